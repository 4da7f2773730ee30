/*
 * test_fault_safe_states.c -- closed-loop regression of the failure cases
 * measured against the unit (spec/requirements.md SR-15, SR-11): each runs
 * a scenario of the default campaign and checks its stated safe state.
 *
 * A dead main-wheel transducer reads 0 pulses, which is what a locked wheel
 * reads: before SR-15 the unit released the brake for the rest of the run
 * (dry: 5122 m, not stopped, no fault). Safe state: WHEEL fault and
 * antiskid inop annunciated within the monitor's time, then manual braking
 * (the pedal passes through), so the stop is abs=off's plus the braking
 * lost before the declaration.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "abs_frame.h"
#include "scenario_ini.h"
#include "test_files.h"
#include "test_scenarios.h"

/* SR-15 default wheel_dead (2 s); the slack covers the estimation window
 * (16 ms) in which the windowed speed falls below the lock threshold */
#define WHEEL_DEAD_S 2.0
#define LATENCY_SLACK_S 0.05

static void check_wheel_sensor_safe_state(const char *path, double onset_s,
                                          double max_off_ratio)
{
    sim_summary_t on;
    sim_summary_t off;
    test_run_scenario(path, &on);
    test_run_scenario_as(path, SIM_ABS_OFF, &off);
    assert_int_equal(on.stopped, 1);
    assert_true(on.faults_seen & ABS_FAULT_WHEEL_SENSOR);
    assert_true(on.first_inop_time_s >= 0.0);
    /* counting starts once the reference is at speed: at the onset, or at
     * nose-gear touchdown when the sensor is dead from the start */
    double counting_from = onset_s;
    if (on.nose_touchdown_time_s > counting_from) {
        counting_from = on.nose_touchdown_time_s;
    }
    const double latency_bound = counting_from - onset_s + WHEEL_DEAD_S + LATENCY_SLACK_S;
    if (on.annunciation_latency_s < 0.0 || on.annunciation_latency_s > latency_bound) {
        fail_msg("%s: annunciation latency %.3f s, bound %.3f s", path,
                 on.annunciation_latency_s, latency_bound);
    }
    /* no declaration before the monitor's time: not a false alarm */
    if (on.annunciation_latency_s < WHEEL_DEAD_S - LATENCY_SLACK_S) {
        fail_msg("%s: declared after %.3f s, before wheel_dead", path, on.annunciation_latency_s);
    }
    if (on.stop_distance_m > max_off_ratio * off.stop_distance_m) {
        fail_msg("%s: %.1f m against abs=off %.1f m (bound x%.2f)", path, on.stop_distance_m,
                 off.stop_distance_m, max_off_ratio);
    }
}

/* Dead from the start: measured 762.2 m against 651.3 m for abs=off
 * (x1.170: 2E until the spin-up timeout, then 2 s of the monitor); bound
 * x1.20. */
static void test_SR_15_dead_wheel_sensor_from_touchdown_dry(void **state)
{
    (void)state;
    check_wheel_sensor_safe_state("scenarios/fault_wheel_sensor_on.ini", 0.0, 1.20);
}

/* Dead from 5 s, during modulation on the wet runway: measured 1139.4 m
 * against 1108.1 m for abs=off (x1.028); bound x1.06. */
static void test_SR_15_dead_wheel_sensor_during_modulation_wet(void **state)
{
    (void)state;
    check_wheel_sensor_safe_state("scenarios/fault_wheel_sensor_late_on.ini", 5.0, 1.06);
}

/* SR-11: a control period inside the documented range whose one-count
 * deceleration swamps decel_enter (0.5 ms: 53.7 m/s2 per pulse) is refused
 * at load, naming the key; before, the unit accepted it and barely braked
 * (5116 m, not stopped). */
static void test_SR_11_coarse_control_period_refused_at_load(void **state)
{
    (void)state;
    char dir[TEST_PATH_MAX];
    char path[TEST_PATH_MAX];
    test_make_scratch_dir(dir, sizeof dir);
    assert_int_equal(test_write_file(dir, "period_0p5ms.ini",
                                     "[scenario]\nabs_unit = on\n[sim]\ncontrol_period_s = 0.0005\n",
                                     path, sizeof path),
                     0);
    static scenario_file_t f;
    char err[1024] = "";
    assert_int_not_equal(scenario_file_load(path, &f, err, sizeof err), 0);
    assert_non_null(strstr(err, ":4: [sim] control_period_s: too coarse"));
    assert_non_null(strstr(err, "53.7 m/s2"));
    test_remove_tree(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_SR_15_dead_wheel_sensor_from_touchdown_dry),
        cmocka_unit_test(test_SR_15_dead_wheel_sensor_during_modulation_wet),
        cmocka_unit_test(test_SR_11_coarse_control_period_refused_at_load),
    };
    return cmocka_run_group_tests_name("fault_safe_states", tests, NULL, NULL);
}
