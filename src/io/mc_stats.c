/* mc_stats.c -- see mc_stats.h. */
#include "mc_stats.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

const double mc_quantile_levels[MC_QUANTILE_COUNT] = {0.01, 0.05, 0.5, 0.95, 0.99};
const char *const mc_quantile_names[MC_QUANTILE_COUNT] = {"p1", "p5", "p50", "p95", "p99"};

int mc_stats_init(mc_stats_t *st, size_t capacity, double runway_m)
{
    memset(st, 0, sizeof *st);
    st->runway_m = runway_m;
    st->capacity = capacity;
    if (capacity > 0 && capacity > (size_t)-1 / sizeof(double) / mc_metric_count) {
        return -1;
    }
    st->values = calloc(capacity * mc_metric_count + 1, sizeof(double));
    return st->values == NULL ? -1 : 0;
}

void mc_stats_free(mc_stats_t *st)
{
    free(st->values);
    st->values = NULL;
}

void mc_stats_add(mc_stats_t *st, mc_sample_status_t status, const sim_summary_t *s)
{
    st->samples++;
    if (status == MC_SAMPLE_INVALID) {
        st->invalid++;
        return;
    }
    if (status != MC_SAMPLE_OK) {
        st->sim_failed++;
        return;
    }
    st->ok++;
    st->not_stopped += !s->stopped;
    st->overrun += !s->stopped || s->stop_distance_m > st->runway_m;
    st->locked += s->wheels_locked != 0;
    st->violated += s->violations != 0u;
    for (size_t m = 0; m < mc_metric_count; m++) {
        double v = mc_metrics[m].get(s);
        if (!isfinite(v) || (mc_metrics[m].stopped_only && !s->stopped)
            || st->n[m] >= st->capacity) {
            continue;
        }
        st->values[m * st->capacity + st->n[m]++] = v;
    }
}

/* P(X <= k), X ~ Binomial(n, p). */
static double binom_cdf(size_t k, double p, size_t n)
{
    return gsl_cdf_binomial_P((unsigned)k, p, (unsigned)n);
}

/* The largest rank l in 1..n with P(X <= l-1) <= tail, 0 if none
 * (P(X <= l-1) grows with l: bisection). */
static size_t rank_lo(double p, size_t n, double tail)
{
    if (binom_cdf(0, p, n) > tail) {
        return 0;
    }
    size_t good = 1;
    size_t bad = n + 1;
    while (bad - good > 1) {
        size_t mid = good + (bad - good) / 2;
        if (binom_cdf(mid - 1, p, n) <= tail) {
            good = mid;
        } else {
            bad = mid;
        }
    }
    return good;
}

/* The smallest rank u in 1..n with P(X <= u-1) >= 1 - tail, 0 if none. */
static size_t rank_hi(double p, size_t n, double tail)
{
    if (binom_cdf(n - 1, p, n) < 1.0 - tail) {
        return 0;
    }
    size_t bad = 0;
    size_t good = n;
    while (good - bad > 1) {
        size_t mid = bad + (good - bad) / 2;
        if (binom_cdf(mid - 1, p, n) >= 1.0 - tail) {
            good = mid;
        } else {
            bad = mid;
        }
    }
    return good;
}

void mc_quantile_estimate(const double *sorted, size_t n, double level, double c,
                          mc_quantile_t *q)
{
    memset(q, 0, sizeof *q);
    q->level = level;
    q->value = NAN;
    q->ci_lo = NAN;
    q->ci_hi = NAN;
    q->coverage = NAN;
    if (n == 0) {
        return;
    }
    q->value = gsl_stats_quantile_from_sorted_data(sorted, 1, n, level);
    double tail = (1.0 - c) / 2.0;
    q->rank_lo = rank_lo(level, n, tail);
    q->rank_hi = rank_hi(level, n, tail);
    double below = 0.0; /* P(X <= rank_lo - 1) */
    double upto = 1.0;  /* P(X <= rank_hi - 1) */
    if (q->rank_lo > 0) {
        q->ci_lo = sorted[q->rank_lo - 1];
        below = binom_cdf(q->rank_lo - 1, level, n);
    }
    if (q->rank_hi > 0) {
        q->ci_hi = sorted[q->rank_hi - 1];
        upto = binom_cdf(q->rank_hi - 1, level, n);
    }
    q->coverage = upto - below;
}

void mc_proportion_estimate(size_t count, size_t n, double c, mc_proportion_t *p)
{
    p->count = count;
    p->n = n;
    if (n == 0) {
        p->p = NAN;
        p->ci_lo = NAN;
        p->ci_hi = NAN;
        return;
    }
    double tail = (1.0 - c) / 2.0;
    double x = (double)count;
    double m = (double)n;
    p->p = x / m;
    p->ci_lo = count == 0 ? 0.0 : gsl_cdf_beta_Pinv(tail, x, m - x + 1.0);
    p->ci_hi = count == n ? 1.0 : gsl_cdf_beta_Qinv(tail, x + 1.0, m - x);
}

void mc_stats_metric(mc_stats_t *st, size_t m, mc_metric_stats_t *out)
{
    if (!st->sorted) {
        for (size_t k = 0; k < mc_metric_count; k++) {
            gsl_sort(st->values + k * st->capacity, 1, st->n[k]);
        }
        st->sorted = 1;
    }
    const double *v = st->values + m * st->capacity;
    size_t n = st->n[m];
    out->n = n;
    out->mean = n > 0 ? gsl_stats_mean(v, 1, n) : NAN;
    out->sd = n > 1 ? gsl_stats_sd(v, 1, n) : NAN;
    out->min = n > 0 ? v[0] : NAN;
    out->max = n > 0 ? v[n - 1] : NAN;
    for (size_t i = 0; i < MC_QUANTILE_COUNT; i++) {
        mc_quantile_estimate(v, n, mc_quantile_levels[i], MC_CONFIDENCE, &out->q[i]);
    }
}
