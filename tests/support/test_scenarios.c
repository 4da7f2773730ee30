/* test_scenarios.c -- see test_scenarios.h. */
#include "test_scenarios.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "scenario_ini.h"

static void run_loaded(const char *path, int override, sim_abs_kind_t unit, sim_trace_fn on_row,
                       void *ctx, sim_summary_t *out)
{
    static scenario_file_t f;
    char err[1024] = "";
    if (scenario_file_load(path, &f, err, sizeof err) != 0) {
        fail_msg("%s", err);
    }
    if (override) {
        f.sc.abs_unit = unit;
    }
    if (sim_run_single(&f.sc, on_row, ctx, out, err, sizeof err) != SIM_OK) {
        fail_msg("%s: %s", path, err);
    }
}

void test_run_scenario(const char *path, sim_summary_t *out)
{
    run_loaded(path, 0, SIM_ABS_ON, NULL, NULL, out);
}

void test_run_scenario_as(const char *path, sim_abs_kind_t unit, sim_summary_t *out)
{
    run_loaded(path, 1, unit, NULL, NULL, out);
}

void test_run_scenario_traced(const char *path, sim_trace_fn on_row, void *ctx,
                              sim_summary_t *out)
{
    run_loaded(path, 0, SIM_ABS_ON, on_row, ctx, out);
}
