/* key_table.c -- see key_table.h. */
#include "key_table.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "utf8.h"
#include "value_parse.h"

const key_desc_t *key_table_find(const key_desc_t *table, size_t n,
                                 const char *section, const char *key)
{
    for (size_t i = 0; i < n; i++) {
        if (strcmp(table[i].section, section) == 0 && strcmp(table[i].key, key) == 0) {
            return &table[i];
        }
    }
    return NULL;
}

int key_table_has_section(const key_desc_t *table, size_t n, const char *section)
{
    for (size_t i = 0; i < n; i++) {
        if (strcmp(table[i].section, section) == 0) {
            return 1;
        }
    }
    return 0;
}

static int fits(int n, size_t len)
{
    return n >= 0 && (size_t)n < len ? 0 : -1;
}

int key_table_range(const key_desc_t *d, char *buf, size_t len)
{
    switch (d->type) {
    case KEY_DOUBLE:
    case KEY_INT:
        return fits(snprintf(buf, len, "[%.9g, %.9g]", d->min, d->max), len);
    case KEY_BOOL:
        return fits(snprintf(buf, len, "true / false"), len);
    case KEY_STRING:
        return fits(snprintf(buf, len, "text, at most %zu characters", d->capacity - 1), len);
    case KEY_ENUM: {
        size_t used = 0;
        buf[0] = '\0';
        for (size_t i = 0; i < d->enum_count; i++) {
            int n = snprintf(buf + used, len - used, "%s%s", i > 0 ? " / " : "",
                             d->enums[i].name);
            if (fits(n, len - used) != 0) {
                return -1;
            }
            used += (size_t)n;
        }
        return 0;
    }
    case KEY_CUSTOM:
    default:
        return fits(snprintf(buf, len, "%s", d->range_text != NULL ? d->range_text : ""), len);
    }
}

int key_table_format(const key_desc_t *d, const void *target, char *buf, size_t len)
{
    const char *field = (const char *)target + d->offset;
    switch (d->type) {
    case KEY_DOUBLE: {
        double v;
        memcpy(&v, field, sizeof v);
        return fits(snprintf(buf, len, "%.9g", v), len);
    }
    case KEY_INT: {
        int v;
        memcpy(&v, field, sizeof v);
        return fits(snprintf(buf, len, "%d", v), len);
    }
    case KEY_BOOL: {
        int v;
        memcpy(&v, field, sizeof v);
        return fits(snprintf(buf, len, "%s", v ? "true" : "false"), len);
    }
    case KEY_ENUM: {
        int v;
        memcpy(&v, field, sizeof v);
        for (size_t i = 0; i < d->enum_count; i++) {
            if (d->enums[i].value == v) {
                return fits(snprintf(buf, len, "%s", d->enums[i].name), len);
            }
        }
        return fits(snprintf(buf, len, "%d", v), len);
    }
    case KEY_STRING:
        return fits(snprintf(buf, len, "%s", field), len);
    case KEY_CUSTOM:
    default:
        return d->format != NULL ? d->format(target, buf, len) : -1;
    }
}

static int set_enum(const key_desc_t *d, char *field, const char *text, char *msg,
                    size_t msg_len)
{
    for (size_t i = 0; i < d->enum_count; i++) {
        /* choices as booleans (value_parse_bool): without regard to case */
        if (strcasecmp(d->enums[i].name, text) == 0) {
            memcpy(field, &d->enums[i].value, sizeof(int));
            return 0;
        }
    }
    char range[256];
    if (key_table_range(d, range, sizeof range) != 0) {
        range[0] = '\0';
    }
    (void)snprintf(msg, msg_len, "value '%s' is not one of %s", text, range);
    return -1;
}

int key_table_set(const key_desc_t *d, void *target, const char *text, char *msg,
                  size_t msg_len)
{
    char *field = (char *)target + d->offset;
    const char *why = "invalid value";
    switch (d->type) {
    case KEY_DOUBLE: {
        double v;
        if (value_parse_double(text, &v, &why) != 0) {
            break;
        }
        if (v < d->min || v > d->max) {
            (void)snprintf(msg, msg_len, "value %s out of range [%.9g, %.9g]", text, d->min,
                           d->max);
            return -1;
        }
        memcpy(field, &v, sizeof v);
        return 0;
    }
    case KEY_INT: {
        long v;
        if (value_parse_long(text, &v, &why) != 0) {
            break;
        }
        if ((double)v < d->min || (double)v > d->max) {
            (void)snprintf(msg, msg_len, "value %s out of range [%.9g, %.9g]", text, d->min,
                           d->max);
            return -1;
        }
        int iv = (int)v; /* range above is within int by construction of the table */
        memcpy(field, &iv, sizeof iv);
        return 0;
    }
    case KEY_BOOL: {
        int v;
        if (value_parse_bool(text, &v, &why) != 0) {
            break;
        }
        memcpy(field, &v, sizeof v);
        return 0;
    }
    case KEY_ENUM:
        return set_enum(d, field, text, msg, msg_len);
    case KEY_STRING: {
        size_t len = strlen(text);
        if (len == 0 || len >= d->capacity) {
            (void)snprintf(msg, msg_len, "value must be 1 to %zu characters", d->capacity - 1);
            return -1;
        }
        if (!utf8_valid(text)) {
            /* Labels go into summary.json, which must be UTF-8. */
            (void)snprintf(msg, msg_len, "value is not valid UTF-8 text");
            return -1;
        }
        memcpy(field, text, len + 1);
        return 0;
    }
    case KEY_CUSTOM:
    default:
        if (d->parse != NULL && d->parse(target, text, &why) == 0) {
            return 0;
        }
        break;
    }
    (void)snprintf(msg, msg_len, "value '%s': %s", text, why);
    return -1;
}
