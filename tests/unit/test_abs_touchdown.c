/* test_abs_touchdown.c -- SR-26: touchdown protection against a WOW
 * discrete that fails to ground in the air. After an air reading only a
 * rolling wheel ends 2E (the spin-up timeout does not), a ground reading
 * that no wheel confirms within the spin-up time is the WOW fault; a unit
 * powered on the ground keeps the timeout. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "abs_rig.h"
#include "abs_unit.h"

#define FULL_PEDAL 1023u

static uint32_t timeout_periods(const rig_t *r)
{
    return (uint32_t)r->p.spinup_timeout_ms * 1000u / RIG_IO.period_us;
}

/* "After the WOW discrete has read air, 2E ends only when a wheel rolls":
 * a ground reading in the air with the pedal held keeps the brake released
 * past the timeout (before SR-26 the pedal passed through 3 s later). */
static void test_SR_26_false_ground_in_air_keeps_release(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    for (int i = 0; i < 50; i++) { /* in the air, pedal held */
        const abs_output_t *o = rig_step(&r, 0.0, 0.0, FULL_PEDAL, 0u, 1u);
        assert_int_equal(o->situation, ABS_SIT_AIRBORNE);
    }
    assert_int_equal(r.s.td_armed, 1u);
    const uint32_t n = timeout_periods(&r);
    for (uint32_t i = 0; i < 3u * n; i++) { /* WOW fails to ground, still in the air */
        const abs_output_t *o = rig_step(&r, 0.0, 0.0, FULL_PEDAL, 1u, 1u);
        assert_int_equal(o->situation, ABS_SIT_NO_SPINUP);
        assert_int_equal(o->valve_dac, 0u);
        assert_int_equal(r.s.spun_up, 0u);
        assert_int_equal(r.s.td_armed, 1u);
    }
}

/* "A ground reading that no wheel confirms within the spin-up time is the
 * WOW fault": declared one period after the timeout, not before, latched. */
static void test_SR_26_unconfirmed_ground_declared_at_timeout(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    (void)rig_step(&r, 0.0, 0.0, FULL_PEDAL, 0u, 1u);
    const uint32_t n = timeout_periods(&r);
    uint32_t declared = 0u;
    for (uint32_t i = 1; i <= n + 5u; i++) {
        const abs_output_t *o = rig_step(&r, 0.0, 0.0, FULL_PEDAL, 1u, 1u);
        if (declared == 0u && (o->faults & ABS_FAULT_WOW) != 0u) {
            declared = i;
        }
    }
    assert_int_equal(declared, n + 1u); /* since_wow reached n in period n */
    assert_int_equal(r.s.wow_dead, 1u);
    /* the WOW fault takes the gear as on the ground: an air reading now
     * keeps 2E, and a wheel that then rolls ends it */
    const abs_output_t *o = rig_step(&r, 0.0, 0.0, FULL_PEDAL, 0u, 1u);
    assert_int_equal(o->situation, ABS_SIT_NO_SPINUP);
    assert_int_equal(o->valve_dac, 0u);
    assert_true((o->faults & ABS_FAULT_WOW) != 0u);
}

/* "Only a rolling wheel disarms it": a wheel below spinup_speed does not,
 * the main wheel at spinup_speed does and then spins up within the
 * estimation window, so the pilot's demand is modulated as at any
 * touchdown; the WOW fault raised before stays (latched). */
static void test_SR_26_main_wheel_rolling_ends_the_wait(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    (void)rig_step(&r, 0.0, 0.0, FULL_PEDAL, 0u, 1u);
    const uint32_t n = timeout_periods(&r);
    for (uint32_t i = 0; i < n + 10u; i++) {
        (void)rig_step(&r, 3.0, 0.0, FULL_PEDAL, 1u, 1u); /* 3 m/s: below spinup_speed */
    }
    assert_int_equal(r.s.td_armed, 1u);
    assert_int_equal(r.s.spun_up, 0u);
    int braked = -1;
    for (int i = 0; i < 200; i++) {
        const abs_output_t *o = rig_step(&r, 68.0, 0.0, FULL_PEDAL, 1u, 1u);
        if (braked < 0 && o->valve_dac > 0u) {
            braked = i;
        }
    }
    assert_int_equal(r.s.td_armed, 0u);
    assert_true(braked > 0 && braked < 50);
    assert_true((r.out.faults & ABS_FAULT_WOW) != 0u);
}

/* The nose wheel turning (a usable nose speed at low_speed) disarms it as
 * well: a main wheel that does not spin up (a dead sensor, a hydroplaning
 * tyre) is then SR-15's and the timeout's, as before SR-26. */
static void test_SR_26_nose_wheel_rolling_restores_the_timeout(void **state)
{
    (void)state;
    rig_t r;
    memset(&r, 0, sizeof r);
    abs_params_default(&r.p, &RIG_IO);
    r.p.spinup_timeout_ms = 1000u; /* before SR-15's 2 s, as in SR-04's test */
    assert_int_equal(abs_init(&r.s, &r.p), ABS_PARAM_OK);
    r.press_adc = -1;
    (void)rig_step(&r, 0.0, 0.0, FULL_PEDAL, 0u, 1u);
    const uint32_t n = timeout_periods(&r);
    for (uint32_t i = 1; i < n; i++) {
        const abs_output_t *o = rig_step(&r, 0.0, 70.0, FULL_PEDAL, 1u, 1u);
        assert_int_equal(o->situation, ABS_SIT_NO_SPINUP);
        assert_int_equal(r.s.td_armed, 0u);
    }
    const abs_output_t *o = rig_step(&r, 0.0, 70.0, FULL_PEDAL, 1u, 1u);
    assert_int_equal(o->situation, ABS_SIT_LOCKED); /* timeout: spin-up assumed, the wheel locked */
    assert_int_equal(o->faults & ABS_FAULT_WOW, 0u);
}

/* "A unit powered on the ground keeps the timeout": parked or at the start
 * of a take-off roll it has read no air, so after the spin-up time the
 * stopped wheels are below low_speed and the pedal passes through. */
static void test_SR_26_powered_on_ground_pedal_after_timeout(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    assert_int_equal(r.s.td_armed, 0u);
    const uint32_t n = timeout_periods(&r);
    for (uint32_t i = 1; i < n; i++) {
        const abs_output_t *o = rig_step(&r, 0.0, 0.0, FULL_PEDAL, 1u, 1u);
        assert_int_equal(o->situation, ABS_SIT_NO_SPINUP);
    }
    const abs_output_t *o = rig_step(&r, 0.0, 0.0, FULL_PEDAL, 1u, 1u);
    assert_int_equal(o->situation, ABS_SIT_INCREASE);
    assert_int_equal(o->valve_dac, abs_pedal_to_dac(FULL_PEDAL));
    assert_int_equal(o->faults & ABS_FAULT_WOW, 0u);
    assert_int_equal(r.s.td_armed, 0u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_SR_26_false_ground_in_air_keeps_release),
        cmocka_unit_test(test_SR_26_unconfirmed_ground_declared_at_timeout),
        cmocka_unit_test(test_SR_26_main_wheel_rolling_ends_the_wait),
        cmocka_unit_test(test_SR_26_nose_wheel_rolling_restores_the_timeout),
        cmocka_unit_test(test_SR_26_powered_on_ground_pedal_after_timeout),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
