/*
 * mc_stats.h -- the statistics of a Monte-Carlo run (stats.json).
 *
 * Percentiles are exact: each metric's values are stored (8 bytes per
 * metric per sample, mc_metric_count metrics: 80 bytes per sample, 8 MB
 * for 100,000 samples), sorted once at the end, and read with GSL's
 * gsl_stats_quantile_from_sorted_data (linear interpolation between order
 * statistics, Hyndman-Fan type 7). A streaming estimator (P^2, gsl_rstat)
 * would keep memory constant but gives no confidence interval and is
 * poor at p1/p99 for a few hundred samples; 80 B per sample is far below
 * what one worker process costs.
 *
 * The confidence interval of percentile p is distribution-free: the order
 * statistics [x_(l), x_(u)] with X ~ Binomial(n, p), l the largest rank
 * with P(X <= l-1) <= (1-c)/2 and u the smallest with
 * P(X <= u-1) >= 1-(1-c)/2 (gsl_cdf_binomial_P), so that its coverage
 * P(l <= X <= u-1) >= c for any continuous distribution; the coverage
 * achieved is reported. A bound that would need a rank outside 1..n (p1
 * with fewer than 368 samples at c = 0.95) is absent (NaN, null in JSON).
 *
 * Proportions (overrun, lock, violation) carry Clopper-Pearson intervals
 * (gsl_cdf_beta_Pinv / Qinv), exact and never narrower than c.
 */
#ifndef SKIDPROOF_MC_STATS_H
#define SKIDPROOF_MC_STATS_H

#include <stddef.h>

#include "mc_metrics.h"

#define MC_CONFIDENCE 0.95
#define MC_QUANTILE_COUNT 5
extern const double mc_quantile_levels[MC_QUANTILE_COUNT]; /* 0.01 0.05 0.5 0.95 0.99 */
extern const char *const mc_quantile_names[MC_QUANTILE_COUNT]; /* "p1" ... "p99" */

typedef struct mc_quantile {
    double level;     /* p */
    double value;     /* the p-quantile of the sample (type 7) */
    double ci_lo;     /* x_(rank_lo), NaN when rank_lo is 0 */
    double ci_hi;     /* x_(rank_hi), NaN when rank_hi is 0 */
    size_t rank_lo;   /* 1-based ranks, 0 = no such bound */
    size_t rank_hi;
    double coverage;  /* P(rank_lo <= X <= rank_hi - 1) */
} mc_quantile_t;

typedef struct mc_metric_stats {
    size_t n;         /* finite values (stopped samples for stopped_only metrics) */
    double mean, sd;  /* sd with n - 1; NaN below 2 values */
    double min, max;  /* NaN without values */
    mc_quantile_t q[MC_QUANTILE_COUNT];
} mc_metric_stats_t;

typedef struct mc_proportion {
    size_t count, n;
    double p;         /* count / n, NaN when n is 0 */
    double ci_lo, ci_hi;
} mc_proportion_t;

typedef struct mc_stats {
    size_t capacity;  /* samples the value store holds */
    double *values;   /* metric m's values at values[m * capacity ...] */
    size_t n[MC_METRIC_MAX];
    size_t samples;   /* every sample added */
    size_t ok;        /* MC_SAMPLE_OK */
    size_t invalid;   /* MC_SAMPLE_INVALID */
    size_t sim_failed;/* MC_SAMPLE_SIM_FAILED */
    size_t not_stopped, overrun, locked, violated; /* among the ok samples */
    double runway_m;  /* runway available; NaN: none given */
    int sorted;
} mc_stats_t;

/* Room for capacity samples. 0 ok, -1 out of memory. */
int mc_stats_init(mc_stats_t *st, size_t capacity, double runway_m);
void mc_stats_free(mc_stats_t *st);

/* Add one sample (s is read only when status is MC_SAMPLE_OK). Samples
 * beyond the capacity are counted but not stored. An overrun is a sample
 * that stopped beyond runway_m or did not stop at all (its stop distance
 * is unknown: counted against the runway, conservatively). */
void mc_stats_add(mc_stats_t *st, mc_sample_status_t status, const sim_summary_t *s);

/* Metric m's statistics (sorts the stored values the first time). */
void mc_stats_metric(mc_stats_t *st, size_t m, mc_metric_stats_t *out);

/* Percentile level of sorted[0..n) with its interval at confidence c. */
void mc_quantile_estimate(const double *sorted, size_t n, double level, double c,
                          mc_quantile_t *q);

/* count of n with its Clopper-Pearson interval at confidence c. */
void mc_proportion_estimate(size_t count, size_t n, double c, mc_proportion_t *p);

#endif /* SKIDPROOF_MC_STATS_H */
