/* mc_stats_json.c -- see mc_stats_json.h. */
#include "mc_stats_json.h"

#include <math.h>

#include "json_writer.h"

#define MC_SEED_DERIVATION                                                                   \
    "sample k: gsl mt19937 seeded with fmix32((seed * 0x9E3779B9 + k) mod 2^32), fmix32 = "  \
    "MurmurHash3's 32-bit finaliser; one draw per [dispersion] line in file order"

static void write_dispersion(json_writer_t *w, const dispersion_t *d)
{
    json_key_object_begin(w, "dispersion");
    for (size_t i = 0; i < d->count; i++) {
        char name[2 * INI_LOADER_NAME_MAX];
        char text[512];
        dispersion_name(&d->e[i], name, sizeof name);
        dispersion_describe(&d->e[i], text, sizeof text);
        json_key_string(w, name, text);
    }
    json_object_end(w);
}

static void write_metric(json_writer_t *w, mc_stats_t *st, size_t m)
{
    mc_metric_stats_t ms;
    mc_stats_metric(st, m, &ms);
    json_key_object_begin(w, mc_metrics[m].name);
    json_key_int(w, "n", (long)ms.n);
    json_key_double(w, "mean", ms.mean);
    json_key_double(w, "sd", ms.sd);
    json_key_double(w, "min", ms.min);
    json_key_double(w, "max", ms.max);
    for (size_t i = 0; i < MC_QUANTILE_COUNT; i++) {
        json_key_double(w, mc_quantile_names[i], ms.q[i].value);
    }
    for (size_t i = 0; i < MC_QUANTILE_COUNT; i++) {
        char key[16];
        (void)snprintf(key, sizeof key, "%s_ci", mc_quantile_names[i]);
        const mc_quantile_t *q = &ms.q[i];
        json_key_object_begin(w, key);
        json_key_double(w, "lo", q->ci_lo);
        json_key_double(w, "hi", q->ci_hi);
        json_key_int(w, "rank_lo", (long)q->rank_lo);
        json_key_int(w, "rank_hi", (long)q->rank_hi);
        json_key_double(w, "coverage", q->coverage);
        json_object_end(w);
    }
    json_object_end(w);
}

static void write_proportion(json_writer_t *w, const char *key, size_t count, size_t n)
{
    mc_proportion_t p;
    mc_proportion_estimate(count, n, MC_CONFIDENCE, &p);
    json_key_object_begin(w, key);
    json_key_int(w, "count", (long)p.count);
    json_key_int(w, "n", (long)p.n);
    json_key_double(w, "p", p.p);
    json_key_double(w, "ci_lo", p.ci_lo);
    json_key_double(w, "ci_hi", p.ci_hi);
    json_object_end(w);
}

static void write_probabilities(json_writer_t *w, const mc_stats_t *st)
{
    json_key_object_begin(w, "probabilities");
    json_key_string(w, "interval", "Clopper-Pearson");
    json_key_double(w, "runway_m", st->runway_m);
    if (!isnan(st->runway_m)) { /* a runway was given */
        write_proportion(w, "stop_beyond_runway", st->overrun, st->ok);
    }
    write_proportion(w, "not_stopped", st->not_stopped, st->ok);
    write_proportion(w, "wheel_lock", st->locked, st->ok);
    write_proportion(w, "violation", st->violated, st->ok);
    json_object_end(w);
}

int mc_stats_json_write(FILE *fp, mc_stats_t *st, const mc_run_info_t *info,
                        const dispersion_t *d)
{
    json_writer_t w;
    json_begin(&w, fp);
    json_key_string(&w, "spec", info->spec);
    json_key_int(&w, "samples", (long)info->samples);
    json_key_int(&w, "seed", (long)info->seed);
    json_key_string(&w, "generator", "gsl mt19937");
    json_key_string(&w, "seed_derivation", MC_SEED_DERIVATION);
    write_dispersion(&w, d);
    json_key_int(&w, "samples_ok", (long)st->ok);
    json_key_int(&w, "samples_invalid", (long)st->invalid);
    json_key_int(&w, "samples_sim_failed", (long)st->sim_failed);
    json_key_double(&w, "confidence", MC_CONFIDENCE);
    json_key_string(&w, "percentiles",
                    "exact, linear between order statistics (Hyndman-Fan 7, "
                    "gsl_stats_quantile_from_sorted_data); *_ci: distribution-free "
                    "order-statistic interval [x_(rank_lo), x_(rank_hi)], binomial coverage");
    json_key_object_begin(&w, "metrics");
    for (size_t m = 0; m < mc_metric_count; m++) {
        write_metric(&w, st, m);
    }
    json_object_end(&w);
    write_probabilities(&w, st);
    json_end(&w);
    return json_ok(&w) ? 0 : -1;
}
