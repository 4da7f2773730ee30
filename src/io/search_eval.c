/* search_eval.c -- see search_eval.h. */
#include "search_eval.h"

#include <math.h>
#include <string.h>

void search_eval_fill(search_eval_t *e, const search_spec_t *spec, size_t start,
                      search_phase_t phase, const double *x, mc_sample_status_t status,
                      const sim_summary_t *s)
{
    memset(e, 0, sizeof *e);
    e->start = start;
    e->phase = phase;
    memcpy(e->x, x, spec->box.disp.count * sizeof x[0]);
    e->status = status;
    e->objective = search_objective_value(spec, status, s, &e->cost);
    e->stop_distance_m = NAN;
    e->locked_wheel_time_s = NAN;
    e->touchdown_time_s = NAN;
    if (status == MC_SAMPLE_OK) {
        e->stopped = s->stopped;
        e->stop_distance_m = s->stop_distance_m;
        e->locked_wheel_time_s = s->locked_wheel_time_s;
        e->touchdown_time_s = s->touchdown_time_s;
    }
}

int search_eval_worse(const search_eval_t *a, const search_eval_t *b)
{
    return a->cost < b->cost;
}

int search_evals_csv_header(FILE *fp, const search_spec_t *spec)
{
    const dispersion_t *d = &spec->box.disp;
    (void)fputs("eval,start,phase", fp);
    for (size_t i = 0; i < d->count; i++) {
        (void)fprintf(fp, ",%s.%s", d->e[i].section, d->e[i].key);
    }
    (void)fputs(",status,objective,stopped,stop_distance_m,locked_wheel_time_s,"
                "touchdown_time_s\n", fp);
    return ferror(fp) ? -1 : 0;
}

/* ",v" with 17 digits; "," alone for a value that is not finite. */
static void num(FILE *fp, double v)
{
    (void)fputc(',', fp);
    if (isfinite(v)) {
        (void)fprintf(fp, "%.17g", v);
    }
}

int search_evals_csv_row(FILE *fp, const search_spec_t *spec, size_t index,
                         const search_eval_t *e)
{
    (void)fprintf(fp, "%zu,%zu,%s", index, e->start,
                  e->phase == SEARCH_PHASE_LOCAL ? "local" : "global");
    for (size_t i = 0; i < spec->box.disp.count; i++) {
        num(fp, e->x[i]);
    }
    (void)fprintf(fp, ",%s", mc_sample_status_text(e->status));
    num(fp, e->objective);
    if (e->status == MC_SAMPLE_OK) {
        (void)fprintf(fp, ",%d", e->stopped);
    } else {
        (void)fputc(',', fp);
    }
    num(fp, e->stop_distance_m);
    num(fp, e->locked_wheel_time_s);
    num(fp, e->touchdown_time_s);
    (void)fputc('\n', fp);
    return ferror(fp) ? -1 : 0;
}
