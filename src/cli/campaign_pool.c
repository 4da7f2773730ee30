/* campaign_pool.c -- see campaign_pool.h. */
#include "campaign_pool.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli.h"

/* The signal that asked the campaign to stop, 0 while none did. */
static volatile sig_atomic_t g_stop_signal = 0;

static void on_stop_signal(int sig)
{
    g_stop_signal = sig;
}

typedef struct slot {
    pid_t pid;        /* 0: free */
    int fd;           /* read end of the worker's result pipe */
    size_t job;
    size_t got;       /* bytes of result received */
    run_result_t result;
} slot_t;

typedef struct pool {
    slot_t slots[CAMPAIGN_POOL_MAX_WORKERS];
    unsigned workers;
    unsigned active;
    const campaign_pool_ops_t *ops;
    campaign_progress_t *progress;
    sigset_t wait_mask; /* the mask while waiting: stop signals deliverable */
} pool_t;

/* SIGINT and SIGTERM are blocked wherever the pool reads, writes or
 * waits (outside pselect, and in the workers), so no call below sees
 * EINTR. */
static int write_all(int fd, const void *buf, size_t len)
{
    const char *p = buf;
    ssize_t n = 1;
    while (len > 0 && n > 0) {
        n = write(fd, p, len);
        p += n > 0 ? n : 0;
        len -= n > 0 ? (size_t)n : 0;
    }
    return len == 0 ? 0 : -1;
}

/* The worker: never returns. exit() rather than _exit() so that a
 * coverage build writes its counters; stdio was flushed before the fork,
 * so nothing buffered is written twice. */
static void worker_main(pool_t *pool, unsigned self, int wfd)
{
    for (unsigned k = 0; k < pool->workers; k++) {
        if (k != self && pool->slots[k].pid != 0) {
            (void)close(pool->slots[k].fd);
        }
    }
    (void)signal(SIGINT, SIG_DFL);
    (void)signal(SIGTERM, SIG_DFL);
    static run_result_t r;
    pool->ops->work(pool->slots[self].job, pool->ops->ctx, &r);
    int rc = write_all(wfd, &r, sizeof r);
    (void)close(wfd);
    exit(-rc); /* 1 when the result could not be sent */
}

/* Start job in a free slot (the caller keeps active < workers). */
static int spawn(pool_t *pool, size_t job)
{
    unsigned k = 0;
    while (pool->slots[k].pid != 0) {
        k++;
    }
    slot_t *s = &pool->slots[k];
    s->job = job;
    s->got = 0;
    int fds[2] = {-1, -1};
    pid_t pid = -1;
    if (pipe(fds) == 0) {
        (void)fflush(NULL);
        pid = fork();
    }
    if (pid < 0) {
        (void)fprintf(stderr, "skidproof: cannot start a worker: %s\n", strerror(errno));
        (void)close(fds[0]);
        (void)close(fds[1]);
        return -1;
    }
    if (pid == 0) {
        (void)close(fds[0]);
        worker_main(pool, k, fds[1]);
    }
    (void)close(fds[1]);
    s->pid = pid;
    s->fd = fds[0];
    pool->active++;
    return 0;
}

/* Read what the worker of s sent; 0 at the end of its pipe. Past a full
 * result only the end is expected: read into a sink so that a
 * misbehaving worker cannot overflow the slot. */
static ssize_t read_some(slot_t *s)
{
    char sink[64];
    size_t room = sizeof s->result - s->got;
    ssize_t n = room > 0 ? read(s->fd, (char *)&s->result + s->got, room)
                         : read(s->fd, sink, sizeof sink);
    s->got += n > 0 && room > 0 ? (size_t)n : 0;
    return n;
}

/* Read the rest of s's result until its pipe ends, reap the worker and
 * report the job. */
static void finish(pool_t *pool, slot_t *s)
{
    while (read_some(s) > 0) {
    }
    (void)close(s->fd);
    int wstatus = 0;
    (void)waitpid(s->pid, &wstatus, 0);
    s->pid = 0;
    pool->active--;
    /* A whole result means the run's outputs were committed, even if the
     * worker was killed on its way out. */
    int complete = s->got == sizeof s->result;
    if (!complete && g_stop_signal != 0) {
        pool->ops->on_killed(s->job, pool->ops->ctx);
        return;
    }
    if (!complete) {
        memset(&s->result, 0, sizeof s->result);
        s->result.status = CLI_EXIT_SIM;
        cli_set_msg(s->result.err, sizeof s->result.err,
                    "worker process of job %zu ended without a result (wait status 0x%x)",
                    s->job, (unsigned)wstatus);
    }
    pool->ops->on_done(s->job, &s->result, pool->ops->ctx);
    campaign_progress_run_done(pool->progress, s->result.status != CLI_EXIT_OK);
}

/* Read what the ready workers sent. */
static void collect(pool_t *pool, const fd_set *ready)
{
    for (unsigned k = 0; k < pool->workers; k++) {
        slot_t *s = &pool->slots[k];
        if (s->pid != 0 && FD_ISSET(s->fd, ready) && read_some(s) <= 0) {
            finish(pool, s);
        }
    }
}

/* Wait for results (or a stop signal, or a progress tick). */
static void wait_some(pool_t *pool)
{
    fd_set ready;
    FD_ZERO(&ready);
    int max_fd = -1;
    for (unsigned k = 0; k < pool->workers; k++) {
        if (pool->slots[k].pid != 0) {
            FD_SET(pool->slots[k].fd, &ready);
            max_fd = pool->slots[k].fd > max_fd ? pool->slots[k].fd : max_fd;
        }
    }
    struct timespec tick = {0, 250000000L};
    const struct timespec *timeout = campaign_progress_wants_ticks(pool->progress) ? &tick : NULL;
    int n = pselect(max_fd + 1, &ready, NULL, NULL, timeout, &pool->wait_mask);
    if (n > 0) {
        collect(pool, &ready);
    }
    campaign_progress_tick(pool->progress);
}

static void kill_all(pool_t *pool)
{
    for (unsigned k = 0; k < pool->workers; k++) {
        if (pool->slots[k].pid != 0) {
            (void)kill(pool->slots[k].pid, SIGKILL);
        }
    }
    /* finish() still takes a result a worker sent just before the kill. */
    for (unsigned k = 0; k < pool->workers; k++) {
        if (pool->slots[k].pid != 0) {
            finish(pool, &pool->slots[k]);
        }
    }
}

int campaign_pool_run(const size_t *jobs, size_t n, unsigned workers,
                      const campaign_pool_ops_t *ops, campaign_progress_t *progress)
{
    static pool_t pool;
    memset(&pool, 0, sizeof pool);
    pool.workers = workers;
    pool.ops = ops;
    pool.progress = progress;
    g_stop_signal = 0;

    struct sigaction act;
    struct sigaction old_int;
    struct sigaction old_term;
    memset(&act, 0, sizeof act);
    act.sa_handler = on_stop_signal;
    (void)sigemptyset(&act.sa_mask);
    sigset_t stop_set;
    sigset_t old_mask;
    (void)sigemptyset(&stop_set);
    (void)sigaddset(&stop_set, SIGINT);
    (void)sigaddset(&stop_set, SIGTERM);
    /* Blocked except inside pselect: a signal between the check of
     * g_stop_signal and the wait cannot be lost. */
    (void)sigprocmask(SIG_BLOCK, &stop_set, &old_mask);
    (void)sigaction(SIGINT, &act, &old_int);
    (void)sigaction(SIGTERM, &act, &old_term);
    pool.wait_mask = old_mask;
    (void)sigdelset(&pool.wait_mask, SIGINT);
    (void)sigdelset(&pool.wait_mask, SIGTERM);

    int rc = 0;
    size_t next = 0;
    while (g_stop_signal == 0 && (next < n || pool.active > 0)) {
        while (g_stop_signal == 0 && pool.active < pool.workers && next < n) {
            if (spawn(&pool, jobs[next]) != 0) {
                break;
            }
            next++;
        }
        if (pool.active == 0) {
            rc = -1; /* nothing running and nothing could start */
            break;
        }
        wait_some(&pool);
    }
    if (g_stop_signal != 0) {
        kill_all(&pool);
        rc = g_stop_signal;
    }
    (void)sigaction(SIGINT, &old_int, NULL);
    (void)sigaction(SIGTERM, &old_term, NULL);
    (void)sigprocmask(SIG_SETMASK, &old_mask, NULL);
    return rc;
}
