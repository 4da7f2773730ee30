/*
 * test_plant_components.c -- strut, brake hysteresis, servo valve and the
 * RPCS pressure response (src/plant/strut.c, brake.c, rpcs.c).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>

#include "aero.h"
#include "brake.h"
#include "plant_params.h"
#include "rpcs.h"
#include "strut.h"

#define assert_close(a, b, tol) check_close((a), (b), (tol), #a, __FILE__, __LINE__)
static void check_close(double a, double b, double tol, const char *what, const char *file,
                        int line)
{
    if (!(fabs(a - b) <= tol)) {
        print_error("%s:%d: %s = %.12g, expected %.12g +- %.3g\n", file, line, what, a, b, tol);
        fail();
    }
}

static void test_strut_force_zero_extended_and_monotone(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    const plant_strut_params_t *m = &p.main_strut;
    assert_close(strut_force(m, 0.0, -3.0), 0.0, 0.0);
    assert_close(strut_force(m, -0.1, 2.0), 0.0, 0.0);
    double prev = 0.0;
    for (int i = 1; i <= 400; ++i) {
        double d = m->stroke_max_m * (double)i / 400.0;
        double f = strut_spring_force(m, d);
        assert_true(f > prev);
        prev = f;
        assert_true(strut_force(m, d, -10.0) >= 0.0); /* fast rebound never pulls */
    }
    /* rebound damping is stronger than compression damping */
    assert_true(-strut_damping_force(m, -1.0) > strut_damping_force(m, 1.0));
}

/* PR-04: strut force non-decreasing in the stroke for a fixed stroke rate,
 * from extended (0) through the clamp at stroke_max, for both struts and
 * compression, rest and rebound rates. The proof covers the pow-free
 * stages (strut_real.h); the pow step is the assumption tested below. */
static void test_PR_04_strut_force_monotone_in_stroke(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    const plant_strut_params_t *struts[2] = {&p.main_strut, &p.nose_strut};
    static const double rates[] = {-10.0, -1.0, -0.1, 0.0, 0.1, 1.0, 10.0};
    for (int k = 0; k < 2; ++k) {
        const plant_strut_params_t *m = struts[k];
        for (size_t j = 0; j < sizeof rates / sizeof rates[0]; ++j) {
            double prev = strut_force(m, -0.1, rates[j]);
            double prev_spring = strut_spring_force(m, -0.1);
            for (int i = -99; i <= 12000; ++i) {
                double d = 1.2 * m->stroke_max_m * (double)i / 10000.0;
                double f = strut_force(m, d, rates[j]);
                double fs = strut_spring_force(m, d);
                assert_true(f >= prev);
                assert_true(fs >= prev_spring);
                prev = f;
                prev_spring = fs;
            }
        }
    }
}

/* The assumption PR-04's proof rests on (strut_real.h): libm pow(x, n) is
 * non-decreasing in x >= 1 for the declared exponents n in [1, 1.5]. Checked
 * on a geometric grid of bases up to 1e3 (the ratio L/(L - stroke_max) of the
 * default struts is 5 and 4.5), each with its 32 next doubles. */
static void test_PR_04_pow_monotone_assumption(void **state)
{
    (void)state;
    for (int e = 0; e <= 50; ++e) {
        double n = 1.0 + 0.01 * (double)e;
        double prev = pow(1.0, n);
        for (int i = 1; i <= 20000; ++i) {
            double x = pow(10.0, 3.0 * (double)i / 20000.0); /* 1 .. 1e3 */
            double y = pow(x, n);
            assert_true(y >= prev);
            double xn = x;
            double yn = y;
            for (int k = 0; k < 32; ++k) {
                xn = nextafter(xn, INFINITY);
                double y1 = pow(xn, n);
                assert_true(y1 >= yn);
                yn = y1;
            }
            prev = y;
        }
    }
}

static void test_brake_play_release_branch_above_apply_branch(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    double w = p.brake.hysteresis_pa;
    double y = 0.0;
    double apply[21];
    for (int i = 0; i <= 20; ++i) {
        y = brake_play(y, 1e6 * (double)i, w);
        apply[i] = y;
    }
    for (int i = 20; i >= 0; --i) {
        y = brake_play(y, 1e6 * (double)i, w);
        assert_true(y >= apply[i]);
        if (i >= 1 && i <= 19) {
            assert_close(y - apply[i], 2.0 * w, 1e-6); /* loop width */
        }
    }
    assert_close(y, 0.0, 0.0); /* fully released: no residual torque */
    assert_close(brake_torque(&p.brake, 0.0), 0.0, 0.0);
    assert_close(brake_torque(&p.brake, 1e9), p.brake.torque_capacity_nm, 0.0);
    assert_true(brake_torque(&p.brake, -5.0) >= 0.0);
}

static void test_valve_flow_direction_follows_spool(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    const plant_hydraulic_params_t *h = &p.hydraulics;
    assert_close(valve_flow(h, 0.0, 5e6), 0.0, 0.0);
    assert_true(valve_flow(h, 5e-4, 5e6) > 0.0);   /* supply -> line */
    assert_true(valve_flow(h, -5e-4, 5e6) < 0.0);  /* line -> return */
    assert_true(valve_flow(h, 5e-4, 5e6) > valve_flow(h, 5e-4, 15e6));
    assert_close(valve_spool_target(h, 1e9, 0.0), h->valve_max_displacement_m, 0.0);
    assert_close(valve_spool_target(h, 0.0, 1e9), -h->valve_max_displacement_m, 0.0);
}

static void test_rpcs_tracks_command_and_releases(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    const plant_hydraulic_params_t *h = &p.hydraulics;
    rpcs_state_t y = {0.0, h->return_pressure_pa, h->return_pressure_pa, 0.0, 0.0};
    double cmd = 10e6;
    double t_90 = -1.0;
    for (int i = 0; i < 1000; ++i) { /* 0.5 s at 0.5 ms */
        assert_int_equal(rpcs_step(&y, h, cmd, 5e-4), 0);
        assert_true(y.brake_pressure_pa >= h->vapour_pressure_pa &&
                    y.brake_pressure_pa <= h->supply_pressure_pa);
        if (t_90 < 0.0 && y.brake_pressure_pa > 0.9 * cmd) {
            t_90 = 5e-4 * (double)(i + 1);
        }
    }
    assert_close(y.brake_pressure_pa, cmd, 0.03 * cmd);
    assert_true(t_90 > 0.01 && t_90 < 0.3); /* fill the clearance, then rise */
    assert_true(y.piston_pos_m > h->running_clearance_m);
    for (int i = 0; i < 1000; ++i) {
        assert_int_equal(rpcs_step(&y, h, 0.0, 5e-4), 0);
    }
    assert_true(y.brake_pressure_pa < 0.5e6);
    assert_true(brake_stack_force(h, y.piston_pos_m) <= 0.0);
}

static void test_aero_forces_vanish_at_rest_and_spoilers_dump_lift(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    aero_forces_t a = aero_forces(&p, 0.0, 0.0, 0.05, 0.0, 0.0);
    assert_close(a.lift_n + a.drag_n + a.fx_n + a.fz_n + a.moment_nm, 0.0, 0.0);
    aero_forces_t clean = aero_forces(&p, 60.0, 0.0, 0.0, 0.0, 0.0);
    aero_forces_t dumped = aero_forces(&p, 60.0, 0.0, 0.0, 0.0, 1.0);
    assert_close(dumped.lift_n, clean.lift_n * p.aero.spoiler_cl_factor, 1e-6 * clean.lift_n);
    assert_true(dumped.fx_n < 0.0 && clean.fx_n < 0.0); /* drag retards */
    /* the paper's eq. 9: moment n F L; reverse thrust is negative */
    thrust_forces_t t = thrust_forces(&p.engine, 1.0, 0.0, 1.0);
    assert_close(t.thrust_n, -2.0 * p.engine.reverse_thrust_n, 0.0);
    assert_close(t.moment_nm, t.thrust_n * p.engine.thrust_arm_m, 1e-9);
    p.engine.thrust_angle_rad = 0.1;
    t = thrust_forces(&p.engine, 1.0, 0.0, 0.0);
    assert_close(t.fz_n, t.thrust_n * sin(0.1), 1e-9);
}

static void test_strut_clamps_beyond_stroke(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    const plant_strut_params_t *m = &p.main_strut;
    assert_close(strut_spring_force(m, 2.0 * m->stroke_max_m), strut_spring_force(m, m->stroke_max_m),
                 0.0);
}

static void test_piston_stays_within_its_stops(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    plant_hydraulic_params_t *h = &p.hydraulics;
    h->stack_stiffness_npm = 1e6; /* soft stack: full pressure drives the piston to its stop */
    rpcs_state_t y = {0.0, h->return_pressure_pa, h->return_pressure_pa, 0.0, 0.0};
    for (int i = 0; i < 2000; ++i) {
        assert_int_equal(rpcs_step(&y, h, h->supply_pressure_pa, 5e-4), 0);
        assert_true(y.piston_pos_m >= 0.0 && y.piston_pos_m <= h->piston_travel_max_m);
    }
    assert_close(y.piston_pos_m, h->piston_travel_max_m, 0.0);
    for (int i = 0; i < 10000; ++i) { /* 5 s: the full travel drains through the valve */
        assert_int_equal(rpcs_step(&y, h, 0.0, 5e-4), 0);
        assert_true(y.piston_pos_m >= 0.0 && y.piston_pos_m <= h->piston_travel_max_m);
    }
    assert_true(y.piston_pos_m < h->running_clearance_m); /* stack unclamped again */
    rpcs_state_t bad = y;
    assert_int_equal(rpcs_step(&bad, h, NAN, 5e-4), 1); /* refused, unchanged */
    assert_memory_equal(&bad, &y, sizeof y);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_strut_force_zero_extended_and_monotone),
        cmocka_unit_test(test_brake_play_release_branch_above_apply_branch),
        cmocka_unit_test(test_valve_flow_direction_follows_spool),
        cmocka_unit_test(test_rpcs_tracks_command_and_releases),
        cmocka_unit_test(test_aero_forces_vanish_at_rest_and_spoilers_dump_lift),
        cmocka_unit_test(test_strut_clamps_beyond_stroke),
        cmocka_unit_test(test_piston_stays_within_its_stops),
        cmocka_unit_test(test_PR_04_strut_force_monotone_in_stroke),
        cmocka_unit_test(test_PR_04_pow_monotone_assumption),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
