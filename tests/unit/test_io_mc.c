/*
 * test_io_mc.c -- the pieces of `skidproof mc` in src/io, in process:
 *  - [dispersion] lines: each distribution accepted; each malformed line,
 *    unknown or non-numeric key and bound outside the key's range refused,
 *    through the loader with file:line: [dispersion] key;
 *  - the draws: the truncated normal never leaves [lo, hi], has the
 *    truncated mean and no mass piled at the bounds (a clamped normal
 *    would); uniform, triangular and choice have their support and mean;
 *    integer keys get whole numbers; sample k depends on (seed, k), each
 *    sample of a run has its own generator seed;
 *  - a sample's values go through the key parser and the cross-field
 *    checks; its scenario.ini has the values in place and no [dispersion];
 *  - percentiles with their order-statistic intervals against a linear
 *    search of the binomial CDF, Clopper-Pearson against the table value;
 *  - samples.csv and stats.json rows and fields.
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
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>

#include "dispersion.h"
#include "ini_rewrite.h"
#include "mc_samples_csv.h"
#include "mc_spec.h"
#include "mc_stats.h"
#include "mc_stats_json.h"
#include "test_files.h"

static dispersion_t g_disp;
static gsl_rng *g_rng;

static void summary_with(sim_summary_t *s, int stopped, double distance_m);

static void scratch_path(const char *name, char *buf, size_t len)
{
    int n = snprintf(buf, len, "%s/%s", test_scratch_dir, name);
    assert_true(n > 0 && (size_t)n < len);
}
static mc_spec_t g_spec;

static int set_line(const char *name, const char *text, char *msg, size_t len)
{
    return dispersion_set(&g_disp, name, text, msg, len);
}

static void expect_refused(const char *name, const char *text, const char *want)
{
    char msg[512] = "";
    int rc = set_line(name, text, msg, sizeof msg);
    if (rc != 2 || strstr(msg, want) == NULL) {
        fail_msg("%s = %s: rc %d, message '%s' (want '%s')", name, text, rc, msg, want);
    }
}

static void test_each_distribution_is_accepted(void **state)
{
    (void)state;
    char msg[512];
    dispersion_init(&g_disp, scenario_keys, scenario_key_count);
    assert_int_equal(set_line("airframe.mass_kg", "normal(64000, 3200, 57600, 70400)", msg,
                              sizeof msg), 0);
    assert_int_equal(set_line("runway.mu_max", " uniform ( 0.3 , 0.5 ) ", msg, sizeof msg), 0);
    assert_int_equal(set_line("environment.headwind_mps", "triangular(-3, 0, 2)", msg,
                              sizeof msg), 0);
    assert_int_equal(set_line("sim.plant_substeps", "choice(2, 3, 4)", msg, sizeof msg), 0);
    assert_int_equal(g_disp.count, 4);
    const dispersion_entry_t *e = &g_disp.e[0];
    assert_int_equal(e->kind, DISP_NORMAL);
    assert_true(e->lo == 57600.0 && e->hi == 70400.0);
    assert_true(g_disp.e[3].lo == 2.0 && g_disp.e[3].hi == 4.0);
    char text[128];
    dispersion_describe(&g_disp.e[1], text, sizeof text);
    assert_string_equal(text, "uniform(0.3, 0.5)");
    dispersion_describe(&g_disp.e[3], text, sizeof text);
    assert_string_equal(text, "choice(2, 3, 4)");
    dispersion_name(&g_disp.e[2], text, sizeof text);
    assert_string_equal(text, "environment.headwind_mps");
    /* truncated descriptions stay terminated */
    dispersion_describe(&g_disp.e[0], text, 12);
    assert_int_equal(strlen(text), 11);
    dispersion_describe(&g_disp.e[0], text, 4);
    assert_string_equal(text, "nor");
    dispersion_describe(&g_disp.e[1], text, 17); /* all but the ")" */
    assert_string_equal(text, "uniform(0.3, 0.5");
    /* the INI text of a value: 17 digits, integers whole, or too long */
    assert_int_equal(dispersion_format(&g_disp.e[0], 0.1, text, sizeof text), 0);
    assert_string_equal(text, "0.10000000000000001");
    assert_int_equal(dispersion_format(&g_disp.e[3], 3.0, text, sizeof text), 0);
    assert_string_equal(text, "3");
    assert_int_equal(dispersion_format(&g_disp.e[0], 0.1, text, 5), -1);
}

static void test_bad_lines_are_refused(void **state)
{
    (void)state;
    dispersion_init(&g_disp, scenario_keys, scenario_key_count);
    expect_refused("mass_kg", "uniform(1, 2)", "expected section.key");
    expect_refused(".mass_kg", "uniform(1, 2)", "expected section.key");
    expect_refused("airframe.", "uniform(1, 2)", "expected section.key");
    expect_refused("airframe.masss_kg", "uniform(1, 2)", "[airframe] masss_kg is not a scenario key");
    expect_refused("scenario.abs_unit", "choice(1, 2)", "is not a numeric key");
    expect_refused("runway.wet_speed_enabled", "choice(0, 1)", "is not a numeric key");
    expect_refused("runway.mu_max", "0.4", "expected normal(...)");
    expect_refused("runway.mu_max", "", "expected normal(...)");
    expect_refused("runway.mu_max", " \t ", "expected normal(...)");
    expect_refused("runway.mu_max", "()", "unknown distribution");
    expect_refused("a_section_name_longer_than_the_loader_would_ever_pass_on_to_us_xxxxx.mu_max",
                   "uniform(1, 2)", "expected section.key");
    expect_refused("runway.a_key_name_longer_than_the_loader_would_ever_pass_on_to_us_xxxxxxxx",
                   "uniform(1, 2)", "expected section.key");
    expect_refused("runway.mu_max", "uniform(0.3, 0.5", "expected normal(...)");
    expect_refused("runway.mu_max", "gamma(2, 3)", "unknown distribution");
    expect_refused("runway.mu_max", "uniform(0.3)", "uniform(lo, hi) takes 2 arguments");
    expect_refused("runway.mu_max", "uniform(0.3, 0.4, 0.5)", "takes 2 arguments");
    expect_refused("runway.mu_max", "choice(0.3)", "takes 2 to 16 values");
    expect_refused("runway.mu_max",
                   "choice(0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1)",
                   "takes 2 to 16 values");
    expect_refused("runway.mu_max", "uniform(0.3, x)", "argument 2 ' x': not a number");
    expect_refused("runway.mu_max", "uniform(0.5, 0.3)", "need lo < hi");
    expect_refused("runway.mu_max", "uniform(0.01, 0.5)",
                   "argument 1 = 0.01 outside the key's range [0.05, 1.2]");
    expect_refused("airframe.mass_kg", "normal(64000, 3200, 57600, 700000)",
                   "argument 4 = 700000 outside the key's range [1000, 600000]");
    expect_refused("airframe.mass_kg", "normal(64000, 0, 57600, 70400)", "sd = 0 must be > 0");
    expect_refused("airframe.mass_kg", "normal(80000, 3200, 57600, 70400)", "lo <= mean <= hi");
    expect_refused("airframe.mass_kg", "normal(50000, 3200, 57600, 70400)", "lo <= mean <= hi");
    expect_refused("airframe.mass_kg", "normal(64000, 3200, 70400, 57600)", "need lo < hi");
    expect_refused("runway.mu_max", "triangular(0.3, 0.6, 0.5)", "lo <= mode <= hi");
    expect_refused("runway.mu_max", "triangular(0.3, 0.2, 0.5)", "lo <= mode <= hi");
    expect_refused("runway.mu_max", "triangular(0.5, 0.5, 0.5)", "need lo < hi");
    expect_refused("sim.plant_substeps", "choice(2, 2.5)", "choice value 2.5: the key is an integer");
    assert_int_equal(g_disp.count, 0);
    char msg[256];
    for (int i = 0; i < DISPERSION_MAX; i++) {
        assert_int_equal(set_line("runway.mu_max", "uniform(0.3, 0.5)", msg, sizeof msg), 0);
    }
    expect_refused("runway.slip_peak", "uniform(0.1, 0.15)", "more than 32 dispersed keys");
}

/* A spec file in the scratch directory, loaded with mc_spec_load. */
static int load_spec(const char *name, const char *text, char *err, size_t len)
{
    char path[TEST_PATH_MAX];
    static char keep[8][TEST_PATH_MAX]; /* the spec keeps its path */
    static size_t next;
    assert_int_equal(test_write_file(test_scratch_dir, name, text, path, sizeof path), 0);
    char *slot = keep[next++ % 8];
    (void)snprintf(slot, TEST_PATH_MAX, "%s", path);
    return mc_spec_load(slot, &g_spec, err, len);
}

static void expect_spec_error(const char *text, const char *want)
{
    char err[1024] = "";
    if (load_spec("bad.ini", text, err, sizeof err) == 0 || strstr(err, want) == NULL) {
        fail_msg("loaded or wrong message '%s' (want '%s')", err, want);
    }
}

static void test_spec_errors_name_file_line_key(void **state)
{
    (void)state;
    expect_spec_error("[runway]\nmu_max = 0.4\n\n[dispersion]\nairframe.mass_kg = normal(64000, "
                      "3200, 57600, 700000)\n",
                      "bad.ini:5: [dispersion] airframe.mass_kg: argument 4 = 700000 outside");
    expect_spec_error("[dispersion]\nrunway.mu_max = uniform(0.3, 0.5)\nrunway.mu_max = "
                      "uniform(0.3, 0.6)\n",
                      "bad.ini:3: [dispersion] runway.mu_max: duplicate key (first set on line 2)");
    expect_spec_error("[runway]\nmu_max = 0.4\n", "bad.ini: [dispersion]: no dispersed keys");
    expect_spec_error("[scenario]\nabs_unit = external\n[external]\naddress = /tmp/x.sock\n"
                      "[dispersion]\nrunway.mu_max = uniform(0.3, 0.5)\n",
                      "bad.ini:2: [scenario] abs_unit: external is not supported by mc");
    /* the base is checked as skidproof run checks it */
    expect_spec_error("[runway]\nmu_max = 1.7\n[dispersion]\nrunway.slip_peak = uniform(0.1, "
                      "0.15)\n",
                      "bad.ini:2: [runway] mu_max: value 1.7 out of range");
}

static double mean_of(const double *v, size_t n)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++) {
        s += v[i];
    }
    return s / (double)n;
}

#define DRAWS 20000

/* Entry i's values over DRAWS samples of seed 7. */
static void draw_column(const dispersion_t *d, size_t col, double *out)
{
    double values[DISPERSION_MAX];
    for (size_t k = 0; k < DRAWS; k++) {
        dispersion_draw(d, g_rng, 7, k, values);
        out[k] = values[col];
    }
}

static void test_truncated_normal_stays_inside_without_atoms(void **state)
{
    (void)state;
    static double v[DRAWS];
    char msg[256];
    dispersion_init(&g_disp, scenario_keys, scenario_key_count);
    /* an asymmetric window: 1 sd below the mean, 0.25 sd above */
    const double mean = 64000.0;
    const double sd = 4000.0;
    const double lo = 60000.0;
    const double hi = 65000.0;
    assert_int_equal(set_line("airframe.mass_kg", "normal(64000, 4000, 60000, 65000)", msg,
                              sizeof msg), 0);
    draw_column(&g_disp, 0, v);
    size_t at_bounds = 0;
    for (size_t k = 0; k < DRAWS; k++) {
        if (!(v[k] >= lo && v[k] <= hi)) {
            fail_msg("draw %zu = %.17g outside [%g, %g]", k, v[k], lo, hi);
        }
        at_bounds += v[k] == lo || v[k] == hi;
    }
    /* an untruncated normal clamped to the window would put ~20 % of the
     * draws on the bounds */
    assert_true(at_bounds <= 2);
    double a = (lo - mean) / sd;
    double b = (hi - mean) / sd;
    double z = gsl_cdf_ugaussian_P(b) - gsl_cdf_ugaussian_P(a);
    double want = mean + sd * (gsl_ran_ugaussian_pdf(a) - gsl_ran_ugaussian_pdf(b)) / z;
    double got = mean_of(v, DRAWS);
    /* sd of the truncated distribution is below (hi - lo) / 2: 5 standard errors */
    assert_true(fabs(got - want) < 5.0 * 2500.0 / sqrt((double)DRAWS));
}

static void test_other_distributions(void **state)
{
    (void)state;
    static double v[DRAWS];
    char msg[256];
    dispersion_init(&g_disp, scenario_keys, scenario_key_count);
    assert_int_equal(set_line("runway.mu_max", "uniform(0.3, 0.5)", msg, sizeof msg), 0);
    assert_int_equal(set_line("environment.headwind_mps", "triangular(-3, 0, 9)", msg,
                              sizeof msg), 0);
    assert_int_equal(set_line("sim.plant_substeps", "choice(2, 3, 5)", msg, sizeof msg), 0);
    assert_int_equal(set_line("faults.fault_seed", "uniform(1, 1000)", msg, sizeof msg), 0);
    assert_int_equal(set_line("runway.slip_peak", "triangular(0.1, 0.1, 0.2)", msg, sizeof msg),
                     0);
    draw_column(&g_disp, 0, v);
    for (size_t k = 0; k < DRAWS; k++) {
        assert_true(v[k] >= 0.3 && v[k] < 0.5);
    }
    assert_true(fabs(mean_of(v, DRAWS) - 0.4) < 0.003);
    draw_column(&g_disp, 1, v);
    for (size_t k = 0; k < DRAWS; k++) {
        assert_true(v[k] >= -3.0 && v[k] <= 9.0);
    }
    assert_true(fabs(mean_of(v, DRAWS) - 2.0) < 0.1); /* (lo + mode + hi) / 3 */
    draw_column(&g_disp, 2, v);
    size_t count[6] = {0};
    for (size_t k = 0; k < DRAWS; k++) {
        assert_true(v[k] == 2.0 || v[k] == 3.0 || v[k] == 5.0);
        count[(int)v[k]]++;
    }
    const int choices[] = {2, 3, 5};
    for (size_t c = 0; c < 3; c++) {
        assert_true(fabs((double)count[choices[c]] / DRAWS - 1.0 / 3.0) < 0.02);
    }
    draw_column(&g_disp, 3, v);
    for (size_t k = 0; k < DRAWS; k++) {
        assert_true(v[k] == floor(v[k]) && v[k] >= 1.0 && v[k] <= 1000.0);
    }
    draw_column(&g_disp, 4, v);
    for (size_t k = 0; k < DRAWS; k++) {
        assert_true(v[k] >= 0.1 && v[k] <= 0.2);
    }
    assert_true(fabs(mean_of(v, DRAWS) - 0.4 / 3.0) < 0.003);
}

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a;
    uint32_t y = *(const uint32_t *)b;
    return (x > y) - (x < y);
}

static void test_sample_depends_on_seed_and_index(void **state)
{
    (void)state;
    char msg[256];
    dispersion_init(&g_disp, scenario_keys, scenario_key_count);
    assert_int_equal(set_line("runway.mu_max", "uniform(0.3, 0.5)", msg, sizeof msg), 0);
    double a[DISPERSION_MAX];
    double b[DISPERSION_MAX];
    double c[DISPERSION_MAX];
    dispersion_draw(&g_disp, g_rng, 1, 5, a);
    dispersion_draw(&g_disp, g_rng, 1, 6, b);
    dispersion_draw(&g_disp, g_rng, 2, 5, c);
    assert_true(a[0] != b[0]);
    assert_true(a[0] != c[0]);
    /* the same (seed, k) again, after other draws: the same value */
    dispersion_draw(&g_disp, g_rng, 1, 5, b);
    assert_true(a[0] == b[0]);
    /* no two samples of a run share a generator seed */
    static uint32_t seeds[100000];
    for (uint32_t k = 0; k < 100000; k++) {
        seeds[k] = dispersion_sample_seed(1, k);
    }
    qsort(seeds, 100000, sizeof seeds[0], cmp_u32);
    for (uint32_t k = 1; k < 100000; k++) {
        assert_true(seeds[k] != seeds[k - 1]);
    }
    /* the documented derivation, by value */
    assert_int_equal(dispersion_sample_seed(0, 0), 0u);
    assert_int_equal(dispersion_sample_seed(1, 0), 0x92CA2F0Eu);
    assert_int_equal(dispersion_sample_seed(7, 3), 0x21DC9DAAu);
}

static void test_sample_applies_values_and_rechecks(void **state)
{
    (void)state;
    char err[1024];
    assert_int_equal(load_spec("spec.ini",
                               "[runway]\nmu_max = 0.4\npatch_enabled = true\npatch_mu_max = 0.05\n"
                               "[dispersion]\nairframe.mass_kg = uniform(60000, 68000)\n"
                               "runway.patch_mu_max = uniform(0.05, 0.6)\n"
                               "sim.plant_substeps = choice(2, 3)\n",
                               err, sizeof err),
                     0);
    static scenario_file_t f;
    double values[3] = {61234.567890123456, 0.1, 3.0};
    assert_int_equal(mc_spec_sample(&g_spec, values, &f, err, sizeof err), 0);
    assert_true(f.sc.plant.airframe.mass_kg == 61234.567890123456);
    assert_int_equal(f.sc.sim.plant_substeps, 3);
    assert_string_equal(err, "");
    /* a patch as slippery as the runway breaks a relation: invalid sample */
    values[1] = 0.5;
    assert_int_equal(mc_spec_sample(&g_spec, values, &f, err, sizeof err), -1);
    assert_non_null(strstr(err, "spec.ini:4: [runway] patch_mu_max: must be below mu_max"));
    /* a value outside the key's range never comes from a draw, but apply
     * still refuses it through the key parser */
    values[1] = 0.2;
    values[0] = 1e9;
    assert_int_equal(mc_spec_sample(&g_spec, values, &f, err, sizeof err), -1);
    assert_non_null(strstr(err, "[airframe] mass_kg: value 1000000000 out of range"));
}

static void test_sample_scenario_file(void **state)
{
    (void)state;
    char err[1024];
    /* a byte-order mark, a key set in the base, a key only dispersed, a
     * second [dispersion] block, comments */
    assert_int_equal(load_spec("base.ini",
                               "\xEF\xBB\xBF; the base\n[runway]\nmu_max\t= 0.4 ; wet\n"
                               "[dispersion]\nrunway.mu_max = uniform(0.3, 0.5)\n"
                               "[airframe]\n# kept\nchord_m = 4.17\n"
                               "[dispersion]\nairframe.mass_kg = uniform(60000, 68000)\n",
                               err, sizeof err),
                     0);
    char path[TEST_PATH_MAX];
    scratch_path("sample.ini", path, sizeof path);
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    double values[2] = {0.35, 61000.5};
    assert_int_equal(mc_spec_write_sample(&g_spec, values, 12, 9, fp, err, sizeof err), 0);
    assert_int_equal(fclose(fp), 0);
    char *text = test_read_file(path);
    assert_non_null(text);
    assert_non_null(strstr(text, "; skidproof mc: sample 12, seed 9\n; the base\n[runway]\n"
                                 "; skidproof mc: sample 12, seed 9\nmu_max = 0.34999999999999998\n"));
    assert_non_null(strstr(text, "[airframe]\n# kept\nchord_m = 4.17\n"));
    assert_non_null(strstr(text, "[airframe]\nmass_kg = 61000.5\n"));
    assert_non_null(strstr(text, "[scenario]\nname = base_sample_12\n"));
    assert_null(strstr(text, "dispersion"));
    assert_null(strstr(text, "\xEF\xBB\xBF"));
    free(text);
    static scenario_file_t f;
    assert_int_equal(scenario_file_load(path, &f, err, sizeof err), 0);
    assert_true(f.sc.plant.friction.mu_max_peak == 0.35);
    assert_true(f.sc.plant.airframe.mass_kg == 61000.5);
    assert_string_equal(f.name, "base_sample_12");
}

static void test_long_name_and_full_disk(void **state)
{
    (void)state;
    char err[1024];
    /* a 63-character name has no room for _sample_K: it is kept */
    assert_int_equal(load_spec("long.ini",
                               "[scenario]\nname = "
                               "a_name_of_sixty_three_characters_which_is_the_most_it_can_hold\n"
                               "[dispersion]\nrunway.mu_max = uniform(0.3, 0.5)\n",
                               err, sizeof err),
                     0);
    FILE *fp = tmpfile();
    assert_non_null(fp);
    double values[1] = {0.4};
    assert_int_equal(mc_spec_write_sample(&g_spec, values, 3, 1, fp, err, sizeof err), 0);
    (void)fclose(fp);
    /* writes to a full disk: every writer says so */
    FILE *full = fopen("/dev/full", "w");
    assert_non_null(full);
    assert_int_equal(setvbuf(full, NULL, _IONBF, 0), 0);
    sim_summary_t s;
    summary_with(&s, 1, 800.0);
    assert_int_equal(mc_samples_csv_header(full, &g_spec.disp), -1);
    assert_int_equal(mc_samples_csv_row(full, &g_spec.disp, 0, values, MC_SAMPLE_OK, &s), -1);
    mc_stats_t st;
    assert_int_equal(mc_stats_init(&st, 0, NAN), 0);
    const mc_run_info_t info = {"long.ini", 0, 1};
    assert_int_equal(mc_stats_json_write(full, &st, &info, &g_spec.disp), -1);
    mc_stats_free(&st);
    (void)fclose(full);
    /* a store that does not fit in memory */
    assert_int_equal(mc_stats_init(&st, (size_t)-1 / sizeof(double) / 10 - 1, NAN), -1);
}

static void test_rewrite_errors(void **state)
{
    (void)state;
    char err[512];
    FILE *fp = tmpfile();
    assert_non_null(fp);
    ini_subst_t subs[INI_REWRITE_MAX + 1];
    for (size_t i = 0; i <= INI_REWRITE_MAX; i++) {
        subs[i] = (ini_subst_t){"runway", "mu_max", "0.4"};
    }
    assert_int_equal(ini_rewrite("scenarios/dry_on.ini", fp, NULL, subs, INI_REWRITE_MAX + 1,
                                 "n", err, sizeof err), -1);
    assert_non_null(strstr(err, "more than 40 keys"));
    assert_int_equal(ini_rewrite("no/such.ini", fp, NULL, subs, 1, "n", err, sizeof err), -1);
    assert_non_null(strstr(err, "no/such.ini: cannot open"));
    /* a directory opens but cannot be read */
    assert_int_equal(ini_rewrite("scenarios", fp, NULL, subs, 1, "n", err, sizeof err), -1);
    assert_non_null(strstr(err, "scenarios: cannot read"));
    (void)fclose(fp);
    /* a stream that cannot be written */
    FILE *ro = fopen("scenarios/dry_on.ini", "r");
    assert_non_null(ro);
    assert_int_equal(ini_rewrite("scenarios/dry_on.ini", ro, NULL, subs, 1, "n", err, sizeof err),
                     -1);
    assert_non_null(strstr(err, "write error"));
    (void)fclose(ro);
}

/* The interval ranks by a linear search of the binomial CDF. */
static void ranks_by_search(double p, size_t n, size_t *lo, size_t *hi)
{
    *lo = 0;
    *hi = 0;
    for (size_t r = 1; r <= n; r++) {
        double f = gsl_cdf_binomial_P((unsigned)(r - 1), p, (unsigned)n); /* P(X <= r-1) */
        if (f <= 0.025) {
            *lo = r;
        }
        if (*hi == 0 && f >= 0.975) {
            *hi = r;
        }
    }
}

static void test_quantile_intervals(void **state)
{
    (void)state;
    static double x[1000];
    for (size_t i = 0; i < 1000; i++) {
        x[i] = (double)i;
    }
    const size_t sizes[] = {1, 8, 72, 200, 368, 1000};
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        for (size_t qi = 0; qi < MC_QUANTILE_COUNT; qi++) {
            size_t n = sizes[s];
            double p = mc_quantile_levels[qi];
            mc_quantile_t q;
            mc_quantile_estimate(x, n, p, 0.95, &q);
            size_t lo = 0;
            size_t hi = 0;
            ranks_by_search(p, n, &lo, &hi);
            if (q.rank_lo != lo || q.rank_hi != hi) {
                fail_msg("n %zu p %g: ranks %zu %zu, search %zu %zu", n, p, q.rank_lo,
                         q.rank_hi, lo, hi);
            }
            assert_true(q.value >= 0.0 && q.value <= (double)(n - 1));
            assert_true(q.coverage >= 0.95);
            assert_true(lo == 0 ? isnan(q.ci_lo) : q.ci_lo == (double)(lo - 1));
            assert_true(hi == 0 ? isnan(q.ci_hi) : q.ci_hi == (double)(hi - 1));
        }
    }
    /* p1 has a lower bound from 368 samples on, not at 367 */
    mc_quantile_t q;
    mc_quantile_estimate(x, 367, 0.01, 0.95, &q);
    assert_int_equal(q.rank_lo, 0);
    mc_quantile_estimate(x, 368, 0.01, 0.95, &q);
    assert_int_equal(q.rank_lo, 1);
    mc_quantile_estimate(x, 200, 0.5, 0.95, &q);
    assert_int_equal(q.rank_lo, 86);
    assert_int_equal(q.rank_hi, 115);
    assert_true(q.value == 99.5);
    mc_quantile_estimate(x, 0, 0.5, 0.95, &q);
    assert_true(isnan(q.value) && isnan(q.ci_lo) && isnan(q.coverage));
}

static void test_proportions(void **state)
{
    (void)state;
    mc_proportion_t p;
    mc_proportion_estimate(5, 100, 0.95, &p);
    assert_true(p.p == 0.05);
    assert_true(fabs(p.ci_lo - 0.01643) < 5e-5 && fabs(p.ci_hi - 0.11284) < 5e-5);
    mc_proportion_estimate(0, 200, 0.95, &p);
    assert_true(p.ci_lo == 0.0 && fabs(p.ci_hi - 0.01828) < 5e-5);
    mc_proportion_estimate(200, 200, 0.95, &p);
    assert_true(p.ci_hi == 1.0 && fabs(p.ci_lo - 0.98172) < 5e-5);
    mc_proportion_estimate(0, 0, 0.95, &p);
    assert_true(isnan(p.p) && isnan(p.ci_lo) && isnan(p.ci_hi));
}

static void summary_with(sim_summary_t *s, int stopped, double distance_m)
{
    memset(s, 0, sizeof *s);
    s->stopped = stopped;
    s->stop_distance_m = distance_m;
    s->stop_time_s = 20.0;
    s->ideal_stop_distance_m = NAN;
    s->antiskid_efficiency = 0.95;
    s->touchdown_speed_mps = 69.0;
}

static void test_stats_and_outputs(void **state)
{
    (void)state;
    mc_stats_t st;
    assert_int_equal(mc_stats_init(&st, 3, 900.0), 0);
    sim_summary_t s;
    summary_with(&s, 1, 800.0);
    mc_stats_add(&st, MC_SAMPLE_OK, &s);
    summary_with(&s, 1, 1000.0);
    s.wheels_locked = 1;
    s.violations = 0x5u; /* two requirements */
    mc_stats_add(&st, MC_SAMPLE_OK, &s);
    summary_with(&s, 0, 700.0); /* not stopped: an overrun, no stop distance */
    mc_stats_add(&st, MC_SAMPLE_OK, &s);
    mc_stats_add(&st, MC_SAMPLE_INVALID, NULL);
    mc_stats_add(&st, MC_SAMPLE_SIM_FAILED, NULL);
    /* the fourth touchdown speed is beyond the capacity: counted, not stored */
    summary_with(&s, 1, 900.0);
    mc_stats_add(&st, MC_SAMPLE_OK, &s);
    assert_int_equal(st.samples, 6);
    assert_int_equal(st.ok, 4);
    assert_int_equal(st.invalid, 1);
    assert_int_equal(st.sim_failed, 1);
    assert_int_equal(st.overrun, 2);
    assert_int_equal(st.not_stopped, 1);
    assert_int_equal(st.locked, 1);
    assert_int_equal(st.violated, 1);
    mc_metric_stats_t ms;
    mc_stats_metric(&st, 0, &ms); /* stop_distance_m: the stopped ones */
    assert_int_equal(ms.n, 3);
    assert_true(ms.min == 800.0 && ms.max == 1000.0 && ms.mean == 900.0 && ms.sd == 100.0);
    assert_true(ms.q[2].value == 900.0);
    mc_stats_metric(&st, 7, &ms); /* touchdown_speed_mps: the capacity */
    assert_int_equal(ms.n, 3);
    mc_stats_metric(&st, 2, &ms); /* ideal_stop_distance_m: all NaN */
    assert_int_equal(ms.n, 0);
    assert_true(isnan(ms.mean) && isnan(ms.min) && isnan(ms.sd));

    /* stats.json: every field, null for what has no value */
    char path[TEST_PATH_MAX];
    scratch_path("stats.json", path, sizeof path);
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    dispersion_init(&g_disp, scenario_keys, scenario_key_count);
    char msg[256];
    assert_int_equal(set_line("runway.mu_max", "uniform(0.3, 0.5)", msg, sizeof msg), 0);
    const mc_run_info_t info = {"spec.ini", 6, 3};
    assert_int_equal(mc_stats_json_write(fp, &st, &info, &g_disp), 0);
    assert_int_equal(fclose(fp), 0);
    char *text = test_read_file(path);
    assert_non_null(text);
    const char *want[] = {"\"samples\": 6,", "\"seed\": 3,", "\"runway.mu_max\": \"uniform(0.3, 0.5)\"",
                          "\"samples_ok\": 4,", "\"samples_invalid\": 1,",
                          "\"samples_sim_failed\": 1,", "\"stop_distance_m\": {\n      \"n\": 3,",
                          "\"p50\": 900,", "\"p99_ci\": {", "\"ideal_stop_distance_m\": {\n      "
                          "\"n\": 0,\n      \"mean\": null,", "\"runway_m\": 900,",
                          "\"stop_beyond_runway\": {\n      \"count\": 2,\n      \"n\": 4,",
                          "\"wheel_lock\": {", "\"violation\": {", "\"not_stopped\": {"};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        if (strstr(text, want[i]) == NULL) {
            fail_msg("stats.json lacks '%s':\n%s", want[i], text);
        }
    }
    free(text);
    mc_stats_free(&st);
    /* without a runway no overrun probability */
    assert_int_equal(mc_stats_init(&st, 1, NAN), 0);
    fp = tmpfile();
    assert_non_null(fp);
    assert_int_equal(mc_stats_json_write(fp, &st, &info, &g_disp), 0);
    (void)fclose(fp);
    mc_stats_free(&st);
    assert_int_equal(mc_stats_init(&st, (size_t)-1 / 4, NAN), -1);
}

static void test_samples_csv_rows(void **state)
{
    (void)state;
    char msg[256];
    dispersion_init(&g_disp, scenario_keys, scenario_key_count);
    assert_int_equal(set_line("runway.mu_max", "uniform(0.3, 0.5)", msg, sizeof msg), 0);
    assert_int_equal(set_line("sim.plant_substeps", "choice(2, 3)", msg, sizeof msg), 0);
    char path[TEST_PATH_MAX];
    scratch_path("samples.csv", path, sizeof path);
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    sim_summary_t s;
    summary_with(&s, 1, 812.25);
    s.violations = 0x3u;
    double values[2] = {0.1 + 0.2, 3.0};
    assert_int_equal(mc_samples_csv_header(fp, &g_disp), 0);
    assert_int_equal(mc_samples_csv_row(fp, &g_disp, 0, values, MC_SAMPLE_OK, &s), 0);
    assert_int_equal(mc_samples_csv_row(fp, &g_disp, 1, values, MC_SAMPLE_INVALID, NULL), 0);
    assert_int_equal(mc_samples_csv_row(fp, &g_disp, 2, values, MC_SAMPLE_SIM_FAILED, &s), 0);
    assert_int_equal(fclose(fp), 0);
    char *text = test_read_file(path);
    assert_non_null(text);
    assert_non_null(strstr(text, "sample,runway.mu_max,sim.plant_substeps,status,stopped,"
                                 "wheels_locked,stop_distance_m,"));
    assert_non_null(strstr(text, "\n0,0.30000000000000004,3,ok,1,0,812.25,20,,0,0,0.94999999999999996,"
                                 "0,69,0,2,SR-05 SYS-01\n"));
    assert_non_null(strstr(text, "\n1,0.30000000000000004,3,INVALID,,,,,,,,,,,,,\n"));
    assert_non_null(strstr(text, "\n2,0.30000000000000004,3,SIM-FAIL,,,,,,,,,,,,,\n"));
    /* every row has the header's number of fields */
    size_t commas[4] = {0};
    size_t row = 0;
    for (const char *p = text; *p != '\0' && row < 4; p++) {
        commas[row] += *p == ',';
        row += *p == '\n';
    }
    assert_true(commas[1] == commas[0] && commas[2] == commas[0] && commas[3] == commas[0]);
    free(text);
    assert_string_equal(mc_sample_status_text(MC_SAMPLE_OK), "ok");
}

static int setup(void **state)
{
    (void)gsl_set_error_handler_off();
    g_rng = dispersion_rng_alloc();
    return g_rng == NULL ? -1 : test_scratch_setup(state);
}

static int teardown(void **state)
{
    gsl_rng_free(g_rng);
    return test_scratch_teardown(state);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_each_distribution_is_accepted),
        cmocka_unit_test(test_bad_lines_are_refused),
        cmocka_unit_test(test_spec_errors_name_file_line_key),
        cmocka_unit_test(test_truncated_normal_stays_inside_without_atoms),
        cmocka_unit_test(test_other_distributions),
        cmocka_unit_test(test_sample_depends_on_seed_and_index),
        cmocka_unit_test(test_sample_applies_values_and_rechecks),
        cmocka_unit_test(test_sample_scenario_file),
        cmocka_unit_test(test_long_name_and_full_disk),
        cmocka_unit_test(test_rewrite_errors),
        cmocka_unit_test(test_quantile_intervals),
        cmocka_unit_test(test_proportions),
        cmocka_unit_test(test_stats_and_outputs),
        cmocka_unit_test(test_samples_csv_rows),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
