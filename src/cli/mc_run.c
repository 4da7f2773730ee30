/* mc_run.c -- every sample of `skidproof mc` through the worker pool (see
 * mc_cli.h).
 *
 * The samples go to the pool in batches of MC_BATCH indices. A worker
 * draws its sample from (seed, k) itself and sends back the summary; the
 * batch's results are then written to samples.csv and added to the
 * statistics in index order, so both are the same for any -j, and memory
 * holds one batch of summaries plus the stored metrics (mc_stats.h), never
 * a trace. A batch ends when its slowest sample does: about half a
 * sample's time idle per core and batch, some 0.4 % of a 256-sample batch
 * on two cores. */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "campaign_pool.h"
#include "cli.h"
#include "mc_cli.h"
#include "mc_samples_csv.h"
#include "mc_stats.h"
#include "mc_stats_json.h"
#include "out_file.h"

#define MC_BATCH 256
#define MC_MESSAGES_MAX 10 /* failed samples reported one by one on stderr */

typedef struct mc_batch_result {
    mc_sample_status_t status;
    sim_summary_t summary;
} mc_batch_result_t;

typedef struct mc_ctx {
    const mc_spec_t *spec;
    const mc_options_t *opt;
    gsl_rng *rng;
    size_t first;                        /* sample index of the batch's slot 0 */
    mc_batch_result_t batch[MC_BATCH];
    size_t messages;                     /* failure messages printed */
} mc_ctx_t;

/* In a worker: draw sample job, check it, simulate it (with the ideal
 * reference run, as `skidproof run` does: SYS-01 needs it). */
static void work(size_t job, void *ctx, run_result_t *r)
{
    const mc_ctx_t *c = ctx;
    static scenario_file_t f;
    double values[DISPERSION_MAX];
    char msg[RUN_ERR_MAX];
    memset(r, 0, sizeof *r);
    dispersion_draw(&c->spec->disp, c->rng, c->opt->seed, job, values);
    if (mc_spec_sample(c->spec, values, &f, msg, sizeof msg) != 0) {
        cli_set_msg(r->err, sizeof r->err, "sample %zu: drawn values refused: %s", job, msg);
        r->status = CLI_EXIT_USAGE;
        return;
    }
    int rc = sim_run(&f.sc, NULL, NULL, &r->summary, msg, sizeof msg);
    if (rc != SIM_OK) {
        cli_set_msg(r->err, sizeof r->err, "sample %zu: simulation failed (code %d): %s", job, rc,
                    msg);
        r->status = CLI_EXIT_SIM;
        return;
    }
    r->status = CLI_EXIT_OK;
}

static void on_done(size_t job, const run_result_t *r, void *ctx)
{
    mc_ctx_t *c = ctx;
    mc_batch_result_t *b = &c->batch[job - c->first];
    b->status = r->status == CLI_EXIT_OK      ? MC_SAMPLE_OK
                : r->status == CLI_EXIT_USAGE ? MC_SAMPLE_INVALID
                                              : MC_SAMPLE_SIM_FAILED;
    b->summary = r->summary;
    if (r->status != CLI_EXIT_OK && c->messages++ < MC_MESSAGES_MAX) {
        (void)fprintf(stderr, "skidproof: %s\n", r->err);
    }
}

static void on_killed(size_t job, void *ctx)
{
    (void)job; /* a sample has no files of its own: nothing to remove */
    (void)ctx;
}

/* The batch's rows in index order, and its samples into the statistics.
 * A failed write leaves csv's error flag set: the commit reports it. */
static void flush_batch(mc_ctx_t *c, size_t n, FILE *csv, mc_stats_t *st)
{
    for (size_t i = 0; i < n; i++) {
        const mc_batch_result_t *b = &c->batch[i];
        double values[DISPERSION_MAX];
        /* the worker's draw again: a pure function of (seed, k) */
        dispersion_draw(&c->spec->disp, c->rng, c->opt->seed, c->first + i, values);
        (void)mc_samples_csv_row(csv, &c->spec->disp, c->first + i, values, b->status,
                                 &b->summary);
        mc_stats_add(st, b->status, &b->summary);
    }
}

/* Every batch; the signal that stopped the run, -1 if no worker could
 * start, 0 when all ran. */
static int run_batches(mc_ctx_t *c, FILE *csv, mc_stats_t *st)
{
    static size_t jobs[MC_BATCH];
    campaign_progress_t progress;
    campaign_progress_init(&progress, stderr, c->opt->progress, c->opt->samples, 0);
    progress.label = "mc";
    campaign_pool_ops_t ops = {work, on_done, on_killed, c};
    int rc = 0;
    for (c->first = 0; rc == 0 && c->first < c->opt->samples; c->first += MC_BATCH) {
        size_t n = c->opt->samples - c->first < MC_BATCH ? c->opt->samples - c->first : MC_BATCH;
        for (size_t i = 0; i < n; i++) {
            jobs[i] = c->first + i;
        }
        rc = campaign_pool_run(jobs, n, c->opt->jobs, &ops, &progress);
        if (rc == 0) {
            flush_batch(c, n, csv, st);
        }
    }
    campaign_progress_finish(&progress);
    return rc;
}

static void print_proportion(const char *what, size_t count, size_t n)
{
    mc_proportion_t p;
    mc_proportion_estimate(count, n, MC_CONFIDENCE, &p);
    (void)printf("P(%s) = %.4f [%.4f, %.4f] (%zu of %zu)\n", what, p.p, p.ci_lo, p.ci_hi, count,
                 n);
}

/* A few lines on stdout: what stats.json holds in full. */
static void print_summary(const mc_options_t *opt, mc_stats_t *st)
{
    mc_metric_stats_t ms;
    mc_stats_metric(st, 0, &ms); /* mc_metrics[0]: stop_distance_m */
    (void)printf("mc: %zu samples of %s (seed %u): %zu ok, %zu invalid, %zu simulation failed\n",
                 st->samples, opt->spec_path, (unsigned)opt->seed, st->ok, st->invalid,
                 st->sim_failed);
    (void)printf("%s (%zu stopped): mean %.1f, sd %.1f, min %.1f, p50 %.1f, p95 %.1f, "
                 "p99 %.1f, max %.1f\n",
                 mc_metrics[0].name, ms.n, ms.mean, ms.sd, ms.min, ms.q[2].value, ms.q[3].value,
                 ms.q[4].value, ms.max);
    if (!isnan(opt->runway_m)) {
        char what[64];
        (void)snprintf(what, sizeof what, "stop beyond %.0f m or no stop", opt->runway_m);
        print_proportion(what, st->overrun, st->ok);
    }
    print_proportion("wheel lock", st->locked, st->ok);
    print_proportion("SR or SYS violation", st->violated, st->ok);
    (void)printf("outputs: %s/%s, %s/%s\n", opt->out_dir, MC_SAMPLES_CSV, opt->out_dir,
                 MC_STATS_JSON);
}

static int write_outputs(mc_ctx_t *c, out_set_t *set, FILE *csv, FILE *json, mc_stats_t *st)
{
    char err[RUN_ERR_MAX];
    int rc = run_batches(c, csv, st);
    if (rc > 0) {
        out_set_abort(set);
        (void)fprintf(stderr, "skidproof: mc stopped by %s after %zu of %zu samples; no %s or "
                      "%s written\n", rc == SIGINT ? "SIGINT" : "SIGTERM", st->samples,
                      c->opt->samples, MC_SAMPLES_CSV, MC_STATS_JSON);
        return 128 + rc;
    }
    if (rc < 0) {
        out_set_abort(set);
        (void)fprintf(stderr, "skidproof: mc: the samples could not be run\n");
        return CLI_EXIT_SIM;
    }
    if (c->messages > MC_MESSAGES_MAX) {
        (void)fprintf(stderr, "skidproof: %zu more failed samples not shown (%s, status)\n",
                      c->messages - MC_MESSAGES_MAX, MC_SAMPLES_CSV);
    }
    const mc_run_info_t info = {c->opt->spec_path, c->opt->samples, c->opt->seed};
    /* a failed write leaves the stream's error flag set: the commit
     * reports it */
    (void)mc_stats_json_write(json, st, &info, &c->spec->disp);
    if (out_set_commit(set, err, sizeof err) != 0) {
        out_set_abort(set);
        (void)fprintf(stderr, "skidproof: %s\n", err);
        return CLI_EXIT_OUTPUT;
    }
    print_summary(c->opt, st);
    if (fflush(stdout) != 0) {
        (void)fprintf(stderr, "skidproof: stdout: write error\n");
        return CLI_EXIT_OUTPUT;
    }
    return st->ok == st->samples ? CLI_EXIT_OK : CLI_EXIT_SIM;
}

int mc_run_all(const mc_spec_t *spec, const mc_options_t *opt, gsl_rng *rng)
{
    static mc_ctx_t c;
    memset(&c, 0, sizeof c);
    c.spec = spec;
    c.opt = opt;
    c.rng = rng;
    mc_stats_t st;
    if (mc_stats_init(&st, opt->samples, opt->runway_m) != 0) {
        (void)fprintf(stderr, "skidproof: mc: out of memory for the metrics of %zu samples "
                      "(%zu bytes each)\n", opt->samples, mc_metric_count * sizeof(double));
        return CLI_EXIT_SIM;
    }
    char err[RUN_ERR_MAX];
    out_set_t set;
    out_set_init(&set);
    /* both temporaries first: a directory that cannot take them fails
     * before any sample runs */
    FILE *csv = out_set_open(&set, opt->out_dir, MC_SAMPLES_CSV, err, sizeof err);
    FILE *json = csv != NULL ? out_set_open(&set, opt->out_dir, MC_STATS_JSON, err, sizeof err)
                             : NULL;
    int status = CLI_EXIT_OUTPUT;
    if (json == NULL) {
        out_set_abort(&set);
        (void)fprintf(stderr, "skidproof: %s\n", err);
    } else {
        (void)mc_samples_csv_header(csv, &spec->disp); /* errors: at the commit */
        status = write_outputs(&c, &set, csv, json, &st);
    }
    mc_stats_free(&st);
    return status;
}
