/* run_one.c -- see run_one.h. */
#include "run_one.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "hil_client.h"
#include "out_file.h"
#include "summary_json.h"
#include "trace_csv.h"

static int sim_failed(run_result_t *r, int rc, const char *name, const char *msg)
{
    cli_set_msg(r->err, sizeof r->err, "%s: simulation failed (code %d): %s", name, rc, msg);
    r->status = CLI_EXIT_SIM;
    return r->status;
}

/* sim_run with the scenario's unit: linked, or external (abs_unit =
 * external) through a connection that lives for this run only. */
static hil_client_t client; /* one run at a time per process; its real-time record */

static int run_sim(const scenario_file_t *f, sim_trace_fn on_row, void *ctx, sim_summary_t *out,
                   char *msg, size_t len)
{
    client.rt.on = 0;
    if (!f->external.enabled) {
        return sim_run(&f->sc, on_row, ctx, out, msg, len);
    }
    sim_unit_ops_t ops;
    char why[RUN_ERR_MAX];
    memset(out, 0, sizeof *out);
    if (hil_client_open(&client, &f->external, f->sc.sim.control_period_s, &ops, why,
                        sizeof why) != 0) {
        cli_set_msg(msg, len, "external unit: %s", why);
        return SIM_ERR_UNIT;
    }
    int rc = sim_run_with_unit(&f->sc, &ops, on_row, ctx, out, msg, len);
    hil_client_close(&client);
    return rc;
}

/* Drop the temporaries, and the run's directory if this run created it
 * (rmdir only removes it while empty). */
static void discard(out_set_t *set, const char *out_dir, int created_dir)
{
    out_set_abort(set);
    if (created_dir) {
        (void)rmdir(out_dir);
    }
}

static int output_failed(run_result_t *r, out_set_t *set, const char *out_dir, int created_dir,
                         const char *msg)
{
    discard(set, out_dir, created_dir);
    cli_set_msg(r->err, sizeof r->err, "%s", msg);
    r->status = CLI_EXIT_OUTPUT;
    return r->status;
}

int run_one(const scenario_file_t *f, const char *source_path, const char *out_dir,
            run_result_t *r)
{
    char msg[RUN_ERR_MAX];
    memset(r, 0, sizeof *r);
    r->rt = &client.rt;
    if (out_dir == NULL) {
        int rc = run_sim(f, NULL, NULL, &r->summary, msg, sizeof msg);
        return rc != SIM_OK ? sim_failed(r, rc, f->name, msg) : CLI_EXIT_OK;
    }
    out_set_t set;
    out_set_init(&set);
    struct stat st;
    int created_dir = stat(out_dir, &st) != 0;
    if (out_dir_make(out_dir, msg, sizeof msg) != 0) {
        return output_failed(r, &set, out_dir, 0, msg);
    }
    FILE *trace = out_set_open(&set, out_dir, RUN_ONE_TRACE, msg, sizeof msg);
    if (trace == NULL) {
        return output_failed(r, &set, out_dir, created_dir, msg);
    }
    if (trace_csv_header(trace) != 0) {
        return output_failed(r, &set, out_dir, created_dir, "trace.csv: write error");
    }
    int rc = run_sim(f, trace_csv_on_row, trace, &r->summary, msg, sizeof msg);
    if (rc == SIM_ERR_TRACE) {
        char where[RUN_ERR_MAX];
        cli_set_msg(where, sizeof where, "%s/trace.csv: write error", out_dir);
        return output_failed(r, &set, out_dir, created_dir, where);
    }
    if (rc != SIM_OK) {
        discard(&set, out_dir, created_dir);
        return sim_failed(r, rc, f->name, msg);
    }
    FILE *summary = out_set_open(&set, out_dir, RUN_ONE_SUMMARY, msg, sizeof msg);
    if (summary == NULL) {
        return output_failed(r, &set, out_dir, created_dir, msg);
    }
    if (summary_json_write_rt(summary, f, source_path, &r->summary, r->rt) != 0) {
        char where[RUN_ERR_MAX];
        cli_set_msg(where, sizeof where, "%s/summary.json: write error", out_dir);
        return output_failed(r, &set, out_dir, created_dir, where);
    }
    if (out_set_commit(&set, msg, sizeof msg) != 0) {
        return output_failed(r, &set, out_dir, created_dir, msg);
    }
    r->status = CLI_EXIT_OK;
    return CLI_EXIT_OK;
}
