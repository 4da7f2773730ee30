/*
 * test_acceptance_bounds.c -- closed-loop acceptance of every abs=on
 * scenario of the default campaign against the ideal oracle of the same
 * scenario, with bounds tight enough to catch a 2 % regression:
 *  - stop distance / ideal stop distance <= the measured ratio + 0.015
 *    (a 2 % longer stop adds about 0.021 at these ratios);
 *  - antiskid efficiency (braking friction over mu_peak x load, over the
 *    tyre-limited braking where the antiskid is the limit, metrics.h) >= the
 *    measured value - 0.015, where the unit modulates;
 *  - locked-wheel time (slip > 0.9 above 5 m/s) <= 0.1 s, the SR-05 lock
 *    definition, except where the scenario is a known exception (below);
 *  - a scenario marked so must pass through 3E (locked wheel) and release:
 *    3E periods counted, and the run still stops within its bound;
 *  - no closed-loop requirement violation (src/sim/sys_monitor.h) beyond
 *    the row's listed exceptions.
 * The measured figures are those of `make run` (reports: build/campaign);
 * when a change moves one of them legitimately, update the row and state the
 * old and new figure in the commit.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#include <cmocka.h>

#include "sys_monitor.h"
#include "test_scenarios.h"

typedef struct bound {
    const char *scenario;   /* scenarios/<name>.ini, abs_unit = on */
    double ratio_max;       /* stop distance / ideal; measured + 0.015 */
    double util_min;        /* antiskid efficiency; measured - 0.015 (0: not bounded) */
    double locked_max_s;    /* locked-wheel time */
    int needs_3e;           /* 1: the run must pass through 3E */
    uint32_t allowed;       /* closed-loop violations accepted (sys_monitor bits), 0: none */
} bound_t;

#define SR05 (1u << SYS_MON_BIT_SR_05)

/* measured ratio, utilisation and locked time in the comment of each row */
static const bound_t BOUNDS[] = {
    {"dry_on", 1.038, 0.924, 0.1, 0, 0},                /* 1.023, 0.940, 0.000 */
    {"damp_on", 1.048, 0.947, 0.1, 0, 0},               /* 1.032, 0.962, 0.000 */
    {"wet_on", 1.041, 0.954, 0.1, 0, 0},                /* 1.026, 0.969, 0.000 */
    {"snow_on", 1.063, 0.928, 0.1, 0, 0},               /* 1.048, 0.944, 0.000 */
    {"wetspeed_on", 1.057, 0.938, 0.1, 0, 0},           /* 1.041, 0.953, 0.000 */
    {"pedals_on", 1.044, 0.952, 0.1, 0, 0},             /* 1.028, 0.967, 0.000 */
    {"fault_pressure_sat_on", 1.042, 0.954, 0.1, 0, 0}, /* 1.027, 0.969, 0.000 */
    /* the nose sensor dies at 4 s: NOSE at 4.10 s (SR-14's rolled-nose rule;
     * 9.0 s before it: 1.027, 0.932, 0.048). The 0.235 s are the low-speed
     * pass-through at 5.6-5.1 m/s, entered when the fault ramp takes the
     * reference below low_speed with the aircraft at 5.6 m/s (SYS-05 counts
     * from 6 m/s: not violated); bounded so that it cannot grow unnoticed */
    {"fault_nose_sensor_on", 1.036, 0.938, 0.3, 0, 0},  /* 1.021, 0.953, 0.235 */
    /* the mu 0.05 patch: the wheel locks for 0.17 s at about 56 m/s before
     * 3E releases it. SR-05 ("no wheel lock in closed loop on any runway")
     * is not met here: an open item (spec/requirements.md), bounded so that
     * it cannot get worse unnoticed */
    {"hydroplane_on", 1.064, 0.925, 0.2, 1, SR05},         /* 1.048, 0.940, 0.170 */
    /* manual braking after the crew switches antiskid off: locks by design */
    {"fault_switch_off_on", 1.203, 0.000, 1e9, 0, 0},     /* 1.188, 0.757, 19.218 */
};

static void check_bound(const bound_t *b)
{
    char path[128];
    int n = snprintf(path, sizeof path, "scenarios/%s.ini", b->scenario);
    assert_true(n > 0 && (size_t)n < sizeof path);
    sim_summary_t on;
    sim_summary_t ideal;
    test_run_scenario(path, &on);
    test_run_scenario_as(path, SIM_ABS_IDEAL, &ideal);
    assert_int_equal(on.stopped, 1);
    assert_int_equal(ideal.stopped, 1);
    const double ratio = on.stop_distance_m / ideal.stop_distance_m;
    if (ratio > b->ratio_max) {
        fail_msg("%s: stop %.1f m / ideal %.1f m = %.4f > %.3f", b->scenario, on.stop_distance_m,
                 ideal.stop_distance_m, ratio, b->ratio_max);
    }
    if (b->util_min > 0.0 && on.antiskid_efficiency < b->util_min) {
        fail_msg("%s: antiskid efficiency %.4f < %.3f", b->scenario, on.antiskid_efficiency,
                 b->util_min);
    }
    if (on.locked_wheel_time_s > b->locked_max_s) {
        fail_msg("%s: locked %.3f s > %.3f s", b->scenario, on.locked_wheel_time_s,
                 b->locked_max_s);
    }
    /* the closed-loop requirement monitors (SYS-02/05/06/09, SR-05) */
    if ((on.violations & ~b->allowed) != 0u) {
        fail_msg("%s: requirement violations 0x%x (allowed 0x%x)", b->scenario, on.violations,
                 b->allowed);
    }
    if (b->needs_3e && on.situation_periods[3] == 0) {
        fail_msg("%s: never in 3E", b->scenario);
    }
}

static void test_SR_05_SR_06_acceptance_bounds_default_campaign(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof BOUNDS / sizeof BOUNDS[0]; i++) {
        check_bound(&BOUNDS[i]);
    }
}

/* The bounds bite: the same check on a scenario whose unit is switched off
 * (manual braking locks the wheel and stops long) fails each bound. */
static void test_acceptance_bound_rejects_abs_off(void **state)
{
    (void)state;
    sim_summary_t off;
    sim_summary_t ideal;
    test_run_scenario_as("scenarios/wet_on.ini", SIM_ABS_OFF, &off);
    test_run_scenario_as("scenarios/wet_on.ini", SIM_ABS_IDEAL, &ideal);
    assert_true(off.stop_distance_m / ideal.stop_distance_m > BOUNDS[2].ratio_max);
    assert_true(off.antiskid_efficiency < BOUNDS[2].util_min);
    assert_true(off.locked_wheel_time_s > BOUNDS[2].locked_max_s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_SR_05_SR_06_acceptance_bounds_default_campaign),
        cmocka_unit_test(test_acceptance_bound_rejects_abs_off),
    };
    return cmocka_run_group_tests_name("acceptance_bounds", tests, NULL, NULL);
}
