/* test_abs_restart.c -- the warm restart (SR-22): the failures the unit had
 * declared survive a reset during the rollout, and a declared wheel-sensor
 * failure hands the pedal straight through (SR-15) instead of waiting for a
 * spin-up its failed sensor cannot show. Each test compares the warm restart
 * with the power-up it replaces, so that a restart that dropped a latch, or
 * a 2E wait that came back, fails. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "abs_rig.h"
#include "abs_unit.h"

/* A rig rolling at 60 m/s whose wheel sensor has been declared failed by an
 * over-range count (SR-10, latched as SR-15) and whose pressure reading has
 * read 0 under full command for press_fault_periods (SR-17). */
static void fail_wheel_and_pressure(rig_t *r)
{
    rig_init(r);
    rig_rollout(r, 60.0);
    abs_frame_t f = {0u, 1023u, (uint16_t)(r->s.wheel_max_pulses + 1u), 0u, 1u, 1u, 1023u};
    f.nose_pulses = rig_pulses(60.0, 0.34, 4096u, &r->nose_frac);
    rig_frame(r, f);
    assert_int_equal(r->s.wheel_dead, 1u);
    r->press_adc = 0;
    for (int i = 0; i < (int)r->s.press_fault_periods; i++) {
        rig_step(r, 58.2, 60.0, 1023u, 1u, 1u);
    }
    assert_int_equal(r->s.press_dead, 1u);
    r->press_adc = -1;
}

/* SR-22: "a unit reset on the ground keeps the failures declared before
 * it". After abs_restart from the retained record the first period already
 * annunciates both failures and passes the full pedal through (10E, command
 * = demand); a power-up (abs_init) forgets them and withholds the brake in
 * 2E. */
static void test_SR_22_warm_restart_keeps_failures(void **state)
{
    (void)state;
    rig_t r;
    fail_wheel_and_pressure(&r);
    abs_retained_t kept;
    abs_retain(&r.s, &kept);
    assert_int_equal(kept.wheel_dead, 1u);
    assert_int_equal(kept.press_dead, 1u);
    assert_int_equal(kept.nose_dead, 0u);
    assert_int_equal(kept.wow_dead, 0u);
    assert_int_equal(kept.pedal_dead + kept.pedal_a_dead + kept.pedal_b_dead, 0u);

    rig_t cold = r;
    assert_int_equal(abs_restart(&r.s, &r.p, &kept), ABS_PARAM_OK);
    assert_int_equal(r.s.situation, ABS_SIT_AIRBORNE);
    assert_int_equal(r.s.cmd_q8, 0u);
    rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
    assert_int_equal(r.out.faults, ABS_FAULT_WHEEL_SENSOR | ABS_FAULT_BRAKE_PRESSURE);
    assert_int_equal(r.out.antiskid_inop, 1u);
    assert_int_equal(r.out.situation, ABS_SIT_INCREASE);
    assert_int_equal(r.out.valve_dac, 4095u);

    assert_int_equal(abs_init(&cold.s, &cold.p), ABS_PARAM_OK);
    rig_step(&cold, 58.2, 60.0, 1023u, 1u, 1u);
    assert_int_equal(cold.out.faults, 0u);
    assert_int_equal(cold.out.situation, ABS_SIT_NO_SPINUP);
    assert_int_equal(cold.out.valve_dac, 0u);
}

/* SR-22: each byte of the record is one latch, restored on its own; a
 * corrupted byte (any non-zero value) is a failure: the record errs towards
 * manual braking. */
static void test_SR_22_each_latch_restored_and_corruption_fails_safe(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    abs_retained_t kept;
    memset(&kept, 0, sizeof kept);
    kept.nose_dead = 0xA5u;
    kept.pedal_b_dead = 2u;
    assert_int_equal(abs_restart(&r.s, &r.p, &kept), ABS_PARAM_OK);
    assert_int_equal(r.s.nose_dead, 1u);
    assert_int_equal(r.s.pedal_b_dead, 1u);
    assert_int_equal(r.s.wheel_dead + r.s.wow_dead + r.s.press_dead + r.s.pedal_dead +
                         r.s.pedal_a_dead, 0u);
    memset(&kept, 0, sizeof kept);
    kept.wow_dead = 1u;
    kept.pedal_dead = 1u;
    kept.pedal_a_dead = 1u;
    assert_int_equal(abs_restart(&r.s, &r.p, &kept), ABS_PARAM_OK);
    assert_int_equal(r.s.wow_dead + r.s.pedal_dead + r.s.pedal_a_dead, 3u);
    assert_int_equal(r.s.nose_dead + r.s.pedal_b_dead + r.s.wheel_dead + r.s.press_dead, 0u);
    /* an empty record is a power-up */
    memset(&kept, 0, sizeof kept);
    assert_int_equal(abs_restart(&r.s, &r.p, &kept), ABS_PARAM_OK);
    abs_retained_t back;
    memset(&back, 0xFF, sizeof back);
    abs_retain(&r.s, &back);
    assert_memory_equal(&back, &kept, sizeof kept);
}

/* SR-22 with SR-11: a restart validates the parameters as abs_init does and
 * leaves no usable state when they are refused. */
static void test_SR_22_restart_refuses_invalid_params(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    abs_retained_t kept;
    memset(&kept, 1, sizeof kept);
    r.p.window_periods = 0u;
    const int rc = abs_restart(&r.s, &r.p, &kept);
    assert_int_equal(rc, ABS_PARAM_WINDOW);
    assert_int_equal(r.s.initialized, 0u);
}

/* SR-15: "a declared wheel-sensor failure ends the spin-up wait". A wheel
 * sensor dead from touchdown (0 pulses, nose wheel rolling at 60 m/s) is
 * declared after wheel_dead_periods; from that period the pedal passes
 * through although the spin-up timeout (3 s) has not elapsed. */
static void test_SR_15_declared_failure_ends_spinup_wait(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    int periods = 0;
    while (r.s.wheel_dead == 0u && periods < 5000) {
        rig_step(&r, 0.0, 60.0, 1023u, 1u, 1u);
        if (r.s.wheel_dead == 0u) {
            assert_int_equal(r.out.situation, ABS_SIT_NO_SPINUP);
            assert_int_equal(r.out.valve_dac, 0u);
        }
        periods++;
    }
    assert_int_equal(r.s.wheel_dead, 1u);
    assert_true(periods < (int)r.s.spinup_periods);
    assert_int_equal(r.out.situation, ABS_SIT_INCREASE);
    assert_int_equal(r.out.valve_dac, 4095u);
    assert_int_equal(r.out.antiskid_inop, 1u);
    /* airborne again: 1E, the failure kept */
    rig_step(&r, 0.0, 60.0, 1023u, 0u, 1u);
    assert_int_equal(r.out.situation, ABS_SIT_AIRBORNE);
    assert_int_equal(r.out.valve_dac, 0u);
    assert_int_equal(r.s.wheel_dead, 1u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_SR_22_warm_restart_keeps_failures),
        cmocka_unit_test(test_SR_22_each_latch_restored_and_corruption_fails_safe),
        cmocka_unit_test(test_SR_22_restart_refuses_invalid_params),
        cmocka_unit_test(test_SR_15_declared_failure_ends_spinup_wait),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
