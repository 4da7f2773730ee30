/*
 * test_scenarios.h -- closed-loop test helper: load a scenario file through
 * the same loader as the CLI and simulate it (no trace, no ideal rerun).
 */
#ifndef SKIDPROOF_TEST_SCENARIOS_H
#define SKIDPROOF_TEST_SCENARIOS_H

#include "sim.h"

/* Load path and run it; fails the current cmocka test on any error. */
void test_run_scenario(const char *path, sim_summary_t *out);

/* The same scenario run with another unit (abs_unit = off / ideal / on). */
void test_run_scenario_as(const char *path, sim_abs_kind_t unit, sim_summary_t *out);

/* The same as test_run_scenario with every trace row passed to on_row. */
void test_run_scenario_traced(const char *path, sim_trace_fn on_row, void *ctx,
                              sim_summary_t *out);

#endif /* SKIDPROOF_TEST_SCENARIOS_H */
