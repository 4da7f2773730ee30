/*
 * campaign_pool.h -- run a campaign's scenarios in worker processes, at
 * most N at a time.
 *
 * Processes, not threads: the simulator keeps per-run state and was
 * written single-threaded, and a worker that crashes takes only its own
 * run with it. Each worker runs one job and sends its run_result_t back
 * through a pipe; the campaign process receives results in completion
 * order and leaves the ordering of the tables to its caller.
 *
 * SIGINT and SIGTERM are blocked in the workers (they inherit the mask),
 * so a terminal's Ctrl-C, which reaches the whole process group, is seen
 * by the campaign process alone: it starts no further job, kills the
 * running workers (SIGKILL: a run has nothing worth saving half-way) and
 * reports them through on_killed so that their temporaries are removed.
 */
#ifndef SKIDPROOF_CAMPAIGN_POOL_H
#define SKIDPROOF_CAMPAIGN_POOL_H

#include <stddef.h>

#include "campaign_progress.h"
#include "run_one.h"

#define CAMPAIGN_POOL_MAX_WORKERS 256

typedef struct campaign_pool_ops {
    /* In a worker process: run job, fill *r. */
    void (*work)(size_t job, void *ctx, run_result_t *r);
    /* In the campaign process, in completion order. */
    void (*on_done)(size_t job, const run_result_t *r, void *ctx);
    /* In the campaign process: job was running when the campaign stopped. */
    void (*on_killed)(size_t job, void *ctx);
    void *ctx;
} campaign_pool_ops_t;

/* Run jobs[0..n) with at most workers processes (the caller checks
 * 1 <= workers <= CAMPAIGN_POOL_MAX_WORKERS). A worker that dies without a result (a crash) is reported to
 * on_done as a simulation failure. Returns 0 once every job has run, the
 * signal number (SIGINT, SIGTERM) that stopped the campaign, or -1 when no
 * worker could be started (message on stderr). */
int campaign_pool_run(const size_t *jobs, size_t n, unsigned workers,
                      const campaign_pool_ops_t *ops, campaign_progress_t *progress);

#endif /* SKIDPROOF_CAMPAIGN_POOL_H */
