/*
 * campaign_progress.h -- the campaign's progress line on stderr:
 *   campaign: 12/26 done, 0 failed, 8.3 runs/s, ETA 2 s
 * On a terminal it is redrawn in place (carriage return) and ended with a
 * newline when the campaign ends; on anything else (--progress into a
 * log) one line is written per finished run.
 */
#ifndef SKIDPROOF_CAMPAIGN_PROGRESS_H
#define SKIDPROOF_CAMPAIGN_PROGRESS_H

#include <stddef.h>
#include <stdio.h>

typedef enum progress_mode {
    PROGRESS_AUTO,   /* shown when stderr is a terminal */
    PROGRESS_FORCED, /* --progress */
    PROGRESS_QUIET   /* --quiet */
} progress_mode_t;

typedef struct campaign_progress {
    FILE *fp;
    const char *label; /* the line's first word: "campaign" unless the caller sets it */
    int shown;        /* 0: every call is a no-op */
    int tty;          /* redraw in place */
    size_t total;     /* runs to do (skipped ones excluded) */
    size_t skipped;   /* runs --resume found complete */
    size_t done;
    size_t failed;
    double start_s;   /* monotonic clock */
    double drawn_s;   /* last redraw */
} campaign_progress_t;

/* Monotonic time in s (CLOCK_MONOTONIC). */
double campaign_clock_s(void);

void campaign_progress_init(campaign_progress_t *p, FILE *fp, progress_mode_t mode,
                            size_t total, size_t skipped);

/* A run finished (failed: its status was not ok): count and show it. */
void campaign_progress_run_done(campaign_progress_t *p, int failed);

/* Redraw on a terminal when the last redraw is older than 0.5 s, so that
 * runs/s and the ETA move while long runs are going. */
void campaign_progress_tick(campaign_progress_t *p);

/* End the line on a terminal. */
void campaign_progress_finish(campaign_progress_t *p);

/* 1 when ticks are useful (a terminal line is shown). */
int campaign_progress_wants_ticks(const campaign_progress_t *p);

#endif /* SKIDPROOF_CAMPAIGN_PROGRESS_H */
