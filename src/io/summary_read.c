/* summary_read.c -- see summary_read.h. */
#include "summary_read.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sys_monitor.h"

typedef enum { FIELD_DOUBLE, FIELD_BOOL, FIELD_UNIT, FIELD_VIOLATIONS } field_kind_t;

typedef struct field {
    const char *object; /* "" top level, else the enclosing member's key */
    const char *key;
    field_kind_t kind;
    size_t offset;      /* into sim_summary_t */
} field_t;

#define F(obj, key, kind, member) {obj, key, kind, offsetof(sim_summary_t, member)}
static const field_t fields[] = {
    F("", "abs_unit", FIELD_UNIT, abs_unit),
    F("", "stopped", FIELD_BOOL, stopped),
    F("", "stop_distance_m", FIELD_DOUBLE, stop_distance_m),
    F("", "stop_time_s", FIELD_DOUBLE, stop_time_s),
    F("", "ideal_stop_distance_m", FIELD_DOUBLE, ideal_stop_distance_m),
    F("", "antiskid_efficiency", FIELD_DOUBLE, antiskid_efficiency),
    F("", "max_slip_after_spinup", FIELD_DOUBLE, max_slip_after_spinup),
    F("", "spinup_slip_peak", FIELD_DOUBLE, spinup_slip_peak),
    F("", "spinup_end_time_s", FIELD_DOUBLE, spinup_end_time_s),
    F("", "locked_wheel_time_s", FIELD_DOUBLE, locked_wheel_time_s),
    F("", "peak_pressure_pa", FIELD_DOUBLE, peak_pressure_pa),
    F("", "brake_energy_j", FIELD_DOUBLE, brake_energy_j),
    F("", "runway_mu_max", FIELD_DOUBLE, runway_mu_max),
    F("touchdown", "speed_mps", FIELD_DOUBLE, touchdown_speed_mps),
    F("touchdown", "sink_rate_mps", FIELD_DOUBLE, touchdown_sink_rate_mps),
    F("", "violations", FIELD_VIOLATIONS, violations),
};
#undef F
#define N_FIELDS (sizeof fields / sizeof fields[0])

#define LINE_MAX_CHARS 1024
#define KEY_MAX_CHARS 64

typedef struct reader {
    const char *path;
    int line;
    char *err;
    size_t err_len;
} reader_t;

static int bad(const reader_t *r, const char *key, const char *what, const char *value)
{
    (void)snprintf(r->err, r->err_len, "%s:%d: %s: %s '%s'", r->path, r->line, key, what, value);
    return -1;
}

static int parse_double(const reader_t *r, const char *key, const char *v, double *out)
{
    if (strcmp(v, "null") == 0) {
        *out = NAN;
        return 0;
    }
    char *end = NULL;
    /* ERANGE is not checked: the writer's subnormals underflow (and read
     * back exactly); an overflow gives infinity, which is refused. */
    double x = strtod(v, &end);
    if (end == v || *end != '\0' || !isfinite(x)) {
        return bad(r, key, "not a number:", v);
    }
    *out = x;
    return 0;
}

/* A JSON list of requirement IDs (the texts of sys_monitor_id) -> its bit mask. */
static int parse_violations(const reader_t *r, const char *key, const char *v, uint32_t *out)
{
    size_t len = strlen(v);
    if (len < 2 || v[0] != '[' || v[len - 1] != ']') {
        return bad(r, key, "not a list:", v);
    }
    uint32_t mask = 0;
    const char *p = v + 1;
    while (*p != ']') {
        const char *close = *p == '"' ? strchr(p + 1, '"') : NULL;
        char id[KEY_MAX_CHARS];
        size_t n = close != NULL ? (size_t)(close - p - 1) : 0;
        if (close == NULL || n == 0 || n >= sizeof id) {
            return bad(r, key, "not a list of requirement IDs:", v);
        }
        memcpy(id, p + 1, n);
        id[n] = '\0';
        int k = 0;
        while (sys_monitor_id(k) != NULL && strcmp(sys_monitor_id(k), id) != 0) {
            k++;
        }
        if (sys_monitor_id(k) == NULL) {
            return bad(r, key, "unknown requirement ID", id);
        }
        mask |= 1u << k;
        p = close + 1;
        if (strncmp(p, ", ", 2) == 0) {
            p += 2;
        } else if (*p != ']') {
            return bad(r, key, "not a list of requirement IDs:", v);
        }
    }
    *out = mask;
    return 0;
}

static int parse_field(const reader_t *r, const field_t *f, const char *v, sim_summary_t *s)
{
    char *base = (char *)s;
    switch (f->kind) {
    case FIELD_DOUBLE: {
        double x;
        if (parse_double(r, f->key, v, &x) != 0) {
            return -1;
        }
        memcpy(base + f->offset, &x, sizeof x);
        return 0;
    }
    case FIELD_BOOL: {
        if (strcmp(v, "true") != 0 && strcmp(v, "false") != 0) {
            return bad(r, f->key, "not true or false:", v);
        }
        int b = v[0] == 't';
        memcpy(base + f->offset, &b, sizeof b);
        return 0;
    }
    case FIELD_UNIT: {
        sim_abs_kind_t kind;
        if (strcmp(v, "\"off\"") == 0) {
            kind = SIM_ABS_OFF;
        } else if (strcmp(v, "\"ideal\"") == 0) {
            kind = SIM_ABS_IDEAL;
        } else if (strcmp(v, "\"on\"") == 0) {
            kind = SIM_ABS_ON;
        } else {
            return bad(r, f->key, "not off, ideal or on:", v);
        }
        memcpy(base + f->offset, &kind, sizeof kind);
        return 0;
    }
    case FIELD_VIOLATIONS:
    default: {
        uint32_t mask;
        if (parse_violations(r, f->key, v, &mask) != 0) {
            return -1;
        }
        memcpy(base + f->offset, &mask, sizeof mask);
        return 0;
    }
    }
}

/* One line: "key": value[,] inside object. Returns 0, or -1 on error;
 * *opened is set to the key when the value opens an object. */
static int parse_member(const reader_t *r, char *line, const char *object, char *opened,
                        sim_summary_t *s, int *seen)
{
    char *close = strchr(line + 1, '"');
    if (close == NULL || strncmp(close, "\": ", 3) != 0 || (size_t)(close - line) > KEY_MAX_CHARS) {
        return bad(r, "(line)", "not a \"key\": value member:", line);
    }
    *close = '\0';
    const char *key = line + 1;
    char *v = close + 3;
    size_t vlen = strlen(v);
    if (vlen > 0 && v[vlen - 1] == ',') {
        v[--vlen] = '\0';
    }
    if (strcmp(v, "{") == 0) {
        (void)snprintf(opened, KEY_MAX_CHARS, "%s", key);
        return 0;
    }
    for (size_t i = 0; i < N_FIELDS; i++) {
        if (strcmp(fields[i].object, object) == 0 && strcmp(fields[i].key, key) == 0) {
            if (seen[i]) {
                return bad(r, key, "duplicate key", key);
            }
            seen[i] = 1;
            return parse_field(r, &fields[i], v, s);
        }
    }
    return 0; /* a member the tables do not use */
}

static int read_lines(FILE *fp, reader_t *r, sim_summary_t *s, int *seen)
{
    char buf[LINE_MAX_CHARS];
    char object[KEY_MAX_CHARS] = "";
    int depth = 0;
    while (fgets(buf, sizeof buf, fp) != NULL) {
        r->line++;
        size_t len = strlen(buf);
        if (len > 0 && buf[len - 1] == '\n') {
            buf[--len] = '\0';
        } else if (!feof(fp)) {
            return bad(r, "(line)", "longer than", "1023 characters");
        }
        char *line = buf + strspn(buf, " ");
        if (strcmp(line, "{") == 0 && depth == 0) {
            depth = 1;
        } else if ((strcmp(line, "}") == 0 || strcmp(line, "},") == 0) && depth > 0) {
            depth--;
            object[0] = '\0';
        } else if (line[0] == '"' && depth > 0) {
            char opened[KEY_MAX_CHARS] = "";
            if (parse_member(r, line, object, opened, s, seen) != 0) {
                return -1;
            }
            if (opened[0] != '\0') {
                if (depth > 1) {
                    return bad(r, opened, "nested too deep:", line);
                }
                depth++;
                memcpy(object, opened, sizeof object);
            }
        } else {
            return bad(r, "(line)", "not a \"key\": value member:", line);
        }
    }
    return 0;
}

int summary_json_read(const char *path, sim_summary_t *s, char *err, size_t err_len)
{
    memset(s, 0, sizeof *s);
    FILE *fp = fopen(path, "r");
    if (fp == NULL) {
        (void)snprintf(err, err_len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    reader_t r = {path, 0, err, err_len};
    int seen[N_FIELDS] = {0};
    int rc = read_lines(fp, &r, s, seen);
    if (rc == 0 && ferror(fp) != 0) {
        (void)snprintf(err, err_len, "%s: read error", path);
        rc = -1;
    }
    (void)fclose(fp);
    for (size_t i = 0; rc == 0 && i < N_FIELDS; i++) {
        if (!seen[i]) {
            (void)snprintf(err, err_len, "%s: missing key '%s%s%s'", path, fields[i].object,
                           fields[i].object[0] != '\0' ? "." : "", fields[i].key);
            rc = -1;
        }
    }
    return rc;
}
