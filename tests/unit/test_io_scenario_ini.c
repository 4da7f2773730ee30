/*
 * test_io_scenario_ini.c -- scenario files: good files load to the expected
 * values; every class of malformed input is refused with a message naming
 * file:line: [section] key.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "scenario_ini.h"
#include "test_files.h"

#define assert_dbl_equal(a, b)                                                   \
    do {                                                                         \
        double a_ = (a);                                                         \
        double b_ = (b);                                                         \
        if (!(a_ == b_)) {                                                       \
            fail_msg("%s = %.17g, expected %.17g", #a, a_, b_);                  \
        }                                                                        \
    } while (0)

static scenario_file_t g_file;


/* Load text as dir/name; returns the loader status, message in err. */
static int load_text(const char *name, const char *text, char *path, size_t path_len,
                     char *err, size_t err_len)
{
    assert_int_equal(test_write_file(test_scratch_dir, name, text, path, path_len), 0);
    return scenario_file_load(path, &g_file, err, err_len);
}

/* The load must fail and err must start with "<path><suffix>". */
static void expect_error(const char *text, const char *suffix)
{
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    char want[TEST_PATH_MAX + 256];
    assert_int_equal(load_text("bad.ini", text, path, sizeof path, err, sizeof err), -1);
    int n = snprintf(want, sizeof want, "%s%s", path, suffix);
    assert_true(n > 0 && (size_t)n < sizeof want);
    if (strncmp(err, want, strlen(want)) != 0) {
        fail_msg("error message\n  got:  %s\n  want: %s...", err, want);
    }
}

static void test_good_file_loads_expected_values(void **state)
{
    (void)state;
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    const char *text = "; a comment\n"
                       "[scenario]\n"
                       "abs_unit = ideal\n"
                       "\n"
                       "[runway]\n"
                       "mu_max = 0.4   ; inline comment\n"
                       "wet_speed_enabled = yes\n"
                       "mu_model = table\n"
                       "mu_curve_points = 0:0, 0.1:0.9, 0.2:1, 1:0.6\n"
                       "[pedal]\n"
                       "before_touchdown = true\n"
                       "[touchdown]\n"
                       "ground_speed_mps = 65.5\n"
                       "[abs]\n"
                       "window_periods = 8\n";
    assert_int_equal(load_text("wet_ideal.ini", text, path, sizeof path, err, sizeof err), 0);
    const scenario_t *sc = &g_file.sc;
    assert_int_equal(sc->abs_unit, SIM_ABS_IDEAL);
    assert_dbl_equal(sc->plant.friction.mu_max_peak, 0.4);
    assert_int_equal(sc->plant.friction.wet_speed_enabled, 1);
    assert_int_equal(sc->plant.friction.model, PLANT_MU_TABLE);
    assert_int_equal(sc->plant.friction.table_count, 4);
    assert_dbl_equal(sc->plant.friction.table_slip[1], 0.1);
    assert_dbl_equal(sc->plant.friction.table_mu_ratio[3], 0.6);
    assert_int_equal(sc->pedal.before_touchdown, 1);
    assert_dbl_equal(sc->initial.ground_speed_mps, 65.5);
    assert_int_equal(sc->abs.window_periods, 8);
    assert_string_equal(g_file.name, "wet_ideal");
    assert_string_equal(g_file.group, "wet");
}

static void test_unset_keys_keep_defaults(void **state)
{
    (void)state;
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    static scenario_t def;
    scenario_default(&def);
    assert_int_equal(load_text("only_mu.ini", "[runway]\nmu_max = 0.2\n", path, sizeof path,
                               err, sizeof err), 0);
    static scenario_t expect;
    expect = def;
    expect.plant.friction.mu_max_peak = 0.2;
    assert_memory_equal(&g_file.sc, &expect, sizeof expect);
    assert_string_equal(g_file.group, "only_mu");
}

static void test_explicit_name_and_group(void **state)
{
    (void)state;
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    assert_int_equal(load_text("x.ini", "[scenario]\nname = alpha\ngroup = beta\n", path,
                               sizeof path, err, sizeof err), 0);
    assert_string_equal(g_file.name, "alpha");
    assert_string_equal(g_file.group, "beta");
}

static void test_missing_file(void **state)
{
    (void)state;
    char err[1024] = "";
    char path[TEST_PATH_MAX];
    int n = snprintf(path, sizeof path, "%s/does_not_exist.ini", test_scratch_dir);
    assert_true(n > 0 && (size_t)n < sizeof path);
    assert_int_equal(scenario_file_load(path, &g_file, err, sizeof err), -1);
    char want[TEST_PATH_MAX + 64];
    n = snprintf(want, sizeof want, "%s: cannot open: No such file or directory", path);
    assert_true(n > 0 && (size_t)n < sizeof want);
    assert_string_equal(err, want);
}

static void test_directory_instead_of_file(void **state)
{
    (void)state;
    char err[1024] = "";
    assert_int_equal(scenario_file_load(test_scratch_dir, &g_file, err, sizeof err), -1);
    assert_non_null(strstr(err, test_scratch_dir));
    assert_non_null(strstr(err, "cannot"));
}

static void test_unknown_section(void **state)
{
    (void)state;
    expect_error("[runway]\nmu_max = 0.5\n\n[runwya]\n", ":4: [runwya]: unknown section");
}

static void test_unknown_key(void **state)
{
    (void)state;
    expect_error("[runway]\nmu_max = 0.5\nmu_mx = 0.4\n", ":3: [runway] mu_mx: unknown key");
}

static void test_key_outside_section(void **state)
{
    (void)state;
    expect_error("mu_max = 0.5\n", ":1: mu_max: key outside any [section]");
}

static void test_out_of_range(void **state)
{
    (void)state;
    expect_error("[runway]\n\n\nmu_max = 1.7\n",
                 ":4: [runway] mu_max: value 1.7 out of range [0.05, 1.2]");
    expect_error("[sim]\nplant_substeps = 0\n",
                 ":2: [sim] plant_substeps: value 0 out of range [1, 100]");
}

static void test_malformed_numbers(void **state)
{
    (void)state;
    static const char *const bad[] = {"0.4x", "nan", "inf", "-inf", "0x1p-2", "1e999",
                                      "0.4 0.5", "--1", "four"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char text[128];
        int n = snprintf(text, sizeof text, "[runway]\nmu_max = %s\n", bad[i]);
        assert_true(n > 0 && (size_t)n < sizeof text);
        expect_error(text, ":2: [runway] mu_max: value '");
    }
    expect_error("[runway]\nmu_max =\n", ":2: [runway] mu_max: value '': empty value");
    expect_error("[sim]\nplant_substeps = 4.5\n", ":2: [sim] plant_substeps: value '4.5': not an integer");
}

static void test_bad_bool_and_enum(void **state)
{
    (void)state;
    expect_error("[pedal]\nbefore_touchdown = maybe\n",
                 ":2: [pedal] before_touchdown: value 'maybe': not a boolean");
    expect_error("[scenario]\nabs_unit = auto\n",
                 ":2: [scenario] abs_unit: value 'auto' is not one of off / ideal / on");
}

/* One case rule for booleans and choices: case does not matter. */
static void test_case_rule(void **state)
{
    (void)state;
    char path[TEST_PATH_MAX];
    char err[512];
    int rc = load_text("case.ini", "[scenario]\nabs_unit = ON\n[pedal]\nbefore_touchdown = TRUE\n",
                       path, sizeof path, err, sizeof err);
    if (rc != 0) {
        fail_msg("%s", err);
    }
    assert_int_equal(g_file.sc.abs_unit, SIM_ABS_ON);
    assert_int_equal(g_file.sc.pedal.before_touchdown, 1);
}

/* No line end (a device, a huge comment) or a file beyond the limit:
 * refused after a bounded read, naming the line. */
static void test_bounded_reads(void **state)
{
    (void)state;
    char err[512];
    assert_int_equal(scenario_file_load("/dev/zero", &g_file, err, sizeof err), -1);
    assert_non_null(strstr(err, "/dev/zero:1: line too long"));
}

static void test_duplicate_key(void **state)
{
    (void)state;
    expect_error("[runway]\nmu_max = 0.5\n[pedal]\nfraction = 1\n[runway]\nmu_max = 0.4\n",
                 ":6: [runway] mu_max: duplicate key (first set on line 2)");
}

static void test_syntax_error(void **state)
{
    (void)state;
    expect_error("[runway]\nmu_max 0.5\n", ":2: syntax error");
    expect_error("[runway\nmu_max = 0.5\n", ":1: syntax error");
}

static void test_line_too_long(void **state)
{
    (void)state;
    char text[1024];
    int n = snprintf(text, sizeof text, "[scenario]\ndescription = ");
    while (n < 600) {
        text[n++] = 'x';
    }
    text[n++] = '\n';
    text[n] = '\0';
    expect_error(text, ":2: line too long");
}

static void test_bad_curve(void **state)
{
    (void)state;
    expect_error("[runway]\nmu_curve_points = 0:0, 0.2:1, 0.1:0.9, 1:0.7\n",
                 ":2: [runway] mu_curve_points: value '0:0, 0.2:1, 0.1:0.9, 1:0.7': slip points "
                 "must be strictly increasing");
    expect_error("[runway]\nmu_curve_points = 0:0, 0.2\n",
                 ":2: [runway] mu_curve_points: value '0:0, 0.2': expected x:y pairs");
    expect_error("[runway]\nmu_curve_points = 0:0, 0.5:1.5, 1:0.7\n",
                 ":2: [runway] mu_curve_points: value '0:0, 0.5:1.5, 1:0.7': slip and mu_ratio "
                 "must lie in [0, 1]");
}

static void test_bad_curve_shapes(void **state)
{
    (void)state;
    static const char *const bad[][2] = {
        {"0:0", "need at least 2 slip:mu_ratio points"},
        {"-0.1:0, 1:0.7", "slip and mu_ratio must lie in [0, 1]"},
        {"0:0, 1.5:0.7", "slip and mu_ratio must lie in [0, 1]"},
        {"0:0, 1:-0.1", "slip and mu_ratio must lie in [0, 1]"},
        {"0:0, 0.5:1, 0.5:0.9, 1:0.7", "slip points must be strictly increasing"},
        {"0.1:0, 1:0.7", "curve must start at 0:0 and end at slip 1"},
        {"0:0, 0.1:0.9, 0.1000001:1, 1:0.7", "slip points must be at least 1e-6 apart"},
        {"0:0.1, 1:0.7", "curve must start at 0:0 and end at slip 1"},
        {"0:0, 0.9:0.7", "curve must start at 0:0 and end at slip 1"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char text[256];
        char want[256];
        int n = snprintf(text, sizeof text, "[runway]\nmu_curve_points = %s\n", bad[i][0]);
        assert_true(n > 0 && (size_t)n < sizeof text);
        n = snprintf(want, sizeof want, ":2: [runway] mu_curve_points: value '%s': %s", bad[i][0],
                     bad[i][1]);
        assert_true(n > 0 && (size_t)n < sizeof want);
        expect_error(text, want);
    }
}

static void test_cross_field_checks_name_the_key(void **state)
{
    (void)state;
    expect_error("[runway]\npatch_enabled = true\npatch_length_m = 0\n",
                 ":3: [runway] patch_length_m: must be > 0");
    expect_error("[runway]\nmu_max = 0.3\npatch_enabled = true\npatch_length_m = 100\n"
                 "patch_mu_max = 0.5\n",
                 ":5: [runway] patch_mu_max: must be below mu_max");
    expect_error("[sim]\ncontrol_period_s = 0.0025005\n",
                 ":2: [sim] control_period_s: must be a whole number of microseconds");
}

static void test_abs_section_is_delegated(void **state)
{
    (void)state;
    expect_error("[abs]\nwindow_periods = 8\nno_such_key = 1\n", ":3: [abs] no_such_key: unknown key");
    expect_error("[abs]\nwindow_periods = 1000\n", ":2: [abs] window_periods: ");
}

static void test_name_must_be_a_plain_word(void **state)
{
    (void)state;
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    assert_int_equal(load_text("n.ini", "[scenario]\nname = ../escape\n", path, sizeof path,
                               err, sizeof err), -1);
    assert_non_null(strstr(err, "[scenario] name"));
}

static void test_crlf_lines_and_line_numbers(void **state)
{
    (void)state;
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    assert_int_equal(load_text("crlf.ini", "[runway]\r\nmu_max = 0.3\r\n", path, sizeof path, err,
                               sizeof err), 0);
    assert_dbl_equal(g_file.sc.plant.friction.mu_max_peak, 0.3);
    expect_error("; c\r\n[runway]\r\nmu_max = 2\r\n", ":3: [runway] mu_max: value 2 out of range");
}

static void test_non_utf8_label_is_refused(void **state)
{
    (void)state;
    expect_error("[scenario]\ndescription = caf\xe9\n",
                 ":2: [scenario] description: value is not valid UTF-8 text");
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    assert_int_equal(load_text("utf8.ini", "[scenario]\ndescription = caf\xc3\xa9\n", path,
                               sizeof path, err, sizeof err), 0);
}

static void test_nul_byte_is_refused(void **state)
{
    (void)state;
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    int n = snprintf(path, sizeof path, "%s/nul.ini", test_scratch_dir);
    assert_true(n > 0 && (size_t)n < sizeof path);
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    static const char bytes[] = "[runway]\nmu_max = 0.3\0junk\n";
    assert_int_equal(fwrite(bytes, 1, sizeof bytes - 1, fp), sizeof bytes - 1);
    assert_int_equal(fclose(fp), 0);
    assert_int_equal(scenario_file_load(path, &g_file, err, sizeof err), -1);
    assert_non_null(strstr(err, "nul.ini:2: NUL byte"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_good_file_loads_expected_values),
        cmocka_unit_test(test_unset_keys_keep_defaults),
        cmocka_unit_test(test_explicit_name_and_group),
        cmocka_unit_test(test_missing_file),
        cmocka_unit_test(test_directory_instead_of_file),
        cmocka_unit_test(test_unknown_section),
        cmocka_unit_test(test_unknown_key),
        cmocka_unit_test(test_key_outside_section),
        cmocka_unit_test(test_out_of_range),
        cmocka_unit_test(test_malformed_numbers),
        cmocka_unit_test(test_bad_bool_and_enum),
        cmocka_unit_test(test_case_rule),
        cmocka_unit_test(test_bounded_reads),
        cmocka_unit_test(test_duplicate_key),
        cmocka_unit_test(test_syntax_error),
        cmocka_unit_test(test_line_too_long),
        cmocka_unit_test(test_bad_curve),
        cmocka_unit_test(test_bad_curve_shapes),
        cmocka_unit_test(test_cross_field_checks_name_the_key),
        cmocka_unit_test(test_abs_section_is_delegated),
        cmocka_unit_test(test_name_must_be_a_plain_word),
        cmocka_unit_test(test_crlf_lines_and_line_numbers),
        cmocka_unit_test(test_nul_byte_is_refused),
        cmocka_unit_test(test_non_utf8_label_is_refused),
    };
    return cmocka_run_group_tests(tests, test_scratch_setup, test_scratch_teardown);
}
