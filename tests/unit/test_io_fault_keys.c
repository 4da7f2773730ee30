/*
 * test_io_fault_keys.c -- the [faults] magnitude keys of the fault models:
 * they load into sim_fault_params_t, each out-of-range value is refused
 * naming file:line: [faults] key and its range, a reduced supply that does
 * not reduce is refused naming the key, and sim_run refuses the same
 * values when a caller skips the loader.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "scenario_ini.h"
#include "sim.h"
#include "test_files.h"

static scenario_file_t g_file;

/* The load of text must fail with err starting "<path><suffix>". */
static void expect_error(const char *text, const char *suffix)
{
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    assert_int_equal(test_write_file(test_scratch_dir, "f.ini", text, path, sizeof path), 0);
    assert_int_equal(scenario_file_load(path, &g_file, err, sizeof err), -1);
    char want[TEST_PATH_MAX + 256];
    int n = snprintf(want, sizeof want, "%s%s", path, suffix);
    assert_true(n > 0 && (size_t)n < sizeof want);
    if (strncmp(err, want, strlen(want)) != 0) {
        fail_msg("error message\n  got:  %s\n  want: %s...", err, want);
    }
}

static void test_magnitudes_load(void **state)
{
    (void)state;
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    const char *text = "[faults]\n"
                       "main_sensor_dropout_time_s = 4\n"
                       "main_sensor_dropout_s = 0.001\n"
                       "main_sensor_dropout_gap_s = 0.2\n"
                       "main_sensor_noise_rate_hz = 300\n"
                       "nose_sensor_noise_rate_hz = 400\n"
                       "wow_invalid_value = 255\n"
                       "supply_loss_tau_s = 0\n"
                       "supply_reduced_pa = 12e6\n"
                       "brake_leak_flow_m3ps = 1e-5\n"
                       "brake_leak_fluid_m3 = 0.004\n"
                       "fault_seed = 42\n";
    assert_int_equal(test_write_file(test_scratch_dir, "ok.ini", text, path, sizeof path), 0);
    assert_int_equal(scenario_file_load(path, &g_file, err, sizeof err), 0);
    const sim_fault_params_t *p = &g_file.sc.fault_params;
    assert_true(g_file.sc.faults.main_sensor_dropout_time_s == 4.0);
    assert_true(p->main_sensor_dropout_s == 0.001 && p->main_sensor_dropout_gap_s == 0.2);
    assert_true(p->main_sensor_noise_rate_hz == 300.0 && p->nose_sensor_noise_rate_hz == 400.0);
    assert_int_equal(p->wow_invalid_value, 255);
    assert_true(p->supply_loss_tau_s == 0.0 && p->supply_reduced_pa == 12e6);
    assert_true(p->brake_leak_flow_m3ps == 1e-5 && p->brake_leak_fluid_m3 == 0.004);
    assert_int_equal(p->fault_seed, 42);
}

static void test_out_of_range_magnitudes_name_file_line_key(void **state)
{
    (void)state;
    expect_error("[faults]\nmain_sensor_dropout_s = 0\n",
                 ":2: [faults] main_sensor_dropout_s: value 0 out of range [1e-05, 1]");
    expect_error("[faults]\n\nmain_sensor_dropout_gap_s = 1000\n",
                 ":3: [faults] main_sensor_dropout_gap_s: value 1000 out of range [0.0001, 100]");
    expect_error("[faults]\nnose_sensor_noise_rate_hz = -5\n",
                 ":2: [faults] nose_sensor_noise_rate_hz: value -5 out of range [1, 1000000]");
    expect_error("[faults]\nwow_invalid_value = 1\n",
                 ":2: [faults] wow_invalid_value: value 1 out of range [2, 255]");
    expect_error("[faults]\nsupply_loss_tau_s = 61\n",
                 ":2: [faults] supply_loss_tau_s: value 61 out of range [0, 60]");
    expect_error("[faults]\nbrake_leak_flow_m3ps = 1\n",
                 ":2: [faults] brake_leak_flow_m3ps: value 1 out of range [1e-07, 0.01]");
    expect_error("[faults]\nbrake_leak_fluid_m3 = 0\n",
                 ":2: [faults] brake_leak_fluid_m3: value 0 out of range [1e-05, 1]");
    expect_error("[faults]\nfault_seed = -1\n",
                 ":2: [faults] fault_seed: value -1 out of range [0, 999999999]");
}

static void test_reduced_supply_must_reduce(void **state)
{
    (void)state;
    /* the default supply is 20.68 MPa */
    expect_error("[faults]\nsupply_reduced_time_s = 3\nsupply_reduced_pa = 25e6\n",
                 ":3: [faults] supply_reduced_pa: must be below [hydraulics] supply_pressure_pa");
    expect_error("[hydraulics]\nsupply_pressure_pa = 8e6\n[faults]\nsupply_reduced_time_s = 3\n"
                 "supply_reduced_pa = 9e6\n",
                 ":5: [faults] supply_reduced_pa: must be below [hydraulics] supply_pressure_pa");
    /* without the fault the magnitude is not used: a low supply stays valid */
    char path[TEST_PATH_MAX];
    char err[1024] = "";
    assert_int_equal(test_write_file(test_scratch_dir, "low.ini",
                                     "[hydraulics]\nsupply_pressure_pa = 8e6\n"
                                     "[io]\npressure_full_scale_pa = 2e7\n",
                                     path, sizeof path),
                     0);
    if (scenario_file_load(path, &g_file, err, sizeof err) != 0) {
        fail_msg("%s", err);
    }
}

static void test_sim_run_refuses_what_the_loader_refuses(void **state)
{
    (void)state;
    static scenario_t sc;
    sim_summary_t out;
    char err[256];
    scenario_default(&sc);
    sc.fault_params.main_sensor_noise_rate_hz = 0.0;
    assert_int_equal(sim_run_single(&sc, NULL, NULL, &out, err, sizeof err), SIM_ERR_CONFIG);
    assert_non_null(strstr(err, "faults.main_sensor_noise_rate_hz"));
    scenario_default(&sc);
    sc.faults.supply_reduced_time_s = 3.0;
    sc.fault_params.supply_reduced_pa = 30e6;
    assert_int_equal(sim_run_single(&sc, NULL, NULL, &out, err, sizeof err), SIM_ERR_CONFIG);
    assert_non_null(strstr(err, "faults.supply_reduced_pa"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_magnitudes_load),
        cmocka_unit_test(test_out_of_range_magnitudes_name_file_line_key),
        cmocka_unit_test(test_reduced_supply_must_reduce),
        cmocka_unit_test(test_sim_run_refuses_what_the_loader_refuses),
    };
    return cmocka_run_group_tests(tests, test_scratch_setup, test_scratch_teardown);
}
