/* mc_samples_csv.c -- see mc_samples_csv.h. */
#include "mc_samples_csv.h"

#include <math.h>

#include "sys_monitor.h"

int mc_samples_csv_header(FILE *fp, const dispersion_t *d)
{
    int rc = fputs("sample", fp) < 0;
    for (size_t i = 0; i < d->count; i++) {
        rc |= fprintf(fp, ",%s.%s", d->e[i].section, d->e[i].key) < 0;
    }
    rc |= fputs(",status,stopped,wheels_locked", fp) < 0;
    for (size_t m = 0; m < mc_metric_count; m++) {
        rc |= fprintf(fp, ",%s", mc_metrics[m].name) < 0;
    }
    rc |= fputs(",violations\n", fp) < 0;
    return rc ? -1 : 0;
}

static int num(FILE *fp, double v)
{
    if (fputc(',', fp) == EOF) {
        return -1;
    }
    return isfinite(v) && fprintf(fp, "%.17g", v) < 0 ? -1 : 0;
}

int mc_samples_csv_row(FILE *fp, const dispersion_t *d, size_t k, const double *values,
                       mc_sample_status_t status, const sim_summary_t *s)
{
    int rc = fprintf(fp, "%zu", k) < 0;
    for (size_t i = 0; i < d->count; i++) {
        rc |= num(fp, values[i]);
    }
    rc |= fprintf(fp, ",%s", mc_sample_status_text(status)) < 0;
    if (status != MC_SAMPLE_OK || s == NULL) {
        for (size_t m = 0; m < mc_metric_count + 3; m++) {
            rc |= fputc(',', fp) == EOF;
        }
        rc |= fputc('\n', fp) == EOF;
        return rc ? -1 : 0;
    }
    rc |= fprintf(fp, ",%d,%d", s->stopped, s->wheels_locked) < 0;
    for (size_t m = 0; m < mc_metric_count; m++) {
        rc |= num(fp, mc_metrics[m].get(s));
    }
    rc |= fputc(',', fp) == EOF;
    const char *sep = "";
    for (int b = 0; sys_monitor_id(b) != NULL; b++) {
        if (s->violations & (1u << b)) {
            rc |= fprintf(fp, "%s%s", sep, sys_monitor_id(b)) < 0;
            sep = " ";
        }
    }
    rc |= fputc('\n', fp) == EOF;
    return rc ? -1 : 0;
}
