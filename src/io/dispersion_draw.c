/* dispersion_draw.c -- sample k's values of a dispersion (dispersion.h):
 * GSL's mt19937 generator and distributions. */
#include <math.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>

#include "dispersion.h"

uint32_t dispersion_sample_seed(uint32_t seed, uint64_t k)
{
    /* Golden-ratio multiple of the run's seed plus the index: for one seed
     * the k are distinct mod 2^32, and fmix32 is a bijection, so the
     * samples' seeds are distinct too; fmix32 spreads neighbouring indices
     * over the whole seed space (MT19937's seeding then decorrelates them). */
    uint32_t h = seed * 0x9E3779B9u + (uint32_t)k;
    h ^= h >> 16;
    h *= 0x85EBCA6Bu;
    h ^= h >> 13;
    h *= 0xC2B2AE35u;
    h ^= h >> 16;
    return h;
}

static double draw_one(const dispersion_entry_t *e, gsl_rng *r)
{
    const double *a = e->arg;
    switch (e->kind) {
    case DISP_NORMAL: {
        /* Inverse CDF on [P(lo), P(hi)]: exactly the truncated normal with
         * one uniform draw, where rejection would loop without bound on a
         * narrow window. */
        double p_lo = gsl_cdf_gaussian_P(a[2] - a[0], a[1]);
        double p_hi = gsl_cdf_gaussian_P(a[3] - a[0], a[1]);
        return a[0] + gsl_cdf_gaussian_Pinv(gsl_ran_flat(r, p_lo, p_hi), a[1]);
    }
    case DISP_UNIFORM:
        return gsl_ran_flat(r, a[0], a[1]);
    case DISP_TRIANGULAR: {
        /* GSL has no triangular distribution: its closed-form inverse CDF
         * of one GSL uniform draw. */
        double u = gsl_rng_uniform(r);
        double width = a[2] - a[0];
        if (u * width < a[1] - a[0]) {
            return a[0] + sqrt(u * width * (a[1] - a[0]));
        }
        return a[2] - sqrt((1.0 - u) * width * (a[2] - a[1]));
    }
    case DISP_CHOICE:
    default:
        return a[gsl_rng_uniform_int(r, (unsigned long)e->n_args)];
    }
}

gsl_rng *dispersion_rng_alloc(void)
{
    return gsl_rng_alloc(gsl_rng_mt19937);
}

void dispersion_draw(const dispersion_t *d, gsl_rng *r, uint32_t seed, uint64_t k,
                     double *values)
{
    gsl_rng_set(r, dispersion_sample_seed(seed, k));
    for (size_t i = 0; i < d->count; i++) {
        const dispersion_entry_t *e = &d->e[i];
        /* The clamp only catches the last-bit round-off of P and Pinv at
         * the bounds (and Pinv(0) = -inf when P(lo) underflows): the
         * support stays [lo, hi] as documented. */
        double v = fmin(fmax(draw_one(e, r), e->lo), e->hi);
        values[i] = e->desc->type == KEY_INT ? round(v) : v;
    }
}
