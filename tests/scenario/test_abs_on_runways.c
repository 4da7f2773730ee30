/*
 * test_abs_on_runways.c -- closed-loop acceptance of the fixed-point unit
 * (abs_unit = on) on the four reference runways, scenario files loaded as
 * `skidproof campaign` loads them:
 *  - no wheel lock on any runway (SR-05 in closed loop);
 *  - antiskid efficiency >= 0.90 on every runway (efficiency counts the
 *    friction the brake can reach: on the dry runway the brake saturates at
 *    supply pressure below about 45 m/s, src/sim/metrics.h);
 *  - on the dry runway the unit also stops within 6 % of the ideal distance,
 *    and its friction utilisation (brake limit ignored) stays within 0.06 of
 *    the ideal oracle's.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#include <cmocka.h>

#include "test_scenarios.h"

static void run(const char *runway, const char *unit, sim_summary_t *out)
{
    char path[256];
    int n = snprintf(path, sizeof path, "scenarios/%s_%s.ini", runway, unit);
    assert_true(n > 0 && (size_t)n < sizeof path);
    test_run_scenario(path, out);
}

static void check_no_lock_efficiency(const char *runway, const sim_summary_t *on)
{
    assert_int_equal(on->stopped, 1);
    assert_false(on->wheels_locked);
    if (on->antiskid_efficiency < 0.90) {
        fail_msg("%s: antiskid efficiency %.3f < 0.90", runway, on->antiskid_efficiency);
    }
}

static void check_modulating_runway(const char *runway)
{
    sim_summary_t on;
    run(runway, "on", &on);
    check_no_lock_efficiency(runway, &on);
}

static void test_SR_05_abs_on_damp_no_lock_efficiency(void **state)
{
    (void)state;
    check_modulating_runway("damp");
}

static void test_SR_05_abs_on_wet_no_lock_efficiency(void **state)
{
    (void)state;
    check_modulating_runway("wet");
}

static void test_SR_05_abs_on_snow_no_lock_efficiency(void **state)
{
    (void)state;
    check_modulating_runway("snow");
}

static void test_SR_05_abs_on_dry_no_lock_near_ideal(void **state)
{
    (void)state;
    sim_summary_t on, ideal;
    run("dry", "on", &on);
    run("dry", "ideal", &ideal);
    check_no_lock_efficiency("dry", &on);
    if (on.friction_utilisation < ideal.friction_utilisation - 0.06) {
        fail_msg("dry: friction utilisation %.3f vs ideal %.3f", on.friction_utilisation,
                 ideal.friction_utilisation);
    }
    if (on.stop_distance_m > 1.06 * ideal.stop_distance_m) {
        fail_msg("dry: %.1f m vs ideal %.1f m", on.stop_distance_m, ideal.stop_distance_m);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_SR_05_abs_on_damp_no_lock_efficiency),
        cmocka_unit_test(test_SR_05_abs_on_wet_no_lock_efficiency),
        cmocka_unit_test(test_SR_05_abs_on_snow_no_lock_efficiency),
        cmocka_unit_test(test_SR_05_abs_on_dry_no_lock_near_ideal),
    };
    return cmocka_run_group_tests_name("abs_on_runways", tests, NULL, NULL);
}
