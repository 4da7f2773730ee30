/*
 * ini_loader.h -- load an INI file into a struct through a key table, on
 * top of libinih.
 *
 * Debian's libinih is built without INI_HANDLER_LINENO, so the loader feeds
 * inih through its own line reader (ini_parse_stream) and counts lines
 * there; the reader also rejects unknown [sections] (inih does not report
 * section headers to the handler) and over-long lines (inih would split
 * them silently).
 *
 * Every error message starts with "path:line: [section] key: " (or
 * "path: " when no line applies), e.g.
 *   scenarios/wet.ini:12: [runway] mu_max: value 1.7 out of range [0.05, 1.2]
 */
#ifndef SKIDPROOF_INI_LOADER_H
#define SKIDPROOF_INI_LOADER_H

#include <stddef.h>

#include "key_table.h"

#define INI_LOADER_MAX_SEEN 256  /* distinct keys one file may set */
#define INI_LOADER_NAME_MAX 64   /* longest section or key name */
#define INI_LOADER_MAX_BYTES 1048576 /* longest file read: 1 MiB, some 200 times a scenario */

/* A section handled by another module's setter (e.g. [abs] by
 * abs_config_set). Returns 0 ok, 1 unknown key, 2 bad value (msg says why). */
typedef int (*ini_delegate_fn)(void *target, const char *key, const char *value,
                               char *msg, size_t msg_len);

typedef struct ini_delegate {
    const char *section;
    ini_delegate_fn set;
    void *target;
} ini_delegate_t;

typedef struct ini_schema {
    const key_desc_t *keys; /* table of this file's own keys */
    size_t key_count;
    void *target;           /* struct the table's offsets refer to */
    const ini_delegate_t *delegates;
    size_t delegate_count;
} ini_schema_t;

typedef struct ini_seen_key {
    char section[INI_LOADER_NAME_MAX];
    char key[INI_LOADER_NAME_MAX];
    int line;
} ini_seen_key_t;

/* What the file set, with line numbers, for duplicate detection and for
 * cross-field checks that must name a line. */
typedef struct ini_seen {
    ini_seen_key_t keys[INI_LOADER_MAX_SEEN];
    size_t count;
} ini_seen_t;

/* Parse path into schema->target (already holding the defaults).
 * 0 ok; -1 on any error, message in err. seen may not be NULL. */
int ini_load(const char *path, const ini_schema_t *schema, ini_seen_t *seen,
             char *err, size_t err_len);

/* Line where section/key was set, 0 if the file did not set it. */
int ini_seen_line(const ini_seen_t *seen, const char *section, const char *key);

/* Format "path:line: [section] key: " + msg into err (line from seen, or
 * "path: [section] key: " if the key kept its default). */
void ini_key_error(char *err, size_t err_len, const char *path, const ini_seen_t *seen,
                   const char *section, const char *key, const char *msg);

#endif /* SKIDPROOF_INI_LOADER_H */
