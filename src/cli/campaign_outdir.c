/* campaign_outdir.c -- see campaign_outdir.h. */
#include "campaign_outdir.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "out_file.h"
#include "out_guard.h"
#include "summary_read.h"

#define CAMPAIGN_CSV "campaign.csv"

static int report(int status, const char *msg)
{
    (void)fprintf(stderr, "skidproof: %s\n", msg);
    return status;
}

/* DIR/<scenario>/<file> into buf. 0 ok, -1 too long. */
static int run_file(char *buf, size_t len, const char *dir, const char *name, const char *file)
{
    char sub[OUT_PATH_MAX];
    return out_path_join(sub, sizeof sub, dir, name) != 0 ? -1
                                                          : out_path_join(buf, len, sub, file);
}

static int is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* Temporaries in DIR and in the folders of this campaign's scenarios. A
 * folder left empty was created by a run killed before its commit. */
static int sweep(const campaign_outdir_t *o, const campaign_entry_t *e, size_t n)
{
    char err[RUN_ERR_MAX];
    size_t removed = 0;
    size_t left = 0;
    if (out_sweep_temporaries(o->dir, &removed, &left, err, sizeof err) != 0) {
        return report(CLI_EXIT_OUTPUT, err);
    }
    for (size_t i = 0; i < n; i++) {
        char sub[OUT_PATH_MAX];
        size_t before = removed;
        if (out_path_join(sub, sizeof sub, o->dir, e[i].file.name) != 0) {
            continue; /* reported when the run tries to write there */
        }
        if (out_sweep_temporaries(sub, &removed, &left, err, sizeof err) != 0) {
            return report(CLI_EXIT_OUTPUT, err);
        }
        if (removed > before && left == 0) {
            (void)rmdir(sub);
        }
    }
    if (removed > 0 && !o->quiet) {
        (void)fprintf(stderr,
                      "skidproof: %s: removed %zu stale temporary file%s of an interrupted "
                      "campaign\n",
                      o->dir, removed, removed == 1 ? "" : "s");
    }
    return CLI_EXIT_OK;
}

/* The old manifest's row says e is complete and its files still are. */
static int resumable(const campaign_outdir_t *o, const manifest_t *old, campaign_entry_t *e)
{
    const manifest_row_t *row = manifest_find(old, e->file.name);
    if (row == NULL || row->status != MANIFEST_OK
        || strcmp(row->input_sha256, e->input_sha256) != 0
        || strcmp(row->files, RUN_ONE_FILES) != 0) {
        return 0;
    }
    char trace[OUT_PATH_MAX];
    char summary[OUT_PATH_MAX];
    char err[RUN_ERR_MAX];
    if (run_file(trace, sizeof trace, o->dir, e->file.name, RUN_ONE_TRACE) != 0
        || run_file(summary, sizeof summary, o->dir, e->file.name, RUN_ONE_SUMMARY) != 0
        || !is_file(trace) || !is_file(summary)) {
        return 0;
    }
    /* A summary that does not read back is rerun, not trusted. */
    return summary_json_read(summary, &e->result.summary, err, sizeof err) == 0;
}

static int mark_resumable(campaign_outdir_t *o, campaign_entry_t *e, size_t n)
{
    char path[OUT_PATH_MAX];
    char err[RUN_ERR_MAX];
    if (out_path_join(path, sizeof path, o->dir, MANIFEST_NAME) != 0) {
        return report(CLI_EXIT_OUTPUT, "manifest path too long");
    }
    /* The old rows are read into the scratch manifest, which open
     * rewrites next from the entries' states. */
    int rc = manifest_read(path, &o->manifest, err, sizeof err);
    if (rc < 0) {
        return report(CLI_EXIT_USAGE, err);
    }
    for (size_t i = 0; rc == 0 && i < n; i++) {
        if (resumable(o, &o->manifest, &e[i])) {
            e[i].state = CAMPAIGN_SKIPPED;
            e[i].result.status = CLI_EXIT_OK;
        }
    }
    return CLI_EXIT_OK;
}

int campaign_outdir_open(campaign_outdir_t *o, const char *dir, campaign_entry_t *e, size_t n,
                         int resume, int quiet)
{
    char err[RUN_ERR_MAX];
    o->dir = dir;
    o->lock_fd = -1;
    o->quiet = quiet;
    if (out_dir_make(dir, err, sizeof err) != 0) {
        return report(CLI_EXIT_OUTPUT, err);
    }
    if (out_dir_lock(dir, &o->lock_fd, err, sizeof err) != 0) {
        return report(CLI_EXIT_OUTPUT, err);
    }
    int status = sweep(o, e, n);
    char csv[OUT_PATH_MAX];
    if (status == CLI_EXIT_OK && out_path_join(csv, sizeof csv, dir, CAMPAIGN_CSV) == 0
        && unlink(csv) != 0 && errno != ENOENT) {
        cli_set_msg(err, sizeof err, "%s: cannot remove: %s", csv, strerror(errno));
        status = report(CLI_EXIT_OUTPUT, err);
    }
    if (status == CLI_EXIT_OK && resume) {
        status = mark_resumable(o, e, n);
    }
    return status == CLI_EXIT_OK ? campaign_outdir_record(o, e, n) : status;
}

int campaign_outdir_record(campaign_outdir_t *o, const campaign_entry_t *e, size_t n)
{
    manifest_t *m = &o->manifest;
    m->count = 0;
    for (size_t i = 0; i < n; i++) {
        if (e[i].state == CAMPAIGN_PENDING) {
            continue;
        }
        manifest_row_t *row = &m->rows[m->count++];
        memcpy(row->name, e[i].file.name, sizeof row->name);
        memcpy(row->input_sha256, e[i].input_sha256, sizeof row->input_sha256);
        int ok = e[i].state != CAMPAIGN_INTERRUPTED && e[i].result.status == CLI_EXIT_OK;
        row->status = e[i].state == CAMPAIGN_INTERRUPTED ? MANIFEST_INTERRUPTED
                      : ok                               ? MANIFEST_OK
                                                         : MANIFEST_FAILED;
        (void)snprintf(row->files, sizeof row->files, "%s", ok ? RUN_ONE_FILES : "");
    }
    char err[RUN_ERR_MAX];
    if (manifest_write(o->dir, m, err, sizeof err) != 0) {
        return report(CLI_EXIT_OUTPUT, err);
    }
    return CLI_EXIT_OK;
}

void campaign_outdir_discard_run(const campaign_outdir_t *o, const campaign_entry_t *e)
{
    char sub[OUT_PATH_MAX];
    char err[RUN_ERR_MAX];
    size_t removed = 0;
    size_t left = 0;
    if (out_path_join(sub, sizeof sub, o->dir, e->file.name) != 0) {
        return;
    }
    if (out_sweep_temporaries(sub, &removed, &left, err, sizeof err) != 0) {
        (void)report(CLI_EXIT_OUTPUT, err);
        return;
    }
    if (left == 0) {
        (void)rmdir(sub);
    }
}

int campaign_outdir_reload(const campaign_outdir_t *o, campaign_entry_t *e, size_t n)
{
    int status = CLI_EXIT_OK;
    for (size_t i = 0; i < n; i++) {
        if (e[i].state == CAMPAIGN_PENDING || e[i].state == CAMPAIGN_INTERRUPTED
            || e[i].result.status != CLI_EXIT_OK) {
            continue;
        }
        char path[OUT_PATH_MAX];
        run_result_t *r = &e[i].result;
        if (run_file(path, sizeof path, o->dir, e[i].file.name, RUN_ONE_SUMMARY) != 0) {
            cli_set_msg(r->err, sizeof r->err, "%s/%s: path too long", o->dir, e[i].file.name);
        } else if (summary_json_read(path, &r->summary, r->err, sizeof r->err) == 0) {
            continue;
        }
        r->status = CLI_EXIT_OUTPUT;
        status = report(CLI_EXIT_OUTPUT, r->err);
    }
    return status;
}

int campaign_outdir_write_csv(const campaign_outdir_t *o, const campaign_entry_t *e, size_t n)
{
    char err[RUN_ERR_MAX];
    out_set_t set;
    out_set_init(&set);
    FILE *fp = out_set_open(&set, o->dir, CAMPAIGN_CSV, err, sizeof err);
    if (fp != NULL) {
        /* A failed write leaves the stream's error flag set, and
         * out_set_commit reports it as "campaign.csv: write error". */
        (void)campaign_write_csv(fp, e, n);
    }
    if (fp == NULL || out_set_commit(&set, err, sizeof err) != 0) {
        return report(CLI_EXIT_OUTPUT, err);
    }
    return CLI_EXIT_OK;
}

void campaign_outdir_close(campaign_outdir_t *o)
{
    out_dir_unlock(o->lock_fd);
    o->lock_fd = -1;
}
