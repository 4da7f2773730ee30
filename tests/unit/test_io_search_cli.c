/*
 * test_io_search_cli.c -- `skidproof search` end to end (build/skidproof,
 * run from the repository root) on tiny searches of the dry landing:
 *  - over mu_max alone, the smallest stop margin is at the lowest
 *    friction: the worst case found lies at the lower bound (a search
 *    that minimised the wrong sign, or never polished, ends elsewhere);
 *  - `skidproof run worst.ini` gives the stop distance, hence the margin,
 *    that search.json reports, and worst.ini holds the worst values;
 *  - the same seed gives the same bytes, -j 1 and -j 2 too; another seed
 *    other evaluations (the seed reaches NLopt);
 *  - locked_time is maximised: the worst is the largest locked time of
 *    evals.csv;
 *  - points that break a relation are rows of their own, their reason is
 *    on stderr, and with none simulated there is no worst.ini (status 1);
 *  - a bad spec is refused with file:line, bad options with status 2,
 *    a locked DIR with status 3.
 */
#include <fcntl.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmocka.h>

#include "out_guard.h"
#include "test_files.h"

#define MU_LO 0.3
#define MU_HI 0.6

/* 16 evaluations: 8 of CRS2's random points, 8 of BOBYQA from the best */
static const char g_mu_text[] =
    "[scenario]\n"
    "abs_unit = on\n"
    "[search]\n"
    "objective = stop_margin\n"
    "runway_m = 700\n"
    "max_evals = 16\n"
    "local_fraction = 0.5\n"
    "runway.mu_max = 0.3, 0.6\n";

/* two keys, two starts: for -j and the seed */
static const char g_two_text[] =
    "[scenario]\n"
    "abs_unit = on\n"
    "[search]\n"
    "objective = stop_margin\n"
    "runway_m = 700\n"
    "max_evals = 12\n"
    "starts = 2\n"
    "runway.mu_max = 0.5, 0.8\n"
    "airframe.mass_kg = 60000, 68000\n";

/* abs off: the wheels lock, for longer on some runways than on others */
static const char g_locked_text[] =
    "[scenario]\n"
    "abs_unit = off\n"
    "[search]\n"
    "objective = locked_time\n"
    "max_evals = 8\n"
    "local_algorithm = none\n"
    "algorithm = GN_DIRECT_L\n"
    "runway.mu_max = 0.2, 0.8\n";

static char g_mu[TEST_PATH_MAX];
static char g_two[TEST_PATH_MAX];
static char g_locked[TEST_PATH_MAX];

static void out_dir(const char *name, char *buf)
{
    test_join_path(buf, TEST_PATH_MAX, test_scratch_dir, name);
}

/* search <spec> --out <out> [extra...], stdout to stdout_file (may be NULL). */
static int search(const char *spec, const char *out, const char *const *extra,
                  const char *stdout_file, char **err)
{
    const char *args[32];
    size_t n = 0;
    args[n++] = "search";
    args[n++] = spec;
    args[n++] = "--out";
    args[n++] = out;
    for (size_t i = 0; extra != NULL && extra[i] != NULL && n < 31; i++) {
        args[n++] = extra[i];
    }
    args[n] = NULL;
    return test_run_cli(args, stdout_file, err);
}

static void search_ok(const char *spec, const char *out, const char *const *extra)
{
    char *err = NULL;
    int rc = search(spec, out, extra, NULL, &err);
    if (rc != 0) {
        fail_msg("search %s: status %d: %s", spec, rc, err != NULL ? err : "");
    }
    free(err);
}

/* The worst object of search.json. */
static const char *worst_of(const char *json)
{
    const char *w = strstr(json, "\"worst\": {");
    assert_non_null(w);
    return w;
}

/* Field f (0-based) of CSV line p as a number (NaN when empty). */
static double csv_number(const char *p, size_t f)
{
    for (size_t i = 0; i < f; i++) {
        p = strchr(p, ',');
        assert_non_null(p);
        p++;
    }
    return *p == ',' || *p == '\n' ? NAN : strtod(p, NULL);
}

static void test_worst_mu_is_at_the_lower_bound(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    out_dir("mu", out);
    search_ok(g_mu, out, (const char *const[]){"--seed", "4", NULL});
    char *json = test_read_in(out, "search.json");
    const char *w = worst_of(json);
    double mu = test_json_number(w, "runway.mu_max");
    double margin = test_json_number(w, "objective");
    /* the bound itself or within a thousandth of the range of it */
    if (!(mu >= MU_LO && mu <= MU_LO + 1e-3 * (MU_HI - MU_LO))) {
        fail_msg("worst mu_max %.17g, expected at the lower bound %.17g", mu, MU_LO);
    }
    assert_int_equal((long)test_json_number(json, "evaluations"), 16);
    /* no evaluation of evals.csv has a smaller margin, and the ones at
     * the upper part of the range have larger ones */
    char *csv = test_read_in(out, "evals.csv");
    size_t rows = 0;
    for (const char *p = strchr(csv, '\n') + 1; *p != '\0'; p = strchr(p, '\n') + 1) {
        double row_mu = csv_number(p, 3);
        double row_margin = csv_number(p, 5);
        assert_true(row_margin >= margin);
        if (row_mu > MU_LO + 0.5 * (MU_HI - MU_LO)) {
            assert_true(row_margin > margin + 10.0);
        }
        rows++;
    }
    assert_int_equal(rows, 16);
    free(csv);
    free(json);
}

static void test_worst_ini_reruns_to_the_same_margin(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char ini[TEST_PATH_MAX];
    char summary_path[TEST_PATH_MAX];
    out_dir("mu", out);
    test_join_path(ini, sizeof ini, out, "worst.ini");
    test_join_path(summary_path, sizeof summary_path, out, "rerun.json");
    const char *run[] = {"run", ini, NULL};
    assert_int_equal(test_run_cli(run, summary_path, NULL), 0);
    char *summary = test_read_file(summary_path);
    assert_non_null(summary);
    char *json = test_read_in(out, "search.json");
    const char *w = worst_of(json);
    double stop_m = test_json_number(summary, "stop_distance_m");
    assert_true(stop_m == test_json_number(w, "stop_distance_m"));
    assert_true(700.0 - stop_m == test_json_number(w, "objective"));
    /* the worst value is in the file, which has no [search] left */
    char *text = test_read_in(out, "worst.ini");
    assert_null(strstr(text, "[search]"));
    char line[96];
    (void)snprintf(line, sizeof line, "mu_max = %.17g\n", test_json_number(w, "runway.mu_max"));
    assert_non_null(strstr(text, line));
    assert_non_null(strstr(summary, "\"scenario\": \"search_mu_worst\""));
    free(text);
    free(json);
    free(summary);
}

static void test_seed_and_jobs(void **state)
{
    (void)state;
    char a[TEST_PATH_MAX];
    char b[TEST_PATH_MAX];
    char c[TEST_PATH_MAX];
    out_dir("two_a", a);
    out_dir("two_b", b);
    out_dir("two_c", c);
    search_ok(g_two, a, (const char *const[]){"--seed", "7", "-j", "1", NULL});
    search_ok(g_two, b, (const char *const[]){"--seed=7", "-j2", NULL});
    search_ok(g_two, c, (const char *const[]){"--seed", "8", "-j", "2", NULL});
    const char *files[] = {"evals.csv", "search.json", "worst.ini"};
    for (size_t i = 0; i < 3; i++) {
        char *x = test_read_in(a, files[i]);
        char *y = test_read_in(b, files[i]);
        assert_string_equal(x, y);
        free(x);
        free(y);
    }
    char *x = test_read_in(a, "evals.csv");
    char *z = test_read_in(c, "evals.csv");
    assert_string_not_equal(x, z);
    /* 12 over two starts, each its own block of rows */
    size_t lines = 0;
    for (const char *p = x; *p != '\0'; p++) {
        lines += *p == '\n';
    }
    assert_int_equal(lines, 13);
    assert_non_null(strstr(x, "\n6,1,global,"));
    free(x);
    free(z);
}

static void test_locked_time_is_maximised(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    out_dir("locked", out);
    search_ok(g_locked, out, NULL);
    char *json = test_read_in(out, "search.json");
    assert_non_null(strstr(json, "\"worst_is\": \"largest\""));
    double worst = test_json_number(worst_of(json), "objective");
    char *csv = test_read_in(out, "evals.csv");
    double max = -1.0;
    double min = INFINITY;
    for (const char *p = strchr(csv, '\n') + 1; *p != '\0'; p = strchr(p, '\n') + 1) {
        double v = csv_number(p, 5);
        max = fmax(max, v);
        min = fmin(min, v);
    }
    assert_true(worst == max);
    assert_true(max > min); /* else the check above tells nothing */
    assert_true(worst > 0.0);
    free(csv);
    free(json);
}

static void test_no_point_simulated(void **state)
{
    (void)state;
    char spec[TEST_PATH_MAX];
    char out[TEST_PATH_MAX];
    char path[TEST_PATH_MAX];
    out_dir("invalid", out);
    /* a patch of mu 0.5 on runways of mu 0.1 to 0.2: never a low patch */
    assert_int_equal(test_write_file(test_scratch_dir, "invalid.ini",
                                     "[runway]\npatch_enabled = true\npatch_start_m = 300\n"
                                     "patch_length_m = 100\npatch_mu_max = 0.5\n[search]\n"
                                     "objective = stop_margin\nrunway_m = 900\nmax_evals = 4\n"
                                     "runway.mu_max = 0.1, 0.2\n", spec, sizeof spec), 0);
    test_expect_cli((const char *const[]){"search", spec, "--out", out, NULL}, 1,
                    "invalid.ini:5: [runway] patch_mu_max: must be below mu_max");
    char *csv = test_read_in(out, "evals.csv");
    assert_non_null(strstr(csv, "\n3,0,local,"));
    assert_non_null(strstr(csv, ",INVALID,,,,,\n"));
    assert_null(strstr(csv, ",ok,"));
    free(csv);
    char *json = test_read_in(out, "search.json");
    assert_non_null(strstr(json, "\"evaluations_failed\": 4"));
    assert_null(strstr(json, "\"scenario\""));
    free(json);
    test_join_path(path, sizeof path, out, "worst.ini");
    assert_false(test_exists(path));
}

static void test_bad_spec_and_options(void **state)
{
    (void)state;
    char bad[TEST_PATH_MAX];
    char out[TEST_PATH_MAX];
    out_dir("bad", out);
    assert_int_equal(test_write_file(test_scratch_dir, "bad.ini",
                                     "[search]\nobjective = stop_margin\nrunway_m = 700\n"
                                     "runway.mu_max = 0.01, 0.6\n", bad, sizeof bad), 0);
    test_expect_cli((const char *const[]){"search", bad, "--out", out, NULL}, 2,
                    "bad.ini:4: [search] runway.mu_max: argument 1 = 0.01 outside the key's "
                    "range [0.05, 1.2]");
    assert_false(test_exists(out)); /* refused before the directory is made */
    test_expect_cli((const char *const[]){"search", g_mu, NULL}, 2, "--out DIR is required");
    test_expect_cli((const char *const[]){"search", "--out", out, NULL}, 2, "missing SPEC.ini");
    test_expect_cli((const char *const[]){"search", g_mu, "--out", out, "--evals", "0", NULL}, 2,
                    "--evals: 0: need at least 1");
    test_expect_cli((const char *const[]){"search", g_mu, "--out", out, "--evals", "x", NULL}, 2,
                    "--evals: value 'x': not a whole number");
    test_expect_cli((const char *const[]){"search", g_two, "--out", out, "--evals", "1", NULL},
                    2, "fewer evaluations than the spec's 2 starts");
    test_expect_cli((const char *const[]){"search", g_mu, "--out", out, "--seed", NULL}, 2,
                    "--seed needs a value");
    test_expect_cli((const char *const[]){"search", g_mu, "--out", out, "--frob", NULL}, 2,
                    "unexpected argument '--frob'");
}

static void test_locked_directory(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char lock[TEST_PATH_MAX];
    out_dir("mu", out);
    test_join_path(lock, sizeof lock, out, OUT_LOCK_NAME);
    int fd = open(lock, O_RDWR | O_CREAT, 0600);
    assert_true(fd >= 0);
    assert_int_equal(flock(fd, LOCK_EX | LOCK_NB), 0);
    test_expect_cli((const char *const[]){"search", g_mu, "--out", out, NULL}, 3,
                    "output directory in use");
    (void)close(fd);
}

static int setup(void **state)
{
    if (test_scratch_setup(state) != 0) {
        return -1;
    }
    return test_write_file(test_scratch_dir, "search_mu.ini", g_mu_text, g_mu, sizeof g_mu) != 0
           || test_write_file(test_scratch_dir, "two.ini", g_two_text, g_two, sizeof g_two) != 0
           || test_write_file(test_scratch_dir, "locked.ini", g_locked_text, g_locked,
                              sizeof g_locked) != 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_worst_mu_is_at_the_lower_bound),
        cmocka_unit_test(test_worst_ini_reruns_to_the_same_margin),
        cmocka_unit_test(test_seed_and_jobs),
        cmocka_unit_test(test_locked_time_is_maximised),
        cmocka_unit_test(test_no_point_simulated),
        cmocka_unit_test(test_bad_spec_and_options),
        cmocka_unit_test(test_locked_directory),
    };
    return cmocka_run_group_tests(tests, setup, test_scratch_teardown);
}
