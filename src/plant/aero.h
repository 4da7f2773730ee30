/*
 * aero.h -- aerodynamic forces and pitch moment (paper eqs. 1-6) and engine
 * thrust (paper eqs. 7-9), projected on the earth axes.
 */
#ifndef SKIDPROOF_AERO_H
#define SKIDPROOF_AERO_H

#include "plant_acsl.h"
#include "plant_params.h"

typedef struct aero_forces {
    double lift_n;     /* perpendicular to the air-relative velocity */
    double drag_n;     /* along it, opposing */
    double fx_n;       /* earth-x projection of lift + drag */
    double fz_n;       /* earth-z projection */
    double moment_nm;  /* pitch moment about the CG, nose up positive */
} aero_forces_t;

/* Forces at airspeed components (airspeed_x = ground speed + head wind,
 * vertical speed zdot), pitch theta, pitch rate and spoiler fraction 0..1. */
/*@ requires aero_params_ok(p);
    requires \is_finite(airspeed_x_mps) && -1.0e+3 <= airspeed_x_mps <= 1.0e+3;
    requires \is_finite(zdot_mps) && -1.0e+3 <= zdot_mps <= 1.0e+3;
    requires \is_finite(theta_rad) && -4.0 <= theta_rad <= 4.0;
    requires \is_finite(thetadot_radps) && -10.0 <= thetadot_radps <= 10.0;
    requires \is_finite(spoiler_fraction) && 0.0 <= spoiler_fraction <= 1.0;
    assigns \nothing;
    // 0x1.0c6f7a0b5ed8dp-20: the double 1e-6 of the C test (ACSL reals are exact)
    ensures PR_12_aero_zero_at_rest:
        airspeed_x_mps * airspeed_x_mps + zdot_mps * zdot_mps <= 0x1.0c6f7a0b5ed8dp-20 ==>
        \result.lift_n == 0.0 && \result.drag_n == 0.0 && \result.fx_n == 0.0 &&
        \result.fz_n == 0.0 && \result.moment_nm == 0.0;
*/
aero_forces_t aero_forces(const plant_params_t *p, double airspeed_x_mps, double zdot_mps,
                          double theta_rad, double thetadot_radps, double spoiler_fraction);

typedef struct thrust_forces {
    double thrust_n;   /* total along the thrust line, negative in reverse */
    double fx_n;
    double fz_n;
    double moment_nm;
} thrust_forces_t;

/* Thrust of all engines at reverse fraction 0 (idle forward) .. 1 (full
 * reverse); cos/sin of the pitch angle are passed in. */
/*@ requires engine_params_ok(e);
    requires \is_finite(cos_theta) && -1.0 <= cos_theta <= 1.0;
    requires \is_finite(sin_theta) && -1.0 <= sin_theta <= 1.0;
    requires \is_finite(reverse_fraction) && 0.0 <= reverse_fraction <= 1.0;
    assigns \nothing;
    ensures PR_12_thrust_bounds: -e->engine_count * e->reverse_thrust_n <= \result.thrust_n <=
                                 e->engine_count * e->idle_thrust_n;
    ensures PR_12_thrust_idle: reverse_fraction == 0.0 ==>
        \result.thrust_n == e->engine_count * e->idle_thrust_n;
    ensures PR_12_thrust_moment: \result.moment_nm == \result.thrust_n * e->thrust_arm_m;
*/
thrust_forces_t thrust_forces(const plant_engine_params_t *e, double cos_theta, double sin_theta,
                              double reverse_fraction);

#endif /* SKIDPROOF_AERO_H */
