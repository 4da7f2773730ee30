/*
 * mc_stats_json.h -- stats.json of `skidproof mc` (docs/scenarios.md
 * "Monte-Carlo"): the run's provenance (spec, samples, seed, generator,
 * seed derivation, dispersion), the sample counts, per metric n, mean, sd,
 * min, max and the percentiles with their intervals (mc_stats.h), and the
 * probabilities with Clopper-Pearson intervals. Written with the project's
 * json_writer (a non-finite figure is null). Nothing in it depends on -j or
 * on timing, so -j 1 and -j 2 give the same bytes.
 */
#ifndef SKIDPROOF_MC_STATS_JSON_H
#define SKIDPROOF_MC_STATS_JSON_H

#include <stdint.h>
#include <stdio.h>

#include "dispersion.h"
#include "mc_stats.h"

typedef struct mc_run_info {
    const char *spec;  /* the spec file as given */
    size_t samples;    /* --samples */
    uint32_t seed;     /* --seed */
} mc_run_info_t;

/* 0 ok, -1 on write error. */
int mc_stats_json_write(FILE *fp, mc_stats_t *st, const mc_run_info_t *info,
                        const dispersion_t *d);

#endif /* SKIDPROOF_MC_STATS_JSON_H */
