/*
 * test_io_mc_cli.c -- `skidproof mc` end to end (build/skidproof, run from
 * the repository root) on a tiny Monte-Carlo of 8 dry landings:
 *  - -j 1 and -j 2 write the same samples.csv and stats.json bytes;
 *  - --sample K writes DIR/sample_K/{scenario.ini,trace.csv,summary.json},
 *    its row on stdout equals row K of samples.csv, its summary.json has
 *    the row's figures, and `skidproof run` on its scenario.ini gives the
 *    same summary;
 *  - the truncated normal's column stays inside [lo, hi];
 *  - stats.json has every field, p50 within [min, max];
 *  - a bad dispersion line is refused with file:line: [dispersion] key;
 *  - samples whose values break a relation (INVALID) or whose simulation
 *    fails (SIM-FAIL) are rows of their own and make the status 1;
 *  - the lock, stale temporaries, SIGINT, output errors and bad options.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "out_guard.h"
#include "test_files.h"

#define N_SAMPLES "8"

static const char g_spec_text[] =
    "; a tiny Monte-Carlo of the dry landing\n"
    "[scenario]\n"
    "abs_unit = on\n"
    "\n"
    "[runway]\n"
    "mu_max = 0.6\n"
    "\n"
    "[dispersion]\n"
    "airframe.mass_kg = normal(64000, 3200, 60000, 66000)\n"
    "runway.mu_max = uniform(0.4, 0.8)\n"
    "environment.headwind_mps = triangular(-3, 0, 2)\n"
    "faults.fault_seed = uniform(1, 1000)\n";

static char g_spec[TEST_PATH_MAX];

static void write_spec(const char *name, const char *text, char *path)
{
    assert_int_equal(test_write_file(test_scratch_dir, name, text, path, TEST_PATH_MAX), 0);
}

/* mc <spec> --samples 8 --seed 3 --out <out> [extra...]; stdout to out_file. */
static int mc(const char *spec, const char *out, const char *const *extra, const char *out_file,
              char **err)
{
    const char *args[32];
    size_t n = 0;
    args[n++] = "mc";
    args[n++] = spec;
    args[n++] = "--samples";
    args[n++] = N_SAMPLES;
    args[n++] = "--seed";
    args[n++] = "3";
    args[n++] = "--out";
    args[n++] = out;
    for (size_t i = 0; extra != NULL && extra[i] != NULL && n < 31; i++) {
        args[n++] = extra[i];
    }
    args[n] = NULL;
    return test_run_cli(args, out_file, err);
}

/* Line k (0-based) of text into a heap string. */
static char *line_of(const char *text, size_t k)
{
    const char *p = text;
    for (size_t i = 0; i < k && p != NULL; i++) {
        p = strchr(p, '\n');
        p = p != NULL ? p + 1 : NULL;
    }
    assert_non_null(p);
    size_t len = strcspn(p, "\n");
    char *line = malloc(len + 1);
    assert_non_null(line);
    memcpy(line, p, len);
    line[len] = '\0';
    return line;
}

/* Field f (0-based) of a CSV line without quotes, into buf. */
static void field_of(const char *line, size_t f, char *buf, size_t len)
{
    const char *p = line;
    for (size_t i = 0; i < f; i++) {
        p = strchr(p, ',');
        assert_non_null(p);
        p++;
    }
    size_t n = strcspn(p, ",");
    assert_true(n < len);
    memcpy(buf, p, n);
    buf[n] = '\0';
}

/* Index of column name in the header line. */
static size_t column(const char *header, const char *name)
{
    size_t f = 0;
    char buf[128];
    for (;;) {
        field_of(header, f, buf, sizeof buf);
        if (strcmp(buf, name) == 0) {
            return f;
        }
        f++;
    }
}

static void test_parallel_equals_serial(void **state)
{
    (void)state;
    char j1[TEST_PATH_MAX];
    char j2[TEST_PATH_MAX];
    test_join_path(j1, sizeof j1, test_scratch_dir, "j1");
    test_join_path(j2, sizeof j2, test_scratch_dir, "j2");
    const char *one[] = {"-j", "1", "--runway-m", "700", NULL};
    const char *two[] = {"-j2", "--runway-m=700", NULL};
    char *err = NULL;
    int rc = mc(g_spec, j1, one, NULL, &err);
    if (rc != 0) {
        fail_msg("mc -j 1: status %d: %s", rc, err);
    }
    free(err);
    assert_int_equal(mc(g_spec, j2, two, NULL, NULL), 0);
    const char *files[] = {"samples.csv", "stats.json"};
    for (size_t i = 0; i < 2; i++) {
        char *a = test_read_in(j1, files[i]);
        char *b = test_read_in(j2, files[i]);
        assert_string_equal(a, b);
        free(a);
        free(b);
    }
    /* nine lines: the header and one row per sample, in index order */
    char *csv = test_read_in(j1, "samples.csv");
    size_t lines = 0;
    for (const char *p = csv; *p != '\0'; p++) {
        lines += *p == '\n';
    }
    assert_int_equal(lines, 9);
    for (size_t k = 0; k < 8; k++) {
        char *row = line_of(csv, k + 1);
        char idx[16];
        field_of(row, 0, idx, sizeof idx);
        assert_int_equal(strtol(idx, NULL, 10), (long)k);
        free(row);
    }
    free(csv);
}

static void test_truncated_normal_column_stays_inside(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "j1");
    char *csv = test_read_in(out, "samples.csv");
    char *header = line_of(csv, 0);
    size_t mass = column(header, "airframe.mass_kg");
    size_t seed = column(header, "faults.fault_seed");
    size_t status = column(header, "status");
    for (size_t k = 0; k < 8; k++) {
        char *row = line_of(csv, k + 1);
        char buf[64];
        field_of(row, mass, buf, sizeof buf);
        double v = strtod(buf, NULL);
        if (!(v > 60000.0 && v < 66000.0)) {
            /* on a bound: a normal clamped to the window, not truncated */
            fail_msg("sample %zu: mass %s outside (60000, 66000)", k, buf);
        }
        field_of(row, seed, buf, sizeof buf);
        assert_null(strchr(buf, '.')); /* an integer key: a whole number */
        field_of(row, status, buf, sizeof buf);
        assert_string_equal(buf, "ok");
        free(row);
    }
    free(header);
    free(csv);
}

static void test_stats_fields(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "j1");
    char *json = test_read_in(out, "stats.json");
    const char *keys[] = {"\"samples\": 8,", "\"seed\": 3,", "\"generator\": \"gsl mt19937\"",
                          "\"seed_derivation\": ", "\"samples_ok\": 8,", "\"confidence\": ",
                          "\"runway_m\": 700,", "\"stop_beyond_runway\": {", "\"wheel_lock\": {",
                          "\"violation\": {", "\"interval\": \"Clopper-Pearson\""};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        if (strstr(json, keys[i]) == NULL) {
            fail_msg("stats.json lacks %s", keys[i]);
        }
    }
    const char *metrics[] = {"stop_distance_m", "locked_wheel_time_s", "max_slip_after_spinup",
                             "antiskid_efficiency", "violations_count"};
    const char *fields[] = {"n", "mean", "sd", "min", "max", "p1", "p5", "p50", "p95", "p99"};
    for (size_t m = 0; m < sizeof metrics / sizeof metrics[0]; m++) {
        char want[96];
        (void)snprintf(want, sizeof want, "\"%s\": {", metrics[m]);
        const char *obj = strstr(strstr(json, "\"metrics\""), want);
        assert_non_null(obj);
        const char *end = strstr(obj, "\"p99_ci\"");
        assert_non_null(end);
        for (size_t f = 0; f < sizeof fields / sizeof fields[0]; f++) {
            char key[32];
            (void)snprintf(key, sizeof key, "\"%s\": ", fields[f]);
            const char *at = strstr(obj, key);
            if (at == NULL || at > end) {
                fail_msg("%s lacks %s", metrics[m], fields[f]);
            }
        }
        assert_non_null(strstr(obj, "\"p50_ci\": {"));
        double lo = test_json_number(obj, "min");
        double hi = test_json_number(obj, "max");
        double p50 = test_json_number(obj, "p50");
        assert_true(test_json_number(obj, "n") == 8.0);
        if (!(p50 >= lo && p50 <= hi)) {
            fail_msg("%s: p50 %g outside [%g, %g]", metrics[m], p50, lo, hi);
        }
    }
    free(json);
}

static void test_one_sample_reproduces_its_row(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char row_file[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "j1");
    test_join_path(row_file, sizeof row_file, test_scratch_dir, "row5.csv");
    const char *args[] = {"mc", g_spec, "--sample", "5", "--seed", "3", "--out", out, NULL};
    char *err = NULL;
    int rc = test_run_cli(args, row_file, &err);
    if (rc != 0) {
        fail_msg("mc --sample 5: status %d: %s", rc, err);
    }
    free(err);
    char *csv = test_read_in(out, "samples.csv");
    char *got = test_read_file(row_file);
    assert_non_null(got);
    char *want_header = line_of(csv, 0);
    char *want_row = line_of(csv, 6);
    char *got_header = line_of(got, 0);
    char *got_row = line_of(got, 1);
    assert_string_equal(got_header, want_header);
    assert_string_equal(got_row, want_row);

    /* the folder: scenario.ini, trace.csv, summary.json with the row's figures */
    char dir[TEST_PATH_MAX];
    test_join_path(dir, sizeof dir, out, "sample_5");
    assert_int_equal(test_count_entries(dir), 3);
    char *summary = test_read_in(dir, "summary.json");
    const char *figures[] = {"stop_distance_m", "max_slip_after_spinup", "antiskid_efficiency"};
    for (size_t i = 0; i < 3; i++) {
        char value[64];
        char want[128];
        field_of(want_row, column(want_header, figures[i]), value, sizeof value);
        (void)snprintf(want, sizeof want, "\"%s\": %s,", figures[i], value);
        if (strstr(summary, want) == NULL) {
            fail_msg("summary.json lacks %s", want);
        }
    }
    char *trace = test_read_in(dir, "trace.csv");
    assert_true(strncmp(trace, "time_s", 6) == 0);
    free(trace);

    /* skidproof run on the scenario file: the same summary */
    char ini[TEST_PATH_MAX];
    char run_out[TEST_PATH_MAX];
    test_join_path(ini, sizeof ini, dir, "scenario.ini");
    test_join_path(run_out, sizeof run_out, test_scratch_dir, "run5.json");
    const char *run[] = {"run", ini, NULL};
    assert_int_equal(test_run_cli(run, run_out, NULL), 0);
    char *again = test_read_file(run_out);
    assert_non_null(again);
    assert_string_equal(again, summary);
    char *text = test_read_in(dir, "scenario.ini");
    assert_null(strstr(text, "[dispersion]"));
    assert_non_null(strstr(text, "; skidproof mc: sample 5, seed 3\n"));
    free(text);
    free(again);
    free(summary);
    free(want_header);
    free(want_row);
    free(got_header);
    free(got_row);
    free(got);
    free(csv);
}

static void test_bad_dispersion_line_is_refused(void **state)
{
    (void)state;
    char bad[TEST_PATH_MAX];
    char out[TEST_PATH_MAX];
    write_spec("bad.ini",
               "[runway]\nmu_max = 0.6\n[dispersion]\n"
               "airframe.mass_kg = normal(64000, 3200, 57600, 700000)\n",
               bad);
    test_join_path(out, sizeof out, test_scratch_dir, "bad_out");
    const char *args[] = {"mc", bad, "--samples", "8", "--out", out, NULL};
    test_expect_cli(args, 2,
               "bad.ini:4: [dispersion] airframe.mass_kg: argument 4 = 700000 outside the key's "
               "range [1000, 600000]");
    assert_false(test_exists(out)); /* refused before anything is written */
    write_spec("bad2.ini", "[dispersion]\nrunway.mu_mx = uniform(0.3, 0.5)\n", bad);
    test_expect_cli(args, 2, "bad2.ini:2: [dispersion] runway.mu_mx: [runway] mu_mx is not a scenario key");
}

static void test_failed_samples_are_rows(void **state)
{
    (void)state;
    char spec[TEST_PATH_MAX];
    char out[TEST_PATH_MAX];
    /* a patch at least as slippery as the runway is refused; a 600 t
     * aircraft bottoms its struts */
    write_spec("fail.ini",
               "[runway]\nmu_max = 0.4\npatch_enabled = true\n[dispersion]\n"
               "runway.patch_mu_max = uniform(0.05, 0.8)\n"
               "airframe.mass_kg = choice(64000, 600000)\n",
               spec);
    test_join_path(out, sizeof out, test_scratch_dir, "fail_out");
    char *err = NULL;
    /* 24 samples: each kind at least once for any seed but with odds of
     * about 1 in 500 (the test uses seed 3, which has all three) */
    const char *more[] = {"--samples", "24", NULL};
    assert_int_equal(mc(spec, out, more, NULL, &err), 1);
    assert_non_null(strstr(err, "drawn values refused"));
    assert_non_null(strstr(err, "[runway] patch_mu_max: must be below mu_max"));
    assert_non_null(strstr(err, "simulation failed"));
    assert_non_null(strstr(err, "more failed samples not shown (samples.csv, status)"));
    free(err);
    char *csv = test_read_in(out, "samples.csv");
    char *header = line_of(csv, 0);
    size_t status = column(header, "status");
    long invalid = -1;
    long failed = -1;
    size_t ok = 0;
    for (size_t k = 0; k < 24; k++) {
        char *row = line_of(csv, k + 1);
        char buf[32];
        field_of(row, status, buf, sizeof buf);
        invalid = invalid < 0 && strcmp(buf, "INVALID") == 0 ? (long)k : invalid;
        failed = failed < 0 && strcmp(buf, "SIM-FAIL") == 0 ? (long)k : failed;
        ok += strcmp(buf, "ok") == 0;
        free(row);
    }
    assert_true(invalid >= 0 && failed >= 0 && ok > 0);
    char *json = test_read_in(out, "stats.json");
    assert_null(strstr(json, "\"samples_invalid\": 0,"));
    assert_null(strstr(json, "\"samples_sim_failed\": 0,"));
    free(json);
    /* each again alone: the same row, status 1 */
    const long ks[2] = {invalid, failed};
    for (size_t i = 0; i < 2; i++) {
        char k[16];
        char row_file[TEST_PATH_MAX];
        (void)snprintf(k, sizeof k, "%ld", ks[i]);
        test_join_path(row_file, sizeof row_file, test_scratch_dir, "row_fail.csv");
        const char *one[] = {"mc", spec, "--sample", k, "--seed", "3", "--out", out, NULL};
        assert_int_equal(test_run_cli(one, row_file, NULL), 1);
        char *got = test_read_file(row_file);
        assert_non_null(got);
        char *got_row = line_of(got, 1);
        char *want_row = line_of(csv, (size_t)ks[i] + 1);
        assert_string_equal(got_row, want_row);
        free(got_row);
        free(want_row);
        free(got);
    }
    free(header);
    free(csv);
}

static void test_lock_and_stale_temporaries(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char stale[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "locked");
    assert_int_equal(mkdir(out, 0777), 0);
    char err[512];
    int fd = -1;
    assert_int_equal(out_dir_lock(out, &fd, err, sizeof err), 0);
    char *msg = NULL;
    assert_int_equal(mc(g_spec, out, NULL, NULL, &msg), 3);
    assert_non_null(strstr(msg, "in use by another campaign"));
    free(msg);
    out_dir_unlock(fd);
    assert_int_equal(test_write_file(out, ".samples.csv.tmpAbC123", "half", stale, sizeof stale),
                     0);
    /* --quiet wins over --progress, whatever their order */
    const char *quiet[] = {"--quiet", "--progress", "-j", "2", NULL};
    char *progress = NULL;
    assert_int_equal(mc(g_spec, out, quiet, NULL, &progress), 0);
    assert_null(strstr(progress, "mc: "));
    free(progress);
    assert_false(test_exists(stale));
    /* lock file, samples.csv, stats.json */
    assert_int_equal(test_count_entries(out), 3);
}

static void test_progress_and_summary(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char table[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "progress");
    test_join_path(table, sizeof table, test_scratch_dir, "summary.txt");
    const char *forced[] = {"--progress", "--runway-m", "650.5", NULL};
    char *err = NULL;
    assert_int_equal(mc(g_spec, out, forced, table, &err), 0);
    assert_non_null(strstr(err, "mc: 8/8 done, 0 failed, "));
    free(err);
    char *text = test_read_file(table);
    assert_non_null(text);
    assert_non_null(strstr(text, "mc: 8 samples of "));
    assert_non_null(strstr(text, "stop_distance_m (8 stopped): mean "));
    assert_non_null(strstr(text, "P(stop beyond 650 m or no stop) = "));
    assert_non_null(strstr(text, "P(wheel lock) = "));
    assert_non_null(strstr(text, "P(SR or SYS violation) = "));
    free(text);
}

/* A long mc in the background, stopped by sig once its temporaries exist. */
static void stop_with(int sig, const char *name)
{
    char out[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, name);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        int null_fd = open("/dev/null", O_WRONLY);
        (void)dup2(null_fd, 1);
        (void)dup2(null_fd, 2);
        execl(test_cli_binary(), test_cli_binary(), "mc", g_spec, "--samples", "100000", "--out",
              out, "-j", "2", (char *)NULL);
        _exit(127);
    }
    /* the lock file and the two temporaries, then a little running */
    char csv[TEST_PATH_MAX];
    test_join_path(csv, sizeof csv, out, "samples.csv");
    for (int tries = 0; tries < 4000 && test_count_entries(out) < 3; tries++) {
        struct timespec ms = {0, 1000000L};
        (void)nanosleep(&ms, NULL);
    }
    struct timespec settle = {0, 200000000L};
    (void)nanosleep(&settle, NULL);
    assert_int_equal(kill(pid, sig), 0);
    int wstatus = 0;
    assert_int_equal(waitpid(pid, &wstatus, 0), pid);
    assert_true(WIFEXITED(wstatus));
    assert_int_equal(WEXITSTATUS(wstatus), 128 + sig);
    assert_false(test_exists(csv));
    assert_int_equal(test_count_entries(out), 1); /* the lock file only */
}

static void test_signals_leave_no_outputs(void **state)
{
    (void)state;
    stop_with(SIGINT, "interrupted");
    stop_with(SIGTERM, "terminated");
}

/* The CLI with one resource limited (RLIMIT_NOFILE, RLIMIT_AS); stdout to
 * out_file or /dev/null. Returns the exit status, stderr in *err. */
static int run_limited(const char *const *args, int resource, rlim_t limit, const char *out_file,
                       char **err)
{
    char se[TEST_PATH_MAX];
    test_join_path(se, sizeof se, test_scratch_dir, "limited_err.txt");
    int o = open(out_file != NULL ? out_file : "/dev/null", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int e = open(se, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    assert_true(o >= 0 && e >= 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        struct rlimit lim = {limit, limit};
        if (dup2(o, 1) < 0 || dup2(e, 2) < 0 || close(o) != 0 || close(e) != 0
            || setrlimit(resource, &lim) != 0) {
            _exit(126);
        }
        char *argv[32];
        size_t n = 0;
        argv[n++] = (char *)test_cli_binary();
        for (size_t i = 0; args[i] != NULL && n < 31; i++) {
            argv[n++] = (char *)args[i];
        }
        argv[n] = NULL;
        execv(argv[0], argv);
        _exit(127);
    }
    (void)close(o);
    (void)close(e);
    int wstatus = 0;
    assert_int_equal(waitpid(pid, &wstatus, 0), pid);
    assert_true(WIFEXITED(wstatus));
    *err = test_read_file(se);
    assert_non_null(*err);
    return WEXITSTATUS(wstatus);
}

static void expect_limited(const char *const *args, int resource, rlim_t limit, int status,
                           const char *want)
{
    char *err = NULL;
    int rc = run_limited(args, resource, limit, NULL, &err);
    if (rc != status || strstr(err, want) == NULL) {
        fail_msg("limit %lu: status %d (want %d), stderr: %s (want '%s')", (unsigned long)limit,
                 rc, status, err, want);
    }
    free(err);
}

static void test_resource_limits(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "limited");
    const char *all[] = {"mc", g_spec, "--samples", "8", "--out", out, NULL};
    /* 0-2 and the lock (3): no descriptor left to look for temporaries */
    expect_limited(all, RLIMIT_NOFILE, 4, 3, "limited: cannot open: Too many open files");
    /* samples.csv's temporary (4) but not stats.json's */
    expect_limited(all, RLIMIT_NOFILE, 5, 3, "stats.json: cannot create: Too many open files");
    /* both temporaries but no pipe to a worker */
    expect_limited(all, RLIMIT_NOFILE, 6, 1, "cannot start a worker");
    assert_int_equal(test_count_entries(out), 1); /* nothing left but the lock */
    /* --sample: the spec cannot be read again for the sample's file */
    const char *one[] = {"mc", g_spec, "--sample", "1", "--out", out, NULL};
    expect_limited(one, RLIMIT_NOFILE, 5, 3, "tiny.ini: cannot open: Too many open files");
    /* the metrics of 10^8 samples do not fit in 256 MB */
    const char *huge[] = {"mc", g_spec, "--samples", "100000000", "--out", out, NULL};
    expect_limited(huge, RLIMIT_AS, 256UL << 20, 1,
                   "out of memory for the metrics of 100000000 samples (80 bytes each)");
}

static void test_full_stdout_and_files_in_the_way(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "full");
    const char *all[] = {"mc", g_spec, "--samples", "8", "--out", out, NULL};
    char *err = NULL;
    assert_int_equal(test_run_cli(all, "/dev/full", &err), 3);
    assert_non_null(strstr(err, "stdout: write error"));
    free(err);
    const char *one[] = {"mc", g_spec, "--sample", "1", "--samples", "8", "--out", out, NULL};
    err = NULL;
    assert_int_equal(test_run_cli(one, "/dev/full", &err), 3);
    assert_non_null(strstr(err, "stdout: write error"));
    free(err);
    /* a directory where the sample's summary.json or scenario.ini goes */
    char sample[TEST_PATH_MAX];
    char in_way[TEST_PATH_MAX];
    test_join_path(sample, sizeof sample, out, "sample_1");
    test_join_path(in_way, sizeof in_way, sample, "summary.json");
    test_remove_tree(in_way); /* the file the run above wrote */
    assert_int_equal(mkdir(in_way, 0777), 0);
    test_expect_cli(one, 3, "summary.json: cannot replace: is a directory");
    test_join_path(in_way, sizeof in_way, sample, "scenario.ini");
    test_remove_tree(in_way);
    assert_int_equal(mkdir(in_way, 0777), 0);
    test_expect_cli(one, 3, "scenario.ini: cannot replace: is a directory");
}

static void test_too_long_sample_path_exits_3(void **state)
{
    (void)state;
    /* DIR/.skidproof.lock fits in 4095 characters, DIR/sample_5/scenario.ini not */
    char out[TEST_PATH_MAX];
    int n = snprintf(out, sizeof out, "%s", test_scratch_dir);
    assert_true(n > 0 && n < 4075 - 201);
    while (strlen(out) < 4075 - 201) {
        size_t len = strlen(out);
        (void)snprintf(out + len, sizeof out - len, "/%.200s",
                       "dddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddd"
                       "dddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddd"
                       "dddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddddd");
    }
    size_t len = strlen(out);
    out[len] = '/';
    memset(out + len + 1, 'e', 4075 - len - 1);
    out[4075] = '\0';
    const char *one[] = {"mc", g_spec, "--sample", "5", "--out", out, NULL};
    test_expect_cli(one, 3, "/sample_5/scenario.ini: path too long");
}

static void test_output_errors(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char in_way[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "in_the_way");
    test_join_path(in_way, sizeof in_way, out, "stats.json");
    assert_int_equal(mkdir(out, 0777), 0);
    assert_int_equal(mkdir(in_way, 0777), 0);
    char *err = NULL;
    assert_int_equal(mc(g_spec, out, NULL, NULL, &err), 3);
    assert_non_null(strstr(err, "stats.json: cannot replace: is a directory"));
    free(err);
    char csv[TEST_PATH_MAX];
    test_join_path(csv, sizeof csv, out, "samples.csv");
    assert_false(test_exists(csv)); /* all or nothing */
    /* --out below a file */
    char file_out[TEST_PATH_MAX];
    test_join_path(file_out, sizeof file_out, g_spec, "out");
    err = NULL;
    assert_int_equal(mc(g_spec, file_out, NULL, NULL, &err), 3);
    assert_non_null(strstr(err, "cannot create"));
    free(err);
    /* --sample K where the sample's folder is a file */
    char sample_file[TEST_PATH_MAX];
    test_join_path(sample_file, sizeof sample_file, out, "sample_2");
    assert_int_equal(test_write_file(out, "sample_2", "x", NULL, 0), 0);
    const char *one[] = {"mc", g_spec, "--sample", "2", "--out", out, NULL};
    test_expect_cli(one, 3, "sample_2: cannot create");
}

static void test_bad_options(void **state)
{
    (void)state;
    const char *cases[][10] = {
        {"mc", NULL},
        {"mc", g_spec, "--samples", "8", NULL},
        {"mc", g_spec, "--out", "x", NULL},
        {"mc", g_spec, "--out", "x", "--samples", "0", NULL},
        {"mc", g_spec, "--out", "x", "--samples", "8x", NULL},
        {"mc", g_spec, "--out", "x", "--samples", "8", "--seed", "-1"},
        {"mc", g_spec, "--out", "x", "--samples", "8", "--seed=4294967296", NULL},
        {"mc", g_spec, "--out", "x", "--samples", "8", "--sample", "8"},
        {"mc", g_spec, "--out", "x", "--samples", "8", "--runway-m", "0"},
        {"mc", g_spec, "--out", "x", "--samples", "8", "--runway-m", NULL},
        {"mc", g_spec, "--out", "x", "--samples", "8", "--frobnicate", NULL},
        {"mc", g_spec, g_spec, "--out", "x", "--samples", "8", NULL},
        {"mc", g_spec, "--out", "x", "--samples", "8", "-j", "0"},
        {"mc", g_spec, "--out", "x", "--samples", "8", "--sample=", NULL},
        {"mc", "no/such.ini", "--out", "x", "--samples", "8", NULL},
        {"mc", g_spec, "--out", "x", "--samplesX", "8", NULL},
        {"mc", g_spec, "--out", "x", "--samples", "abc", NULL},
        {"mc", g_spec, "--out", "x", "--samples", NULL},
        {"mc", g_spec, "--out", "x", "--samples", "8", "--seed", NULL},
        {"mc", g_spec, "--out", "x", "--samples", "8", "--runway-m", "abc"},
    };
    const char *want[] = {
        "missing SPEC.ini", "--out DIR is required", "--samples N is required",
        "--samples: 0: need at least 1", "--samples: value '8x': not a whole number",
        "--seed: value '-1'", "--seed: value '4294967296': not a whole number in [0, 4294967295]",
        "--sample 8: not below --samples", "--runway-m: value '0'", "--runway-m needs a value",
        "unexpected argument '--frobnicate'", "unexpected argument", "-j: value '0'",
        "--sample needs a value", "no/such.ini: cannot open",
        "unexpected argument '--samplesX'", "--samples: value 'abc': not a whole number",
        "--samples needs a value", "--seed needs a value", "--runway-m: value 'abc'",
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        test_expect_cli(cases[i], 2, want[i]);
    }
    const char *help[] = {"mc", "--help", NULL};
    test_expect_cli(help, 0, NULL);
    const char *h[] = {"mc", g_spec, "-h", NULL};
    test_expect_cli(h, 0, NULL);
}

static int setup(void **state)
{
    int rc = test_scratch_setup(state);
    if (rc == 0) {
        rc = test_write_file(test_scratch_dir, "tiny.ini", g_spec_text, g_spec, sizeof g_spec);
    }
    return rc;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_parallel_equals_serial),
        cmocka_unit_test(test_truncated_normal_column_stays_inside),
        cmocka_unit_test(test_stats_fields),
        cmocka_unit_test(test_one_sample_reproduces_its_row),
        cmocka_unit_test(test_bad_dispersion_line_is_refused),
        cmocka_unit_test(test_failed_samples_are_rows),
        cmocka_unit_test(test_lock_and_stale_temporaries),
        cmocka_unit_test(test_progress_and_summary),
        cmocka_unit_test(test_signals_leave_no_outputs),
        cmocka_unit_test(test_resource_limits),
        cmocka_unit_test(test_full_stdout_and_files_in_the_way),
        cmocka_unit_test(test_too_long_sample_path_exits_3),
        cmocka_unit_test(test_output_errors),
        cmocka_unit_test(test_bad_options),
    };
    return cmocka_run_group_tests(tests, setup, test_scratch_teardown);
}
