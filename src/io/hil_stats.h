/*
 * hil_stats.h -- distribution of a bench's timing samples (period jitter,
 * unit response time) in whole microseconds: a histogram of 1 us bins, so
 * that a 60 s run at 2 ms (30 000 samples) or hours of running keeps a
 * fixed size and its quantiles are exact to the microsecond.
 */
#ifndef SKIDPROOF_HIL_STATS_H
#define SKIDPROOF_HIL_STATS_H

#include <stdint.h>

#define HIL_HIST_BINS 65536 /* 0 .. 65 535 us; a larger sample counts in `over` */

typedef struct hil_hist {
    uint32_t bin[HIL_HIST_BINS];
    uint64_t n;     /* samples */
    uint64_t over;  /* samples above the last bin */
    int64_t max_us; /* largest sample, exact (-1: none) */
} hil_hist_t;

void hil_hist_clear(hil_hist_t *h);

/* One sample; a negative one counts as 0 us. */
void hil_hist_add(hil_hist_t *h, int64_t us);

/* The nearest-rank q-quantile (0 < q <= 1): the smallest sample with at
 * least ceil(q n) samples at or below it; a sample above the bins reads
 * as max_us. -1 with no samples. */
int64_t hil_hist_quantile(const hil_hist_t *h, double q);

#endif /* SKIDPROOF_HIL_STATS_H */
