/*
 * test_sim_brake_limit.c -- the brake ceiling (src/sim/brake_limit.c) against
 * the plant's own hydraulics: the static formula must give the torque the
 * RPCS and brake models settle at under a held command, independently of the
 * formula's algebra.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>

#include "brake.h"
#include "brake_limit.h"
#include "plant_params.h"
#include "rpcs.h"

/* Held command cmd_pa for 2 s from rest; the torque on the apply branch. */
static double settled_torque(const plant_params_t *p, double cmd_pa, double *brake_pa)
{
    const plant_hydraulic_params_t *h = &p->hydraulics;
    rpcs_state_t y = {0.0, h->return_pressure_pa, h->return_pressure_pa, 0.0, 0.0};
    double play = 0.0;
    for (int i = 0; i < 4000; ++i) {
        assert_int_equal(rpcs_step(&y, h, cmd_pa, 5e-4), 0);
        play = brake_play(play, brake_stack_force(h, y.piston_pos_m) / h->piston_area_m2,
                          p->brake.hysteresis_pa);
    }
    *brake_pa = y.brake_pressure_pa;
    return brake_torque(&p->brake, play);
}

static void test_ceiling_matches_the_settled_plant(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    const double supply = p.hydraulics.supply_pressure_pa;
    const double fractions[] = {0.25, 0.5, 0.75, 1.0};
    for (size_t i = 0; i < sizeof fractions / sizeof fractions[0]; ++i) {
        double brake_pa = 0.0;
        const double t = settled_torque(&p, fractions[i] * supply, &brake_pa);
        const double ceiling = brake_static_torque_nm(&p, brake_pa);
        print_message("command %.2f x supply: brake %.3f MPa, settled %.1f N m, ceiling %.1f N m\n",
                      fractions[i], brake_pa * 1e-6, t, ceiling);
        /* the piston may come to rest anywhere the seal's dry friction can
         * hold it: +- R_dry / A of clamp pressure around the frictionless
         * balance the ceiling assumes */
        const double band_nm =
            p.brake.torque_gain_nmppa * p.hydraulics.piston_dry_friction_n / p.hydraulics.piston_area_m2;
        assert_true(fabs(t - ceiling) <= band_nm);
    }
    /* at supply: below the nominal capacity (preload, spring, hysteresis) */
    const double at_supply = brake_static_torque_nm(&p, supply);
    assert_true(at_supply < p.brake.torque_capacity_nm && at_supply > 0.9 * p.brake.torque_capacity_nm);
    /* below the preload the stack is not reached */
    assert_true(brake_static_torque_nm(&p, 0.5 * p.hydraulics.return_spring_preload_n /
                                               p.hydraulics.piston_area_m2) == 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ceiling_matches_the_settled_plant),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
