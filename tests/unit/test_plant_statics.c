/*
 * test_plant_statics.c -- the aircraft standing and rolling on its struts:
 * static equilibrium (loads sum to m g, nose share from the geometry), a
 * free-rolling wheel at (near) zero slip, and the load transfer of braking
 * from rigid-body statics (the friction's pitch arm is the CG height).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>

#include "plant.h"

#define assert_close(a, b, tol) check_close((a), (b), (tol), #a, __FILE__, __LINE__)
static void check_close(double a, double b, double tol, const char *what, const char *file,
                        int line)
{
    if (!(fabs(a - b) <= tol)) {
        print_error("%s:%d: %s = %.12g, expected %.12g +- %.3g\n", file, line, what, a, b, tol);
        fail();
    }
}

static const plant_inputs_t no_brake = {0.0, 0, 0.0};

static void run(plant_state_t *s, const plant_params_t *p, double seconds, plant_aux_t *aux)
{
    int n = (int)(seconds / 1e-3 + 0.5);
    for (int i = 0; i < n; ++i) {
        assert_int_equal(plant_step(s, p, &no_brake, 1e-3, aux), PLANT_OK);
    }
}

static void test_static_equilibrium_loads_sum_to_weight(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    p.engine.idle_thrust_n = 0.0; /* parked: nothing pushes */
    plant_initial_t ic;
    plant_initial_default(&ic);
    ic.on_ground = 1;
    ic.ground_speed_mps = 0.0;
    plant_state_t s;
    assert_int_equal(plant_init(&s, &p, &ic), PLANT_OK);
    plant_aux_t aux;
    run(&s, &p, 5.0, &aux);
    double w = p.airframe.mass_kg * p.env.gravity_mps2;
    double total = aux.nose_normal_n + aux.main_normal_n;
    assert_close(total, w, 1e-3 * w);
    double share = -p.main_strut.attach_x_m / (p.nose_strut.attach_x_m - p.main_strut.attach_x_m);
    assert_close(aux.nose_normal_n / total, share, 0.01 * share);
    /* at rest: no motion left */
    assert_close(s.zdot_mps, 0.0, 1e-3);
    assert_close(s.thetadot_radps, 0.0, 1e-4);
    assert_close(s.xdot_mps, 0.0, 1e-9);
}

static void test_strut_settles_at_init_equilibrium(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    p.engine.idle_thrust_n = 0.0;
    plant_initial_t ic;
    plant_initial_default(&ic);
    ic.on_ground = 1;
    ic.ground_speed_mps = 0.0;
    plant_state_t s;
    assert_int_equal(plant_init(&s, &p, &ic), PLANT_OK);
    double z0 = s.z_m;
    double th0 = s.theta_rad;
    run(&s, &p, 5.0, NULL);
    assert_close(s.z_m, z0, 2e-3);     /* plant_init's small-angle solution is near-exact */
    assert_close(s.theta_rad, th0, 2e-4);
}

static void test_free_rolling_wheels_stay_at_zero_slip(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    plant_initial_t ic;
    plant_initial_default(&ic);
    ic.on_ground = 1;
    ic.ground_speed_mps = 40.0;
    ic.wheels_spun_up = 1;
    plant_state_t s;
    assert_int_equal(plant_init(&s, &p, &ic), PLANT_OK);
    plant_aux_t aux;
    for (int i = 0; i < 10000; ++i) {
        assert_int_equal(plant_step(&s, &p, &no_brake, 1e-3, &aux), PLANT_OK);
        /* rolling resistance alone needs a slip of about mu_roll / mu'(0) */
        assert_true(fabs(aux.main_slip) < 2e-3);
        assert_true(fabs(aux.nose_slip) < 2e-3);
    }
    assert_true(s.xdot_mps > 30.0); /* still rolling after 10 s */
}

static void test_strut_force_zero_when_extended_in_flight(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    plant_initial_t ic;
    plant_initial_default(&ic);
    ic.main_gear_height_m = 2.0;
    plant_state_t s;
    assert_int_equal(plant_init(&s, &p, &ic), PLANT_OK);
    plant_aux_t aux;
    run(&s, &p, 0.1, &aux);
    assert_close(aux.main_strut_force_n, 0.0, 0.0);
    assert_close(aux.nose_strut_force_n, 0.0, 0.0);
    assert_true(s.main_touchdown_time_s < 0.0);
}

static void test_landing_touches_main_gear_first_then_nose(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    plant_initial_t ic;
    plant_initial_default(&ic);
    plant_state_t s;
    assert_int_equal(plant_init(&s, &p, &ic), PLANT_OK);
    run(&s, &p, 6.0, NULL);
    assert_true(s.main_touchdown_time_s > 0.0);
    assert_true(s.nose_touchdown_time_s > s.main_touchdown_time_s + 0.3);
    assert_close(s.spoiler_fraction, 1.0, 0.0); /* deployed after nose-gear touchdown */
}

/* Quasi-steady braking on the ground, brake torque t_nm (torque mode), no
 * aerodynamics, thrust or nose-wheel rolling friction to speak of: the nose
 * load and the braking friction when the ground speed falls through 8 m/s,
 * and the CG height there. */
static void brake_to_8mps(double t_nm, double *nose_n, double *friction_n, double *h_m)
{
    plant_params_t p;
    plant_params_default(&p);
    p.engine.idle_thrust_n = 0.0;
    p.aero.cl0 = 0.0;
    p.aero.cl_alpha_per_rad = 0.0;
    p.aero.cd0 = 0.0;
    p.aero.cd_k = 0.0;
    p.aero.cm0 = 0.0;
    p.aero.spoilers_enabled = 0;
    plant_initial_t ic;
    plant_initial_default(&ic);
    ic.on_ground = 1;
    ic.ground_speed_mps = 25.0;
    ic.wheels_spun_up = 1;
    plant_state_t s;
    assert_int_equal(plant_init(&s, &p, &ic), PLANT_OK);
    const plant_inputs_t u = {0.0, 1, t_nm};
    plant_aux_t aux;
    for (int i = 0; i < 60000 && s.xdot_mps > 8.0; ++i) {
        assert_int_equal(plant_step(&s, &p, &u, 1e-3, &aux), PLANT_OK);
    }
    assert_true(s.xdot_mps <= 8.0);
    assert_true(fabs(s.thetadot_radps) < 1e-3); /* quasi-steady pitch */
    *nose_n = aux.nose_normal_n;
    *friction_n = aux.main_friction_n;
    *h_m = s.z_m;
}

/* Moments about the CG of the runway forces, pitch steady: the friction F
 * acts at the ground, h below the CG, so between two braking levels the
 * nose load rises by dN = dF h / (x_nose - x_main) (the vertical loads sum
 * to the same weight; the gear's horizontal arms cancel in the
 * difference). The plant computes its moments from its own gear geometry;
 * this figure comes from the state's CG height and the attachment points
 * only. Measured: 1.1 % apart; with the main-gear friction arm x 0.8 in
 * plant.c, dN fell 19 % (24790 -> 19949 N) and this test failed. */
static void test_braking_load_transfer_matches_rigid_body_statics(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    double n1, f1, h1, n2, f2, h2;
    brake_to_8mps(0.15 * p.brake.torque_capacity_nm, &n1, &f1, &h1);
    brake_to_8mps(0.60 * p.brake.torque_capacity_nm, &n2, &f2, &h2);
    assert_true(f2 > 2.0 * f1 && f1 > 0.0);
    const double wheelbase = p.nose_strut.attach_x_m - p.main_strut.attach_x_m;
    const double expect = (f2 - f1) * 0.5 * (h1 + h2) / wheelbase;
    print_message("load transfer: dN %.1f N, statics %.1f N (dF %.1f N, h %.3f m)\n", n2 - n1,
                  expect, f2 - f1, 0.5 * (h1 + h2));
    assert_close(n2 - n1, expect, 0.05 * expect);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_static_equilibrium_loads_sum_to_weight),
        cmocka_unit_test(test_strut_settles_at_init_equilibrium),
        cmocka_unit_test(test_free_rolling_wheels_stay_at_zero_slip),
        cmocka_unit_test(test_braking_load_transfer_matches_rigid_body_statics),
        cmocka_unit_test(test_strut_force_zero_when_extended_in_flight),
        cmocka_unit_test(test_landing_touches_main_gear_first_then_nose),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
