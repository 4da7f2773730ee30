/* state_check.c -- the declared state ranges of plant.h; see state_check.h. */
#include "state_check.h"

#include <float.h>
#include <stddef.h>

/* isfinite for a double without the libm macro's float arm (dead code for
 * the proofs' smoke tests). */
/*@ assigns \nothing;
    ensures \result == 0 || \result == 1;
*/
static int field_finite(double v)
{
    return v >= -DBL_MAX && v <= DBL_MAX;
}

/* The declared ranges of plant.h, every state field (non-finite is out of range). */
typedef struct state_range {
    const char *name;
    double v;
    double lo;
    double hi;
} state_range_t;

/* A new state field must get its range below. (The compiler checks this;
 * Frama-C 25 parses _Static_assert only with -c11, which the WP modules
 * do not pass.) */
#ifndef __FRAMAC__
_Static_assert(sizeof(plant_state_t) == 28 * sizeof(double),
               "plant_state_first_violation lists every field");
#endif

/* First field outside its range; *nonfinite tells whether it is NaN/inf. */
const char *plant_state_first_violation(const plant_state_t *s, const plant_params_t *p,
                                        int *nonfinite)
{
    const plant_hydraulic_params_t *h = &p->hydraulics;
    const double big = 1e15; /* energies and angles: finite is all that is declared */
    const state_range_t r[] = {
        {"time_s", s->time_s, 0.0, 1e5},
        {"x_m", s->x_m, -1e4, 1e5},
        {"xdot_mps", s->xdot_mps, -10.0, 150.0},
        {"z_m", s->z_m, -10.0, 100.0},
        {"zdot_mps", s->zdot_mps, -20.0, 20.0},
        {"theta_rad", s->theta_rad, -0.5, 0.5},
        {"thetadot_radps", s->thetadot_radps, -5.0, 5.0},
        {"nose_omega_radps", s->nose_omega_radps, 0.0, 1000.0},
        {"nose_angle_rad", s->nose_angle_rad, -big, big},
        {"main_omega_radps", s->main_omega_radps, 0.0, 1000.0},
        {"main_angle_rad", s->main_angle_rad, -big, big},
        {"valve_spool_m", s->valve_spool_m, -h->valve_max_displacement_m,
         h->valve_max_displacement_m},
        {"line_pressure_pa", s->line_pressure_pa, h->vapour_pressure_pa, h->supply_pressure_pa},
        {"brake_pressure_pa", s->brake_pressure_pa, h->vapour_pressure_pa, h->supply_pressure_pa},
        {"piston_pos_m", s->piston_pos_m, 0.0, h->piston_travel_max_m},
        {"piston_vel_mps", s->piston_vel_mps, -100.0, 100.0},
        {"brake_play_pa", s->brake_play_pa, 0.0, 1e11},
        {"spoiler_fraction", s->spoiler_fraction, 0.0, 1.0},
        {"reverse_fraction", s->reverse_fraction, 0.0, 1.0},
        {"main_touchdown_time_s", s->main_touchdown_time_s, -1.0, 1e5},
        {"nose_touchdown_time_s", s->nose_touchdown_time_s, -1.0, 1e5},
        {"brake_energy_j", s->brake_energy_j, -big, big},
        {"tyre_energy_j", s->tyre_energy_j, -big, big},
        {"rolling_energy_j", s->rolling_energy_j, -big, big},
        {"aero_work_j", s->aero_work_j, -big, big},
        {"thrust_work_j", s->thrust_work_j, -big, big},
        {"strut_work_j", s->strut_work_j, -big, big},
        {"gravity_work_j", s->gravity_work_j, -big, big},
    };
    /*@ loop invariant 0 <= i <= 28;
        loop invariant \forall integer j; 0 <= j < i ==>
            \is_finite(r[j].v) && r[j].lo <= r[j].v <= r[j].hi;
        loop assigns i;
        loop variant 28 - i;
    */
    for (size_t i = 0; i < sizeof r / sizeof r[0]; ++i) {
        if (!field_finite(r[i].v)) {
            *nonfinite = 1;
            return r[i].name;
        }
        if (!(r[i].v >= r[i].lo && r[i].v <= r[i].hi)) {
            *nonfinite = 0;
            return r[i].name;
        }
    }
    *nonfinite = 0;
    return NULL;
}

const char *plant_state_out_of_range(const plant_state_t *s, const plant_params_t *p)
{
    int nonfinite;
    return plant_state_first_violation(s, p, &nonfinite);
}


int plant_state_commit(plant_state_t *s, const plant_state_t *n, const plant_params_t *p,
                       double nose_stroke_m, double main_stroke_m, const char **field)
{
    int nonfinite;
    *field = plant_state_first_violation(n, p, &nonfinite);
    if (*field != NULL) {
        return nonfinite ? PLANT_ERR_NONFINITE : PLANT_ERR_RANGE;
    }
    if (!(nose_stroke_m < p->nose_strut.stroke_max_m && main_stroke_m < p->main_strut.stroke_max_m)) {
        return PLANT_ERR_STRUT_BOTTOMED;
    }
    *s = *n;
    return PLANT_OK;
}
