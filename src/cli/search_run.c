/* search_run.c -- every start of `skidproof search` through the worker
 * pool, then its outputs (see search_cli.h).
 *
 * A start is one optimiser run and its evaluations follow from each
 * other, so the parallel unit is the start, not the evaluation. A worker
 * writes its start's evaluations into a file of its own that the search
 * process opened before the pool forked (an unlinked tmpfile: nothing to
 * clean up after a kill), with a head that it writes last; the search
 * process reads the files back in start order, so evals.csv, search.json
 * and worst.ini are the same for any -j. */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "campaign_pool.h"
#include "cli.h"
#include "out_file.h"
#include "run_one.h"
#include "search_cli.h"
#include "search_json.h"

typedef struct start_head {
    int done; /* 1 once the start ended: the rest is valid */
    search_start_out_t out;
} start_head_t;

typedef struct run_ctx {
    const search_spec_t *spec;
    const search_options_t *opt;
    FILE *files[SEARCH_STARTS_MAX];
    int status[SEARCH_STARTS_MAX]; /* CLI_EXIT_* of each start */
    size_t written;                /* in a worker: evaluations stored */
    int write_failed;
} run_ctx_t;

static int put_at(int fd, const void *buf, size_t len, off_t at)
{
    return pwrite(fd, buf, len, at) == (ssize_t)len ? 0 : -1;
}

static int get_at(int fd, void *buf, size_t len, off_t at)
{
    return pread(fd, buf, len, at) == (ssize_t)len ? 0 : -1;
}

static off_t record_at(size_t i)
{
    return (off_t)(sizeof(start_head_t) + i * sizeof(search_eval_t));
}

/* In a worker: the start's k-th evaluation into its file. */
static void store(const search_eval_t *e, void *ctx)
{
    run_ctx_t *c = ctx;
    int fd = fileno(c->files[e->start]);
    if (put_at(fd, e, sizeof *e, record_at(c->written)) != 0) {
        c->write_failed = 1;
    }
    c->written++;
}

static void work(size_t job, void *ctx, run_result_t *r)
{
    run_ctx_t *c = ctx;
    memset(r, 0, sizeof *r);
    c->written = 0;
    c->write_failed = 0;
    start_head_t head;
    memset(&head, 0, sizeof head);
    char msg[RUN_ERR_MAX];
    uint32_t seed = dispersion_sample_seed(c->opt->seed, job);
    if (search_start_run(c->spec, job, seed, store, c, &head.out, msg, sizeof msg) != 0) {
        cli_set_msg(r->err, sizeof r->err, "%s", msg);
        r->status = CLI_EXIT_SIM;
        return;
    }
    head.done = 1;
    if (c->write_failed || put_at(fileno(c->files[job]), &head, sizeof head, 0) != 0) {
        cli_set_msg(r->err, sizeof r->err, "start %zu: cannot store its evaluations", job);
        r->status = CLI_EXIT_OUTPUT;
        return;
    }
    r->status = CLI_EXIT_OK;
}

static void on_done(size_t job, const run_result_t *r, void *ctx)
{
    run_ctx_t *c = ctx;
    c->status[job] = r->status;
    if (r->status != CLI_EXIT_OK) {
        (void)fprintf(stderr, "skidproof: search: %s\n", r->err[0] != '\0' ? r->err : "a start "
                      "died without a result");
    }
}

static void on_killed(size_t job, void *ctx)
{
    (void)job; /* a start's file is unlinked already */
    (void)ctx;
}

/* Every start's evaluations into evals.csv in start order; the worst
 * into *worst and the starts' figures into info. -1 when a start's file
 * cannot be read back. */
static int merge(run_ctx_t *c, FILE *csv, search_result_t *res, search_start_info_t *info,
                 search_eval_t *worst)
{
    size_t index = 0;
    for (size_t k = 0; k < c->spec->starts; k++) {
        int fd = fileno(c->files[k]);
        start_head_t head;
        if (get_at(fd, &head, sizeof head, 0) != 0 || !head.done) {
            memset(&head, 0, sizeof head); /* the start failed: reported by on_done */
        }
        search_start_info_t *s = &info[k];
        s->seed = dispersion_sample_seed(c->opt->seed, k);
        s->evals = head.out.evals;
        s->first = index;
        s->best = index;
        s->global_code = head.out.global_code;
        s->global_result = search_result_name(head.out.global_code);
        s->local_code = head.out.local_code;
        s->local_result = search_result_name(head.out.local_code);
        double best_cost = INFINITY;
        for (size_t i = 0; i < head.out.evals; i++, index++) {
            search_eval_t e;
            if (get_at(fd, &e, sizeof e, record_at(i)) != 0) {
                (void)fprintf(stderr, "skidproof: search: start %zu: cannot read its "
                              "evaluations back\n", k);
                return -1;
            }
            (void)search_evals_csv_row(csv, c->spec, index, &e); /* errors: at the commit */
            res->failed += e.status != MC_SAMPLE_OK;
            if (e.cost < best_cost) {
                best_cost = e.cost;
                s->best = index;
            }
            /* ties keep the earlier evaluation: the result does not
             * depend on which start finished first */
            if (res->evals == 0 || search_eval_worse(&e, worst)) {
                *worst = e;
                res->worst = index;
            }
            res->evals++;
        }
    }
    return 0;
}

/* Load DIR/worst.ini back and run it as `skidproof run` would: its
 * objective must be the one the search reported. */
static int check_worst(const search_spec_t *spec, const char *path, const search_eval_t *worst)
{
    static scenario_file_t f;
    static sim_summary_t s;
    char err[RUN_ERR_MAX];
    if (scenario_file_load(path, &f, err, sizeof err) != 0
        || sim_run(&f.sc, NULL, NULL, &s, err, sizeof err) != SIM_OK) {
        (void)fprintf(stderr, "skidproof: search: %s does not run: %s\n", path, err);
        return CLI_EXIT_SIM;
    }
    double cost = 0.0;
    double v = search_objective_value(spec, MC_SAMPLE_OK, &s, &cost);
    if (!(v == worst->objective)) {
        (void)fprintf(stderr, "skidproof: search: %s gives %s = %.17g, the search %.17g\n", path,
                      search_objective_name(spec->objective), v, worst->objective);
        return CLI_EXIT_SIM;
    }
    return CLI_EXIT_OK;
}

static void print_summary(const search_spec_t *spec, const search_options_t *opt,
                          const search_result_t *res, const search_eval_t *w)
{
    (void)printf("search: %zu evaluations of %s (seed %u; %s then %s; %zu start%s): %zu failed\n",
                 res->evals, opt->spec_path, (unsigned)opt->seed, spec->algorithm,
                 spec->local_algorithm, spec->starts, spec->starts == 1 ? "" : "s", res->failed);
    (void)printf("worst %s: %.6g %s (evaluation %zu, start %zu, %s)", search_objective_name(
                 spec->objective), w->objective, spec->objective == SEARCH_LOCKED_TIME ? "s" : "m",
                 res->worst, w->start, w->phase == SEARCH_PHASE_LOCAL ? "local" : "global");
    for (size_t i = 0; i < spec->box.disp.count; i++) {
        char name[2 * INI_LOADER_NAME_MAX];
        dispersion_name(&spec->box.disp.e[i], name, sizeof name);
        (void)printf("%s %s = %.9g", i == 0 ? ":" : ",", name, w->x[i]);
    }
    (void)printf("\nstop distance %.6g m (%s), locked wheel time %.6g s\n", w->stop_distance_m,
                 w->stopped ? "stopped" : "not stopped", w->locked_wheel_time_s);
    (void)printf("outputs: %s/%s, %s/%s, %s/%s\n", opt->out_dir, SEARCH_EVALS_CSV, opt->out_dir,
                 SEARCH_JSON, opt->out_dir, SEARCH_WORST_INI);
}

/* The outputs once every start ran: evals.csv and search.json always,
 * worst.ini when the worst case was simulated. */
static int write_outputs(run_ctx_t *c, out_set_t *set, FILE *csv, FILE *json)
{
    static search_start_info_t info[SEARCH_STARTS_MAX];
    static search_eval_t worst;
    char err[RUN_ERR_MAX];
    search_result_t res = {c->opt->seed, 0, 0, 0, &worst, info, c->spec->starts, NULL};
    if (merge(c, csv, &res, info, &worst) != 0) {
        return CLI_EXIT_OUTPUT;
    }
    if (res.evals == 0) {
        (void)fprintf(stderr, "skidproof: search: no evaluation was made\n");
        return CLI_EXIT_SIM;
    }
    int ok = worst.status == MC_SAMPLE_OK;
    if (ok) {
        FILE *ini = out_set_open(set, c->opt->out_dir, SEARCH_WORST_INI, err, sizeof err);
        if (ini == NULL || search_spec_write_worst(c->spec, worst.x, res.worst, c->opt->seed,
                                                   ini, err, sizeof err) != 0) {
            (void)fprintf(stderr, "skidproof: %s\n", err);
            return CLI_EXIT_OUTPUT;
        }
        res.scenario = SEARCH_WORST_INI;
    }
    (void)search_json_write(json, c->spec, &res); /* errors: at the commit */
    if (out_set_commit(set, err, sizeof err) != 0) {
        (void)fprintf(stderr, "skidproof: %s\n", err);
        return CLI_EXIT_OUTPUT;
    }
    if (!ok) {
        (void)fprintf(stderr, "skidproof: search: no evaluation could be simulated (%s), no "
                      "%s written\n", SEARCH_EVALS_CSV, SEARCH_WORST_INI);
        return CLI_EXIT_SIM;
    }
    char path[OUT_PATH_MAX];
    (void)out_path_join(path, sizeof path, c->opt->out_dir, SEARCH_WORST_INI);
    int status = check_worst(c->spec, path, &worst);
    print_summary(c->spec, c->opt, &res, &worst);
    if (fflush(stdout) != 0) {
        (void)fprintf(stderr, "skidproof: stdout: write error\n");
        return CLI_EXIT_OUTPUT;
    }
    for (size_t k = 0; k < c->spec->starts; k++) {
        status = cli_worse_exit(status, c->status[k] == CLI_EXIT_OK ? 0 : CLI_EXIT_SIM);
    }
    return cli_worse_exit(status, res.failed > 0 ? CLI_EXIT_SIM : CLI_EXIT_OK);
}

/* The starts through the pool, then the outputs. */
static int run_starts(run_ctx_t *c, out_set_t *set, FILE *csv, FILE *json)
{
    static size_t jobs[SEARCH_STARTS_MAX];
    size_t n = c->spec->starts;
    for (size_t k = 0; k < n; k++) {
        jobs[k] = k;
        c->status[k] = CLI_EXIT_SIM; /* until its result arrives */
    }
    campaign_progress_t progress;
    campaign_progress_init(&progress, stderr, PROGRESS_QUIET, n, 0);
    campaign_pool_ops_t ops = {work, on_done, on_killed, c};
    unsigned workers = c->opt->jobs < n ? c->opt->jobs : (unsigned)n;
    int rc = campaign_pool_run(jobs, n, workers, &ops, &progress);
    if (rc > 0) {
        (void)fprintf(stderr, "skidproof: search stopped by %s; no outputs written\n",
                      rc == SIGINT ? "SIGINT" : "SIGTERM");
        return 128 + rc;
    }
    if (rc < 0) {
        (void)fprintf(stderr, "skidproof: search: the starts could not be run\n");
        return CLI_EXIT_SIM;
    }
    return write_outputs(c, set, csv, json);
}

int search_run_all(const search_spec_t *spec, const search_options_t *opt)
{
    static run_ctx_t c;
    memset(&c, 0, sizeof c);
    c.spec = spec;
    c.opt = opt;
    char err[RUN_ERR_MAX];
    out_set_t set;
    out_set_init(&set);
    /* the temporaries first: a directory that cannot take them fails
     * before any evaluation */
    FILE *csv = out_set_open(&set, opt->out_dir, SEARCH_EVALS_CSV, err, sizeof err);
    FILE *json = csv != NULL ? out_set_open(&set, opt->out_dir, SEARCH_JSON, err, sizeof err)
                             : NULL;
    if (json == NULL) {
        out_set_abort(&set);
        (void)fprintf(stderr, "skidproof: %s\n", err);
        return CLI_EXIT_OUTPUT;
    }
    int status = CLI_EXIT_OK;
    for (size_t k = 0; k < spec->starts && status == CLI_EXIT_OK; k++) {
        c.files[k] = tmpfile();
        if (c.files[k] == NULL) {
            (void)fprintf(stderr, "skidproof: search: no temporary file for start %zu\n", k);
            status = CLI_EXIT_OUTPUT;
        }
    }
    if (status == CLI_EXIT_OK) {
        (void)search_evals_csv_header(csv, spec); /* errors: at the commit */
        status = run_starts(&c, &set, csv, json);
    }
    out_set_abort(&set); /* after a commit: nothing left to do */
    for (size_t k = 0; k < spec->starts; k++) {
        if (c.files[k] != NULL) {
            (void)fclose(c.files[k]);
        }
    }
    return status;
}
