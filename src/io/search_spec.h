/*
 * search_spec.h -- a worst-case search spec (`skidproof search SPEC.ini`,
 * docs/scenarios.md "Worst-case search"): a scenario file, the base, plus
 * a [search] section that names the objective, the optimiser and the box
 * of searched keys:
 *
 *   [search]
 *   objective = stop_margin          ; or locked_time
 *   runway_m = 950                   ; stop_margin only
 *   algorithm = GN_CRS2_LM           ; global phase (NLopt name)
 *   local_algorithm = LN_BOBYQA      ; polish from the global best, or none
 *   max_evals = 200                  ; over all starts
 *   local_fraction = 0.25            ; of each start's evaluations: the polish
 *   starts = 1                       ; independent starts (run in parallel)
 *   runway.mu_max = 0.3, 0.5         ; section.key = lo, hi
 *
 * The searched keys go through the [dispersion] key lookup and range check
 * (dispersion_add_range), so a box side must lie inside the key's own
 * documented range; a point of the box is then applied and checked as a
 * Monte-Carlo sample is (mc_spec_sample). Nothing here calls NLopt: the
 * algorithm names are checked against the derivative-free, bound-
 * constrained ones the command supports, and src/cli maps them.
 */
#ifndef SKIDPROOF_SEARCH_SPEC_H
#define SKIDPROOF_SEARCH_SPEC_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "mc_metrics.h"
#include "mc_spec.h"

#define SEARCH_SECTION "search"
#define SEARCH_ALGORITHM_MAX 24
#define SEARCH_EVALS_MAX 1000000UL
#define SEARCH_STARTS_MAX 256
/* A run that does not stop before max_time_s has no stop distance, only
 * the distance rolled: its margin is that of the distance rolled less
 * this much, below any margin of a run that stopped on a real runway
 * while still ordering the runs that did not stop by how far they got. */
#define SEARCH_NOT_STOPPED_PENALTY_M 1.0e6
/* What the optimiser is told for a point that could not be simulated
 * (INVALID, SIM-FAIL): worse than nothing, so it steers away from it;
 * evals.csv shows the point with an empty objective. */
#define SEARCH_FAILED_COST 1.0e9

typedef enum search_objective {
    SEARCH_STOP_MARGIN, /* runway_m - stop distance, minimised */
    SEARCH_LOCKED_TIME  /* locked_wheel_time_s, maximised */
} search_objective_t;

typedef struct search_spec {
    mc_spec_t box; /* path, base, seen; disp holds the searched keys as uniform(lo, hi) */
    search_objective_t objective;
    double runway_m;                             /* NaN unless set */
    char algorithm[SEARCH_ALGORITHM_MAX];        /* "GN_..." */
    char local_algorithm[SEARCH_ALGORITHM_MAX];  /* "LN_..." or "none" */
    size_t max_evals;                            /* over all starts */
    double local_fraction;                       /* of each start's share: the polish */
    size_t starts;                               /* independent starts */
    int has_objective;                           /* the file set objective */
} search_spec_t;

/* Load path. 0 ok; -1 with "path:line: [section] key: reason" in err: any
 * loader error, an unknown [search] key, a bad objective or algorithm, a
 * box side that is not "lo, hi" with lo < hi inside the key's range, no
 * searched key, runway_m missing for stop_margin (or set for
 * locked_time), more starts than max_evals, or abs_unit = external. */
int search_spec_load(const char *path, search_spec_t *spec, char *err, size_t err_len);

/* Start k's evaluations: max_evals shared evenly over the starts (the
 * first ones take the remainder), local_fraction of them, rounded down,
 * for the polish (none without a local algorithm). -1 when there are
 * more starts than evaluations. */
int search_spec_budget(const search_spec_t *spec, size_t k, size_t *global_evals,
                       size_t *local_evals);

/* "stop_margin" / "locked_time". */
const char *search_objective_name(search_objective_t objective);

/* 1 when the worst case is the largest objective (locked_time), 0 when it
 * is the smallest (stop_margin). */
int search_objective_maximised(search_objective_t objective);

/* The objective of one evaluation (NaN unless status is MC_SAMPLE_OK),
 * and in *cost what the optimiser minimises: the objective, its negative
 * when maximised, SEARCH_FAILED_COST for a failed evaluation. */
double search_objective_value(const search_spec_t *spec, mc_sample_status_t status,
                              const sim_summary_t *s, double *cost);

/* Integer keys take whole numbers: x[i] rounded for them, as written. */
void search_spec_round(const search_spec_t *spec, double *x);

/* The worst case as a runnable scenario: the spec without [search], the
 * values in place, [scenario] name = <base name>_worst. 0 ok; -1 with a
 * message. */
int search_spec_write_worst(const search_spec_t *spec, const double *values, size_t eval,
                            uint32_t seed, FILE *out, char *err, size_t err_len);

#endif /* SKIDPROOF_SEARCH_SPEC_H */
