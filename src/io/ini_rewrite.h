/*
 * ini_rewrite.h -- copy an INI file with some keys given new values and
 * one section left out: a Monte-Carlo sample's scenario.ini is its spec
 * without [dispersion] and with the drawn values in place, so that
 * `skidproof run` on it runs exactly the sample.
 *
 * Lines are read as the loader reads them (ini_loader.h: a line is a
 * comment when it starts with ';' or '#', a [section] header, or
 * key = value with the key before the first '=' or ':'). A key the file
 * sets gets its new value on its own line, after a comment saying so; a
 * key the file does not set is appended under its [section] header at the
 * end. Everything else (comments, order, blank lines) is kept. The caller
 * checks the result by loading it.
 */
#ifndef SKIDPROOF_INI_REWRITE_H
#define SKIDPROOF_INI_REWRITE_H

#include <stddef.h>
#include <stdio.h>

#define INI_REWRITE_MAX 40 /* substituted keys */

typedef struct ini_subst {
    const char *section;
    const char *key;
    const char *value; /* INI text */
} ini_subst_t;

/* Copy path to out, without the lines of section drop (header and body,
 * wherever it appears; NULL: drop nothing) and with subs[0..n) in place.
 * note is written as a comment on the first line and on the line before
 * each replaced value (";" + note). 0 ok; -1 with a message in err (the
 * file cannot be read, or a write failed). */
int ini_rewrite(const char *path, FILE *out, const char *drop, const ini_subst_t *subs, size_t n,
                const char *note, char *err, size_t err_len);

#endif /* SKIDPROOF_INI_REWRITE_H */
