/*
 * test_sim_runways.c -- closed-loop results across the paper's runways
 * (mu_max 0.8, 0.6, 0.4, 0.2): ABS off locks the wheels on the wet and snowy
 * runways, stopping distance grows as mu_max falls, abs=ideal is the
 * shortest of all units on every runway; halving the plant step changes the
 * stopping distance by less than 0.1 %.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>

#include "brake_limit.h"
#include "sim.h"

static const double runways[4] = {0.8, 0.6, 0.4, 0.2};

static sim_summary_t run_unit(sim_abs_kind_t unit, double mu_max, int substeps)
{
    static scenario_t sc;
    scenario_default(&sc);
    sc.abs_unit = unit;
    plant_params_set_runway(&sc.plant, mu_max);
    sc.sim.plant_substeps = substeps;
    sim_summary_t s;
    char err[256] = "";
    int rc = sim_run_single(&sc, NULL, NULL, &s, err, sizeof err);
    if (rc != SIM_OK) {
        print_error("sim_run_single: %s\n", err);
    }
    assert_int_equal(rc, SIM_OK);
    assert_true(s.stopped);
    return s;
}

static void test_abs_off_locks_wheels_on_wet_and_snowy(void **state)
{
    (void)state;
    for (int k = 2; k < 4; ++k) {
        sim_summary_t s = run_unit(SIM_ABS_OFF, runways[k], 2);
        assert_true(s.wheels_locked);
        assert_true(s.locked_wheel_time_s > 1.0);
        assert_true(s.max_slip_after_spinup > 0.99);
    }
}

/* Pedal pressed before touchdown without antiskid: the wheels never spin
 * up; the metrics must still call that locked. */
static void test_abs_off_pedal_before_touchdown_counts_as_locked(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.abs_unit = SIM_ABS_OFF;
    plant_params_set_runway(&sc.plant, 0.4);
    sc.pedal.before_touchdown = 1;
    sim_summary_t s;
    char err[256];
    assert_int_equal(sim_run_single(&sc, NULL, NULL, &s, err, sizeof err), SIM_OK);
    assert_true(s.wheels_locked);
    assert_true(s.max_slip_after_spinup > 0.99);
}

static void test_ideal_never_locks_and_holds_slip_near_peak(void **state)
{
    (void)state;
    for (int k = 0; k < 4; ++k) {
        sim_summary_t s = run_unit(SIM_ABS_IDEAL, runways[k], 2);
        assert_false(s.wheels_locked);
        assert_true(s.max_slip_after_spinup < 0.3);
    }
}

typedef struct slip_watch {
    double slip_peak;
    double capacity_nm;
    double worst;  /* largest |slip - slip_peak| while braking at full demand below capacity */
    int rows;
} slip_watch_t;

static int watch_slip(const sim_trace_row_t *r, void *ctx)
{
    slip_watch_t *w = ctx;
    if (r->ground_speed_mps > 10.0 && r->pedal_demand >= 1.0 && r->main_normal_n > 0.0 &&
        r->brake_torque_nm < 0.99 * w->capacity_nm) {
        double e = fabs(r->main_slip - w->slip_peak);
        w->worst = e > w->worst ? e : w->worst;
        ++w->rows;
    }
    return 0;
}

/* The oracle is the physical limit: wherever the brake is not at its
 * ceiling (the plant's brake at supply pressure) it holds the slip at the
 * peak of the true curve. */
static void test_ideal_holds_slip_at_the_curve_peak(void **state)
{
    (void)state;
    for (int k = 0; k < 4; ++k) {
        static scenario_t sc;
        scenario_default(&sc);
        sc.abs_unit = SIM_ABS_IDEAL;
        sc.sim.trace_decimation = 1;
        plant_params_set_runway(&sc.plant, runways[k]);
        /* the oracle's ceiling: the plant's brake at supply pressure */
        slip_watch_t w = {sc.plant.friction.slip_peak,
                          brake_static_torque_nm(&sc.plant, sc.plant.hydraulics.supply_pressure_pa),
                          0.0, 0};
        sim_summary_t s;
        char err[256];
        assert_int_equal(sim_run_single(&sc, watch_slip, &w, &s, err, sizeof err), SIM_OK);
        print_message("mu %.1f: %d rows, worst slip error %.5f\n", runways[k], w.rows, w.worst);
        assert_true(w.rows > 1000);
        assert_true(w.worst < 0.005);
    }
}

static void test_stop_distance_grows_as_mu_falls(void **state)
{
    (void)state;
    const sim_abs_kind_t units[3] = {SIM_ABS_OFF, SIM_ABS_IDEAL, SIM_ABS_ON};
    for (int u = 0; u < 3; ++u) {
        double prev = 0.0;
        for (int k = 0; k < 4; ++k) {
            sim_summary_t s = run_unit(units[u], runways[k], 2);
            print_message("unit %d mu %.1f: %.1f m, %.2f s, efficiency %.3f\n", (int)units[u],
                          runways[k], s.stop_distance_m, s.stop_time_s, s.antiskid_efficiency);
            assert_true(s.stop_distance_m > prev);
            prev = s.stop_distance_m;
        }
    }
}

static void test_ideal_is_shortest_on_every_runway(void **state)
{
    (void)state;
    for (int k = 0; k < 4; ++k) {
        double ideal = run_unit(SIM_ABS_IDEAL, runways[k], 2).stop_distance_m;
        assert_true(ideal < run_unit(SIM_ABS_OFF, runways[k], 2).stop_distance_m);
        assert_true(ideal < run_unit(SIM_ABS_ON, runways[k], 2).stop_distance_m);
    }
}

static void test_sim_run_reports_its_ideal_reference(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    plant_params_set_runway(&sc.plant, 0.4);
    sc.abs_unit = SIM_ABS_OFF;
    sim_summary_t s;
    char err[256];
    assert_int_equal(sim_run(&sc, NULL, NULL, &s, err, sizeof err), SIM_OK);
    double ideal = run_unit(SIM_ABS_IDEAL, 0.4, sc.sim.plant_substeps).stop_distance_m;
    assert_true(fabs(s.ideal_stop_distance_m - ideal) < 1e-9);
    assert_true(s.ideal_stop_distance_m < s.stop_distance_m);
}

static void test_halving_plant_step_changes_stop_distance_below_0_1pct(void **state)
{
    (void)state;
    const sim_abs_kind_t units[2] = {SIM_ABS_OFF, SIM_ABS_IDEAL};
    for (int u = 0; u < 2; ++u) {
        for (int k = 0; k < 4; k += 2) {
            double d1 = run_unit(units[u], runways[k], 2).stop_distance_m;
            double d2 = run_unit(units[u], runways[k], 4).stop_distance_m;
            print_message("unit %d mu %.1f: %.4f m (1 ms) vs %.4f m (0.5 ms)\n", (int)units[u],
                          runways[k], d1, d2);
            assert_true(fabs(d1 - d2) < 1e-3 * d2);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_abs_off_locks_wheels_on_wet_and_snowy),
        cmocka_unit_test(test_abs_off_pedal_before_touchdown_counts_as_locked),
        cmocka_unit_test(test_ideal_never_locks_and_holds_slip_near_peak),
        cmocka_unit_test(test_ideal_holds_slip_at_the_curve_peak),
        cmocka_unit_test(test_stop_distance_grows_as_mu_falls),
        cmocka_unit_test(test_ideal_is_shortest_on_every_runway),
        cmocka_unit_test(test_sim_run_reports_its_ideal_reference),
        cmocka_unit_test(test_halving_plant_step_changes_stop_distance_below_0_1pct),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
