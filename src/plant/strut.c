/* strut.c -- landing-gear shock absorber; see strut.h and docs/model.md. */
#include "strut.h"

#include <math.h>

strut_geometry_t strut_geometry(const plant_strut_params_t *sp, double z_m, double zdot_mps,
                                double cos_theta, double sin_theta, double thetadot_radps)
{
    double c = cos_theta;
    double s = sin_theta;
    /* wheel bottom height with the strut fully extended (body offsets rotated by theta) */
    double zw = z_m + sp->attach_x_m * s - sp->extended_height_m * c;
    double zw_rate = zdot_mps + (sp->attach_x_m * c + sp->extended_height_m * s) * thetadot_radps;
    strut_geometry_t g;
    g.stroke_m = zw < 0.0 ? -zw / c : 0.0;
    g.stroke_rate_mps = zw < 0.0 ? -zw_rate / c : 0.0;
    double h = sp->extended_height_m - g.stroke_m; /* wheel bottom below the CG, body axis */
    g.arm_x_m = sp->attach_x_m * c + h * s;
    g.arm_z_m = sp->attach_x_m * s - h * c;
    return g;
}

#ifdef PLANT_PROOF_REAL
/* typed+real only (strut_real.h): the real models and their monotonicity */
#include "strut_real.h"
#define STRUT_RATIO_REAL                                                                         \
    ensures PR_04_ratio_model: \result == pr_gas_ratio(stroke_m, sp->gas_length_m, sp->stroke_max_m); \
    ensures PR_04_ratio_monotone: \forall real a; a <= stroke_m ==>                             \
        pr_gas_ratio(a, sp->gas_length_m, sp->stroke_max_m) <= \result;
#define STRUT_SPRING_POW_REAL                                                                    \
    ensures PR_04_spring_pow_model:                                                              \
        \result == pr_spring_of_pow(p, sp->strut_count, sp->spring_force_scale_n);              \
    ensures PR_04_spring_pow_monotone: \forall real q; q <= p ==>                               \
        pr_spring_of_pow(q, sp->strut_count, sp->spring_force_scale_n) <= \result;
#else
#define STRUT_RATIO_REAL
#define STRUT_SPRING_POW_REAL
#endif

/* Gas compression ratio L/(L - min(d, stroke_max)) at a stroke d > 0: >= 1
 * since stroke_max < L; non-decreasing in d (PR-04, over the reals). */
/*@ requires strut_params_ok(sp);
    requires \is_finite(stroke_m) && 0.0 < stroke_m <= 1.0e+4;
    assigns \nothing;
    ensures \is_finite(\result);
    STRUT_RATIO_REAL
*/
static double strut_gas_ratio(const plant_strut_params_t *sp, double stroke_m)
{
    double d = stroke_m < sp->stroke_max_m ? stroke_m : sp->stroke_max_m;
    return sp->gas_length_m / (sp->gas_length_m - d); /* >= 1 since stroke_max < L */
}

/* Spring force of all struts from p = ratio^n: count * max(0, scale (p - 1));
 * non-decreasing in p (PR-04, over the reals). */
/*@ requires strut_params_ok(sp);
    requires \is_finite(p);
    assigns \nothing;
    ensures \is_finite(\result) && \result >= 0.0;
    STRUT_SPRING_POW_REAL
*/
static double strut_spring_of_pow(const plant_strut_params_t *sp, double p)
{
    double f = sp->spring_force_scale_n * (p - 1.0);
    return (double)sp->strut_count * (f > 0.0 ? f : 0.0);
}

/* PR-04: >= 0, 0 when extended; monotone in the stroke as the composition
 * of strut_gas_ratio, pow(., n) and strut_spring_of_pow (pow: assumption,
 * strut_real.h). The same operations in the same order as one expression. */
double strut_spring_force(const plant_strut_params_t *sp, double stroke_m)
{
    if (!(stroke_m > 0.0)) {
        return 0.0;
    }
    double ratio = strut_gas_ratio(sp, stroke_m);
    return strut_spring_of_pow(sp, pow(ratio, sp->polytropic_exponent));
}

double strut_damping_force(const plant_strut_params_t *sp, double stroke_rate_mps)
{
    double v = stroke_rate_mps;
    double quad = sp->damping_quad_ns2pm2 * (v < 0.0 ? sp->rebound_factor : 1.0);
    double av = v < 0.0 ? -v : v;
    return (double)sp->strut_count * (sp->damping_linear_nspm * v + quad * v * av);
}

/* PR-04: axial force >= 0, 0 when extended. */
double strut_force(const plant_strut_params_t *sp, double stroke_m, double stroke_rate_mps)
{
    if (!(stroke_m > 0.0)) {
        return 0.0;
    }
    double f = strut_spring_force(sp, stroke_m) + strut_damping_force(sp, stroke_rate_mps);
    return f > 0.0 ? f : 0.0;
}
