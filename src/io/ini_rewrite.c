/* ini_rewrite.c -- see ini_rewrite.h. */
#include "ini_rewrite.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

typedef struct rewrite {
    FILE *out;
    const ini_subst_t *subs;
    size_t n;
    int done[INI_REWRITE_MAX];
    const char *note;
    int failed; /* a write failed */
} rewrite_t;

static void put(rewrite_t *w, const char *a, const char *b, const char *c)
{
    if (fprintf(w->out, "%s%s%s", a, b, c) < 0) {
        w->failed = 1;
    }
}

static void put_value(rewrite_t *w, const ini_subst_t *s)
{
    if (fprintf(w->out, "%s = %s\n", s->key, s->value) < 0) {
        w->failed = 1;
    }
}

/* "[name]..." -> name into buf (the loader has checked the header). */
static void section_name(const char *t, char *buf, size_t len)
{
    (void)snprintf(buf, len, "%.*s", (int)strcspn(t + 1, "]"), t + 1);
}

/* The substitution for the key of line t in section, or -1. */
static int find_subst(const rewrite_t *w, const char *section, const char *t)
{
    size_t key_len = strcspn(t, "=:");
    if (t[key_len] == '\0') {
        return -1; /* not a key = value line */
    }
    while (key_len > 0 && strchr(" \t", t[key_len - 1]) != NULL) {
        key_len--; /* t[key_len - 1] is never the terminator here */
    }
    for (size_t i = 0; i < w->n; i++) {
        const ini_subst_t *s = &w->subs[i];
        if (strcmp(s->section, section) == 0 && strlen(s->key) == key_len
            && strncmp(s->key, t, key_len) == 0) {
            return (int)i;
        }
    }
    return -1;
}

/* The keys the file did not set, each under its section's header. */
static void append_rest(rewrite_t *w)
{
    for (size_t i = 0; i < w->n; i++) {
        if (w->done[i]) {
            continue;
        }
        put(w, "\n; ", w->note, "\n");
        put(w, "[", w->subs[i].section, "]\n");
        for (size_t j = i; j < w->n; j++) {
            if (!w->done[j] && strcmp(w->subs[j].section, w->subs[i].section) == 0) {
                put_value(w, &w->subs[j]);
                w->done[j] = 1;
            }
        }
    }
}

static void copy_lines(rewrite_t *w, FILE *in, const char *drop)
{
    char section[128] = "";
    int dropping = 0;
    char *line = NULL;
    size_t cap = 0;
    int first = 1;
    while (getline(&line, &cap, in) >= 0) {
        const char *text = line;
        /* the loader (inih) skips a UTF-8 byte-order mark on the first
         * line; it would not be the first line any more after the note */
        if (first && strncmp(text, "\xEF\xBB\xBF", 3) == 0) {
            text += 3;
        }
        first = 0;
        const char *t = text + strspn(text, " \t");
        if (*t == '[') {
            section_name(t, section, sizeof section);
            dropping = drop != NULL && strcmp(section, drop) == 0;
        }
        if (dropping) {
            continue;
        }
        /* a header, a comment or an empty line ('\0' is in the set too) */
        int k = strchr("[;#", *t) != NULL ? -1 : find_subst(w, section, t);
        if (k >= 0) {
            put(w, "; ", w->note, "\n");
            put_value(w, &w->subs[k]);
            w->done[k] = 1;
            continue;
        }
        put(w, text, "", "");
    }
    free(line);
}

int ini_rewrite(const char *path, FILE *out, const char *drop, const ini_subst_t *subs, size_t n,
                const char *note, char *err, size_t err_len)
{
    if (n > INI_REWRITE_MAX) {
        (void)snprintf(err, err_len, "%s: more than %d keys to substitute", path,
                       INI_REWRITE_MAX);
        return -1;
    }
    FILE *in = fopen(path, "r");
    if (in == NULL) {
        (void)snprintf(err, err_len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    rewrite_t w;
    memset(&w, 0, sizeof w);
    w.out = out;
    w.subs = subs;
    w.n = n;
    w.note = note;
    put(&w, "; ", note, "\n");
    copy_lines(&w, in, drop);
    int read_error = ferror(in);
    int saved_errno = errno;
    (void)fclose(in);
    if (read_error) {
        (void)snprintf(err, err_len, "%s: cannot read: %s", path, strerror(saved_errno));
        return -1;
    }
    append_rest(&w);
    if (w.failed) {
        (void)snprintf(err, err_len, "%s: write error while copying", path);
        return -1;
    }
    return 0;
}
