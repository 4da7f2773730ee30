/* test_abs_monitors.c -- the unit's FMEA monitors (spec/fmea.md): the
 * pressure-command disagreement and the frozen pressure reading (SR-17), a speed sensor repeating its count
 * (SR-18) and the WOW cross-check (SR-19). Each is driven to one period
 * short of its declaration and then over it, so that an off-by-one in a
 * count, a wrong comparison or a lost latch fails a test; and each is shown
 * silent on the input that a working sensor or valve produces. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "abs_rig.h"
#include "abs_unit.h"

/* The ADC count of p_kpa on the rig's 25 MPa transducer. */
static uint16_t adc_of_kpa(double p_kpa)
{
    return (uint16_t)(p_kpa / 25000.0 * 1023.0 + 0.5);
}

/* SR-17: "a brake pressure that does not follow the command raises a fault".
 * A transducer reading 0 under full command: BRAKE_PRESSURE after exactly
 * press_fault_periods, latched, the antiskid still modulating. */
static void test_SR_17_pressure_reading_lost_declared(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    const int n = (int)r.s.press_fault_periods;
    assert_int_equal(n, 100); /* 0.2 s of 2 ms periods */
    assert_int_equal(r.s.press_tol_dac, 197u); /* 1000 kPa x 4095 / 20684 kPa, rounded down */
    r.press_adc = 0;
    for (int i = 0; i < n - 1; i++) {
        rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
    }
    assert_int_equal(r.s.press_bad, (unsigned)(n - 1));
    assert_int_equal(r.out.faults, 0u);
    rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
    assert_int_equal(r.s.press_dead, 1u);
    assert_int_equal(r.out.faults, ABS_FAULT_BRAKE_PRESSURE);
    assert_int_equal(r.out.antiskid_inop, 0u); /* the antiskid still protects */
    /* latched: a reading that comes back is not trusted again */
    r.press_adc = -1;
    for (int i = 0; i < 50; i++) {
        rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
    }
    assert_int_equal(r.s.press_dead, 1u);
    assert_int_equal(r.out.faults, ABS_FAULT_BRAKE_PRESSURE);
}

/* SR-17: pressure without a command (a blocked return line, a valve stuck
 * open) is a disagreement too. */
static void test_SR_17_pressure_without_command_declared(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    r.press_adc = adc_of_kpa(2000.0);
    for (int i = 0; i < (int)r.s.press_fault_periods; i++) {
        rig_step(&r, 0.0, 0.0, ABS_PEDAL_ZERO_ADC, 0u, 1u);
    }
    assert_int_equal(r.out.valve_dac, 0u);
    assert_int_equal(r.out.faults, ABS_FAULT_BRAKE_PRESSURE);
}

/* SR-17: a disagreement shorter than press_fault_periods (the apply and
 * release transients of a working valve) restarts the count; a reading
 * within the tolerance is no disagreement at all. */
static void test_SR_17_transients_and_tolerance_not_declared(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    const int n = (int)r.s.press_fault_periods;
    for (int k = 0; k < 5; k++) {
        r.press_adc = 0;
        for (int i = 0; i < n - 1; i++) {
            rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
        }
        r.press_adc = -1;
        rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
        assert_int_equal(r.s.press_bad, 0u);
    }
    /* 0.9 MPa below the command, for 1 s */
    r.press_adc = adc_of_kpa(20684.0 - 900.0);
    for (int i = 0; i < 5 * n; i++) {
        rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
    }
    assert_int_equal(r.s.press_bad, 0u);
    assert_int_equal(r.out.faults, 0u);
    /* 1.1 MPa below: counted */
    r.press_adc = adc_of_kpa(20684.0 - 1100.0);
    rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
    assert_int_equal(r.s.press_bad, 1u);
}

/* SR-17: "a frozen pressure reading raises a fault". The reading frozen at
 * the pressure the brake holds (no disagreement), then the command moved
 * 250 DAC counts (1.26 MPa, above press_tol_dac) down for one period and
 * back: the disagreement count restarts once the command is back within
 * the tolerance, the frozen count does not, and BRAKE_PRESSURE comes after
 * exactly press_fault_periods of the unchanged count after the move. */
static void test_SR_17_frozen_reading_declared(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    const int n = (int)r.s.press_fault_periods;
    r.press_adc = ideal_press_adc(r.out.valve_dac);
    rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
    assert_int_equal(r.s.press_still, 0u);
    rig_step(&r, 58.2, 60.0, 973u, 1u, 1u); /* demand 3845 */
    assert_int_equal(r.out.valve_dac, 3845u);
    assert_int_equal(r.s.press_still, 0u); /* the move is seen in the next period */
    for (int i = 1; i < n; i++) {
        rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
        assert_int_equal(r.s.press_still, (unsigned)i);
        assert_int_equal(r.out.faults, 0u);
    }
    assert_true(r.s.press_bad < (unsigned)n - 1u);
    rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
    assert_int_equal(r.s.press_still, (unsigned)n);
    assert_int_equal(r.s.press_dead, 1u);
    assert_int_equal(r.out.faults, ABS_FAULT_BRAKE_PRESSURE);
}

/* SR-17: no frozen reading without a command move beyond the tolerance
 * (a steady brake legitimately reads one count for ever), and a reading
 * that changes by one count restarts the test from the command of that
 * period; a live loop (the rig's ideal brake) under a moving command never
 * counts. */
static void test_SR_17_steady_or_live_reading_not_frozen(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    const int n = (int)r.s.press_fault_periods;
    const uint16_t held = ideal_press_adc(r.out.valve_dac);
    r.press_adc = held;
    /* steady demand, moves of 150 DAC counts (0.76 MPa, within the tolerance) */
    for (int i = 0; i < 5 * n; i++) {
        rig_step(&r, 58.2, 60.0, (i % 40) == 0 ? 993u : 1023u, 1u, 1u);
        assert_int_equal(r.s.press_still, 0u);
    }
    /* a move beyond it, then a one-count change half-way */
    rig_step(&r, 58.2, 60.0, 973u, 1u, 1u);
    for (int i = 0; i < n / 2; i++) {
        rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
    }
    assert_true(r.s.press_still > 0u);
    r.press_adc = held - 1;
    rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
    assert_int_equal(r.s.press_still, 0u);
    assert_int_equal(r.s.press_freeze_dac, r.out.valve_dac);
    for (int i = 0; i < 2 * n; i++) {
        rig_step(&r, 58.2, 60.0, 1023u, 1u, 1u);
    }
    assert_int_equal(r.s.press_still, 0u);
    assert_int_equal(r.out.faults, 0u);
    /* the ideal brake follows a command swinging by 1.26 MPa */
    r.press_adc = -1;
    for (int i = 0; i < 10 * n; i++) {
        rig_step(&r, 58.2, 60.0, (i % 50) < 5 ? 973u : 1023u, 1u, 1u);
        assert_int_equal(r.s.press_still, 0u);
    }
    assert_int_equal(r.out.faults, 0u);
}

/* Steps with hand-made counts: wheel and nose as given, each plus one in
 * every other period where its alt flag is set (a sensor at a speed between
 * two counts). */
static void step_counts(rig_t *r, uint16_t wheel, int alt_wheel, uint16_t nose, int alt_nose,
                        int periods)
{
    for (int i = 0; i < periods; i++) {
        const uint16_t odd = (uint16_t)(i & 1);
        const abs_frame_t f = {0u, 1023u, (uint16_t)(wheel + (alt_wheel ? odd : 0u)),
                               (uint16_t)(nose + (alt_nose ? odd : 0u)), 1u, 1u, 1023u};
        rig_frame(r, f);
    }
}

/* SR-18: a nose sensor repeating its non-zero count is declared failed
 * after exactly stuck_periods: NOSE fault, the reference on the fault ramp. */
static void test_SR_18_stuck_nose_count_declared(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    const int n = (int)r.s.stuck_periods;
    assert_int_equal(n, 150); /* 0.3 s */
    /* 60 m/s on the 0.34 m nose wheel: 230.1 pulses per period, 58.2 m/s on
     * the 0.56 m main wheel 135.5; the nose count sticks at 230 */
    step_counts(&r, 135u, 1, 231u, 0, 1);
    step_counts(&r, 136u, 1, 230u, 0, 1);
    assert_int_equal(r.s.nose_same, 0u); /* the first 230 after another count */
    step_counts(&r, 135u, 1, 230u, 0, n - 1);
    assert_int_equal(r.s.nose_same, (unsigned)(n - 1));
    assert_int_equal(r.s.nose_dead, 0u);
    step_counts(&r, 135u, 0, 230u, 0, 1);
    assert_int_equal(r.s.nose_dead, 1u);
    assert_true(r.out.faults & ABS_FAULT_NOSE_SENSOR);
    assert_false(r.out.faults & ABS_FAULT_WHEEL_SENSOR);
    /* the reference no longer follows the nose wheel: it falls on the ramp */
    const int32_t ref = r.s.ref_mmps;
    step_counts(&r, 100u, 1, 400u, 1, 10);
    assert_true(r.s.ref_mmps < ref);
}

/* SR-18: a wheel sensor repeating its count is a WHEEL failure: antiskid
 * inop, manual braking. */
static void test_SR_18_stuck_wheel_count_declared(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    const int n = (int)r.s.stuck_periods;
    step_counts(&r, 134u, 0, 230u, 1, 1);
    step_counts(&r, 135u, 0, 230u, 1, n - 1);
    assert_int_equal(r.s.wheel_same, (unsigned)(n - 2));
    assert_int_equal(r.s.wheel_dead, 0u);
    step_counts(&r, 135u, 0, 231u, 0, 1);
    assert_int_equal(r.s.wheel_same, (unsigned)(n - 1));
    assert_int_equal(r.s.wheel_dead, 0u);
    step_counts(&r, 135u, 0, 230u, 0, 1);
    assert_int_equal(r.s.wheel_dead, 1u);
    assert_true(r.out.faults & ABS_FAULT_WHEEL_SENSOR);
    assert_int_equal(r.out.antiskid_inop, 1u);
    assert_int_equal(r.out.situation, ABS_SIT_INCREASE);
    assert_int_equal(r.out.valve_dac, 4095u);
}

/* SR-18: the counts of rolling wheels vary (the pulse fraction carries
 * over), at constant speed and while slowing: no declaration in 20 s. A
 * wheel at rest (count 0) is SR-14's and SR-15's, not a stuck count. */
static void test_SR_18_rolling_counts_not_declared(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    double v = 60.0;
    for (int i = 0; i < 10000; i++) {
        v = (i < 5000) ? 60.0 : v - 3.0 * 0.002;
        rig_step(&r, v * 0.97, v, 1023u, 1u, 1u);
        assert_true(r.s.nose_same < r.s.stuck_periods / 4u &&
                    r.s.wheel_same < r.s.stuck_periods / 4u);
    }
    assert_int_equal(r.out.faults, 0u);
    rig_t z;
    rig_init(&z);
    step_counts(&z, 0u, 0, 0u, 0, 2 * (int)z.s.stuck_periods);
    assert_int_equal(z.s.nose_same, 0u);
    assert_int_equal(z.s.wheel_same, 0u);
}

/* SR-19: WOW reading air with both wheels turning: WOW fault after exactly
 * wow_dead_periods, and the unit then takes the gear as on the ground
 * (spin-up, then braking), latched. */
static void test_SR_19_wow_air_with_wheels_rolling_declared(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    const int n = (int)r.s.wow_dead_periods;
    assert_int_equal(n, 100); /* 0.2 s */
    /* the window fills first: the speeds reach low_speed after a few periods */
    int i = 0;
    while (r.s.wow_bad == 0u && i < 20) {
        rig_step(&r, 60.0, 60.0, 1023u, 0u, 1u);
        i++;
    }
    assert_int_equal(r.s.wow_bad, 1u);
    for (int k = 1; k < n - 1; k++) {
        rig_step(&r, 60.0, 60.0, 1023u, 0u, 1u);
    }
    assert_int_equal(r.s.wow_bad, (unsigned)(n - 1));
    assert_int_equal(r.out.situation, ABS_SIT_AIRBORNE);
    assert_int_equal(r.out.valve_dac, 0u);
    assert_int_equal(r.out.faults, 0u);
    rig_step(&r, 60.0, 60.0, 1023u, 0u, 1u);
    assert_int_equal(r.s.wow_dead, 1u);
    assert_int_equal(r.out.faults, ABS_FAULT_WOW);
    assert_true(r.out.situation != ABS_SIT_AIRBORNE);
    for (int k = 0; k < 1000; k++) {
        rig_step(&r, 58.2, 60.0, 1023u, 0u, 1u);
    }
    assert_int_equal(r.s.wow_dead, 1u);
    assert_int_equal(r.out.situation, ABS_SIT_INCREASE);
    assert_int_equal(r.out.valve_dac, 4095u);
}

/* SR-19: in the air the discrete is right and nothing counts: a spinning
 * main wheel alone, a nose wheel below low_speed, both wheels still turning
 * after a lift-off with no demand, or a main wheel the pilot brakes in the
 * air (it stops; the nose wheel spins on); touchdown protection holds. */
static void test_SR_19_airborne_not_declared(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    for (int k = 0; k < 2000; k++) {
        rig_step(&r, 60.0, 0.0, 1023u, 0u, 1u);
    }
    for (int k = 0; k < 2000; k++) {
        rig_step(&r, 60.0, 4.9, 1023u, 0u, 1u);
    }
    for (int k = 0; k < 2000; k++) {
        rig_step(&r, 60.0, 60.0, ABS_PEDAL_ZERO_ADC, 0u, 1u); /* lift-off, pedals released */
    }
    for (int k = 0; k < 2000; k++) {
        rig_step(&r, 60.0 * 0.79, 60.0, 1023u, 0u, 1u); /* braked: below spinup_ratio */
    }
    assert_int_equal(r.s.wow_bad, 0u);
    assert_int_equal(r.s.wow_dead, 0u);
    assert_int_equal(r.out.situation, ABS_SIT_AIRBORNE);
    assert_int_equal(r.out.valve_dac, 0u);
    assert_int_equal(r.out.faults, 0u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_SR_17_pressure_reading_lost_declared),
        cmocka_unit_test(test_SR_17_pressure_without_command_declared),
        cmocka_unit_test(test_SR_17_transients_and_tolerance_not_declared),
        cmocka_unit_test(test_SR_17_frozen_reading_declared),
        cmocka_unit_test(test_SR_17_steady_or_live_reading_not_frozen),
        cmocka_unit_test(test_SR_18_stuck_nose_count_declared),
        cmocka_unit_test(test_SR_18_stuck_wheel_count_declared),
        cmocka_unit_test(test_SR_18_rolling_counts_not_declared),
        cmocka_unit_test(test_SR_19_wow_air_with_wheels_rolling_declared),
        cmocka_unit_test(test_SR_19_airborne_not_declared),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
