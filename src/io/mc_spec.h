/*
 * mc_spec.h -- a Monte-Carlo spec file (`skidproof mc SPEC.ini`): a
 * scenario file, the base, plus a [dispersion] section (dispersion.h).
 * It is read by the scenario loader itself, so the base is checked as
 * `skidproof run` would check it and every message names file:line: key.
 */
#ifndef SKIDPROOF_MC_SPEC_H
#define SKIDPROOF_MC_SPEC_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "dispersion.h"
#include "ini_loader.h"
#include "scenario_ini.h"

typedef struct mc_spec {
    const char *path;
    scenario_file_t base; /* the scenario without the dispersion */
    dispersion_t disp;
    ini_seen_t seen;      /* what the file set, for the per-sample messages */
} mc_spec_t;

/* Load path. 0 ok; -1 with "path:line: [section] key: reason" in err: any
 * loader error, a [dispersion] line that is not a numeric key, a bound
 * outside the key's range, no [dispersion] lines, or abs_unit = external
 * (one external unit serves one run at a time; the samples run in
 * parallel). */
int mc_spec_load(const char *path, mc_spec_t *spec, char *err, size_t err_len);

/* The base with values[0..disp.count) in place, checked again for the
 * relations between keys. 0 ok; -1 (the sample is invalid) with the
 * loader's message in err. */
int mc_spec_sample(const mc_spec_t *spec, const double *values, scenario_file_t *out, char *err,
                   size_t err_len);

/* Sample k's scenario file: the spec without [dispersion], the drawn
 * values in place (ini_rewrite.h) and [scenario] name = <base name>_sample_<k>.
 * 0 ok; -1 with a message. */
int mc_spec_write_sample(const mc_spec_t *spec, const double *values, size_t k, uint32_t seed,
                         FILE *out, char *err, size_t err_len);

/* The general form of mc_spec_write_sample, for any spec that keeps a
 * base and a dispersion_t of keys (the search spec too): spec's file
 * without section drop, values[0..disp.count) in place, [scenario] name =
 * <base name><suffix>, note on the changed lines. 0 ok; -1 with a
 * message. */
int mc_spec_write_values(const mc_spec_t *spec, const double *values, const char *drop,
                         const char *suffix, const char *note, FILE *out, char *err,
                         size_t err_len);

#endif /* SKIDPROOF_MC_SPEC_H */
