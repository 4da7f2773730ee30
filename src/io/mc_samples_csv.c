/* mc_samples_csv.c -- see mc_samples_csv.h. */
#include "mc_samples_csv.h"

#include <math.h>

#include "sys_monitor.h"

/* Writes are checked once, through the stream's error flag (sticky). */
int mc_samples_csv_header(FILE *fp, const dispersion_t *d)
{
    (void)fputs("sample", fp);
    for (size_t i = 0; i < d->count; i++) {
        (void)fprintf(fp, ",%s.%s", d->e[i].section, d->e[i].key);
    }
    (void)fputs(",status,stopped,wheels_locked", fp);
    for (size_t m = 0; m < mc_metric_count; m++) {
        (void)fprintf(fp, ",%s", mc_metrics[m].name);
    }
    (void)fputs(",violations\n", fp);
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

int mc_samples_csv_row(FILE *fp, const dispersion_t *d, size_t k, const double *values,
                       mc_sample_status_t status, const sim_summary_t *s)
{
    (void)fprintf(fp, "%zu", k);
    for (size_t i = 0; i < d->count; i++) {
        num(fp, values[i]);
    }
    (void)fprintf(fp, ",%s", mc_sample_status_text(status));
    if (status != MC_SAMPLE_OK) {
        /* stopped, wheels_locked, the metrics, violations: all empty */
        for (size_t m = 0; m < mc_metric_count + 3; m++) {
            (void)fputc(',', fp);
        }
        (void)fputc('\n', fp);
        return ferror(fp) ? -1 : 0;
    }
    (void)fprintf(fp, ",%d,%d", s->stopped, s->wheels_locked);
    for (size_t m = 0; m < mc_metric_count; m++) {
        num(fp, mc_metrics[m].get(s));
    }
    (void)fputc(',', fp);
    const char *sep = "";
    for (int b = 0; sys_monitor_id(b) != NULL; b++) {
        if (s->violations & (1u << b)) {
            (void)fprintf(fp, "%s%s", sep, sys_monitor_id(b));
            sep = " ";
        }
    }
    (void)fputc('\n', fp);
    return ferror(fp) ? -1 : 0;
}
