/* campaign_progress.c -- see campaign_progress.h. */
#include "campaign_progress.h"

#include <time.h>
#include <unistd.h>

#define PROGRESS_REDRAW_S 0.5

double campaign_clock_s(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0) {
        return 0.0;
    }
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

void campaign_progress_init(campaign_progress_t *p, FILE *fp, progress_mode_t mode,
                            size_t total, size_t skipped)
{
    p->fp = fp;
    p->label = "campaign";
    p->tty = isatty(fileno(fp));
    p->shown = mode == PROGRESS_FORCED || (mode == PROGRESS_AUTO && p->tty);
    p->total = total;
    p->skipped = skipped;
    p->done = 0;
    p->failed = 0;
    p->start_s = campaign_clock_s();
    p->drawn_s = p->start_s;
}

static void draw(campaign_progress_t *p)
{
    double now_s = campaign_clock_s();
    double elapsed_s = now_s - p->start_s;
    double rate_per_s = elapsed_s > 0.0 ? (double)p->done / elapsed_s : 0.0;
    char skipped[48] = "";
    if (p->skipped > 0) {
        (void)snprintf(skipped, sizeof skipped, " (%zu skipped)", p->skipped);
    }
    char eta[32] = "ETA -";
    if (rate_per_s > 0.0) {
        (void)snprintf(eta, sizeof eta, "ETA %.0f s", (double)(p->total - p->done) / rate_per_s);
    }
    /* \033[K clears what a longer earlier line left on the terminal. */
    (void)fprintf(p->fp, "%s%s: %zu/%zu done%s, %zu failed, %.1f runs/s, %s%s",
                  p->tty ? "\r" : "", p->label, p->done, p->total, skipped, p->failed, rate_per_s, eta,
                  p->tty ? "\033[K" : "\n");
    (void)fflush(p->fp);
    p->drawn_s = now_s;
}

void campaign_progress_run_done(campaign_progress_t *p, int failed)
{
    p->done++;
    p->failed += failed != 0;
    if (p->shown) {
        draw(p);
    }
}

void campaign_progress_tick(campaign_progress_t *p)
{
    if (campaign_progress_wants_ticks(p) && campaign_clock_s() - p->drawn_s >= PROGRESS_REDRAW_S) {
        draw(p);
    }
}

void campaign_progress_finish(campaign_progress_t *p)
{
    if (p->shown && p->tty) {
        (void)fputc('\n', p->fp);
        (void)fflush(p->fp);
    }
}

int campaign_progress_wants_ticks(const campaign_progress_t *p)
{
    return p->shown && p->tty;
}
