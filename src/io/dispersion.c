/* dispersion.c -- parsing and applying [dispersion] lines (dispersion.h);
 * the draws are in dispersion_draw.c. */
#include "dispersion.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "value_parse.h"

typedef struct dist_form {
    const char *name;
    dispersion_kind_t kind;
    size_t min_args, max_args;
    const char *signature; /* for messages */
} dist_form_t;

/* indexed by dispersion_kind_t */
static const dist_form_t forms[] = {
    {"normal", DISP_NORMAL, 4, 4, "normal(mean, sd, lo, hi)"},
    {"uniform", DISP_UNIFORM, 2, 2, "uniform(lo, hi)"},
    {"triangular", DISP_TRIANGULAR, 3, 3, "triangular(lo, mode, hi)"},
    {"choice", DISP_CHOICE, 2, DISPERSION_ARGS_MAX, "choice(v1, v2, ...)"},
};
#define FORM_COUNT (sizeof forms / sizeof forms[0])

static int is_blank(char c)
{
    return c == ' ' || c == '\t';
}

/* len without the blanks that end text[0..len). */
static size_t trim_end(const char *text, size_t len)
{
    while (len > 0 && is_blank(text[len - 1])) {
        len--;
    }
    return len;
}

void dispersion_init(dispersion_t *d, const key_desc_t *keys, size_t key_count)
{
    memset(d, 0, sizeof *d);
    d->keys = keys;
    d->key_count = key_count;
}

void dispersion_name(const dispersion_entry_t *e, char *buf, size_t len)
{
    (void)snprintf(buf, len, "%s.%s", e->section, e->key);
}

/* "section.key" -> the numeric row of the table. */
static int find_key(const dispersion_t *d, const char *name, dispersion_entry_t *e, char *msg,
                    size_t msg_len)
{
    const char *dot = strchr(name, '.');
    size_t sec_len = dot != NULL ? (size_t)(dot - name) : 0;
    if (dot == NULL || sec_len == 0 || dot[1] == '\0' || sec_len >= sizeof e->section
        || strlen(dot + 1) >= sizeof e->key) {
        (void)snprintf(msg, msg_len, "expected section.key of a scenario key (skidproof keys)");
        return -1;
    }
    memcpy(e->section, name, sec_len);
    e->section[sec_len] = '\0';
    (void)snprintf(e->key, sizeof e->key, "%s", dot + 1);
    e->desc = key_table_find(d->keys, d->key_count, e->section, e->key);
    if (e->desc == NULL) {
        (void)snprintf(msg, msg_len, "[%s] %s is not a scenario key (skidproof keys)", e->section,
                       e->key);
        return -1;
    }
    if (e->desc->type != KEY_DOUBLE && e->desc->type != KEY_INT) {
        (void)snprintf(msg, msg_len, "[%s] %s is not a numeric key: only numbers and integers "
                       "can be dispersed", e->section, e->key);
        return -1;
    }
    return 0;
}

/* "name(a, b, ...)" -> form and arguments. */
static int parse_call(const char *text, dispersion_entry_t *e, char *msg, size_t msg_len)
{
    char buf[256];
    text += strspn(text, " \t");
    size_t len = trim_end(text, strlen(text));
    const char *open = strchr(text, '(');
    if (len >= sizeof buf || open == NULL || text[len - 1] != ')') {
        (void)snprintf(msg, msg_len, "value '%s': expected normal(...), uniform(...), "
                       "triangular(...) or choice(...)", text);
        return -1;
    }
    size_t name_len = trim_end(text, (size_t)(open - text));
    const dist_form_t *form = NULL;
    for (size_t i = 0; i < FORM_COUNT; i++) {
        if (strlen(forms[i].name) == name_len && strncmp(forms[i].name, text, name_len) == 0) {
            form = &forms[i];
        }
    }
    if (form == NULL) {
        (void)snprintf(msg, msg_len, "value '%s': unknown distribution (normal, uniform, "
                       "triangular, choice)", text);
        return -1;
    }
    /* the arguments between the parentheses, comma-separated */
    size_t args_len = len - 1 - (size_t)(open + 1 - text);
    memcpy(buf, open + 1, args_len);
    buf[args_len] = '\0';
    e->kind = form->kind;
    e->n_args = 0;
    char *save = NULL;
    for (char *tok = strtok_r(buf, ",", &save); tok != NULL; tok = strtok_r(NULL, ",", &save)) {
        const char *why = NULL;
        if (e->n_args >= form->max_args) {
            e->n_args = form->max_args + 1;
            break;
        }
        if (value_parse_double(tok, &e->arg[e->n_args], &why) != 0) {
            (void)snprintf(msg, msg_len, "%s: argument %zu '%s': %s", form->signature,
                           e->n_args + 1, tok, why);
            return -1;
        }
        e->n_args++;
    }
    if (e->n_args < form->min_args || e->n_args > form->max_args) {
        if (form->min_args == form->max_args) {
            (void)snprintf(msg, msg_len, "%s takes %zu arguments", form->signature,
                           form->min_args);
        } else {
            (void)snprintf(msg, msg_len, "%s takes %zu to %zu values", form->signature,
                           form->min_args, form->max_args);
        }
        return -1;
    }
    return 0;
}

/* The shape of the arguments, and the support [lo, hi] of the draws. */
static int check_shape(dispersion_entry_t *e, char *msg, size_t msg_len)
{
    const double *a = e->arg;
    switch (e->kind) {
    case DISP_NORMAL:
        e->lo = a[2];
        e->hi = a[3];
        if (!(a[1] > 0.0)) {
            (void)snprintf(msg, msg_len, "normal(mean, sd, lo, hi): sd = %.9g must be > 0", a[1]);
            return -1;
        }
        if (!(a[2] < a[3]) || a[0] < a[2] || a[0] > a[3]) {
            (void)snprintf(msg, msg_len, "normal(mean, sd, lo, hi): need lo < hi and lo <= mean "
                           "<= hi (got mean %.9g in [%.9g, %.9g])", a[0], a[2], a[3]);
            return -1;
        }
        return 0;
    case DISP_UNIFORM:
        e->lo = a[0];
        e->hi = a[1];
        if (!(a[0] < a[1])) {
            (void)snprintf(msg, msg_len, "uniform(lo, hi): need lo < hi (got %.9g, %.9g)", a[0],
                           a[1]);
            return -1;
        }
        return 0;
    case DISP_TRIANGULAR:
        e->lo = a[0];
        e->hi = a[2];
        if (!(a[0] < a[2]) || a[1] < a[0] || a[1] > a[2]) {
            (void)snprintf(msg, msg_len, "triangular(lo, mode, hi): need lo < hi and lo <= mode "
                           "<= hi (got %.9g, %.9g, %.9g)", a[0], a[1], a[2]);
            return -1;
        }
        return 0;
    case DISP_CHOICE:
    default:
        e->lo = a[0];
        e->hi = a[0];
        for (size_t i = 1; i < e->n_args; i++) {
            e->lo = fmin(e->lo, a[i]);
            e->hi = fmax(e->hi, a[i]);
        }
        return 0;
    }
}

/* Every argument that is a value of the key lies in its range (sd is not
 * a value); an integer key's choices are whole numbers. */
static int check_range(const dispersion_entry_t *e, char *msg, size_t msg_len)
{
    const key_desc_t *k = e->desc;
    for (size_t i = 0; i < e->n_args; i++) {
        double v = e->arg[i];
        if (e->kind == DISP_NORMAL && i == 1) {
            continue;
        }
        if (v < k->min || v > k->max) {
            (void)snprintf(msg, msg_len, "argument %zu = %.9g outside the key's range [%.9g, %.9g]",
                           i + 1, v, k->min, k->max);
            return -1;
        }
        if (k->type == KEY_INT && e->kind == DISP_CHOICE && v != floor(v)) {
            (void)snprintf(msg, msg_len, "choice value %.9g: the key is an integer", v);
            return -1;
        }
    }
    return 0;
}

/* The next free entry, cleared; NULL (message in msg) when d is full. */
static dispersion_entry_t *next_entry(dispersion_t *d, char *msg, size_t msg_len)
{
    if (d->count >= DISPERSION_MAX) {
        (void)snprintf(msg, msg_len, "more than %d dispersed keys", DISPERSION_MAX);
        return NULL;
    }
    dispersion_entry_t *e = &d->e[d->count];
    memset(e, 0, sizeof *e);
    return e;
}

int dispersion_set(void *target, const char *name, const char *text, char *msg,
                   size_t msg_len)
{
    dispersion_t *d = target;
    dispersion_entry_t *e = next_entry(d, msg, msg_len);
    if (e == NULL || find_key(d, name, e, msg, msg_len) != 0
        || parse_call(text, e, msg, msg_len) != 0 || check_shape(e, msg, msg_len) != 0
        || check_range(e, msg, msg_len) != 0) {
        return 2;
    }
    d->count++; /* a repeated line is refused by the loader (duplicate key) */
    return 0;
}

int dispersion_add_range(dispersion_t *d, const char *name, double lo, double hi, char *msg,
                         size_t msg_len)
{
    dispersion_entry_t *e = next_entry(d, msg, msg_len);
    if (e == NULL || find_key(d, name, e, msg, msg_len) != 0) {
        return -1;
    }
    e->kind = DISP_UNIFORM;
    e->arg[0] = lo;
    e->arg[1] = hi;
    e->n_args = 2;
    if (check_shape(e, msg, msg_len) != 0 || check_range(e, msg, msg_len) != 0) {
        return -1;
    }
    d->count++;
    return 0;
}

void dispersion_describe(const dispersion_entry_t *e, char *buf, size_t len)
{
    /* snprintf returns what it would have written: once used reaches len
     * the text is cut and nothing more is appended */
    size_t used = (size_t)snprintf(buf, len, "%s(", forms[e->kind].name);
    for (size_t i = 0; i < e->n_args && used < len; i++) {
        used += (size_t)snprintf(buf + used, len - used, "%s%.9g", i > 0 ? ", " : "", e->arg[i]);
    }
    if (used < len) {
        (void)snprintf(buf + used, len - used, ")");
    }
}

int dispersion_format(const dispersion_entry_t *e, double v, char *buf, size_t len)
{
    int n = e->desc->type == KEY_INT ? snprintf(buf, len, "%.0f", v)
                                     : snprintf(buf, len, "%.17g", v);
    return (size_t)n >= len ? -1 : 0; /* (a negative n, never seen, is huge here) */
}

int dispersion_apply(const dispersion_t *d, const double *values, void *target, char *msg,
                     size_t msg_len)
{
    for (size_t i = 0; i < d->count; i++) {
        const dispersion_entry_t *e = &d->e[i];
        /* cannot truncate: %.0f of any double is at most 310 characters */
        char text[400];
        char why[256];
        (void)dispersion_format(e, values[i], text, sizeof text);
        if (key_table_set(e->desc, target, text, why, sizeof why) != 0) {
            (void)snprintf(msg, msg_len, "[%s] %s: %s", e->section, e->key, why);
            return -1;
        }
    }
    return 0;
}
