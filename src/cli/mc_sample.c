/* mc_sample.c -- `skidproof mc SPEC --sample K`: one sample alone (see
 * mc_cli.h).
 *
 * The sample's scenario file is written first and then loaded back and
 * run like `skidproof run` would run it, so that what the folder holds is
 * reproducible from its scenario.ini alone; the metrics are those of
 * row K of samples.csv because both come from the same draw of (seed, K)
 * through the same key parser. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "mc_cli.h"
#include "mc_samples_csv.h"
#include "out_file.h"
#include "out_guard.h"
#include "run_one.h"

static int fail(int status, const char *msg)
{
    (void)fprintf(stderr, "skidproof: %s\n", msg);
    return status;
}

/* DIR/sample_K/scenario.ini, atomically. */
static int write_scenario(const mc_spec_t *spec, const mc_options_t *opt, const double *values,
                          const char *dir)
{
    char err[RUN_ERR_MAX];
    size_t removed = 0;
    size_t left = 0;
    if (out_dir_make(dir, err, sizeof err) != 0
        || out_sweep_temporaries(dir, &removed, &left, err, sizeof err) != 0) {
        return fail(CLI_EXIT_OUTPUT, err);
    }
    out_set_t set;
    out_set_init(&set);
    FILE *fp = out_set_open(&set, dir, MC_SAMPLE_INI, err, sizeof err);
    if (fp == NULL) {
        return fail(CLI_EXIT_OUTPUT, err);
    }
    if (mc_spec_write_sample(spec, values, (size_t)opt->sample, opt->seed, fp, err, sizeof err)
            != 0
        || out_set_commit(&set, err, sizeof err) != 0) {
        out_set_abort(&set);
        return fail(CLI_EXIT_OUTPUT, err);
    }
    return CLI_EXIT_OK;
}

int mc_run_sample(const mc_spec_t *spec, const mc_options_t *opt, gsl_rng *rng)
{
    static scenario_file_t f;
    static run_result_t r;
    double values[DISPERSION_MAX];
    char dir[OUT_PATH_MAX];
    char path[OUT_PATH_MAX];
    char err[RUN_ERR_MAX];
    size_t k = (size_t)opt->sample;
    int n = snprintf(path, sizeof path, "%s/sample_%zu/%s", opt->out_dir, k, MC_SAMPLE_INI);
    if ((size_t)n >= sizeof path) {
        (void)fprintf(stderr, "skidproof: %s/sample_%zu/%s: path too long\n", opt->out_dir, k,
                      MC_SAMPLE_INI);
        return CLI_EXIT_OUTPUT;
    }
    (void)snprintf(dir, sizeof dir, "%s/sample_%zu", opt->out_dir, k); /* a prefix of path */
    dispersion_draw(&spec->disp, rng, opt->seed, k, values);
    int status = write_scenario(spec, opt, values, dir);
    if (status != CLI_EXIT_OK) {
        return status;
    }
    mc_sample_status_t sample_status = MC_SAMPLE_OK;
    if (scenario_file_load(path, &f, err, sizeof err) != 0) {
        (void)fprintf(stderr, "skidproof: sample %zu: drawn values refused: %s\n", k, err);
        sample_status = MC_SAMPLE_INVALID;
    } else if (run_one(&f, path, dir, &r) != CLI_EXIT_OK) {
        (void)fprintf(stderr, "skidproof: sample %zu: %s\n", k, r.err);
        if (r.status != CLI_EXIT_SIM) {
            return r.status;
        }
        sample_status = MC_SAMPLE_SIM_FAILED;
    }
    (void)mc_samples_csv_header(stdout, &spec->disp);
    (void)mc_samples_csv_row(stdout, &spec->disp, k, values, sample_status, &r.summary);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        return fail(CLI_EXIT_OUTPUT, "stdout: write error");
    }
    return sample_status == MC_SAMPLE_OK ? CLI_EXIT_OK : CLI_EXIT_SIM;
}
