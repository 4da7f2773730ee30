/*
 * test_io_search_spec.c -- the pieces of `skidproof search` in src/io, in
 * process:
 *  - a [search] section is parsed into the objective, the algorithms, the
 *    budget and the box (as uniform(lo, hi) entries of the key table);
 *  - each bad line is refused through the loader with file:line:
 *    [search] key (a range outside the key's own range, an unknown or
 *    non-numeric key, a bad objective or algorithm, lo >= hi), and the
 *    relations between lines with the line of the key to change;
 *  - the evaluations are shared over the starts without loss;
 *  - the objective: margin, its penalty when not stopped, locked time
 *    maximised through a negative cost, failures steered away from;
 *  - integer keys are rounded; worst.ini has the values, no [search], and
 *    loads as a scenario with them;
 *  - an evals.csv row.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "search_eval.h"
#include "search_spec.h"
#include "test_files.h"

static search_spec_t g_spec;

#define BASE                                                                                 \
    "[scenario]\n"            /* line 1 */                                                   \
    "abs_unit = on\n"         /* 2 */                                                        \
    "[runway]\n"              /* 3 */                                                        \
    "mu_max = 0.4\n"          /* 4 */                                                        \
    "[search]\n"              /* 5 */                                                        \
    "objective = stop_margin\n" /* 6 */                                                      \
    "runway_m = 900\n"        /* 7 */

static int load(const char *name, const char *text, char *err, size_t len)
{
    char path[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, name, text, path, sizeof path), 0);
    err[0] = '\0';
    return search_spec_load(path, &g_spec, err, len);
}

/* The file BASE + extra is refused with a message that contains
 * "<name>:<want>". */
static void expect_refused(const char *extra, const char *want)
{
    char text[2048];
    char err[1024];
    (void)snprintf(text, sizeof text, "%s%s", BASE, extra);
    int rc = load("bad.ini", text, err, sizeof err);
    char full[512];
    (void)snprintf(full, sizeof full, "bad.ini%s", want);
    if (rc != -1 || strstr(err, full) == NULL) {
        fail_msg("[search] ...%s: rc %d, message '%s' (want '%s')", extra, rc, err, full);
    }
}

static void test_spec_is_parsed(void **state)
{
    (void)state;
    char err[1024];
    int rc = load("ok.ini", BASE
                  "algorithm = GN_DIRECT_L\n"
                  "local_algorithm = LN_COBYLA\n"
                  "max_evals = 41\n"
                  "local_fraction = 0.5\n"
                  "starts = 3\n"
                  "runway.mu_max = 0.3, 0.5\n"
                  "sim.plant_substeps = 2, 4\n",
                  err, sizeof err);
    if (rc != 0) {
        fail_msg("%s", err);
    }
    assert_int_equal(g_spec.objective, SEARCH_STOP_MARGIN);
    assert_true(g_spec.runway_m == 900.0);
    assert_string_equal(g_spec.algorithm, "GN_DIRECT_L");
    assert_string_equal(g_spec.local_algorithm, "LN_COBYLA");
    assert_int_equal(g_spec.max_evals, 41);
    assert_int_equal(g_spec.starts, 3);
    assert_int_equal(g_spec.box.disp.count, 2);
    const dispersion_entry_t *e = &g_spec.box.disp.e[0];
    assert_string_equal(e->section, "runway");
    assert_string_equal(e->key, "mu_max");
    assert_true(e->lo == 0.3 && e->hi == 0.5);
    /* the base itself is the scenario file's, without the box */
    assert_true(g_spec.box.base.sc.plant.friction.mu_max_peak == 0.4);

    /* 41 over 3 starts: 14, 14, 13; half of each for the polish */
    size_t total = 0;
    const size_t want_share[] = {14, 14, 13};
    for (size_t k = 0; k < 3; k++) {
        size_t g = 0;
        size_t l = 0;
        assert_int_equal(search_spec_budget(&g_spec, k, &g, &l), 0);
        assert_int_equal(g + l, want_share[k]);
        assert_int_equal(l, want_share[k] / 2);
        total += g + l;
    }
    assert_int_equal(total, 41);
    snprintf(g_spec.local_algorithm, sizeof g_spec.local_algorithm, "none");
    size_t g = 0;
    size_t l = 0;
    assert_int_equal(search_spec_budget(&g_spec, 0, &g, &l), 0);
    assert_int_equal(l, 0);
    assert_int_equal(g, 14);
    g_spec.max_evals = 2; /* fewer evaluations than starts */
    assert_int_equal(search_spec_budget(&g_spec, 0, &g, &l), -1);
}

static void test_defaults(void **state)
{
    (void)state;
    char err[1024];
    assert_int_equal(load("defaults.ini", BASE "runway.mu_max = 0.3, 0.5\n", err, sizeof err), 0);
    assert_string_equal(g_spec.algorithm, "GN_CRS2_LM");
    assert_string_equal(g_spec.local_algorithm, "LN_BOBYQA");
    assert_int_equal(g_spec.max_evals, 200);
    assert_int_equal(g_spec.starts, 1);
    assert_true(g_spec.local_fraction == 0.25);
}

static void test_bad_lines_name_file_line_key(void **state)
{
    (void)state;
    expect_refused("runway.mu_max = 0.01, 0.5\n",
                   ":8: [search] runway.mu_max: argument 1 = 0.01 outside the key's range "
                   "[0.05, 1.2]");
    expect_refused("airframe.mass_kg = 57600, 700000\n",
                   ":8: [search] airframe.mass_kg: argument 2 = 700000 outside the key's range");
    expect_refused("runway.mu_mx = 0.3, 0.5\n",
                   ":8: [search] runway.mu_mx: [runway] mu_mx is not a scenario key");
    expect_refused("scenario.abs_unit = 0, 1\n",
                   ":8: [search] scenario.abs_unit: [scenario] abs_unit is not a numeric key");
    expect_refused("runway.mu_max = 0.5, 0.3\n",
                   ":8: [search] runway.mu_max: need lo < hi (got 0.5, 0.3)");
    expect_refused("runway.mu_max = 0.3\n",
                   ":8: [search] runway.mu_max: value '0.3': expected lo, hi");
    expect_refused("runway.mu_max = 0.3, x\n", ":8: [search] runway.mu_max: hi ' x': not a number");
    expect_refused("objectiv = stop_margin\n", ":8: [search] objectiv: unknown key");
    expect_refused("algorithm = LN_BOBYQA\n",
                   ":8: [search] algorithm: value 'LN_BOBYQA': expected one of GN_CRS2_LM");
    expect_refused("local_algorithm = GN_DIRECT\n",
                   ":8: [search] local_algorithm: value 'GN_DIRECT': expected one of LN_BOBYQA");
    expect_refused("max_evals = 0\n", ":8: [search] max_evals: value '0': not a whole number");
    expect_refused("local_fraction = 1\n", ":8: [search] local_fraction: value '1': not in [0, 1)");
    expect_refused("runway.mu_max = 0.3, 0.5\nrunway.mu_max = 0.3, 0.4\n",
                   ":9: [search] runway.mu_max: duplicate key (first set on line 8)");
}

static void test_bad_objective_and_relations(void **state)
{
    (void)state;
    char err[1024];
    assert_int_equal(load("obj.ini", "[search]\nobjective = stop_distance\nrunway.mu_max = 0.3, 0.5\n",
                          err, sizeof err), -1);
    assert_non_null(strstr(err, "obj.ini:2: [search] objective: value 'stop_distance': expected "
                                "stop_margin or locked_time"));
    assert_int_equal(load("noobj.ini", "[search]\nrunway_m = 900\nrunway.mu_max = 0.3, 0.5\n",
                          err, sizeof err), -1);
    assert_non_null(strstr(err, "noobj.ini: [search] objective: missing"));
    assert_int_equal(load("norunway.ini", "[search]\nobjective = stop_margin\n"
                          "runway.mu_max = 0.3, 0.5\n", err, sizeof err), -1);
    assert_non_null(strstr(err, "norunway.ini: [search] runway_m: missing"));
    assert_int_equal(load("locked.ini", "[search]\nobjective = locked_time\nrunway_m = 900\n"
                          "runway.mu_max = 0.3, 0.5\n", err, sizeof err), -1);
    assert_non_null(strstr(err, "locked.ini:3: [search] runway_m: used only with objective = "
                                "stop_margin"));
    assert_int_equal(load("nokeys.ini", BASE, err, sizeof err), -1);
    assert_non_null(strstr(err, "nokeys.ini: [search]: no searched keys"));
    assert_int_equal(load("starts.ini", BASE "max_evals = 2\nstarts = 3\nrunway.mu_max = 0.3, 0.5\n",
                          err, sizeof err), -1);
    assert_non_null(strstr(err, "starts.ini:9: [search] starts: more starts than max_evals"));
    assert_int_equal(load("ext.ini", "[scenario]\nabs_unit = external\n[external]\n"
                          "address = /tmp/x.sock\n[search]\nobjective = locked_time\n"
                          "runway.mu_max = 0.3, 0.5\n", err, sizeof err), -1);
    assert_non_null(strstr(err, "ext.ini:2: [scenario] abs_unit: external is not supported by "
                                "search"));
    /* the base is checked as `skidproof run` checks it */
    assert_int_equal(load("base.ini", "[runway]\nmu_max = 7\n[search]\nobjective = locked_time\n"
                          "runway.mu_max = 0.3, 0.5\n", err, sizeof err), -1);
    assert_non_null(strstr(err, "base.ini:2: [runway] mu_max: value 7 out of range"));
}

static void summary(sim_summary_t *s, int stopped, double distance_m, double locked_s)
{
    memset(s, 0, sizeof *s);
    s->stopped = stopped;
    s->stop_distance_m = distance_m;
    s->locked_wheel_time_s = locked_s;
}

static void test_objective_values(void **state)
{
    (void)state;
    char err[1024];
    assert_int_equal(load("v.ini", BASE "runway.mu_max = 0.3, 0.5\n", err, sizeof err), 0);
    sim_summary_t s;
    double cost = 0.0;
    summary(&s, 1, 850.0, 0.5);
    assert_true(search_objective_value(&g_spec, MC_SAMPLE_OK, &s, &cost) == 50.0);
    assert_true(cost == 50.0);
    summary(&s, 1, 1000.0, 0.5);
    assert_true(search_objective_value(&g_spec, MC_SAMPLE_OK, &s, &cost) == -100.0);
    /* not stopped: the distance rolled counts, less the penalty */
    summary(&s, 0, 1000.0, 0.5);
    double v = search_objective_value(&g_spec, MC_SAMPLE_OK, &s, &cost);
    assert_true(v == -100.0 - SEARCH_NOT_STOPPED_PENALTY_M);
    assert_true(cost == v);
    summary(&s, 0, 1100.0, 0.5);
    assert_true(search_objective_value(&g_spec, MC_SAMPLE_OK, &s, &cost) < v);
    assert_true(isnan(search_objective_value(&g_spec, MC_SAMPLE_SIM_FAILED, NULL, &cost)));
    assert_true(cost == SEARCH_FAILED_COST);
    assert_int_equal(search_objective_maximised(g_spec.objective), 0);

    g_spec.objective = SEARCH_LOCKED_TIME;
    summary(&s, 1, 850.0, 0.25);
    assert_true(search_objective_value(&g_spec, MC_SAMPLE_OK, &s, &cost) == 0.25);
    assert_true(cost == -0.25); /* the longest lock is the lowest cost */
    assert_int_equal(search_objective_maximised(g_spec.objective), 1);
    assert_string_equal(search_objective_name(g_spec.objective), "locked_time");
}

static void test_worst_ini_and_row(void **state)
{
    (void)state;
    char err[1024];
    char path[TEST_PATH_MAX];
    assert_int_equal(load("w.ini", BASE "runway.mu_max = 0.3, 0.5\nsim.plant_substeps = 2, 4\n"
                          "airframe.mass_kg = 60000, 64000\n", err, sizeof err), 0);
    double x[3] = {0.3125, 2.6, 61000.5};
    search_spec_round(&g_spec, x);
    assert_true(x[1] == 3.0);      /* integer key */
    assert_true(x[2] == 61000.5);  /* number key: untouched */
    test_join_path(path, sizeof path, test_scratch_dir, "w_worst.ini");
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    assert_int_equal(search_spec_write_worst(&g_spec, x, 17, 5, fp, err, sizeof err), 0);
    assert_int_equal(fclose(fp), 0);
    char *text = test_read_file(path);
    assert_non_null(text);
    assert_null(strstr(text, "[search]"));
    assert_null(strstr(text, "objective"));
    assert_non_null(strstr(text, "; skidproof search: worst case, evaluation 17, seed 5"));
    free(text);
    static scenario_file_t f;
    if (scenario_file_load(path, &f, err, sizeof err) != 0) {
        fail_msg("worst.ini does not load: %s", err);
    }
    assert_true(f.sc.plant.friction.mu_max_peak == x[0]);
    assert_int_equal(f.sc.sim.plant_substeps, 3);
    assert_true(f.sc.plant.airframe.mass_kg == 61000.5);
    assert_string_equal(f.name, "w_worst");

    sim_summary_t s;
    summary(&s, 1, 880.25, 0.0);
    s.touchdown_time_s = 0.3;
    search_eval_t e;
    search_eval_fill(&e, &g_spec, 1, SEARCH_PHASE_LOCAL, x, MC_SAMPLE_OK, &s);
    test_join_path(path, sizeof path, test_scratch_dir, "row.csv");
    fp = fopen(path, "w");
    assert_non_null(fp);
    assert_int_equal(search_evals_csv_header(fp, &g_spec), 0);
    assert_int_equal(search_evals_csv_row(fp, &g_spec, 4, &e), 0);
    search_eval_fill(&e, &g_spec, 0, SEARCH_PHASE_GLOBAL, x, MC_SAMPLE_INVALID, NULL);
    assert_int_equal(search_evals_csv_row(fp, &g_spec, 5, &e), 0);
    assert_int_equal(fclose(fp), 0);
    text = test_read_file(path);
    assert_non_null(text);
    assert_string_equal(text,
                        "eval,start,phase,runway.mu_max,sim.plant_substeps,airframe.mass_kg,"
                        "status,objective,stopped,stop_distance_m,locked_wheel_time_s,"
                        "touchdown_time_s\n"
                        "4,1,local,0.3125,3,61000.5,ok,19.75,1,880.25,0,"
                        "0.29999999999999999\n"
                        "5,0,global,0.3125,3,61000.5,INVALID,,,,,\n");
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_spec_is_parsed),
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_bad_lines_name_file_line_key),
        cmocka_unit_test(test_bad_objective_and_relations),
        cmocka_unit_test(test_objective_values),
        cmocka_unit_test(test_worst_ini_and_row),
    };
    return cmocka_run_group_tests(tests, test_scratch_setup, test_scratch_teardown);
}
