/* mc_spec.c -- see mc_spec.h. */
#include "mc_spec.h"

#include <string.h>

#include "ini_rewrite.h"

int mc_spec_load(const char *path, mc_spec_t *spec, char *err, size_t err_len)
{
    spec->path = path;
    dispersion_init(&spec->disp, scenario_keys, scenario_key_count);
    const ini_delegate_t extra = {DISPERSION_SECTION, dispersion_set, &spec->disp};
    if (scenario_file_load_ext(path, &spec->base, &extra, 1, &spec->seen, err, err_len) != 0) {
        return -1;
    }
    if (spec->disp.count == 0) {
        (void)snprintf(err, err_len, "%s: [%s]: no dispersed keys (section.key = "
                       "distribution(...) lines): nothing to sample", path, DISPERSION_SECTION);
        return -1;
    }
    if (spec->base.external.enabled) {
        ini_key_error(err, err_len, path, &spec->seen, "scenario", "abs_unit",
                      "external is not supported by mc: one external unit serves one run at "
                      "a time, and the samples run in parallel");
        return -1;
    }
    return 0;
}

int mc_spec_sample(const mc_spec_t *spec, const double *values, scenario_file_t *out, char *err,
                   size_t err_len)
{
    *out = spec->base;
    char msg[512];
    if (dispersion_apply(&spec->disp, values, out, msg, sizeof msg) != 0) {
        (void)snprintf(err, err_len, "%s: %s", spec->path, msg);
        return -1;
    }
    return scenario_file_check(spec->path, &spec->seen, out, err, err_len);
}

int mc_spec_write_values(const mc_spec_t *spec, const double *values, const char *drop,
                         const char *suffix, const char *note, FILE *out, char *err,
                         size_t err_len)
{
    ini_subst_t subs[DISPERSION_MAX + 1];
    char text[DISPERSION_MAX][64];
    char name[SCENARIO_NAME_MAX];
    size_t n = 0;
    for (size_t i = 0; i < spec->disp.count; i++) {
        const dispersion_entry_t *e = &spec->disp.e[i];
        /* a value inside the key's range: %.17g or a whole number within
         * +-1e9 always fits */
        (void)dispersion_format(e, values[i], text[i], sizeof text[i]);
        subs[n++] = (ini_subst_t){e->section, e->key, text[i]};
    }
    int len = snprintf(name, sizeof name, "%s%s", spec->base.name, suffix);
    if ((size_t)len < sizeof name) { /* else the base name is kept */
        subs[n++] = (ini_subst_t){"scenario", "name", name};
    }
    return ini_rewrite(spec->path, out, drop, subs, n, note, err, err_len);
}

int mc_spec_write_sample(const mc_spec_t *spec, const double *values, size_t k, uint32_t seed,
                         FILE *out, char *err, size_t err_len)
{
    char suffix[32];
    char note[96];
    (void)snprintf(suffix, sizeof suffix, "_sample_%zu", k);
    (void)snprintf(note, sizeof note, "skidproof mc: sample %zu, seed %u", k, (unsigned)seed);
    return mc_spec_write_values(spec, values, DISPERSION_SECTION, suffix, note, out, err,
                                err_len);
}
