/*
 * abs_defensive.h -- SQLite-style markers for defensive code that cannot be
 * reached (mk/coverage.mk). In the release build NEVER(x) is (x) and
 * ALWAYS(x) is (x): the check stays and WP proves the code with it. In the
 * coverage and MC/DC builds (SKIDPROOF_COVERAGE) they are the constants 0
 * and 1, so the impossible branch does not exist in the measured build and
 * 100 % branch and MC/DC coverage stay honest. In the debug build
 * (SKIDPROOF_DEBUG: the fuzz harnesses and their corpus replay, mk/fuzz.mk)
 * the impossible outcome aborts, so a fuzzer that reaches it reports a
 * crash instead of the check quietly handling it. Frama-C never sees the
 * debug form (__FRAMAC__): WP proves the release code. Every use says why
 * it cannot happen.
 */
#ifndef SKIDPROOF_ABS_DEFENSIVE_H
#define SKIDPROOF_ABS_DEFENSIVE_H

#ifdef SKIDPROOF_COVERAGE
/* sizeof keeps the operands "used" (no unused-variable warnings) without
 * evaluating them: no code and no branch of x exists in these builds */
#define NEVER(x) ((void)sizeof(x), 0)
#define ALWAYS(x) ((void)sizeof(x), 1)
#elif defined(SKIDPROOF_DEBUG) && !defined(__FRAMAC__)
#include <stdlib.h>
/* the condition's value is kept, so the code after it is the release code */
#define NEVER(x) ((x) ? (abort(), 1) : 0)
#define ALWAYS(x) ((x) ? 1 : (abort(), 0))
#else
#define NEVER(x) (x)
#define ALWAYS(x) (x)
#endif

#endif /* SKIDPROOF_ABS_DEFENSIVE_H */
