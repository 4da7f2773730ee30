/*
 * mc_cli.h -- `skidproof mc` (docs/scenarios.md "Monte-Carlo"): the
 * options shared by the whole run (mc_run.c) and the re-run of one
 * sample (mc_sample.c), and their entry points. cmd_mc.c parses the
 * options, loads the spec and locks the output directory.
 */
#ifndef SKIDPROOF_MC_CLI_H
#define SKIDPROOF_MC_CLI_H

#include <stddef.h>
#include <stdint.h>

#include "campaign_progress.h"
#include "mc_spec.h"

#define MC_SAMPLES_MAX 100000000UL /* --samples: 8 GB of stored metrics at the limit */
#define MC_SAMPLES_CSV "samples.csv"
#define MC_STATS_JSON "stats.json"
#define MC_SAMPLE_INI "scenario.ini"

typedef struct mc_options {
    const char *spec_path;
    const char *out_dir;
    size_t samples;   /* --samples N; 0 when not given */
    uint32_t seed;    /* --seed S (default 1) */
    long sample;      /* --sample K; -1 when not given */
    unsigned jobs;    /* -j N (default: online cores) */
    double runway_m;  /* --runway-m M; NaN when not given */
    progress_mode_t progress;
} mc_options_t;

/* Every sample through the worker pool into DIR/samples.csv and
 * DIR/stats.json (the directory exists and is locked); rng from
 * dispersion_rng_alloc (each worker reseeds its own copy). Returns the exit
 * status: 0, 1 when a sample failed (the outputs are still written), 3 on
 * an output error, 128 + signal when stopped (no outputs). */
int mc_run_all(const mc_spec_t *spec, const mc_options_t *opt, gsl_rng *rng);

/* Sample opt->sample alone into DIR/sample_K/ (scenario.ini, trace.csv,
 * summary.json) and its samples.csv row on stdout. Exit status as
 * mc_run_all. */
int mc_run_sample(const mc_spec_t *spec, const mc_options_t *opt, gsl_rng *rng);

#endif /* SKIDPROOF_MC_CLI_H */
