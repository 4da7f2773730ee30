/*
 * mc_metrics.h -- what a Monte-Carlo sample reports: its status and the
 * summary metrics that samples.csv lists and stats.json summarises (one
 * table, so that the two cannot disagree on names or order).
 */
#ifndef SKIDPROOF_MC_METRICS_H
#define SKIDPROOF_MC_METRICS_H

#include <stddef.h>

#include "sim.h"

typedef enum mc_sample_status {
    MC_SAMPLE_OK,        /* simulated; the metrics are valid */
    MC_SAMPLE_INVALID,   /* the drawn values break a relation between keys
                            (scenario_file_check): not simulated */
    MC_SAMPLE_SIM_FAILED /* the simulation failed (plant or sim error) */
} mc_sample_status_t;

/* samples.csv's status column: "ok", "INVALID", "SIM-FAIL". */
const char *mc_sample_status_text(mc_sample_status_t status);

typedef struct mc_metric {
    const char *name;  /* samples.csv column and stats.json key (SI suffix) */
    int stopped_only;  /* statistics over the samples that stopped only: a
                          run that did not stop has no stop distance, only
                          the distance rolled until max_time_s */
    double (*get)(const sim_summary_t *s);
} mc_metric_t;

extern const mc_metric_t mc_metrics[];
extern const size_t mc_metric_count;
#define MC_METRIC_MAX 16

/* Number of requirements s violated (bits of s->violations). */
int mc_violation_count(const sim_summary_t *s);

#endif /* SKIDPROOF_MC_METRICS_H */
