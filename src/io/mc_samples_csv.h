/*
 * mc_samples_csv.h -- samples.csv of `skidproof mc`, one row per sample in
 * index order:
 *   sample,<section.key>...,status,stopped,wheels_locked,<mc_metrics>...,violations
 * The dispersed values and the metrics are written with 17 significant
 * digits (%.17g, as summary.json writes them), so a row reads back as the
 * exact doubles of the run and `--sample K` can be compared with it
 * textually. A metric that is not finite (e.g. the efficiency of a run
 * without braking) and every metric of a failed sample are empty fields;
 * violations lists the requirement IDs separated by spaces.
 */
#ifndef SKIDPROOF_MC_SAMPLES_CSV_H
#define SKIDPROOF_MC_SAMPLES_CSV_H

#include <stdio.h>

#include "dispersion.h"
#include "mc_metrics.h"

/* 0 ok, -1 when the stream's error flag is set. */
int mc_samples_csv_header(FILE *fp, const dispersion_t *d);

/* Row of sample k: values[0..d->count) as drawn, s valid when status is
 * MC_SAMPLE_OK (may be NULL otherwise). 0 ok, -1 when the stream's error
 * flag is set. */
int mc_samples_csv_row(FILE *fp, const dispersion_t *d, size_t k, const double *values,
                       mc_sample_status_t status, const sim_summary_t *s);

#endif /* SKIDPROOF_MC_SAMPLES_CSV_H */
