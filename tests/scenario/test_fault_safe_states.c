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
 *
 * The FMEA monitors (SR-17..SR-19) close cases measured the same way:
 * a nose count stuck from 5 s (not stopped, no fault), WOW stuck in the air
 * (1E for the whole roll, not stopped), a transducer reading 0 (x1.44 on
 * wet), a valve stuck closed (no braking, no fault) and a wheel count stuck
 * from 0.5 s on snow (not stopped, no fault). Each is run here with its
 * fault injected by a [faults] key on a default scenario. SR-20 closes
 * drop-outs and noise on both speed sensors (x1.5-1.8, unannunciated).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "abs_frame.h"
#include "scenario_ini.h"
#include "sys_monitor.h"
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

/* Runs base (a default scenario) with one [faults] key at onset_s, and the
 * base itself. */
static void run_with_fault(const char *base, const char *key, double onset_s,
                           sim_summary_t *faulty, sim_summary_t *nominal)
{
    char dir[TEST_PATH_MAX];
    char path[TEST_PATH_MAX];
    char *text = test_read_file(base);
    assert_non_null(text);
    static char buf[16384];
    const int n = snprintf(buf, sizeof buf, "%s\n[faults]\n%s = %.3f\n", text, key, onset_s);
    assert_true(n > 0 && (size_t)n < sizeof buf);
    free(text);
    test_make_scratch_dir(dir, sizeof dir);
    assert_int_equal(test_write_file(dir, "fault.ini", buf, path, sizeof path), 0);
    test_run_scenario(path, faulty);
    test_run_scenario(base, nominal);
    test_remove_tree(dir);
}

/* The safe state of a declared failure: the bit raised within latency_max_s
 * of the onset, stopped within max_ratio of the fault-free run. */
static void check_declared(const char *what, const sim_summary_t *f, const sim_summary_t *n,
                           unsigned bit, double latency_max_s, double max_ratio)
{
    if ((f->faults_seen & bit) == 0u) {
        fail_msg("%s: fault bit 0x%x not raised (faults 0x%x)", what, bit, f->faults_seen);
    }
    if (f->annunciation_latency_s < 0.0 || f->annunciation_latency_s > latency_max_s) {
        fail_msg("%s: annunciated after %.3f s, bound %.3f s", what, f->annunciation_latency_s,
                 latency_max_s);
    }
    if (max_ratio > 0.0 && (!f->stopped || f->stop_distance_m > max_ratio * n->stop_distance_m)) {
        fail_msg("%s: %s %.1f m against %.1f m fault-free (bound x%.2f)", what,
                 f->stopped ? "stopped at" : "not stopped after", f->stop_distance_m,
                 n->stop_distance_m, max_ratio);
    }
}

/* SR-18: nose count stuck from 5 s on wet; before: not stopped, no fault.
 * Measured: NOSE after 0.298 s, x0.996 (the reference on the fault ramp). */
static void test_SR_18_stuck_nose_count_wet(void **state)
{
    (void)state;
    sim_summary_t f, n;
    run_with_fault("scenarios/wet_on.ini", "nose_sensor_stuck_time_s", 5.0, &f, &n);
    check_declared("nose stuck, wet, 5 s", &f, &n, ABS_FAULT_NOSE_SENSOR, 0.35, 1.05);
}

/* SR-18: wheel count stuck from 0.5 s on snow; before: not stopped, no
 * fault. Measured: WHEEL after 0.298 s, x1.256 (manual braking from then
 * on, as abs=off: 1900.5 m). */
static void test_SR_18_stuck_wheel_count_snow(void **state)
{
    (void)state;
    sim_summary_t f, n, off;
    run_with_fault("scenarios/snow_on.ini", "main_sensor_stuck_time_s", 0.5, &f, &n);
    check_declared("wheel stuck, snow, 0.5 s", &f, &n, ABS_FAULT_WHEEL_SENSOR, 0.35, 1.30);
    test_run_scenario_as("scenarios/snow_on.ini", SIM_ABS_OFF, &off);
    assert_true(f.stop_distance_m <= 1.02 * off.stop_distance_m);
}

/* SR-19: WOW stuck in the air from the start on dry; before: 1E for the
 * whole roll, not stopped. Measured: WOW at nose-wheel touchdown + 0.2 s
 * (1.396 s after the onset), x1.048. */
static void test_SR_19_wow_stuck_air_dry(void **state)
{
    (void)state;
    sim_summary_t f, n;
    run_with_fault("scenarios/dry_on.ini", "wow_stuck_air_time_s", 0.0, &f, &n);
    check_declared("WOW stuck air, dry, 0 s", &f, &n, ABS_FAULT_WOW, 2.0, 1.08);
    assert_int_equal(f.wheels_locked, 0);
}

/* SR-17: transducer reading 0 from 0.5 s on wet; before: x1.587, no fault.
 * Measured: BRAKE_PRESSURE after 1.22 s (the first 0.2 s with a command
 * 1 MPa above the reading), x1.011. */
static void test_SR_17_pressure_reading_zero_wet(void **state)
{
    (void)state;
    sim_summary_t f, n;
    run_with_fault("scenarios/wet_on.ini", "pressure_zero_time_s", 0.5, &f, &n);
    check_declared("pressure reads 0, wet, 0.5 s", &f, &n, ABS_FAULT_BRAKE_PRESSURE, 1.5, 1.04);
}

/* SR-17, SYS-10: valve stuck closed from 5 s on wet: no braking is left
 * (no alternate brake in the model), but it is annunciated within SYS-10's
 * 0.3 s; before: no fault. */
static void test_SR_17_valve_stuck_closed_annunciated(void **state)
{
    (void)state;
    sim_summary_t f, n;
    run_with_fault("scenarios/wet_on.ini", "valve_closed_time_s", 5.0, &f, &n);
    check_declared("valve closed, wet, 5 s", &f, &n, ABS_FAULT_BRAKE_PRESSURE, 0.3, 0.0);
    assert_int_equal(f.stopped, 0);
}

/* SR-17: transducer frozen at the first skid on wet (1.828 s, the pressure
 * then near the modulated level, within 1 MPa of the command for most of
 * each cycle); before the frozen-reading rule: BRAKE_PRESSURE after 11.9 s,
 * x1.136. Measured with it: after 0.336 s, x1.003. */
static void test_SR_17_frozen_reading_during_modulation_wet(void **state)
{
    (void)state;
    sim_summary_t f, n;
    run_with_fault("scenarios/wet_on.ini", "pressure_stuck_time_s", 1.828, &f, &n);
    check_declared("pressure frozen, wet, 1.828 s", &f, &n, ABS_FAULT_BRAKE_PRESSURE, 0.5, 1.01);
}

/* Counts the 2E periods at or after a time (the trace has one row per
 * control period in the fmea scenarios). */
typedef struct {
    double from_s;
    long no_spinup_periods;
} sit_count_t;

static int count_no_spinup(const sim_trace_row_t *row, void *ctx)
{
    sit_count_t *c = ctx;
    if (row->time_s >= c->from_s && row->situation == 2u) { /* 2E: the trace numbers the situations 1..10 */
        c->no_spinup_periods++;
    }
    return 0;
}

/* SR-22, SR-15: the wheel sensor dies at 5 s on wet (WHEEL after 2 s),
 * the unit is reset at 8 s. Warm restart: the failure kept, the pedal
 * passes through from the first period after the reset (no 2E at all).
 * Power-up: the failure forgotten, 2E withholds the brake until SR-15
 * declares it again (999 periods, 2 s) and the stop is 77 m longer
 * (measured 1139.4 m against 1216.3 m). */
static void test_SR_22_reset_after_wheel_sensor_failure_wet(void **state)
{
    (void)state;
    sim_summary_t warm, cold;
    sit_count_t w = {8.0, 0};
    sit_count_t c = {8.0, 0};
    test_run_scenario_traced("scenarios/fmea/wet_main5_reset8_on.ini", count_no_spinup, &w, &warm);
    test_run_scenario_traced("scenarios/fmea/wet_main5_reset8_cold_on.ini", count_no_spinup, &c,
                             &cold);
    assert_int_equal(w.no_spinup_periods, 0);
    assert_true(c.no_spinup_periods > 900);
    assert_true((warm.faults_seen & ABS_FAULT_WHEEL_SENSOR) != 0u);
    assert_true(warm.stopped && cold.stopped);
    if (warm.stop_distance_m > cold.stop_distance_m - 50.0) {
        fail_msg("warm restart %.1f m, power-up %.1f m: the kept failure should save > 50 m",
                 warm.stop_distance_m, cold.stop_distance_m);
    }
}

/* SR-23: one missed period at 5 s on wet: before, the doubled count left
 * the window as a spurious skid (879.0 m, x1.018, unannunciated); the frame
 * is now held and the stop is the fault-free run's (measured 863.5 m).
 * Every other period missed from 5 s: the unit is declared failed within
 * 17 frames (measured 30 ms) and the crew brakes manually (measured 1051.0
 * m, abs=off 1108.1 m). */
static void test_SR_23_missed_periods_wet(void **state)
{
    (void)state;
    sim_summary_t once, every, nominal, off;
    test_run_scenario("scenarios/fmea/wet_miss5_on.ini", &once);
    test_run_scenario("scenarios/wet_on.ini", &nominal);
    assert_int_equal(once.stopped, 1);
    assert_int_equal(once.faults_seen, 0u);
    assert_int_equal(once.violations, 0u);
    if (once.stop_distance_m > 1.002 * nominal.stop_distance_m) {
        fail_msg("one missed period: %.1f m against %.1f m", once.stop_distance_m,
                 nominal.stop_distance_m);
    }
    test_run_scenario("scenarios/fmea/wet_miss5_every4ms_on.ini", &every);
    test_run_scenario_as("scenarios/wet_on.ini", SIM_ABS_OFF, &off);
    assert_int_equal(every.stopped, 1);
    assert_true(every.faults_seen & ABS_FAULT_UNIT);
    assert_true(every.first_inop_time_s >= 5.0 && every.first_inop_time_s <= 5.05);
    assert_true(every.stop_distance_m <= off.stop_distance_m);
    assert_int_equal(every.violations, 0u);
}

/* SR-24: decel_enter corrupted at 5 s on wet (40 -> 7.2 m/s^2, inside
 * its range): before, every braking deceleration read as a skid (1550.5 m,
 * x1.795, unannunciated); declared in the same period, manual braking
 * (measured 1051.3 m against abs=off 1108.1 m). */
static void test_SR_24_corrupted_parameter_wet(void **state)
{
    (void)state;
    sim_summary_t f, off;
    test_run_scenario("scenarios/fmea/wet_param5_on.ini", &f);
    test_run_scenario_as("scenarios/wet_on.ini", SIM_ABS_OFF, &off);
    assert_int_equal(f.stopped, 1);
    assert_int_equal(f.faults_seen, ABS_FAULT_UNIT);
    assert_true(f.annunciation_latency_s >= 0.0 && f.annunciation_latency_s <= 0.0025);
    assert_true(f.stop_distance_m <= off.stop_distance_m);
    assert_int_equal(f.violations, 0u);
}

/* SR-25: the fault word lost at the aircraft and the valve stuck closed
 * from 5 s on wet: before, the BRAKE_PRESSURE fault never reached the crew
 * (no inop: an unannunciated total loss, SYS-02 and SYS-10 violated); now
 * the unit sees its fault word not read back and drives inop (measured
 * 0.208 s after the onset). SYS-02 stays violated as for the valve stuck
 * closed alone: the model has no alternate brake to restore braking. The
 * inop line stuck off with the wheel sensor dead: the UNIT bit joins
 * WHEEL on the fault word. */
static void test_SR_25_lost_fault_word_with_valve_closed_wet(void **state)
{
    (void)state;
    sim_summary_t f;
    test_run_scenario("scenarios/fmea/wet_lost5_closed5_on.ini", &f);
    assert_int_equal(f.faults_seen, 0u);
    assert_true(f.first_inop_time_s >= 5.0 && f.first_inop_time_s <= 5.3);
    assert_int_equal(f.violations & (1u << SYS_MON_BIT_SYS_10), 0u);
    sim_summary_t g;
    test_run_scenario("scenarios/fmea/wet_inopoff5_main5_on.ini", &g);
    assert_true(g.first_inop_time_s < 0.0);
    assert_true(g.faults_seen & ABS_FAULT_UNIT);
    assert_true(g.faults_seen & ABS_FAULT_WHEEL_SENSOR);
    assert_int_equal(g.stopped, 1);
}

/* Brake pressure before main-gear touchdown (the gear not yet loaded). */
typedef struct {
    int touched;
    double airborne_peak_pa;
} air_brake_t;

static int track_air_brake(const sim_trace_row_t *row, void *ctx)
{
    air_brake_t *a = ctx;
    if (row->main_normal_n > 0.0) {
        a->touched = 1;
    }
    if (!a->touched && row->brake_pressure_pa > a->airborne_peak_pa) {
        a->airborne_peak_pa = row->brake_pressure_pa;
    }
    return 0;
}

/* SR-26: "after an air reading only a rolling wheel ends touchdown
 * protection". The WOW discrete fails to ground 0.5 s into the approach,
 * 3.9 s before touchdown, with the pilot's feet on the pedals. Before
 * SR-26 the spin-up timeout passed the pedal through at 3.5 s and the
 * aircraft touched down at 20.7 MPa (SYS-06 violated; on wet also SYS-05).
 * Now: the WOW fault 3.0 s after the false reading, the brake released
 * (at its 0.2 MPa return pressure) until the wheels spin up at touchdown,
 * and the stop as with the pedal held and a healthy discrete. */
static void test_SR_26_wow_stuck_ground_in_the_air_wet(void **state)
{
    (void)state;
    sim_summary_t f, n;
    air_brake_t a = {0, 0.0};
    test_run_scenario_traced("scenarios/fmea/wet_wowground_pedalheld_on.ini", track_air_brake, &a, &f);
    test_run_scenario("scenarios/fmea/wet_pedalheld10m_on.ini", &n); /* the same, a healthy discrete */
    assert_true(a.touched);
    if (a.airborne_peak_pa > 0.5e6) {
        fail_msg("%.2f MPa in the air: touchdown on braked wheels", a.airborne_peak_pa * 1e-6);
    }
    assert_true((f.faults_seen & ABS_FAULT_WOW) != 0u);
    assert_true(f.first_fault_time_s >= 3.4 && f.first_fault_time_s <= 3.6);
    assert_int_equal(f.violations, 0u);
    assert_int_equal(f.stopped, 1);
    if (f.stop_distance_m > 1.005 * n.stop_distance_m) {
        fail_msg("%.1f m against %.1f m with a healthy discrete", f.stop_distance_m, n.stop_distance_m);
    }
}

/* SR-20: drop-outs of the main-wheel sensor (0.5 ms at 50 ms mean gaps)
 * from 5 s on wet; before: 1508.0 m (x1.75), unannunciated (spurious 4E
 * releases). Measured: WHEEL after 0.520 s, 1048.7 m, manual braking from
 * then on (abs=off throughout: 1108.1 m). */
static void test_SR_20_wheel_sensor_dropouts_wet(void **state)
{
    (void)state;
    sim_summary_t f, n, off;
    run_with_fault("scenarios/wet_on.ini", "main_sensor_dropout_time_s", 5.0, &f, &n);
    check_declared("wheel drop-outs, wet, 5 s", &f, &n, ABS_FAULT_WHEEL_SENSOR, 1.0, 0.0);
    test_run_scenario_as("scenarios/wet_on.ini", SIM_ABS_OFF, &off);
    assert_int_equal(f.stopped, 1);
    assert_true(f.stop_distance_m <= 1.01 * off.stop_distance_m);
}

/* SR-20: 2000 Hz of noise pulses on the main-wheel sensor from 0.5 s on
 * wet; before: 1538.7 m (x1.78), unannunciated. Measured: WHEEL after
 * 0.082 s, 1108.1 m (as abs=off). */
static void test_SR_20_wheel_sensor_noise_wet(void **state)
{
    (void)state;
    sim_summary_t f, n, off;
    run_with_fault("scenarios/wet_on.ini", "main_sensor_noise_time_s", 0.5, &f, &n);
    check_declared("wheel noise, wet, 0.5 s", &f, &n, ABS_FAULT_WHEEL_SENSOR, 1.0, 0.0);
    test_run_scenario_as("scenarios/wet_on.ini", SIM_ABS_OFF, &off);
    assert_int_equal(f.stopped, 1);
    assert_true(f.stop_distance_m <= 1.01 * off.stop_distance_m);
}

/* SR-20: 2000 Hz of noise on the nose (reference) sensor from 5 s on dry;
 * before: 830.8 m (x1.53), unannunciated (the reference, a maximum, rides
 * the noise: apparent slip). Measured: NOSE after 0.044 s, 617.7 m (x1.137:
 * the reference on SR-14's fault ramp), antiskid kept, no lock. */
static void test_SR_20_nose_sensor_noise_dry(void **state)
{
    (void)state;
    sim_summary_t f, n;
    run_with_fault("scenarios/dry_on.ini", "nose_sensor_noise_time_s", 5.0, &f, &n);
    check_declared("nose noise, dry, 5 s", &f, &n, ABS_FAULT_NOSE_SENSOR, 0.1, 1.16);
    assert_true(f.first_inop_time_s < 0.0);
    assert_int_equal(f.wheels_locked, 0);
}

/* SR-14: the nose sensor dies at 10 m/s on snow (FM-07 at low speed, the
 * grid's last missed safe state). The braked wheel is below spin-up speed,
 * so the 5 s timer never ran; the reference fell at ref_decel_limit
 * (8 m/s^2, the aircraft 1.5) into the low-speed pass-through with the
 * aircraft near 6 m/s: wheel locked 1.13 s, SYS-05, unannunciated, 1524.6 m.
 * Measured with the rolled-nose rule: NOSE after 0.099 s, 1525.4 m (x1.008
 * the fault-free run), no violation, antiskid kept. */
static void test_SR_14_dead_nose_sensor_low_speed_snow(void **state)
{
    (void)state;
    sim_summary_t f, n;
    run_with_fault("scenarios/snow_on.ini", "nose_sensor_fail_time_s", 37.523, &f, &n);
    check_declared("nose dead, snow, 10 m/s", &f, &n, ABS_FAULT_NOSE_SENSOR, 0.12, 1.02);
    assert_true(f.first_inop_time_s < 0.0);
    assert_int_equal(f.violations, 0u);
}

/* SR-14: the nose sensor dies during modulation on wet (5 s, 56 m/s):
 * declared after nose_drop (0.1 s) instead of nose_dead (5 s).
 * Measured: NOSE after 0.098 s, 859.3 m (x0.995), no violation. */
static void test_SR_14_dead_nose_sensor_modulation_wet(void **state)
{
    (void)state;
    sim_summary_t f, n;
    run_with_fault("scenarios/wet_on.ini", "nose_sensor_fail_time_s", 5.0, &f, &n);
    check_declared("nose dead, wet, 5 s", &f, &n, ABS_FAULT_NOSE_SENSOR, 0.12, 1.02);
    assert_int_equal(f.violations, 0u);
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
        cmocka_unit_test(test_SR_17_pressure_reading_zero_wet),
        cmocka_unit_test(test_SR_17_valve_stuck_closed_annunciated),
        cmocka_unit_test(test_SR_17_frozen_reading_during_modulation_wet),
        cmocka_unit_test(test_SR_22_reset_after_wheel_sensor_failure_wet),
        cmocka_unit_test(test_SR_23_missed_periods_wet),
        cmocka_unit_test(test_SR_24_corrupted_parameter_wet),
        cmocka_unit_test(test_SR_25_lost_fault_word_with_valve_closed_wet),
        cmocka_unit_test(test_SR_26_wow_stuck_ground_in_the_air_wet),
        cmocka_unit_test(test_SR_18_stuck_nose_count_wet),
        cmocka_unit_test(test_SR_18_stuck_wheel_count_snow),
        cmocka_unit_test(test_SR_19_wow_stuck_air_dry),
        cmocka_unit_test(test_SR_20_wheel_sensor_dropouts_wet),
        cmocka_unit_test(test_SR_20_wheel_sensor_noise_wet),
        cmocka_unit_test(test_SR_20_nose_sensor_noise_dry),
        cmocka_unit_test(test_SR_14_dead_nose_sensor_low_speed_snow),
        cmocka_unit_test(test_SR_14_dead_nose_sensor_modulation_wet),
    };
    return cmocka_run_group_tests_name("fault_safe_states", tests, NULL, NULL);
}
