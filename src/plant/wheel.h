/*
 * wheel.h -- rotation of one wheel station (paper Sec. G): J w' = Ff R - T,
 * T = brake + rolling-resistance torque, Ff = mu(slip) N. One
 * linearly-implicit Euler step: the friction slope is taken implicitly where
 * it stabilises (rising branch of mu), explicitly on the falling branch
 * (there the physics is unstable: the skid). The wheel never turns backwards:
 * the brake holds it at zero instead.
 */
#ifndef SKIDPROOF_WHEEL_H
#define SKIDPROOF_WHEEL_H

#include "plant_acsl.h"
#include "plant_params.h"

typedef struct wheel_step_result {
    double omega_radps;      /* new angular speed, >= 0 */
    double slip;             /* slip at the start of the step */
    double mu;               /* mu at the start of the step */
    double friction_n;       /* friction force applied over the step (linearised), >0 retards the aircraft */
    double brake_torque_nm;  /* brake torque actually applied (less when the wheel was stopped) */
    double rolling_torque_nm;/* rolling-resistance torque actually applied */
} wheel_step_result_t;

/* Step of length dt_s from omega at ground speed V, normal load N >= 0, peak
 * mu mu_max and brake torque >= 0. */
/*@ requires wheel_params_ok(w) && friction_params_ok(f);
    requires \is_finite(ground_speed_mps) && -1.0e+3 <= ground_speed_mps <= 1.0e+3;
    requires \is_finite(omega_radps) && 0.0 <= omega_radps <= 1.0e+3;
    requires \is_finite(normal_n) && 0.0 <= normal_n <= 1.0e+9;
    requires \is_finite(mu_max) && 0.0 <= mu_max <= 2.0;
    requires \is_finite(brake_torque_nm) && 0.0 <= brake_torque_nm <= 1.0e+7;
    requires \is_finite(dt_s) && 1.0e-6 <= dt_s <= 1.0e-2;
    assigns \nothing;
    ensures PR_11_wheel_no_reverse: \result.omega_radps >= 0.0;
    ensures PR_11_wheel_slip_bounds: -1.0 <= \result.slip <= 1.0;
    ensures PR_11_wheel_mu_bounds: -mu_max <= \result.mu <= mu_max;
    ensures PR_11_wheel_brake_applied: 0.0 <= \result.brake_torque_nm <= brake_torque_nm;
    ensures PR_11_wheel_rolling_applied: 0.0 <= \result.rolling_torque_nm &&
        \result.rolling_torque_nm <= w->rolling_resistance * normal_n * w->radius_m;
*/
wheel_step_result_t wheel_step(const plant_wheel_params_t *w, const plant_friction_params_t *f,
                               double ground_speed_mps, double omega_radps, double normal_n,
                               double mu_max, double brake_torque_nm, double dt_s);

#endif /* SKIDPROOF_WHEEL_H */
