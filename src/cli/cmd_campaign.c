/* cmd_campaign.c -- `skidproof campaign [-j N] [--progress|--quiet]
 * [--resume] DIR|FILES... [--out DIR]`.
 *
 * Every scenario is loaded first: one bad file stops the campaign with
 * status 2 before anything is simulated or written. The runs then go to a
 * pool of N worker processes (campaign_pool.h); their results are kept in
 * the scenario order, so the tables, campaign.csv and the exit status do
 * not depend on N or on which run finished first. With --out the
 * directory is locked and carries a manifest (campaign_outdir.h). */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign_outdir.h"
#include "campaign_pool.h"
#include "campaign_progress.h"
#include "campaign_table.h"
#include "cli.h"
#include "out_file.h"
#include "scenario_list.h"

typedef struct options {
    const char *out_dir;
    unsigned jobs;
    progress_mode_t progress;
    int resume;
} options_t;

typedef struct campaign {
    campaign_entry_t *e;
    size_t n;
    const options_t *opt;
    campaign_outdir_t *out; /* NULL without --out */
    int status;             /* worst exit code so far */
} campaign_t;

/* --progress, --quiet, --resume: 1 consumed, 0 not one of them. */
static int take_flag(const char *arg, options_t *opt)
{
    if (strcmp(arg, "--progress") == 0) {
        opt->progress = opt->progress == PROGRESS_QUIET ? PROGRESS_QUIET : PROGRESS_FORCED;
        return 1;
    }
    if (strcmp(arg, "--quiet") == 0) {
        opt->progress = PROGRESS_QUIET;
        return 1;
    }
    if (strcmp(arg, "--resume") == 0) {
        opt->resume = 1;
        return 1;
    }
    return 0;
}

static int parse_args(int argc, char **argv, scenario_list_t *list, options_t *opt)
{
    char err[RUN_ERR_MAX];
    for (int i = 1; i < argc; i++) {
        int took = cli_take_out_option(argc, argv, &i, &opt->out_dir);
        if (took == 0) {
            took = cli_take_jobs("campaign", argc, argv, &i, &opt->jobs);
        }
        if (took == 0) {
            took = take_flag(argv[i], opt);
        }
        if (took < 0) {
            return CLI_EXIT_USAGE;
        }
        if (took > 0) {
            continue;
        }
        if (argv[i][0] == '-') {
            (void)fprintf(stderr, "skidproof campaign: unknown option '%s' (try --help)\n",
                          argv[i]);
            return CLI_EXIT_USAGE;
        }
        if (scenario_list_add(list, argv[i], err, sizeof err) != 0) {
            (void)fprintf(stderr, "skidproof: %s\n", err);
            return CLI_EXIT_USAGE;
        }
    }
    if (list->count == 0) {
        (void)fprintf(stderr, "skidproof campaign: no scenarios given (try --help)\n");
        return CLI_EXIT_USAGE;
    }
    if (opt->resume && opt->out_dir == NULL) {
        (void)fprintf(stderr, "skidproof campaign: --resume needs --out DIR\n");
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* Load all files; report every bad one. Names must be unique (folders).
 * With --out, hash each file for the manifest. */
static int load_all(campaign_entry_t *e, const scenario_list_t *list, int hash)
{
    int status = CLI_EXIT_OK;
    char err[RUN_ERR_MAX];
    for (size_t i = 0; i < list->count; i++) {
        e[i].path = list->paths[i];
        if (scenario_file_load(list->paths[i], &e[i].file, err, sizeof err) != 0
            || (hash && sha256_file_hex(list->paths[i], e[i].input_sha256, err, sizeof err) != 0)) {
            (void)fprintf(stderr, "skidproof: %s\n", err);
            status = CLI_EXIT_USAGE;
            continue;
        }
        for (size_t j = 0; j < i; j++) {
            if (strcmp(e[j].file.name, e[i].file.name) == 0) {
                (void)fprintf(stderr, "skidproof: %s: [scenario] name: '%s' already used by %s\n",
                              e[i].path, e[i].file.name, e[j].path);
                status = CLI_EXIT_USAGE;
            }
        }
    }
    return status;
}

/* In a worker: one scenario into DIR/<name>/ (or no files). */
static void work(size_t job, void *ctx, run_result_t *r)
{
    const campaign_t *c = ctx;
    const campaign_entry_t *e = &c->e[job];
    char sub[OUT_PATH_MAX];
    const char *dir = NULL;
    if (c->opt->out_dir != NULL) {
        if (out_path_join(sub, sizeof sub, c->opt->out_dir, e->file.name) != 0) {
            memset(r, 0, sizeof *r);
            cli_set_msg(r->err, sizeof r->err, "%s/%s: path too long", c->opt->out_dir,
                        e->file.name);
            r->status = CLI_EXIT_OUTPUT;
            return;
        }
        dir = sub;
    }
    (void)run_one(&e->file, e->path, dir, r);
}

static void on_done(size_t job, const run_result_t *r, void *ctx)
{
    campaign_t *c = ctx;
    campaign_entry_t *e = &c->e[job];
    e->result = *r;
    e->state = CAMPAIGN_DONE;
    if (r->status != CLI_EXIT_OK) {
        (void)fprintf(stderr, "skidproof: %s\n", r->err);
        if (c->out != NULL) {
            campaign_outdir_discard_run(c->out, e); /* a crashed worker's leftovers */
        }
    }
    c->status = cli_worse_exit(c->status, r->status);
    if (c->out != NULL) {
        c->status = cli_worse_exit(c->status, campaign_outdir_record(c->out, c->e, c->n));
    }
}

static void on_killed(size_t job, void *ctx)
{
    campaign_t *c = ctx;
    c->e[job].state = CAMPAIGN_INTERRUPTED;
    if (c->out != NULL) {
        campaign_outdir_discard_run(c->out, &c->e[job]);
    }
}

static int print_tables(const campaign_entry_t *e, size_t n)
{
    if (campaign_print_table(stdout, e, n) != 0 || fputc('\n', stdout) == EOF
        || campaign_print_comparison(stdout, e, n) != 0 || fflush(stdout) != 0) {
        (void)fprintf(stderr, "skidproof: stdout: write error\n");
        return CLI_EXIT_OUTPUT;
    }
    return CLI_EXIT_OK;
}

/* Every pending run through the pool. Returns the signal that stopped
 * the campaign, 0 if none did. */
static int run_pending(campaign_t *c)
{
    static size_t jobs[SCENARIO_LIST_MAX];
    size_t n_jobs = 0;
    for (size_t i = 0; i < c->n; i++) {
        if (c->e[i].state == CAMPAIGN_PENDING) {
            jobs[n_jobs++] = i;
        }
    }
    campaign_progress_t progress;
    campaign_progress_init(&progress, stderr, c->opt->progress, n_jobs, c->n - n_jobs);
    campaign_pool_ops_t ops = {work, on_done, on_killed, c};
    int rc = n_jobs > 0 ? campaign_pool_run(jobs, n_jobs, c->opt->jobs, &ops, &progress) : 0;
    campaign_progress_finish(&progress);
    for (size_t i = 0; rc < 0 && i < c->n; i++) {
        if (c->e[i].state == CAMPAIGN_PENDING) {
            c->e[i].state = CAMPAIGN_DONE;
            c->e[i].result.status = CLI_EXIT_SIM;
            c->status = CLI_EXIT_SIM;
        }
    }
    return rc > 0 ? rc : 0;
}

static int interrupted(campaign_t *c, int sig)
{
    size_t complete = 0;
    for (size_t i = 0; i < c->n; i++) {
        complete += c->e[i].state == CAMPAIGN_DONE || c->e[i].state == CAMPAIGN_SKIPPED;
    }
    if (c->out != NULL) {
        (void)campaign_outdir_record(c->out, c->e, c->n);
    }
    (void)fprintf(stderr, "skidproof: campaign stopped by %s: %zu of %zu runs complete%s%s%s\n",
                  sig == SIGINT ? "SIGINT" : "SIGTERM", complete, c->n,
                  c->out != NULL ? " (manifest " : "", c->out != NULL ? c->out->dir : "",
                  c->out != NULL ? "/" MANIFEST_NAME ")" : "");
    return 128 + sig;
}

static int run_campaign(campaign_entry_t *e, const scenario_list_t *list, const options_t *opt)
{
    static campaign_outdir_t out;
    campaign_t c = {e, list->count, opt, NULL, CLI_EXIT_OK};
    c.status = load_all(e, list, opt->out_dir != NULL);
    if (c.status != CLI_EXIT_OK) {
        return c.status;
    }
    if (opt->out_dir != NULL) {
        c.out = &out;
        c.status = campaign_outdir_open(&out, opt->out_dir, e, c.n, opt->resume,
                                        opt->progress == PROGRESS_QUIET);
        if (c.status != CLI_EXIT_OK) {
            campaign_outdir_close(&out);
            return c.status;
        }
    }
    int sig = run_pending(&c);
    if (sig != 0) {
        c.status = interrupted(&c, sig);
    } else {
        if (c.out != NULL) {
            c.status = cli_worse_exit(c.status, campaign_outdir_reload(c.out, e, c.n));
        }
        c.status = cli_worse_exit(c.status, print_tables(e, c.n));
        if (c.out != NULL) {
            c.status = cli_worse_exit(c.status, campaign_outdir_write_csv(c.out, e, c.n));
        }
    }
    if (c.out != NULL) {
        campaign_outdir_close(c.out);
    }
    return c.status;
}

int cli_cmd_campaign(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            cli_print_help();
            return CLI_EXIT_OK;
        }
    }
    scenario_list_t list = {0};
    options_t opt = {NULL, cli_default_jobs(), PROGRESS_AUTO, 0};
    int status = parse_args(argc, argv, &list, &opt);
    if (status != CLI_EXIT_OK) {
        scenario_list_free(&list);
        return status;
    }
    campaign_entry_t *e = calloc(list.count, sizeof *e);
    if (e == NULL) {
        (void)fprintf(stderr, "skidproof: out of memory\n");
        scenario_list_free(&list);
        return CLI_EXIT_SIM;
    }
    status = run_campaign(e, &list, &opt);
    free(e);
    scenario_list_free(&list);
    return status;
}
