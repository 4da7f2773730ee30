/*
 * search_json.h -- search.json of `skidproof search`: the spec as parsed
 * (objective, box, algorithms, budget, seed), the worst case found with
 * its values, and what each start's optimiser returned.
 */
#ifndef SKIDPROOF_SEARCH_JSON_H
#define SKIDPROOF_SEARCH_JSON_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "search_eval.h"

typedef struct search_start_info {
    size_t evals;              /* evaluations made */
    size_t first;              /* evals.csv index of its first evaluation */
    size_t best;               /* evals.csv index of its worst case */
    const char *global_result; /* NLopt's return code of each phase, by name */
    const char *local_result;  /* "not run" without a polish */
    uint32_t seed;             /* the optimiser's (nlopt_srand) */
    int global_code;           /* and by number */
    int local_code;
} search_start_info_t;

typedef struct search_result {
    uint32_t seed;
    size_t evals;        /* over all starts */
    size_t failed;       /* INVALID or SIM-FAIL */
    size_t worst;        /* evals.csv index */
    const search_eval_t *worst_eval;
    const search_start_info_t *starts;
    size_t start_count;
    const char *scenario; /* the worst case's file name in DIR */
} search_result_t;

/* 0 ok, -1 when a write failed. */
int search_json_write(FILE *fp, const search_spec_t *spec, const search_result_t *r);

#endif /* SKIDPROOF_SEARCH_JSON_H */
