/*
 * abs_config.h -- the INI [abs] section: SI values of the scenario mapped to
 * the fixed-point fields of abs_params_t (host side, doubles allowed here).
 *
 * Usage: fill p->io, abs_params_default(p, &p->io), then abs_config_set for
 * each [abs] key, then abs_init (which checks the cross-field orderings,
 * e.g. slip_exit < slip_enter).
 */
#ifndef SKIDPROOF_ABS_CONFIG_H
#define SKIDPROOF_ABS_CONFIG_H

#include <stddef.h>

#include "abs_params.h"

typedef enum abs_config_field {
    ABS_FIELD_U16,
    ABS_FIELD_U32
} abs_config_field_t;

/* A row's relation to another field (abs_param_table.h kinds LE, GE, LT). */
typedef enum abs_config_rel {
    ABS_REL_NONE,
    ABS_REL_LE, /* field <= other */
    ABS_REL_GE, /* field >= other */
    ABS_REL_LT  /* field < other */
} abs_config_rel_t;

/* One row of abs_param_table.h with its SI figures. */
typedef struct abs_config_key {
    const char *name;        /* key in [abs] */
    const char *unit;        /* SI unit of the INI value, "-" if dimensionless */
    double default_si;       /* value of abs_params_default, SI */
    double min_si;           /* inclusive range, SI */
    double max_si;
    double to_field;         /* field = round(value_si * to_field) */
    size_t offset;           /* offsetof in abs_params_t */
    abs_config_field_t type;
    abs_config_rel_t rel;
    const char *field;       /* the abs_params_t member */
    const char *other;       /* the member of the relation ("NONE" without one) */
    const char *description; /* one line for docs/scenarios.md */
} abs_config_key_t;

extern const abs_config_key_t abs_config_keys[];

/* The static range of an abs_io_config_t field (ABS_IO_TABLE), field units. */
typedef struct abs_io_limit {
    const char *field;
    long lo, hi;
} abs_io_limit_t;
extern const abs_io_limit_t abs_io_limits[];
extern const size_t abs_io_limit_count;
/* NULL for a field not in the table */
const abs_io_limit_t *abs_io_limit(const char *field);
extern const size_t abs_config_key_count;

/* Set one [abs] key from its INI text. 0 ok, 1 unknown key, 2 malformed or
 * out-of-range value (err gets the reason with unit and range). */
int abs_config_set(abs_params_t *p, const char *key, const char *value, char *err,
                   size_t err_len);

/* The key's current value in SI, from the field (for reports). */
double abs_config_get(const abs_params_t *p, const abs_config_key_t *k);

/* The first key (table order) whose value breaks its relation to another key
 * (abs_init's ABS_PARAM_* groups refuse it too), with err naming both keys
 * and their SI values; NULL if every relation holds. */
const abs_config_key_t *abs_config_first_violation(const abs_params_t *p, char *err,
                                                   size_t err_len);

#endif /* SKIDPROOF_ABS_CONFIG_H */
