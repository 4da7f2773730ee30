/*
 * fuzz_attr.h -- attributes shared by the harnesses.
 *
 * FUZZ_ORACLE marks a harness's property checks. They run on every input
 * (often hundreds of times per input), and SanitizerCoverage would trace
 * each of their comparisons: in abs_step that tracing cost more than the
 * controller itself, and an oracle's branches teach the fuzzer nothing the
 * target's own coverage does not (they all pass until one aborts). The
 * attribute drops only the coverage instrumentation: ASan and UBSan still
 * check the oracle's code, and every check still runs. gcc (the replay
 * build) has no coverage instrumentation to drop.
 */
#ifndef SKIDPROOF_FUZZ_ATTR_H
#define SKIDPROOF_FUZZ_ATTR_H

#if defined(__clang__)
/* noinline: inlined into an instrumented caller, the code would be traced. */
#define FUZZ_ORACLE __attribute__((no_sanitize("coverage"), noinline))
#else
#define FUZZ_ORACLE
#endif

#endif /* SKIDPROOF_FUZZ_ATTR_H */
