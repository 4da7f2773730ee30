/* hil_stats.c -- see hil_stats.h. */
#include "hil_stats.h"

#include <string.h>

void hil_hist_clear(hil_hist_t *h)
{
    memset(h, 0, sizeof *h);
    h->max_us = -1;
}

void hil_hist_add(hil_hist_t *h, int64_t us)
{
    if (us < 0) {
        us = 0;
    }
    if (us >= HIL_HIST_BINS) {
        h->over++;
    } else {
        h->bin[us]++;
    }
    h->n++;
    if (us > h->max_us) {
        h->max_us = us;
    }
}

int64_t hil_hist_quantile(const hil_hist_t *h, double q)
{
    if (h->n == 0) {
        return -1;
    }
    /* rank = ceil(q n), at least 1 */
    double r = q * (double)h->n;
    uint64_t rank = (uint64_t)r;
    if ((double)rank < r) {
        rank++;
    }
    if (rank < 1) {
        rank = 1;
    }
    uint64_t seen = 0;
    for (int64_t v = 0; v < HIL_HIST_BINS; v++) {
        seen += h->bin[v];
        if (seen >= rank) {
            return v;
        }
    }
    return h->max_us;
}
