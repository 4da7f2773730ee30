/*
 * test_low_mu_discriminators.c -- closed-loop regression of the two cases
 * where a low-friction runway made the unit act on a wheel it misread
 * (spec/hazards.md FC-06, FC-10; spec/fmea.md FM-42):
 *
 * - SR-15 declared a wheel-sensor failure on a 150 m patch of mu_max
 *   0.01-0.03, where the released wheel stops for the whole crossing
 *   (2.35-2.53 s, longer than wheel_dead): antiskid inop, the wheel then
 *   locked 14.7 s on the mu_max 0.6 runway after the patch, 887-891 m
 *   against 800-804 m (violations SYS-01, SYS-09). A locked reading now
 *   counts only where it cannot be such a wheel.
 * - With the pedal held at touchdown on snow, spin-up was declared as the
 *   main wheel passed 15 m/s, at a third of the ground speed; the wheel was
 *   then braked while it was still the reference (the nose wheel not yet
 *   turning) and ran at true slip 0.6-0.8 for 1.4 s with the unit's slip
 *   at 0-0.4. Spin-up now waits for the wheel to stop accelerating.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#include <cmocka.h>

#include "abs_frame.h"
#include "sys_monitor.h"
#include "test_scenarios.h"

/* SR-15: no fault, no inop on the patches; the distance stays at the
 * fault-free unit's (measured x1.063-1.065 of ideal; with the false
 * declaration x1.18). */
static void check_patch(const char *path)
{
    sim_summary_t on;
    sim_summary_t ideal;
    test_run_scenario(path, &on);
    test_run_scenario_as(path, SIM_ABS_IDEAL, &ideal);
    assert_int_equal(on.stopped, 1);
    if (on.faults_seen != 0u || on.first_inop_time_s >= 0.0) {
        fail_msg("%s: faults 0x%x, inop from %.3f s: a stopped wheel declared a failed sensor", path,
                 on.faults_seen, on.first_inop_time_s);
    }
    if (on.violations & ((1u << SYS_MON_BIT_SYS_01) | (1u << SYS_MON_BIT_SYS_09))) {
        fail_msg("%s: violations 0x%x (SYS-01 or SYS-09)", path, on.violations);
    }
    if (on.stop_distance_m > 1.08 * ideal.stop_distance_m) {
        fail_msg("%s: %.1f m against ideal %.1f m (bound x1.08)", path, on.stop_distance_m,
                 ideal.stop_distance_m);
    }
}

static void test_SR_15_no_declaration_on_low_mu_patches(void **state)
{
    (void)state;
    check_patch("scenarios/fmea/hydroplane_mu001_on.ini");
    check_patch("scenarios/fmea/hydroplane_mu002_on.ini");
    check_patch("scenarios/fmea/hydroplane_mu003_on.ini");
    check_patch("scenarios/hydroplane_on.ini");
}

/* Deepest true slip of the braked main wheel while the nose wheel is not
 * yet turning at 0.8 x ground speed (the reference is then the main wheel). */
typedef struct {
    double max_slip;
    long rows;
} early_slip_t;

static int early_slip_row(const sim_trace_row_t *row, void *ctx)
{
    early_slip_t *e = ctx;
    if (row->weight_on_wheels == 1 && row->brake_torque_applied_nm > 0.0 &&
        row->nose_wheel_speed_mps < 0.8 * row->ground_speed_mps) {
        e->rows++;
        if (row->main_slip > e->max_slip) {
            e->max_slip = row->main_slip;
        }
    }
    return 0;
}

/* SR-04: measured max slip 0.21 over the braked rows before the nose wheel
 * turns (0.6-0.8 before); the snow stop with the pedal held is the stop
 * with the pedal applied after touchdown (1512.3 m against 1512.7 m;
 * 1521.3 m before). */
static void test_SR_04_snow_pedal_held_no_deep_skid_before_nose_spinup(void **state)
{
    (void)state;
    early_slip_t e = {0.0, 0};
    sim_summary_t held;
    sim_summary_t later;
    test_run_scenario_traced("scenarios/fmea/snow_pedalheld_on.ini", early_slip_row, &e, &held);
    test_run_scenario("scenarios/snow_on.ini", &later);
    assert_true(e.rows > 0); /* the brake does act before the nose wheel turns */
    if (e.max_slip > 0.3) {
        fail_msg("slip %.3f while the main wheel was the reference (bound 0.3)", e.max_slip);
    }
    assert_int_equal(held.stopped, 1);
    assert_int_equal(held.faults_seen, 0u);
    if (held.stop_distance_m > 1.003 * later.stop_distance_m) {
        fail_msg("held %.1f m against pedal after touchdown %.1f m (bound x1.003)",
                 held.stop_distance_m, later.stop_distance_m);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_SR_15_no_declaration_on_low_mu_patches),
        cmocka_unit_test(test_SR_04_snow_pedal_held_no_deep_skid_before_nose_spinup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
