/* friction.c -- slip and mu(slip); see friction.h and docs/model.md. */
#include "friction.h"

/*@ requires \is_finite(v) && \is_finite(lo) && \is_finite(hi) && lo <= hi;
    assigns \nothing;
    ensures \is_finite(\result) && lo <= \result <= hi;
    ensures lo <= v <= hi ==> \result == v;
    ensures v <= lo ==> \result == lo;
    ensures v >= hi ==> \result == hi;
*/
static double clampd(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* PR-02: slip in [-1, 1], 0 when rolling, >= 0 while braking. */
double slip_of(double ground_speed_mps, double wheel_speed_mps, double guard_mps)
{
    double den = ground_speed_mps > guard_mps ? ground_speed_mps : guard_mps;
    if (!(den > 0.0)) {
        return 0.0;
    }
    /*@ assert den_bounded: 0.05 <= den <= 1.0e+4; */
    return clampd((ground_speed_mps - wheel_speed_mps) / den, -1.0, 1.0);
}

#ifdef PLANT_PROOF_REAL
/* typed+real only (friction.h): shape_pos is the real formula pr_shape_pos */
#define SHAPE_POS_REAL ensures shape_model: \result == pr_shape_pos(a, sp, r);
#else
#define SHAPE_POS_REAL
#endif

/* Normalised shape on |s| in [0, 1]. */
/*@ requires \is_finite(a) && 0.0 <= a <= 1.0;
    requires \is_finite(sp) && 0.01 <= sp <= 0.5;
    requires \is_finite(r) && 0.0 <= r <= 1.0;
    assigns \nothing;
    ensures shape_finite: \is_finite(\result);
    ensures shape_zero: a == 0.0 ==> \result == 0.0;
    ensures shape_peak: a == sp ==> \result == 1.0;
    SHAPE_POS_REAL
*/
static double shape_pos(double a, double sp, double r)
{
    if (a <= sp) {
        double u = a / sp;
        return 2.0 * u / (1.0 + u * u);
    }
    double w = clampd((a - sp) / (1.0 - sp), 0.0, 1.0);
#ifdef PLANT_PROOF_REAL
    /*@ assert shape_w_model: w == pr_shape_w(a, sp); */
    /*@ assert shape_fall_model: 1.0 - (1.0 - r) * w * w * (3.0 - 2.0 * w) == pr_mu_fall(w, r); */
#endif
    return 1.0 - (1.0 - r) * w * w * (3.0 - 2.0 * w);
}

/*@ requires \is_finite(a) && 0.0 <= a <= 1.0;
    requires \is_finite(sp) && 0.01 <= sp <= 0.5;
    requires \is_finite(r) && 0.0 <= r <= 1.0;
    assigns \nothing;
    ensures \is_finite(\result) && -1.0e+3 <= \result <= 1.0e+3;
*/
static double shape_pos_slope(double a, double sp, double r)
{
    if (a <= sp) {
        double u = a / sp;
        double d = 1.0 + u * u;
        return 2.0 * (1.0 - u * u) / (d * d * sp);
    }
    double w = clampd((a - sp) / (1.0 - sp), 0.0, 1.0);
    return -(1.0 - r) * 6.0 * w * (1.0 - w) / (1.0 - sp);
}

/* PR-01: mu shape in [-1, 1], 0 at 0, 1 at the peak, sign of the slip. */
double mu_shape(double slip, double slip_peak, double locked_ratio)
{
    double s = clampd(slip, -1.0, 1.0);
    double v = clampd(shape_pos(s < 0.0 ? -s : s, slip_peak, locked_ratio), 0.0, 1.0);
    return s < 0.0 ? -v : v;
}

double mu_shape_slope(double slip, double slip_peak, double locked_ratio)
{
    double s = clampd(slip, -1.0, 1.0);
    /* mu is odd in s, so its slope is even */
    return shape_pos_slope(s < 0.0 ? -s : s, slip_peak, locked_ratio);
}

/* Index i of the table segment [i, i+1] holding a (table already checked). */
/*@ requires \valid_read(f) && mu_table_ok(f);
    requires \is_finite(a) && 0.0 <= a <= 1.0;
    assigns \nothing;
    ensures 0 <= \result <= f->table_count - 2;
    ensures a == 0.0 ==> \result == 0;
*/
static int table_segment(const plant_friction_params_t *f, double a)
{
    int i = 0;
    /*@ loop invariant 0 <= i <= f->table_count - 2;
        loop invariant a == 0.0 ==> i == 0;
        loop assigns i;
        loop variant f->table_count - i;
    */
    while (i < f->table_count - 2 && a > f->table_slip[i + 1]) {
        ++i;
    }
    return i;
}

/*@ requires \valid_read(f) && mu_table_ok(f);
    requires \is_finite(a) && 0.0 <= a <= 1.0;
    assigns \nothing;
    ensures \is_finite(\result) && 0.0 <= \result <= 1.0;
    ensures a == 0.0 ==> \result == 0.0;
*/
static double table_ratio(const plant_friction_params_t *f, double a)
{
    int i = table_segment(f, a);
    double s0 = f->table_slip[i];
    double s1 = f->table_slip[i + 1];
    double t = clampd((a - s0) / (s1 - s0), 0.0, 1.0);
    double m = f->table_mu_ratio[i] + t * (f->table_mu_ratio[i + 1] - f->table_mu_ratio[i]);
    return clampd(m, 0.0, 1.0);
}

/*@ requires \valid_read(f) && mu_table_ok(f);
    requires \is_finite(a) && 0.0 <= a <= 1.0;
    assigns \nothing;
    ensures \is_finite(\result);
*/
static double table_slope(const plant_friction_params_t *f, double a)
{
    int i = table_segment(f, a);
    return (f->table_mu_ratio[i + 1] - f->table_mu_ratio[i]) /
           (f->table_slip[i + 1] - f->table_slip[i]);
}

double mu_ratio_of_slip(const plant_friction_params_t *f, double slip)
{
    if (f->model != PLANT_MU_TABLE) {
        return mu_shape(slip, f->slip_peak, f->locked_ratio);
    }
    double s = clampd(slip, -1.0, 1.0);
    double v = table_ratio(f, s < 0.0 ? -s : s);
    return s < 0.0 ? -v : v;
}

double mu_ratio_slope(const plant_friction_params_t *f, double slip)
{
    if (f->model != PLANT_MU_TABLE) {
        return mu_shape_slope(slip, f->slip_peak, f->locked_ratio);
    }
    double s = clampd(slip, -1.0, 1.0);
    return table_slope(f, s < 0.0 ? -s : s);
}

/* PR-01: mu within [-mu_max, mu_max]. */
double mu_of_slip(const plant_friction_params_t *f, double slip, double mu_max)
{
    double m = mu_max > 0.0 ? mu_max : 0.0;
    return clampd(m * mu_ratio_of_slip(f, slip), -m, m);
}

double mu_peak_slip(const plant_friction_params_t *f)
{
    if (f->model != PLANT_MU_TABLE) {
        return f->slip_peak;
    }
    int best = 1;
    /*@ loop invariant 2 <= i <= f->table_count;
        loop invariant 1 <= best < f->table_count && best < i;
        loop assigns i, best;
        loop variant f->table_count - i;
    */
    for (int i = 2; i < f->table_count; ++i) {
        if (f->table_mu_ratio[i] > f->table_mu_ratio[best]) {
            best = i;
        }
    }
    return f->table_slip[best];
}

/* PR-03: peak mu in [0, max(preset, patch)]. */
double mu_max_at(const plant_friction_params_t *f, double x_m, double ground_speed_mps)
{
    double mu = f->mu_max_peak;
    if (f->patch_enabled && x_m >= f->patch_start_m &&
        x_m <= f->patch_start_m + f->patch_length_m) {
        mu = f->patch_mu_max_peak;
    }
    /* ">= 0" rather than "> 0": the same value at V = 0 (factor 1), and a
     * closed bound that Gappa can use for the denominator */
    if (f->wet_speed_enabled && ground_speed_mps >= 0.0) {
        /* rational fall-off: factor 1 at V = 0, wet_ratio_at_ref at the reference speed */
        double k = (1.0 / f->wet_ratio_at_ref - 1.0) / f->wet_ref_speed_mps;
        mu = mu / (1.0 + k * ground_speed_mps);
    }
    return mu > 0.0 ? mu : 0.0;
}
