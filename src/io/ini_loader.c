/* ini_loader.c -- see ini_loader.h. */
#include "ini_loader.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <ini.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct load_ctx {
    const char *path;
    const ini_schema_t *schema;
    ini_seen_t *seen;
    FILE *fp;
    size_t bytes;   /* read so far: bounded by INI_LOADER_MAX_BYTES */
    int line;       /* number of the line inih is processing */
    int failed;     /* first error already in err */
    char *err;
    size_t err_len;
} load_ctx_t;

static int section_known(const ini_schema_t *s, const char *section)
{
    if (key_table_has_section(s->keys, s->key_count, section)) {
        return 1;
    }
    for (size_t i = 0; i < s->delegate_count; i++) {
        if (strcmp(s->delegates[i].section, section) == 0) {
            return 1;
        }
    }
    return 0;
}

static void fail_line(load_ctx_t *c, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Record the first error as "path:line: " + the formatted message. */
static void fail_line(load_ctx_t *c, const char *fmt, ...)
{
    if (c->failed) {
        return;
    }
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    /* A truncated message is still useful. NOLINT: clang-analyzer's valist
     * checker reports ap as uninitialised right after va_start (false
     * positive on x86-64's array-typed va_list). */
    (void)vsnprintf(msg, sizeof msg, fmt, ap); // NOLINT(clang-analyzer-valist.Uninitialized)
    va_end(ap);
    (void)snprintf(c->err, c->err_len, "%s:%d: %s", c->path, c->line, msg);
    c->failed = 1;
}

/* Check a "[name]" header line; 0 if fine or not a header. */
static int check_header(load_ctx_t *c, const char *text)
{
    while (isspace((unsigned char)*text)) {
        text++;
    }
    if (*text != '[') {
        return 0;
    }
    const char *close = strchr(text, ']');
    if (close == NULL) {
        fail_line(c, "syntax error: section header without ']'");
        return -1;
    }
    char name[INI_LOADER_NAME_MAX];
    size_t len = (size_t)(close - text - 1);
    if (len >= sizeof name) {
        fail_line(c, "section name too long");
        return -1;
    }
    memcpy(name, text + 1, len);
    name[len] = '\0';
    if (!section_known(c->schema, name)) {
        fail_line(c, "[%s]: unknown section", name);
        return -1;
    }
    return 0;
}

/* fgets-style reader handed to inih: counts lines and pre-checks them.
 * It reads a byte at a time and never more than the line's limit, so that
 * an input with no line end (/dev/zero, a 300 MB comment) is refused after
 * num bytes, in bounded memory, and a file is read to at most
 * INI_LOADER_MAX_BYTES. */
static char *counting_reader(char *str, int num, void *stream)
{
    load_ctx_t *c = stream;
    if (c->failed || num < 4) {
        return NULL; /* stop inih after the first error */
    }
    size_t len = 0;
    int ch = EOF;
    while ((ch = getc(c->fp)) != EOF) {
        /* inih needs room for "\r\n\0" beyond the text */
        if (len + 2 > (size_t)num) {
            c->line++;
            fail_line(c, "line too long (more than %d characters)", num - 3);
            return NULL;
        }
        if (++c->bytes > INI_LOADER_MAX_BYTES) {
            c->line++;
            fail_line(c, "file longer than %d bytes (not a scenario file?)",
                      INI_LOADER_MAX_BYTES);
            return NULL;
        }
        str[len++] = (char)ch;
        if (ch == '\n') {
            break;
        }
    }
    if (len == 0) {
        return NULL; /* end of file, or a read error (ferror, after inih returns) */
    }
    str[len] = '\0';
    c->line++;
    if (memchr(str, '\0', len) != NULL) {
        fail_line(c, "NUL byte in line (not a text file?)");
        return NULL;
    }
    if (check_header(c, str) != 0) {
        return NULL;
    }
    return str;
}

static int record_seen(load_ctx_t *c, const char *section, const char *key)
{
    ini_seen_t *s = c->seen;
    int prev = ini_seen_line(s, section, key);
    if (prev > 0) {
        fail_line(c, "[%s] %s: duplicate key (first set on line %d)", section, key, prev);
        return -1;
    }
    if (s->count >= INI_LOADER_MAX_SEEN) {
        fail_line(c, "[%s] %s: too many keys in one file", section, key);
        return -1;
    }
    ini_seen_key_t *k = &s->keys[s->count];
    if (strlen(section) >= sizeof k->section || strlen(key) >= sizeof k->key) {
        fail_line(c, "[%s] %s: section or key name too long", section, key);
        return -1;
    }
    (void)snprintf(k->section, sizeof k->section, "%s", section);
    (void)snprintf(k->key, sizeof k->key, "%s", key);
    k->line = c->line;
    s->count++;
    return 0;
}

static int delegate_set(load_ctx_t *c, const char *section, const char *key,
                        const char *value)
{
    const ini_schema_t *s = c->schema;
    for (size_t i = 0; i < s->delegate_count; i++) {
        const ini_delegate_t *d = &s->delegates[i];
        if (strcmp(d->section, section) != 0) {
            continue;
        }
        char msg[256] = "";
        int rc = d->set(d->target, key, value, msg, sizeof msg);
        if (rc == 1) {
            fail_line(c, "[%s] %s: unknown key", section, key);
            return 0;
        }
        if (rc != 0) {
            fail_line(c, "[%s] %s: %s", section, key, msg[0] != '\0' ? msg : "bad value");
            return 0;
        }
        return 1;
    }
    return -1; /* not a delegated section */
}

static int handler(void *user, const char *section, const char *key, const char *value)
{
    load_ctx_t *c = user;
    if (c->failed) {
        return 0;
    }
    if (section[0] == '\0') {
        fail_line(c, "%s: key outside any [section]", key);
        return 0;
    }
    if (record_seen(c, section, key) != 0) {
        return 0;
    }
    int drc = delegate_set(c, section, key, value);
    if (drc >= 0) {
        return drc;
    }
    const ini_schema_t *s = c->schema;
    const key_desc_t *d = key_table_find(s->keys, s->key_count, section, key);
    if (d == NULL) {
        fail_line(c, "[%s] %s: unknown key", section, key);
        return 0;
    }
    char msg[256];
    if (key_table_set(d, s->target, value, msg, sizeof msg) != 0) {
        fail_line(c, "[%s] %s: %s", section, key, msg);
        return 0;
    }
    return 1;
}

int ini_load(const char *path, const ini_schema_t *schema, ini_seen_t *seen, char *err,
             size_t err_len)
{
    load_ctx_t c;
    memset(&c, 0, sizeof c);
    memset(seen, 0, sizeof *seen);
    c.path = path;
    c.schema = schema;
    c.seen = seen;
    c.err = err;
    c.err_len = err_len;
    err[0] = '\0';
    c.fp = fopen(path, "r");
    if (c.fp == NULL) {
        (void)snprintf(err, err_len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    /* Continuation lines would merge text into the previous value. */
    ini_allow_multiline = false;
    ini_stop_on_first_error = true;
    int rc = ini_parse_stream(counting_reader, &c, handler, &c);
    int read_error = ferror(c.fp);
    int saved_errno = errno;
    (void)fclose(c.fp);
    if (c.failed) {
        return -1;
    }
    if (read_error) {
        (void)snprintf(err, err_len, "%s: cannot read: %s", path, strerror(saved_errno));
        return -1;
    }
    if (rc > 0) {
        (void)snprintf(err, err_len, "%s:%d: syntax error (expected [section] or key = value)",
                       path, rc);
        return -1;
    }
    if (rc != 0) {
        (void)snprintf(err, err_len, "%s: cannot parse (inih error %d)", path, rc);
        return -1;
    }
    return 0;
}

int ini_seen_line(const ini_seen_t *seen, const char *section, const char *key)
{
    for (size_t i = 0; i < seen->count; i++) {
        if (strcmp(seen->keys[i].section, section) == 0 && strcmp(seen->keys[i].key, key) == 0) {
            return seen->keys[i].line;
        }
    }
    return 0;
}

void ini_key_error(char *err, size_t err_len, const char *path, const ini_seen_t *seen,
                   const char *section, const char *key, const char *msg)
{
    int line = ini_seen_line(seen, section, key);
    if (line > 0) {
        (void)snprintf(err, err_len, "%s:%d: [%s] %s: %s", path, line, section, key, msg);
    } else {
        (void)snprintf(err, err_len, "%s: [%s] %s: %s", path, section, key, msg);
    }
}
