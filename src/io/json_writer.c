/* json_writer.c -- see json_writer.h. */
#include "json_writer.h"

#include <math.h>

#include "utf8.h"

int json_write_string(FILE *fp, const char *s)
{
    if (fputc('"', fp) == EOF) {
        return -1;
    }
    const unsigned char *p = (const unsigned char *)s;
    while (*p != '\0') {
        int rc;
        size_t n = utf8_sequence_len(p);
        if (n == 0) {
            /* Not UTF-8 (RFC 8259 requires it): U+FFFD for this byte. */
            if (fputs("\\ufffd", fp) < 0) {
                return -1;
            }
            p++;
            continue;
        }
        if (n > 1) {
            if (fwrite(p, 1, n, fp) != n) {
                return -1;
            }
            p += n;
            continue;
        }
        switch (*p) {
        case '"': rc = fputs("\\\"", fp); break;
        case '\\': rc = fputs("\\\\", fp); break;
        case '\n': rc = fputs("\\n", fp); break;
        case '\r': rc = fputs("\\r", fp); break;
        case '\t': rc = fputs("\\t", fp); break;
        default:
            rc = (*p < 0x20) ? fprintf(fp, "\\u%04x", (unsigned)*p) : fputc(*p, fp);
            break;
        }
        if (rc < 0) {
            return -1;
        }
        p++;
    }
    return fputc('"', fp) == EOF ? -1 : 0;
}

static void check(json_writer_t *w, int rc)
{
    if (rc < 0) {
        w->failed = 1;
    }
}

static void member(json_writer_t *w, const char *key)
{
    check(w, fputs(w->need_comma ? ",\n" : "\n", w->fp));
    for (int i = 0; i < w->depth; i++) {
        check(w, fputs("  ", w->fp));
    }
    check(w, json_write_string(w->fp, key));
    check(w, fputs(": ", w->fp));
    w->need_comma = 1;
}

void json_begin(json_writer_t *w, FILE *fp)
{
    w->fp = fp;
    w->depth = 1;
    w->need_comma = 0;
    w->failed = 0;
    check(w, fputc('{', fp));
}

void json_end(json_writer_t *w)
{
    check(w, fputs("\n}\n", w->fp));
    w->depth = 0;
}

void json_key_object_begin(json_writer_t *w, const char *key)
{
    member(w, key);
    check(w, fputc('{', w->fp));
    w->depth++;
    w->need_comma = 0;
}

void json_object_end(json_writer_t *w)
{
    w->depth--;
    check(w, fputc('\n', w->fp));
    for (int i = 0; i < w->depth; i++) {
        check(w, fputs("  ", w->fp));
    }
    check(w, fputc('}', w->fp));
    w->need_comma = 1;
}

void json_key_string(json_writer_t *w, const char *key, const char *value)
{
    member(w, key);
    check(w, json_write_string(w->fp, value));
}

void json_key_string_list(json_writer_t *w, const char *key, const char *const *items, size_t n)
{
    member(w, key);
    check(w, fputc('[', w->fp) == EOF ? -1 : 0);
    for (size_t i = 0; i < n; i++) {
        if (i > 0) {
            check(w, fputs(", ", w->fp));
        }
        check(w, json_write_string(w->fp, items[i]));
    }
    check(w, fputc(']', w->fp) == EOF ? -1 : 0);
}

void json_key_double(json_writer_t *w, const char *key, double value)
{
    member(w, key);
    if (isfinite(value)) {
        check(w, fprintf(w->fp, "%.17g", value));
    } else {
        check(w, fputs("null", w->fp));
    }
}

void json_key_int(json_writer_t *w, const char *key, long value)
{
    member(w, key);
    check(w, fprintf(w->fp, "%ld", value));
}

void json_key_bool(json_writer_t *w, const char *key, int value)
{
    member(w, key);
    check(w, fputs(value ? "true" : "false", w->fp));
}

int json_ok(const json_writer_t *w)
{
    return !w->failed && !ferror(w->fp);
}
