/*
 * test_io_cli.c -- the skidproof command end to end (build/skidproof, run
 * from the repository root): exit statuses, error messages naming
 * file:line: [section] key, and no partial output under --out.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cmocka.h>

#include "test_files.h"



/* Run and expect status; stderr must contain want (if not NULL). */
static const char good_ini[] = "[scenario]\nabs_unit = off\n[runway]\nmu_max = 0.6\n"
                               "[sim]\ntrace_decimation = 50\n";
static const char bad_ini[] = "[scenario]\nabs_unit = off\n[runway]\nmu_mx = 0.6\n";

static void test_usage_errors_exit_2(void **state)
{
    (void)state;
    const char *none[] = {NULL};
    test_expect_cli(none, 2, NULL);
    const char *unknown[] = {"fly", NULL};
    test_expect_cli(unknown, 2, "unknown command 'fly'");
    const char *no_file[] = {"run", NULL};
    test_expect_cli(no_file, 2, "missing SCENARIO.ini");
    const char *no_out[] = {"run", "scenarios/dry_off.ini", "--out", NULL};
    test_expect_cli(no_out, 2, "--out needs a directory");
    const char *bad_opt[] = {"campaign", "--fast", "scenarios", NULL};
    test_expect_cli(bad_opt, 2, "unknown option '--fast'");
    const char *empty_dir[] = {"campaign", test_scratch_dir, NULL};
    test_expect_cli(empty_dir, 2, "no *.ini scenario files");
}

static void test_help_and_version_exit_0(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "help.txt");
    const char *help[] = {"--help", NULL};
    assert_int_equal(test_run_cli(help, out, NULL), 0);
    char *text = test_read_file(out);
    assert_non_null(text);
    assert_non_null(strstr(text, "exit status:"));
    assert_non_null(strstr(text, "3  output error"));
    free(text);
    const char *version[] = {"--version", NULL};
    test_expect_cli(version, 0, NULL);
}

static void test_missing_scenario_exit_2_and_no_output(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "out_missing");
    const char *args[] = {"run", "scenarios/no_such_scenario.ini", "--out", out, NULL};
    test_expect_cli(args, 2, "scenarios/no_such_scenario.ini: cannot open: No such file or directory");
    assert_false(test_exists(out));
}

static void test_bad_scenario_keeps_earlier_outputs(void **state)
{
    (void)state;
    char good[TEST_PATH_MAX];
    char bad[TEST_PATH_MAX];
    char out[TEST_PATH_MAX];
    char trace[TEST_PATH_MAX];
    char summary[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, "good.ini", good_ini, good, sizeof good), 0);
    assert_int_equal(test_write_file(test_scratch_dir, "bad.ini", bad_ini, bad, sizeof bad), 0);
    test_join_path(out, sizeof out, test_scratch_dir, "out");
    test_join_path(trace, sizeof trace, out, "trace.csv");
    test_join_path(summary, sizeof summary, out, "summary.json");

    const char *run_good[] = {"run", good, "--out", out, NULL};
    test_expect_cli(run_good, 0, NULL);
    char *trace_before = test_read_file(trace);
    char *summary_before = test_read_file(summary);
    assert_non_null(trace_before);
    assert_non_null(summary_before);
    assert_non_null(strstr(trace_before, "time_s [s]"));
    assert_non_null(strstr(summary_before, "\"stop_distance_m\": "));
    assert_non_null(strstr(summary_before, "\"abs_unit\": \"off\""));

    char want[TEST_PATH_MAX + 64];
    int n = snprintf(want, sizeof want, "%s:4: [runway] mu_mx: unknown key", bad);
    assert_true(n > 0 && (size_t)n < sizeof want);
    const char *run_bad[] = {"run", bad, "--out", out, NULL};
    test_expect_cli(run_bad, 2, want);

    char *trace_after = test_read_file(trace);
    char *summary_after = test_read_file(summary);
    assert_non_null(trace_after);
    assert_non_null(summary_after);
    assert_string_equal(trace_after, trace_before);
    assert_string_equal(summary_after, summary_before);
    assert_int_equal(test_count_entries(out), 2); /* no temporaries */
    free(trace_before);
    free(summary_before);
    free(trace_after);
    free(summary_after);
}

static void test_campaign_with_one_bad_file_writes_nothing(void **state)
{
    (void)state;
    char sdir[TEST_PATH_MAX];
    char out[TEST_PATH_MAX];
    test_join_path(sdir, sizeof sdir, test_scratch_dir, "scen");
    assert_int_equal(mkdir(sdir, 0777), 0);
    assert_int_equal(test_write_file(sdir, "a_off.ini", good_ini, NULL, 0), 0);
    assert_int_equal(test_write_file(sdir, "b_off.ini",
                                     "[runway]\n; comment\nmu_max = 1.7\n", NULL, 0), 0);
    test_join_path(out, sizeof out, test_scratch_dir, "camp");
    const char *args[] = {"campaign", sdir, "--out", out, NULL};
    test_expect_cli(args, 2, "b_off.ini:3: [runway] mu_max: value 1.7 out of range [0.05, 1.2]");
    assert_false(test_exists(out));
}

static void test_campaign_writes_table_csv_and_folders(void **state)
{
    (void)state;
    char a[TEST_PATH_MAX];
    char b[TEST_PATH_MAX];
    char out[TEST_PATH_MAX];
    char path[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, "x_off.ini", good_ini, a, sizeof a), 0);
    assert_int_equal(test_write_file(test_scratch_dir, "x_ideal.ini",
                                     "[scenario]\nabs_unit = ideal\n[runway]\nmu_max = 0.6\n",
                                     b, sizeof b), 0);
    test_join_path(out, sizeof out, test_scratch_dir, "camp_ok");
    char table[TEST_PATH_MAX];
    test_join_path(table, sizeof table, test_scratch_dir, "table.txt");
    const char *args[] = {"campaign", a, b, "--out", out, NULL};
    assert_int_equal(test_run_cli(args, table, NULL), 0);
    char *text = test_read_file(table);
    assert_non_null(text);
    assert_non_null(strstr(text, "x_off"));
    assert_non_null(strstr(text, "off/ideal")); /* the comparison table */
    free(text);
    test_join_path(path, sizeof path, out, "campaign.csv");
    char *csv = test_read_file(path);
    assert_non_null(csv);
    size_t lines = 0;
    for (const char *p = csv; *p != '\0'; p++) {
        lines += *p == '\n';
    }
    assert_int_equal(lines, 3); /* header + 2 scenarios */
    assert_non_null(strstr(csv, "stop_distance_m [m]"));
    free(csv);
    test_join_path(path, sizeof path, out, "x_ideal/summary.json");
    assert_true(test_exists(path));
    test_join_path(path, sizeof path, out, "x_off/trace.csv");
    assert_true(test_exists(path));
}

/* A group whose on run reaches max_time_s before it stops (the ideal has
 * the time to stop): the results table marks the run, the comparison shows
 * the distance it covered as ">m" and gives it no ratio, and says why. */
static void test_comparison_marks_runs_that_never_stopped(void **state)
{
    (void)state;
    char on[TEST_PATH_MAX];
    char ideal[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, "short_on.ini",
                                     "[scenario]\nabs_unit = on\n[runway]\nmu_max = 0.4\n"
                                     "[sim]\nmax_time_s = 8\n",
                                     on, sizeof on), 0);
    assert_int_equal(test_write_file(test_scratch_dir, "short_ideal.ini",
                                     "[scenario]\nabs_unit = ideal\n[runway]\nmu_max = 0.4\n",
                                     ideal, sizeof ideal), 0);
    char table[TEST_PATH_MAX];
    test_join_path(table, sizeof table, test_scratch_dir, "short_table.txt");
    const char *args[] = {"campaign", on, ideal, NULL};
    assert_int_equal(test_run_cli(args, table, NULL), 0);
    char *text = test_read_file(table);
    assert_non_null(text);
    const char *row = strstr(text, "\nshort ");
    if (row == NULL || strstr(text, " (not stopped)\n") == NULL) {
        fail_msg("no comparison row or no marked run:\n%s", text);
    }
    char off_m[16], ideal_m[16], on_m[16], off_r[16], on_r[16];
    assert_int_equal(sscanf(row, "\nshort %*s %15s %15s %15s %15s %15s", off_m, ideal_m, on_m,
                            off_r, on_r), 5);
    assert_string_equal(off_m, "-");
    assert_true(ideal_m[0] != '>');        /* the ideal stopped */
    assert_true(on_m[0] == '>');           /* covered, not stopped */
    assert_string_equal(on_r, "-");        /* no ratio */
    assert_non_null(strstr(text, ">: not stopped by max_time_s"));
    free(text);
}

static void test_output_error_exit_3(void **state)
{
    (void)state;
    char good[TEST_PATH_MAX];
    char blocker[TEST_PATH_MAX];
    char out[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, "good.ini", good_ini, good, sizeof good), 0);
    assert_int_equal(test_write_file(test_scratch_dir, "plain_file", "x", blocker, sizeof blocker), 0);
    test_join_path(out, sizeof out, blocker, "sub");
    const char *args[] = {"run", good, "--out", out, NULL};
    test_expect_cli(args, 3, "cannot create");

    /* summary.json is a directory: trace.csv must not be replaced either. */
    char dir[TEST_PATH_MAX];
    char sj[TEST_PATH_MAX];
    test_join_path(dir, sizeof dir, test_scratch_dir, "blocked");
    assert_int_equal(mkdir(dir, 0777), 0);
    test_join_path(sj, sizeof sj, dir, "summary.json");
    assert_int_equal(mkdir(sj, 0777), 0);
    assert_int_equal(test_write_file(dir, "trace.csv", "old\n", NULL, 0), 0);
    const char *args2[] = {"run", good, "--out", dir, NULL};
    test_expect_cli(args2, 3, "summary.json: cannot replace: is a directory");
    char tr[TEST_PATH_MAX];
    test_join_path(tr, sizeof tr, dir, "trace.csv");
    char *old = test_read_file(tr);
    assert_non_null(old);
    assert_string_equal(old, "old\n");
    free(old);
    assert_int_equal(test_count_entries(dir), 2);
}

static void test_simulation_failure_exit_1(void **state)
{
    (void)state;
    char path[TEST_PATH_MAX];
    /* A soft, undamped main strut under a hard landing bottoms out. */
    assert_int_equal(test_write_file(test_scratch_dir, "bottom.ini",
                                     "[touchdown]\nsink_rate_mps = 4\n[main_strut]\n"
                                     "spring_force_scale_n = 1000\ndamping_quad_ns2pm2 = 0\n"
                                     "damping_linear_nspm = 0\n",
                                     path, sizeof path), 0);
    const char *args[] = {"run", path, NULL};
    test_expect_cli(args, 1, "simulation failed");
}

static void test_keys_prints_reference(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    test_join_path(out, sizeof out, test_scratch_dir, "keys.md");
    const char *args[] = {"keys", NULL};
    assert_int_equal(test_run_cli(args, out, NULL), 0);
    char *text = test_read_file(out);
    assert_non_null(text);
    assert_non_null(strstr(text, "| `mu_max` | number | - | 0.8 | [0.05, 1.2] |"));
    assert_non_null(strstr(text, "### [abs]"));
    free(text);
}

static void test_stdout_write_error_exit_3(void **state)
{
    (void)state;
    if (!test_exists("/dev/full")) {
        skip();
    }
    const char *keys[] = {"keys", NULL};
    assert_int_equal(test_run_cli(keys, "/dev/full", NULL), 3);
    const char *run[] = {"run", "scenarios/dry_ideal.ini", NULL};
    assert_int_equal(test_run_cli(run, "/dev/full", NULL), 3);
    const char *camp[] = {"campaign", "scenarios/dry_ideal.ini", NULL};
    assert_int_equal(test_run_cli(camp, "/dev/full", NULL), 3);
}

static void test_option_forms(void **state)
{
    (void)state;
    char out[TEST_PATH_MAX];
    char arg[TEST_PATH_MAX + 8];
    test_join_path(out, sizeof out, test_scratch_dir, "eq_form");
    int n = snprintf(arg, sizeof arg, "--out=%s", out);
    assert_true(n > 0 && (size_t)n < sizeof arg);
    const char *run_eq[] = {"run", "scenarios/dry_ideal.ini", arg, NULL};
    test_expect_cli(run_eq, 0, NULL);
    char summary[TEST_PATH_MAX];
    test_join_path(summary, sizeof summary, out, "summary.json");
    assert_true(test_exists(summary));
    const char *empty_eq[] = {"run", "scenarios/dry_ideal.ini", "--out=", NULL};
    test_expect_cli(empty_eq, 2, "--out needs a directory");
    const char *camp_empty_eq[] = {"campaign", "scenarios", "--out=", NULL};
    test_expect_cli(camp_empty_eq, 2, "--out needs a directory");
    const char *two[] = {"run", "scenarios/dry_ideal.ini", "scenarios/dry_off.ini", NULL};
    test_expect_cli(two, 2, "unexpected argument");
    const char *keys_arg[] = {"keys", "extra", NULL};
    test_expect_cli(keys_arg, 2, "takes no arguments");
    const char *run_help[] = {"run", "--help", NULL};
    test_expect_cli(run_help, 0, NULL);
    const char *camp_help[] = {"campaign", "-h", NULL};
    test_expect_cli(camp_help, 0, NULL);
    const char *no_scen[] = {"campaign", NULL};
    test_expect_cli(no_scen, 2, "no scenarios given");
    const char *missing_dir[] = {"campaign", "scenarios", "no_such.ini", NULL};
    test_expect_cli(missing_dir, 2, "no_such.ini: cannot open");
}

static void test_campaign_duplicate_names_exit_2(void **state)
{
    (void)state;
    char a[TEST_PATH_MAX];
    char b[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, "n1.ini", "[scenario]\nname = same\n", a, sizeof a), 0);
    assert_int_equal(test_write_file(test_scratch_dir, "n2.ini", "[scenario]\nname = same\n", b, sizeof b), 0);
    const char *args[] = {"campaign", a, b, NULL};
    test_expect_cli(args, 2, "[scenario] name: 'same' already used by");
}

static void test_campaign_output_dir_error_exit_3(void **state)
{
    (void)state;
    char blocker[TEST_PATH_MAX];
    char out[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, "blocker", "x", blocker, sizeof blocker), 0);
    test_join_path(out, sizeof out, blocker, "camp");
    const char *args[] = {"campaign", "scenarios/dry_ideal.ini", "--out", out, NULL};
    test_expect_cli(args, 3, "cannot create");
}

static void test_campaign_with_failed_simulation_exit_1(void **state)
{
    (void)state;
    char bad[TEST_PATH_MAX];
    char good[TEST_PATH_MAX];
    char out[TEST_PATH_MAX];
    char table[TEST_PATH_MAX];
    char path[TEST_PATH_MAX];
    assert_int_equal(test_write_file(test_scratch_dir, "bottom_off.ini",
                                     "[scenario]\ngroup = hard \"landing\", soft strut\nabs_unit = off\n"
                                     "[touchdown]\nsink_rate_mps = 4\n[main_strut]\n"
                                     "spring_force_scale_n = 1000\ndamping_quad_ns2pm2 = 0\n"
                                     "damping_linear_nspm = 0\n",
                                     bad, sizeof bad), 0);
    assert_int_equal(test_write_file(test_scratch_dir, "bottom_on.ini",
                                     "[scenario]\ngroup = hard \"landing\", soft strut\n"
                                     "[runway]\nmu_max = 0.5\n",
                                     good, sizeof good), 0);
    test_join_path(out, sizeof out, test_scratch_dir, "camp_fail");
    test_join_path(table, sizeof table, test_scratch_dir, "fail_table.txt");
    const char *args[] = {"campaign", bad, good, "--out", out, NULL};
    assert_int_equal(test_run_cli(args, table, NULL), 1);
    char *text = test_read_file(table);
    assert_non_null(text);
    assert_non_null(strstr(text, "SIM-FAIL"));
    assert_non_null(strstr(text, "failed")); /* comparison cell of the failed member */
    free(text);
    test_join_path(path, sizeof path, out, "campaign.csv");
    char *csv = test_read_file(path);
    assert_non_null(csv);
    assert_non_null(strstr(csv, "bottom_off,\"hard \"\"landing\"\", soft strut\",off,SIM-FAIL,0,"));
    free(csv);
    test_join_path(path, sizeof path, out, "bottom_off");
    assert_false(test_exists(path)); /* no folder for the failed run */
    test_join_path(path, sizeof path, out, "bottom_on/summary.json");
    assert_true(test_exists(path));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_usage_errors_exit_2),
        cmocka_unit_test(test_help_and_version_exit_0),
        cmocka_unit_test(test_missing_scenario_exit_2_and_no_output),
        cmocka_unit_test(test_bad_scenario_keeps_earlier_outputs),
        cmocka_unit_test(test_campaign_with_one_bad_file_writes_nothing),
        cmocka_unit_test(test_campaign_writes_table_csv_and_folders),
        cmocka_unit_test(test_comparison_marks_runs_that_never_stopped),
        cmocka_unit_test(test_output_error_exit_3),
        cmocka_unit_test(test_simulation_failure_exit_1),
        cmocka_unit_test(test_keys_prints_reference),
        cmocka_unit_test(test_stdout_write_error_exit_3),
        cmocka_unit_test(test_option_forms),
        cmocka_unit_test(test_campaign_duplicate_names_exit_2),
        cmocka_unit_test(test_campaign_output_dir_error_exit_3),
        cmocka_unit_test(test_campaign_with_failed_simulation_exit_1),
    };
    return cmocka_run_group_tests(tests, test_scratch_setup, test_scratch_teardown);
}
