/*
 * search_eval.h -- one evaluation of a worst-case search (a point of the
 * box, simulated) and evals.csv, one row per evaluation in index order:
 *   eval,start,phase,<section.key>...,status,objective,stopped,
 *   stop_distance_m,locked_wheel_time_s,touchdown_time_s
 * Numbers have 17 significant digits, as samples.csv and summary.json
 * write them; a figure that is not finite, and every figure of a failed
 * evaluation, is an empty field.
 */
#ifndef SKIDPROOF_SEARCH_EVAL_H
#define SKIDPROOF_SEARCH_EVAL_H

#include <stddef.h>
#include <stdio.h>

#include "search_spec.h"

typedef enum search_phase {
    SEARCH_PHASE_GLOBAL, /* the global algorithm over the whole box */
    SEARCH_PHASE_LOCAL   /* the polish from the global phase's best point */
} search_phase_t;

/* Plain data: workers hand it to the search process through a file. */
typedef struct search_eval {
    size_t start;
    search_phase_t phase;
    double x[DISPERSION_MAX]; /* the point, integer keys rounded */
    mc_sample_status_t status;
    double objective;         /* search_objective_value */
    double cost;              /* what the optimiser minimised */
    int stopped;
    double stop_distance_m;
    double locked_wheel_time_s;
    double touchdown_time_s;
} search_eval_t;

/* e from a simulated (or refused) point x; s may be NULL unless status
 * is MC_SAMPLE_OK. */
void search_eval_fill(search_eval_t *e, const search_spec_t *spec, size_t start,
                      search_phase_t phase, const double *x, mc_sample_status_t status,
                      const sim_summary_t *s);

/* 1 when a is a worse case than b (lower cost; equal costs: neither). */
int search_eval_worse(const search_eval_t *a, const search_eval_t *b);

/* 0 ok, -1 when the stream's error flag is set. */
int search_evals_csv_header(FILE *fp, const search_spec_t *spec);
int search_evals_csv_row(FILE *fp, const search_spec_t *spec, size_t index,
                         const search_eval_t *e);

#endif /* SKIDPROOF_SEARCH_EVAL_H */
