/*
 * json_writer.h -- a minimal streaming JSON writer for flat objects.
 *
 * Strings are escaped per RFC 8259; doubles are written with 17 significant
 * digits (round-trip exact). JSON has no NaN or infinity: a non-finite
 * number is written as null, so the output always parses.
 * Errors are sticky: check json_ok() (or the FILE's ferror) once at the end.
 */
#ifndef SKIDPROOF_JSON_WRITER_H
#define SKIDPROOF_JSON_WRITER_H

#include <stdio.h>

typedef struct json_writer {
    FILE *fp;
    int depth;      /* nesting level, for indentation */
    int need_comma; /* a member was already written at this level */
    int failed;     /* a write failed */
} json_writer_t;

void json_begin(json_writer_t *w, FILE *fp);         /* writes "{" */
void json_end(json_writer_t *w);                     /* writes "}\n" */
void json_key_object_begin(json_writer_t *w, const char *key);
void json_object_end(json_writer_t *w);
void json_key_string(json_writer_t *w, const char *key, const char *value);
void json_key_double(json_writer_t *w, const char *key, double value);
void json_key_int(json_writer_t *w, const char *key, long value);
void json_key_bool(json_writer_t *w, const char *key, int value);
/* "key": ["a", "b"] on one line (n may be 0: []). */
void json_key_string_list(json_writer_t *w, const char *key, const char *const *items, size_t n);
int json_ok(const json_writer_t *w); /* 1 if every write succeeded */

/* Write s as a quoted, escaped JSON string. 0 ok, -1 on write error. */
int json_write_string(FILE *fp, const char *s);

#endif /* SKIDPROOF_JSON_WRITER_H */
