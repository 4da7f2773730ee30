/*
 * test_io_edges.c -- edge cases of the io helpers: strict value parsing,
 * scenario file lists, output-set limits, trace/summary write errors and
 * the remaining cross-field checks of scenario files.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cmocka.h>

#include "out_file.h"
#include "scenario_ini.h"
#include "scenario_list.h"
#include "summary_json.h"
#include "test_files.h"
#include "trace_csv.h"
#include "value_parse.h"



static void test_value_parse_integers_and_bools(void **state)
{
    (void)state;
    long v = 0;
    int b = 0;
    const char *why = NULL;
    assert_int_equal(value_parse_long(" 42 ", &v, &why), 0);
    assert_int_equal(v, 42);
    assert_int_equal(value_parse_long("99999999999999999999999", &v, &why), -1);
    assert_string_equal(why, "integer out of representable range");
    assert_int_equal(value_parse_long("", &v, &why), -1);
    assert_string_equal(why, "empty value");
    static const char *const yes[] = {"true", "YES", "On", "1", " yes "};
    static const char *const no[] = {"false", "No", "OFF", "0"};
    for (size_t i = 0; i < sizeof yes / sizeof yes[0]; i++) {
        assert_int_equal(value_parse_bool(yes[i], &b, &why), 0);
        assert_int_equal(b, 1);
    }
    for (size_t i = 0; i < sizeof no / sizeof no[0]; i++) {
        assert_int_equal(value_parse_bool(no[i], &b, &why), 0);
        assert_int_equal(b, 0);
    }
    assert_int_equal(value_parse_bool("2", &b, &why), -1);
    double d = 0.0;
    assert_int_equal(value_parse_double(" -2.5e3 ", &d, &why), 0);
    assert_true(d == -2500.0);
    assert_int_equal(value_parse_double("   ", &d, &why), -1);
}

static void test_value_parse_pairs(void **state)
{
    (void)state;
    double xs[3];
    double ys[3];
    size_t n = 0;
    const char *why = NULL;
    assert_int_equal(value_parse_pairs("0:0, 0.5 : 1 ,1:0.7", xs, ys, 3, &n, &why), 0);
    assert_int_equal(n, 3);
    assert_true(xs[1] == 0.5 && ys[1] == 1.0 && ys[2] == 0.7);
    assert_int_equal(value_parse_pairs("0:0,0.1:0.5,0.2:1,1:0.7", xs, ys, 3, &n, &why), -1);
    assert_string_equal(why, "too many points");
    assert_int_equal(value_parse_pairs("0:0;1:1", xs, ys, 3, &n, &why), -1);
    assert_int_equal(value_parse_pairs("0:x", xs, ys, 3, &n, &why), -1);
    assert_int_equal(value_parse_pairs("0:0,", xs, ys, 3, &n, &why), -1);
}

static void test_scenario_list_files_and_dirs(void **state)
{
    (void)state;
    char sub[TEST_PATH_MAX];
    char with_slash[TEST_PATH_MAX];
    char err[512] = "";
    int n = snprintf(sub, sizeof sub, "%s/list", test_scratch_dir);
    assert_true(n > 0 && (size_t)n < sizeof sub);
    assert_int_equal(mkdir(sub, 0777), 0);
    assert_int_equal(test_write_file(sub, "b.ini", "", NULL, 0), 0);
    assert_int_equal(test_write_file(sub, "a.ini", "", NULL, 0), 0);
    assert_int_equal(test_write_file(sub, "notes.txt", "", NULL, 0), 0);
    assert_int_equal(test_write_file(sub, ".hidden.ini", "", NULL, 0), 0);
    n = snprintf(with_slash, sizeof with_slash, "%s//", sub);
    assert_true(n > 0 && (size_t)n < sizeof with_slash);

    scenario_list_t list = {0};
    assert_int_equal(scenario_list_add(&list, with_slash, err, sizeof err), 0);
    assert_int_equal(scenario_list_add(&list, "x/explicit.ini", err, sizeof err), 0);
    assert_int_equal(list.count, 3);
    assert_non_null(strstr(list.paths[0], "list/a.ini"));
    assert_non_null(strstr(list.paths[1], "list/b.ini"));
    assert_null(strstr(list.paths[0], "//"));
    assert_string_equal(list.paths[2], "x/explicit.ini");
    scenario_list_free(&list);
    assert_int_equal(list.count, 0);

    char name[8];
    assert_int_equal(scenario_name_from_path("a/b/wet_on.ini", name, sizeof name), 0);
    assert_string_equal(name, "wet_on");
    assert_int_equal(scenario_name_from_path("plain", name, sizeof name), 0);
    assert_string_equal(name, "plain");
    assert_int_equal(scenario_name_from_path("much_too_long.ini", name, sizeof name), -1);
}

static void test_scenario_list_limit(void **state)
{
    (void)state;
    static scenario_list_t list;
    char err[512] = "";
    for (int i = 0; i < SCENARIO_LIST_MAX; i++) {
        assert_int_equal(scenario_list_add(&list, "s.ini", err, sizeof err), 0);
    }
    assert_int_equal(scenario_list_add(&list, "s.ini", err, sizeof err), -1);
    assert_non_null(strstr(err, "too many scenario files"));
    scenario_list_free(&list);
}

static void test_out_set_limits(void **state)
{
    (void)state;
    char err[512] = "";
    char dir[TEST_PATH_MAX];
    int n = snprintf(dir, sizeof dir, "%s/limits", test_scratch_dir);
    assert_true(n > 0 && (size_t)n < sizeof dir);
    assert_int_equal(out_dir_make(dir, err, sizeof err), 0);
    out_set_t set;
    out_set_init(&set);
    for (int i = 0; i < OUT_SET_MAX_FILES; i++) {
        char name[16];
        (void)snprintf(name, sizeof name, "f%d", i);
        assert_non_null(out_set_open(&set, dir, name, err, sizeof err));
    }
    assert_null(out_set_open(&set, dir, "one_more", err, sizeof err));
    assert_non_null(strstr(err, "too many output files"));
    out_set_abort(&set);
    assert_int_equal(test_count_entries(dir), 0);

    char missing[TEST_PATH_MAX];
    n = snprintf(missing, sizeof missing, "%s/no/such/dir", test_scratch_dir);
    assert_true(n > 0 && (size_t)n < sizeof missing);
    assert_null(out_set_open(&set, missing, "x", err, sizeof err));
    assert_non_null(strstr(err, "cannot create"));

    static char long_name[300];
    memset(long_name, 'n', sizeof long_name - 1);
    assert_null(out_set_open(&set, test_scratch_dir, long_name, err, sizeof err));
    assert_non_null(strstr(err, "path too long"));
    assert_int_equal(out_dir_make("", err, sizeof err), -1);
    assert_int_equal(out_path_join(long_name, 4, "abc", "d"), -1);
}

static void test_trace_writer_reports_write_errors(void **state)
{
    (void)state;
    FILE *fp = fopen("/dev/full", "w");
    if (fp == NULL) {
        skip();
    }
    assert_int_equal(setvbuf(fp, NULL, _IONBF, 0), 0);
    sim_trace_row_t row;
    memset(&row, 0, sizeof row);
    assert_int_equal(trace_csv_header(fp), -1);
    assert_int_equal(trace_csv_row(fp, &row), -1);
    assert_int_equal(trace_csv_on_row(&row, fp), 1);
    (void)fclose(fp);
}

static void test_trace_row_format(void **state)
{
    (void)state;
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    assert_non_null(fp);
    sim_trace_row_t row;
    memset(&row, 0, sizeof row);
    row.time_s = 0.5;
    row.situation = 7;
    row.x_m = NAN; /* written as an empty field */
    assert_int_equal(trace_csv_header(fp), 0);
    assert_int_equal(trace_csv_row(fp, &row), 0);
    assert_int_equal(fclose(fp), 0);
    assert_non_null(strstr(buf, "time_s [s]"));
    assert_non_null(strstr(buf, "\n0.5,,"));
    assert_non_null(strstr(buf, ",7,")); /* situation, an integer column */
    free(buf);
}

static void test_summary_names_and_write_error(void **state)
{
    (void)state;
    assert_string_equal(summary_abs_unit_name(SIM_ABS_OFF), "off");
    assert_string_equal(summary_abs_unit_name(SIM_ABS_IDEAL), "ideal");
    assert_string_equal(summary_abs_unit_name(SIM_ABS_ON), "on");
    assert_string_equal(summary_abs_unit_name((sim_abs_kind_t)9), "unknown");
    FILE *fp = fopen("/dev/full", "w");
    if (fp == NULL) {
        skip();
    }
    assert_int_equal(setvbuf(fp, NULL, _IONBF, 0), 0);
    static scenario_file_t f;
    scenario_file_default(&f);
    sim_summary_t s;
    memset(&s, 0, sizeof s);
    assert_int_equal(summary_json_write(fp, &f, NULL, &s), -1);
    (void)fclose(fp);
}

/* Load text and expect an error containing want. */
static void expect_load_error(const char *text, const char *want)
{
    static scenario_file_t f;
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    assert_int_equal(test_write_file(test_scratch_dir, "e.ini", text, path, sizeof path), 0);
    if (scenario_file_load(path, &f, err, sizeof err) == 0) {
        fail_msg("loaded, want error '%s' for:\n%s", want, text);
    }
    if (strstr(err, want) == NULL) {
        fail_msg("got '%s', want '%s'", err, want);
    }
}

static void test_more_cross_field_checks(void **state)
{
    (void)state;
    expect_load_error("[main_strut]\nstroke_max_m = 0.6\ngas_length_m = 0.5\n",
                      ":3: [main_strut] gas_length_m: must be greater than stroke_max_m");
    expect_load_error("[nose_strut]\nstroke_max_m = 0.9\ngas_length_m = 0.2\n",
                      ":3: [nose_strut] gas_length_m: must be greater than stroke_max_m");
    expect_load_error("[hydraulics]\nsupply_pressure_pa = 5e6\n[io]\npressure_full_scale_pa = 3e7\n",
                      ":4: [io] pressure_full_scale_pa: must be at most 4 x");
    expect_load_error("[sim]\ncontrol_period_s = 0.015\n",
                      ":2: [sim] control_period_s: must be at most 0.01 s with abs_unit = on");
    expect_load_error("[io]\nwheel_pulses_per_rev = 5000\n",
                      ":2: [io] wheel_pulses_per_rev: must be at most 4096");
    expect_load_error("[io]\nnose_pulses_per_rev = 5000\n",
                      ":2: [io] nose_pulses_per_rev: must be at most 4096");
    expect_load_error("[abs]\nslip_enter = 0.1\nslip_exit = 0.12\n",
                      ":3: [abs] slip_exit: must be below slip_enter (0.0996094); it is 0.120117");
    expect_load_error("[abs]\nlow_speed_mps = 3\nlock_min_speed_mps = 4\n",
                      ":3: [abs] lock_min_speed_mps: must be at most low_speed_mps (3 m/s)");
    expect_load_error("[scenario]\nname = .hidden\n", "[scenario] name: '.hidden' must not");
    expect_load_error("[scenario]\ndescription = \n", ":2: [scenario] description: value must be 1 to 159 characters");
    char text[200];
    int n = snprintf(text, sizeof text, "[scenario]\nname = %0*d\n", 70, 0);
    assert_true(n > 0 && (size_t)n < sizeof text);
    expect_load_error(text, ":2: [scenario] name: value must be 1 to 63 characters");
    expect_load_error("[scenario]\nabs_unit = on\n[abs]\n[abs]\nwindow_periods = x\n",
                      ":5: [abs] window_periods: ");
    expect_load_error("[averyveryveryveryveryveryveryveryveryveryveryveryveryverylongsectionname]\n",
                      ":1: section name too long");
}

static void test_scenario_load_plain(void **state)
{
    (void)state;
    static scenario_t sc;
    char path[TEST_PATH_MAX];
    char err[512] = "";
    assert_int_equal(test_write_file(test_scratch_dir, "p.ini", "[runway]\nmu_max = 0.3\n", path,
                                     sizeof path), 0);
    assert_int_equal(scenario_load(path, &sc, err, sizeof err), 0);
    assert_true(sc.plant.friction.mu_max_peak == 0.3);
    assert_int_equal(test_write_file(test_scratch_dir, "q.ini", "[runway]\nmu_max = 3\n", path,
                                     sizeof path), 0);
    assert_int_equal(scenario_load(path, &sc, err, sizeof err), -1);
    char group[4];
    assert_int_equal(scenario_group_from_name("toolong_on", group, sizeof group), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_value_parse_integers_and_bools),
        cmocka_unit_test(test_value_parse_pairs),
        cmocka_unit_test(test_scenario_list_files_and_dirs),
        cmocka_unit_test(test_scenario_list_limit),
        cmocka_unit_test(test_out_set_limits),
        cmocka_unit_test(test_trace_writer_reports_write_errors),
        cmocka_unit_test(test_trace_row_format),
        cmocka_unit_test(test_summary_names_and_write_error),
        cmocka_unit_test(test_more_cross_field_checks),
        cmocka_unit_test(test_scenario_load_plain),
    };
    return cmocka_run_group_tests(tests, test_scratch_setup, test_scratch_teardown);
}
