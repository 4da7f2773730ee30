/*
 * search_cli.h -- `skidproof search` (docs/scenarios.md "Worst-case
 * search"): the options, one optimiser start (search_opt.c, the only user
 * of NLopt), and the whole search with its outputs (search_run.c).
 * cmd_search.c parses the options, loads the spec and locks the output
 * directory.
 */
#ifndef SKIDPROOF_SEARCH_CLI_H
#define SKIDPROOF_SEARCH_CLI_H

#include <stddef.h>
#include <stdint.h>

#include "search_eval.h"
#include "search_spec.h"

#define SEARCH_EVALS_CSV "evals.csv"
#define SEARCH_JSON "search.json"
#define SEARCH_WORST_INI "worst.ini"

typedef struct search_options {
    const char *spec_path;
    const char *out_dir;
    size_t evals;   /* --evals N; 0: the spec's max_evals */
    uint32_t seed;  /* --seed S (default 1) */
    unsigned jobs;  /* -j N: starts at a time (default: online cores) */
} search_options_t;

/* What one start's optimiser returned. */
typedef struct search_start_out {
    int global_code; /* nlopt_result of each phase; 0 for a phase not run */
    int local_code;
    size_t evals;
} search_start_out_t;

/* Receives every evaluation of a start, in order. */
typedef void (*search_sink_fn)(const search_eval_t *e, void *ctx);

/* Start k of spec in this process: NLopt's generator seeded with
 * nlopt_seed, the global phase over the box, then the polish from its
 * best point, each within its share of the evaluations
 * (search_spec_budget). 0 ok (out filled); -1 with a message in err when
 * NLopt refused the problem. */
int search_start_run(const search_spec_t *spec, size_t k, uint32_t nlopt_seed,
                     search_sink_fn sink, void *sink_ctx, search_start_out_t *out, char *err,
                     size_t err_len);

/* NLopt's name of a return code ("MAXEVAL_REACHED"), "not run" for 0. */
const char *search_result_name(int code);

/* 0 when every algorithm name the spec may hold is one this NLopt has
 * (a check of the list in search_spec.c); -1 with the name in err. */
int search_check_algorithms(const search_spec_t *spec, char *err, size_t err_len);

/* Every start through the worker pool, then DIR/evals.csv, search.json
 * and worst.ini (the directory exists and is locked), and worst.ini run
 * again to check it reproduces the worst objective. Exit status: 0; 1
 * when an evaluation failed or no evaluation succeeded (outputs written,
 * no worst.ini then) or the re-run differs; 3 on an output error; 128 +
 * signal when stopped. */
int search_run_all(const search_spec_t *spec, const search_options_t *opt);

#endif /* SKIDPROOF_SEARCH_CLI_H */
