/*
 * dispersion.h -- the [dispersion] section of a Monte-Carlo spec
 * (`skidproof mc`, docs/scenarios.md "Monte-Carlo"): which numeric
 * scenario keys vary, and how.
 *
 *   [dispersion]
 *   airframe.mass_kg = normal(64000, 3200, 57600, 70400)
 *   environment.headwind_mps = triangular(-5, 0, 15)
 *
 * Each line is section.key = distribution(args) over a KEY_DOUBLE or
 * KEY_INT row of the scenario key table:
 *   normal(mean, sd, lo, hi)     normal truncated to [lo, hi] (lo <= mean <= hi, sd > 0)
 *   uniform(lo, hi)              uniform on [lo, hi)
 *   triangular(lo, mode, hi)     triangular, lo <= mode <= hi
 *   choice(v1, v2, ...)          one of the values, each equally likely
 * Every bound (and mean, mode, choice value) must lie inside the key's own
 * documented range, so that no draw can be refused by the key's range
 * check; an integer key takes the draw rounded to the nearest integer, and
 * its choice values must be whole numbers. Relations between keys (e.g.
 * patch_mu_max below mu_max) are checked per sample (scenario_file_check).
 */
#ifndef SKIDPROOF_DISPERSION_H
#define SKIDPROOF_DISPERSION_H

#include <stddef.h>
#include <stdint.h>

#include <gsl/gsl_rng.h>

#include "ini_loader.h"
#include "key_table.h"

#define DISPERSION_MAX 32      /* dispersed keys in one spec */
#define DISPERSION_ARGS_MAX 16 /* values of one choice(...) */
#define DISPERSION_SECTION "dispersion"

typedef enum dispersion_kind {
    DISP_NORMAL,     /* arg: mean, sd, lo, hi */
    DISP_UNIFORM,    /* arg: lo, hi */
    DISP_TRIANGULAR, /* arg: lo, mode, hi */
    DISP_CHOICE      /* arg: the values */
} dispersion_kind_t;

typedef struct dispersion_entry {
    char section[INI_LOADER_NAME_MAX];
    char key[INI_LOADER_NAME_MAX];
    const key_desc_t *desc; /* the key's row in the table */
    dispersion_kind_t kind;
    double arg[DISPERSION_ARGS_MAX];
    size_t n_args;
    double lo, hi; /* every draw lies in [lo, hi] */
} dispersion_entry_t;

typedef struct dispersion {
    const key_desc_t *keys; /* the table the names refer to */
    size_t key_count;
    dispersion_entry_t e[DISPERSION_MAX]; /* in file order: the order of the draws */
    size_t count;
} dispersion_t;

void dispersion_init(dispersion_t *d, const key_desc_t *keys, size_t key_count);

/* One [dispersion] line; an ini_delegate_fn with target a dispersion_t.
 * 0 ok, 2 with the reason in msg (the loader prefixes path:line: [dispersion]
 * name). */
int dispersion_set(void *target, const char *name, const char *text, char *msg,
                   size_t msg_len);

/* A box side rather than a distribution (the searched keys of
 * `skidproof search`): the key "section.key" over [lo, hi], stored as
 * uniform(lo, hi) with the same key lookup and range check as a
 * [dispersion] line. 0 ok; -1 with the reason in msg ("uniform(lo, hi):
 * need lo < hi ...", "argument 2 = ... outside the key's range ..."). */
int dispersion_add_range(dispersion_t *d, const char *name, double lo, double hi, char *msg,
                         size_t msg_len);

/* "section.key" of entry e into buf (truncated to fit). */
void dispersion_name(const dispersion_entry_t *e, char *buf, size_t len);

/* e's distribution as written, "normal(64000, 3200, 57600, 70400)"
 * (arguments with 9 significant digits), into buf (truncated to fit). */
void dispersion_describe(const dispersion_entry_t *e, char *buf, size_t len);

/* The INI text of value v for e's key, which reads back as exactly v
 * (%.17g; an integer key's value as a whole number). 0 ok, -1 too long. */
int dispersion_format(const dispersion_entry_t *e, double v, char *buf, size_t len);

/* Set every dispersed key of target (the struct of d->keys' offsets) to
 * values[i], through the key table's own parser (dispersion_format's text),
 * so that the scenario is the one a file with those lines would give.
 * 0 ok, -1 with the reason in msg. */
int dispersion_apply(const dispersion_t *d, const double *values, void *target, char *msg,
                     size_t msg_len);

/* The 32-bit seed of sample k's generator from the run's seed (the
 * derivation of docs/scenarios.md): fmix32((seed * 0x9E3779B9 + k) mod 2^32),
 * fmix32 being MurmurHash3's finaliser. A bijection of k for a given seed:
 * no two samples of one run (k < 2^32) share a seed. */
uint32_t dispersion_sample_seed(uint32_t seed, uint64_t k);

/* The generator the draws need (GSL's mt19937), allocated once by the
 * caller and reseeded for every sample; NULL when out of memory. Free it
 * with gsl_rng_free. */
gsl_rng *dispersion_rng_alloc(void);

/* Draw sample k's values (entry order) into values[0..d->count): r (from
 * dispersion_rng_alloc) seeded with dispersion_sample_seed(seed, k), one
 * draw per entry in file order. An integer key's value is rounded. */
void dispersion_draw(const dispersion_t *d, gsl_rng *r, uint32_t seed, uint64_t k,
                     double *values);

#endif /* SKIDPROOF_DISPERSION_H */
