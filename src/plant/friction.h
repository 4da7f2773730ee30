/*
 * friction.h -- tyre/runway friction: slip and mu(slip) (paper eqs. 17-18,
 * Figs. 7-10). Small pure functions without libm, every result clamped, so
 * that the ACSL contracts (mu in [0, mu_max], peak position, slip bounds)
 * follow from the code directly. Negative slip (wheel faster than the
 * ground) gives the mirrored, negative mu.
 */
#ifndef SKIDPROOF_FRICTION_H
#define SKIDPROOF_FRICTION_H

#include "plant_acsl.h"
#include "plant_params.h"

/* PR-01 shape over the reals: the typed+real module (plant-real, which
 * defines PLANT_PROOF_REAL) proves that mu_shape returns the real formula
 * pr_mu_shape of friction_real.h and that this formula rises on
 * [-slip_peak, slip_peak] and falls in |slip| beyond the peak. Under IEEE
 * rounding "\result == the real formula" is false, so plant-ieee, Eva and
 * E-ACSL must never read these clauses: without the macro they are empty.
 * PR_01_rising / PR_01_falling compare the result at slip with the shape
 * at any second slip a on the same side of the peak. */
#ifdef PLANT_PROOF_REAL
#include "friction_real.h"
#define PR_01_MU_SHAPE_REAL                                                                      \
    ensures PR_01_mu_shape_model: \result == pr_mu_shape(slip, slip_peak, locked_ratio);        \
    ensures PR_01_rising: \forall real a; -slip_peak <= a <= slip <= slip_peak ==>              \
        pr_mu_shape(a, slip_peak, locked_ratio) <= \result;                                     \
    ensures PR_01_falling: \forall real a;                                                      \
        (slip_peak <= a <= slip ==> \result <= pr_mu_shape(a, slip_peak, locked_ratio)) &&      \
        (slip <= a <= -slip_peak ==> pr_mu_shape(a, slip_peak, locked_ratio) <= \result);
/* the same for the built-in shape selected through the friction parameters */
#define PR_01_MU_RATIO_REAL                                                                      \
    ensures PR_01_ratio_model: f->model != PLANT_MU_TABLE ==>                                    \
        \result == pr_mu_shape(slip, f->slip_peak, f->locked_ratio);                             \
    ensures PR_01_ratio_rising: f->model != PLANT_MU_TABLE ==> \forall real a;                  \
        -f->slip_peak <= a <= slip <= f->slip_peak ==>                                           \
        pr_mu_shape(a, f->slip_peak, f->locked_ratio) <= \result;                                \
    ensures PR_01_ratio_falling: f->model != PLANT_MU_TABLE ==> \forall real a;                 \
        (f->slip_peak <= a <= slip ==> \result <= pr_mu_shape(a, f->slip_peak, f->locked_ratio)) && \
        (slip <= a <= -f->slip_peak ==> pr_mu_shape(a, f->slip_peak, f->locked_ratio) <= \result);
#else
#define PR_01_MU_SHAPE_REAL
#define PR_01_MU_RATIO_REAL
#endif

/* Slip (V - vw)/max(V, guard) clamped to [-1, 1]; V ground speed, vw wheel
 * surface speed omega R (m/s), guard > 0 keeps the ratio finite near V = 0.
 * Ensures: -1 <= result <= 1; result == 0 when max(V, guard) <= 0 or vw == V. */
/*@ requires \is_finite(ground_speed_mps) && -1.0e+4 <= ground_speed_mps <= 1.0e+4;
    requires \is_finite(wheel_speed_mps) && -1.0e+4 <= wheel_speed_mps <= 1.0e+4;
    requires PR_02_guard: \is_finite(guard_mps) &&
        (0.05 <= guard_mps <= 10.0 || (-10.0 <= guard_mps <= 0.0 && ground_speed_mps <= 0.0));
    assigns \nothing;
    ensures PR_02_slip_bounds: \is_finite(\result) && -1.0 <= \result <= 1.0;
    ensures PR_02_slip_zero_when_rolling: wheel_speed_mps == ground_speed_mps ==> \result == 0.0;
    ensures PR_02_slip_sign: wheel_speed_mps <= ground_speed_mps ==> \result >= 0.0;
*/
double slip_of(double ground_speed_mps, double wheel_speed_mps, double guard_mps);

/* Built-in shape normalised to a peak of 1 at |slip| = slip_peak:
 * 2u/(1+u^2), u = |s|/slip_peak, up to the peak, then a smoothstep fall to
 * locked_ratio at |s| = 1. Result in [-1, 1], sign of s.
 * Requires: 0 < slip_peak < 1, 0 <= locked_ratio <= 1.
 * Ensures: |result| <= 1; result(0) == 0; result(slip_peak) == 1;
 * result(1) == locked_ratio; |result| non-decreasing in |s| on [0, slip_peak]
 * and non-increasing on [slip_peak, 1] (over the reals: PR_01_rising,
 * PR_01_falling); result(-s) == -result(s). */
/*@ requires \is_finite(slip) && -1.0e+6 <= slip <= 1.0e+6;
    requires \is_finite(slip_peak) && 0.01 <= slip_peak <= 0.5;
    requires \is_finite(locked_ratio) && 0.0 <= locked_ratio <= 1.0;
    assigns \nothing;
    ensures PR_01_mu_shape_bounds: \is_finite(\result) && -1.0 <= \result <= 1.0;
    ensures PR_01_mu_shape_zero_at_zero: slip == 0.0 ==> \result == 0.0;
    ensures PR_01_mu_shape_peak: slip == slip_peak ==> \result == 1.0;
    ensures PR_01_mu_shape_sign: (slip >= 0.0 ==> \result >= 0.0) && (slip <= 0.0 ==> \result <= 0.0);
    PR_01_MU_SHAPE_REAL
*/
double mu_shape(double slip, double slip_peak, double locked_ratio);

/* d mu_shape / d slip (the slope used by the linearly-implicit wheel step). */
/*@ requires \is_finite(slip) && -1.0e+6 <= slip <= 1.0e+6;
    requires \is_finite(slip_peak) && 0.01 <= slip_peak <= 0.5;
    requires \is_finite(locked_ratio) && 0.0 <= locked_ratio <= 1.0;
    assigns \nothing;
    ensures PR_01_mu_slope_finite: \is_finite(\result) && -1.0e+3 <= \result <= 1.0e+3;
*/
double mu_shape_slope(double slip, double slip_peak, double locked_ratio);

/* Normalised mu from the curve selected in *f (shape or table), in [-1, 1]. */
/*@ requires friction_params_ok(f);
    requires \is_finite(slip) && -1.0e+6 <= slip <= 1.0e+6;
    assigns \nothing;
    ensures PR_01_mu_ratio_bounds: \is_finite(\result) && -1.0 <= \result <= 1.0;
    ensures PR_01_mu_ratio_zero_at_zero: slip == 0.0 ==> \result == 0.0;
    ensures PR_01_mu_ratio_sign: (slip >= 0.0 ==> \result >= 0.0) && (slip <= 0.0 ==> \result <= 0.0);
    PR_01_MU_RATIO_REAL
*/
double mu_ratio_of_slip(const plant_friction_params_t *f, double slip);

/* Its slope with respect to slip. */
/*@ requires friction_params_ok(f);
    requires \is_finite(slip) && -1.0e+6 <= slip <= 1.0e+6;
    assigns \nothing;
    ensures PR_01_mu_slope_finite: \is_finite(\result);
    ensures PR_01_mu_slope_bounded_shape: f->model != PLANT_MU_TABLE ==> -1.0e+3 <= \result <= 1.0e+3;
*/
double mu_ratio_slope(const plant_friction_params_t *f, double slip);

/* mu = mu_max * mu_ratio_of_slip. Ensures: |result| <= max(mu_max, 0). */
/*@ requires friction_params_ok(f);
    requires \is_finite(slip) && -1.0e+6 <= slip <= 1.0e+6;
    requires \is_finite(mu_max) && -10.0 <= mu_max <= 10.0;
    assigns \nothing;
    ensures PR_01_mu_finite: \is_finite(\result);
    ensures PR_01_mu_bounds: mu_max >= 0.0 ==> -mu_max <= \result <= mu_max;
    ensures PR_01_mu_bounds_nonpositive_peak: mu_max <= 0.0 ==> \result == 0.0;
    ensures PR_01_mu_zero_at_zero: slip == 0.0 ==> \result == 0.0;
    ensures PR_01_mu_sign: (slip >= 0.0 ==> \result >= 0.0) && (slip <= 0.0 ==> \result <= 0.0);
*/
double mu_of_slip(const plant_friction_params_t *f, double slip, double mu_max);

/* Slip of the curve's peak (slip_peak, or the table's argmax), in (0, 1]. */
/*@ requires friction_params_ok(f);
    assigns \nothing;
    ensures PR_01_peak_slip_range: \is_finite(\result) && 0.0 < \result <= 1.0;
    ensures PR_01_peak_slip_shape: f->model != PLANT_MU_TABLE ==> \result == f->slip_peak;
*/
double mu_peak_slip(const plant_friction_params_t *f);

/* Peak mu available at runway position x_m and ground speed V: the preset or
 * the patch value, times the wet-runway speed factor when enabled.
 * Ensures: 0 <= result <= max(mu_max_peak, patch_mu_max_peak, 0); with the
 * wet factor, non-increasing in V >= 0. */
/*@ requires friction_params_ok(f);
    requires \is_finite(x_m) && -1.0e+6 <= x_m <= 1.0e+6;
    requires \is_finite(ground_speed_mps) && -1.0e+4 <= ground_speed_mps <= 1.0e+4;
    assigns \nothing;
    ensures PR_03_mu_max_bounds: \is_finite(\result) && 0.0 <= \result <= \max(f->mu_max_peak, f->patch_mu_max_peak);
    ensures PR_03_mu_max_dry: !f->wet_speed_enabled && !f->patch_enabled ==> \result == f->mu_max_peak;
*/
double mu_max_at(const plant_friction_params_t *f, double x_m, double ground_speed_mps);

#endif /* SKIDPROOF_FRICTION_H */
