/*
 * test_sim_spinup.c -- the spin-up transient and the slip after it
 * (summary.json max_slip_after_spinup, spinup_slip_peak, its time and
 * spinup_end_time_s; src/sim/metrics.h): the transient from a standing
 * wheel peaks at slip 1 at touchdown and ends once the wheel has caught up
 * with the runway, before the pilot brakes; the slip maximum after it is the
 * braking slip, which the ideal oracle holds at the mu peak, not the tail of
 * the spin-up crossing some threshold.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>

#include "sim.h"
#include "test_scenarios.h"

/* The slip the oracle holds: the default curve's peak (the runway scenarios
 * keep the default shape). */
static double default_slip_peak(void)
{
    plant_params_t p;
    plant_params_default(&p);
    return p.friction.slip_peak;
}

/* The transient of a wheel at rest at touchdown: slip 1 at the touchdown
 * step, over before the pedal (1 s after touchdown in these scenarios). */
static void assert_standing_wheel_transient(const char *path, const sim_summary_t *s)
{
    if (!(s->spinup_slip_peak > 0.99 && s->spinup_slip_peak <= 1.0)) {
        fail_msg("%s: spin-up peak slip %.4f, a standing wheel starts at 1", path,
                 s->spinup_slip_peak);
    }
    assert_true(fabs(s->spinup_slip_peak_time_s - s->touchdown_time_s) < 1e-9);
    if (!(s->spinup_end_time_s > s->touchdown_time_s &&
          s->spinup_end_time_s < s->touchdown_time_s + 1.0)) {
        fail_msg("%s: spin-up ended at %.3f s, touchdown at %.3f s", path, s->spinup_end_time_s,
                 s->touchdown_time_s);
    }
}

/* The oracle holds the slip at the curve's peak (0.12): after the spin-up
 * the maximum is that, within 0.005 on dry, wet and snow; counted from the
 * first slip below 0.2 it would be the spin-up's 0.195-0.2. */
static void test_ideal_slip_after_spinup_is_the_held_peak(void **state)
{
    (void)state;
    static const char *const paths[] = {"scenarios/dry_ideal.ini", "scenarios/wet_ideal.ini",
                                        "scenarios/snow_ideal.ini"};
    const double peak = default_slip_peak();
    for (size_t i = 0; i < sizeof paths / sizeof paths[0]; i++) {
        sim_summary_t s;
        test_run_scenario(paths[i], &s);
        assert_standing_wheel_transient(paths[i], &s);
        if (!(s.max_slip_after_spinup < 0.15 && fabs(s.max_slip_after_spinup - peak) < 0.005)) {
            fail_msg("%s: max slip after spin-up %.4f, the oracle holds %.3f", paths[i],
                     s.max_slip_after_spinup, peak);
        }
    }
}

/* Per control period on the dry runway with the unit: the trace's slip
 * falls without a rise from touchdown to the end of the transient, the
 * wheel has caught up there (slip below 0.01), and the summary's maximum is
 * the traced maximum after it (the trace samples one plant step in two). */
typedef struct slip_rows {
    const sim_summary_t *first;  /* the summary of an untraced run of the same scenario */
    double prev;
    int rises;                   /* rows of the transient with a slip above the row before */
    double end_slip;             /* slip of the first row after the transient (-1 before) */
    double max_after;
} slip_rows_t;

static int watch_slip(const sim_trace_row_t *r, void *ctx)
{
    slip_rows_t *w = ctx;
    const double td = w->first->touchdown_time_s;
    const double end = w->first->spinup_end_time_s;
    if (r->time_s > td + 0.002 && r->time_s <= end) {
        w->rises += r->main_slip > w->prev;
    }
    if (r->time_s > end + 0.002) {
        if (w->end_slip < 0.0) {
            w->end_slip = r->main_slip;
        }
        if (r->ground_speed_mps > 5.0) {
            w->max_after = fmax(w->max_after, r->main_slip);
        }
    }
    w->prev = r->main_slip;
    return 0;
}

static void test_transient_ends_when_the_wheel_has_caught_up(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc); /* the dry runway, abs=on, full pedal 1 s after touchdown */
    sc.sim.trace_decimation = 1;
    sim_summary_t s;
    char err[256];
    assert_int_equal(sim_run_single(&sc, NULL, NULL, &s, err, sizeof err), SIM_OK);
    assert_standing_wheel_transient("default", &s);
    slip_rows_t w = {&s, 1.0, 0, -1.0, 0.0};
    sim_summary_t again;
    assert_int_equal(sim_run_single(&sc, watch_slip, &w, &again, err, sizeof err), SIM_OK);
    assert_int_equal(w.rises, 0);
    assert_true(w.end_slip >= 0.0 && w.end_slip < 0.01);
    assert_true(w.max_after <= s.max_slip_after_spinup);
    assert_true(s.max_slip_after_spinup - w.max_after < 0.01);
    assert_true(s.max_slip_after_spinup < 0.19); /* the unit's braking, not the spin-up */
}

/* Wheels already rolling at touchdown: no standing-wheel slip, a transient
 * of a few steps. */
static void test_rolling_wheels_have_no_spinup_slip(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.initial.wheels_spun_up = 1;
    sim_summary_t s;
    char err[256];
    assert_int_equal(sim_run_single(&sc, NULL, NULL, &s, err, sizeof err), SIM_OK);
    assert_true(fabs(s.spinup_slip_peak) < 0.05);
    assert_true(s.spinup_end_time_s - s.touchdown_time_s < 0.1);
}

/* Pedal held through touchdown without antiskid: the wheel never spins up;
 * the transient is declared over 3 s after touchdown and the locked wheel
 * counts from there. */
static void test_wheel_that_never_spins_up_ends_at_the_window(void **state)
{
    (void)state;
    sim_summary_t s;
    test_run_scenario_as("scenarios/pedals_on.ini", SIM_ABS_OFF, &s);
    assert_true(s.spinup_slip_peak > 0.99);
    assert_true(fabs(s.spinup_end_time_s - (s.touchdown_time_s + 3.0)) < 0.002);
    assert_true(s.max_slip_after_spinup > 0.99);
}

/* No touchdown (the run ends in the air): no transient to report. */
static void test_no_touchdown_no_transient(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.initial.main_gear_height_m = 5.0;
    sc.initial.sink_rate_mps = 0.0;
    sc.sim.max_time_s = 1.0; /* the shortest run allowed: the gear is still in the air */
    sim_summary_t s;
    char err[256];
    assert_int_equal(sim_run_single(&sc, NULL, NULL, &s, err, sizeof err), SIM_OK);
    assert_true(s.touchdown_time_s < 0.0);
    assert_true(isnan(s.spinup_slip_peak));
    assert_true(s.spinup_slip_peak_time_s == -1.0 && s.spinup_end_time_s == -1.0);
    assert_true(s.max_slip_after_spinup == 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ideal_slip_after_spinup_is_the_held_peak),
        cmocka_unit_test(test_transient_ends_when_the_wheel_has_caught_up),
        cmocka_unit_test(test_rolling_wheels_have_no_spinup_slip),
        cmocka_unit_test(test_wheel_that_never_spins_up_ends_at_the_window),
        cmocka_unit_test(test_no_touchdown_no_transient),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
