/* abs_config.c -- [abs] INI keys <-> abs_params_t fixed-point fields. */
#include "abs_config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "value_parse.h"

#define ABS_FIELD_TYPE_uint16_t ABS_FIELD_U16
#define ABS_FIELD_TYPE_uint32_t ABS_FIELD_U32
#define ABS_KIND_RANGE ABS_REL_NONE
#define ABS_KIND_MAX ABS_REL_NONE
#define ABS_KIND_LE ABS_REL_LE
#define ABS_KIND_GE ABS_REL_GE
#define ABS_KIND_LT ABS_REL_LT
/* One key per row of src/controller/abs_param_table.h, SI = field / to_field. */
#define ABS_CONFIG_KEY(g, f, t, k, lo, hi, o, def, key, unit, to_field, text)                  \
    {key,  unit, (double)(def) / (to_field), (double)(lo) / (to_field), (double)(hi) / (to_field), \
     to_field, offsetof(abs_params_t, f), ABS_FIELD_TYPE_##t, ABS_KIND_##k, #f, #o, text},

const abs_config_key_t abs_config_keys[] = {ABS_PARAM_TABLE(ABS_CONFIG_KEY)};
#define ABS_IO_LIMIT(g, f, t, k, lo, hi, o) {#f, lo, hi},
const abs_io_limit_t abs_io_limits[] = {ABS_IO_TABLE(ABS_IO_LIMIT)};
const size_t abs_io_limit_count = sizeof abs_io_limits / sizeof abs_io_limits[0];

const abs_io_limit_t *abs_io_limit(const char *field)
{
    for (size_t i = 0; i < abs_io_limit_count; i++) {
        if (strcmp(abs_io_limits[i].field, field) == 0) {
            return &abs_io_limits[i];
        }
    }
    return NULL;
}

const size_t abs_config_key_count = sizeof abs_config_keys / sizeof abs_config_keys[0];

static const abs_config_key_t *find_key(const char *key)
{
    for (size_t i = 0; i < abs_config_key_count; i++) {
        if (strcmp(abs_config_keys[i].name, key) == 0) {
            return &abs_config_keys[i];
        }
    }
    return NULL;
}

int abs_config_set(abs_params_t *p, const char *key, const char *value, char *err,
                   size_t err_len)
{
    const abs_config_key_t *k = find_key(key);
    if (k == NULL) {
        snprintf(err, err_len, "unknown [abs] key '%s'", key);
        return 1;
    }
    double v = 0.0;
    const char *why = NULL;
    if (value_parse_double(value, &v, &why) != 0) {
        snprintf(err, err_len, "%s: '%s' is not a valid value (%s); expected %s in [%g, %g]",
                 k->name, value, why != NULL ? why : "malformed", k->unit, k->min_si, k->max_si);
        return 2;
    }
    if (!(v >= k->min_si && v <= k->max_si)) {
        snprintf(err, err_len, "%s = %g %s is out of range [%g, %g] %s", k->name, v, k->unit,
                 k->min_si, k->max_si, k->unit);
        return 2;
    }
    double f = floor(v * k->to_field + 0.5);
    unsigned char *base = (unsigned char *)p + k->offset;
    if (k->type == ABS_FIELD_U16) {
        uint16_t u = (uint16_t)f;
        memcpy(base, &u, sizeof u);
    } else {
        uint32_t u = (uint32_t)f;
        memcpy(base, &u, sizeof u);
    }
    return 0;
}

double abs_config_get(const abs_params_t *p, const abs_config_key_t *k)
{
    const unsigned char *base = (const unsigned char *)p + k->offset;
    double f;
    if (k->type == ABS_FIELD_U16) {
        uint16_t u;
        memcpy(&u, base, sizeof u);
        f = (double)u;
    } else {
        uint32_t u;
        memcpy(&u, base, sizeof u);
        f = (double)u;
    }
    return f / k->to_field;
}

static const abs_config_key_t *find_field(const char *field)
{
    for (size_t i = 0; i < abs_config_key_count; i++) {
        if (strcmp(abs_config_keys[i].field, field) == 0) {
            return &abs_config_keys[i];
        }
    }
    return NULL;
}

const abs_config_key_t *abs_config_first_violation(const abs_params_t *p, char *err,
                                                   size_t err_len)
{
    for (size_t i = 0; i < abs_config_key_count; i++) {
        const abs_config_key_t *k = &abs_config_keys[i];
        const abs_config_key_t *o = k->rel == ABS_REL_NONE ? NULL : find_field(k->other);
        if (o == NULL) {
            continue;
        }
        /* compare the fields (exact), report in SI */
        const double f = abs_config_get(p, k) * k->to_field;
        const double of = abs_config_get(p, o) * o->to_field;
        const int ok = k->rel == ABS_REL_LE ? f <= of : (k->rel == ABS_REL_GE ? f >= of : f < of);
        if (!ok) {
            const char *ku = strcmp(k->unit, "-") == 0 ? "" : k->unit;
            const char *ou = strcmp(o->unit, "-") == 0 ? "" : o->unit;
            snprintf(err, err_len, "must be %s %s (%g%s%s); it is %g%s%s (as the unit's fixed-point field)",
                     k->rel == ABS_REL_LE ? "at most" : (k->rel == ABS_REL_GE ? "at least" : "below"),
                     o->name, abs_config_get(p, o), *ou != '\0' ? " " : "", ou, abs_config_get(p, k),
                     *ku != '\0' ? " " : "", ku);
            return k;
        }
    }
    return NULL;
}
