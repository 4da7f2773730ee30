/* campaign_manifest.c -- see campaign_manifest.h. */
#include "campaign_manifest.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "out_file.h"

#define MANIFEST_MAGIC "# skidproof campaign manifest 1"
#define MANIFEST_HEADER "scenario\tinput_sha256\tstatus\tfiles"
#define MANIFEST_LINE_MAX 1024

static const char *const status_names[] = {"ok", "failed", "interrupted"};

const char *manifest_status_name(manifest_status_t status)
{
    return status_names[status];
}

const manifest_row_t *manifest_find(const manifest_t *m, const char *name)
{
    for (size_t i = 0; i < m->count; i++) {
        if (strcmp(m->rows[i].name, name) == 0) {
            return &m->rows[i];
        }
    }
    return NULL;
}

/* Write errors stick to the stream (ferror) and are reported by
 * out_set_commit, so the writers below need not check each call. */
static void write_escaped(FILE *fp, const char *s)
{
    for (const char *p = s; *p != '\0'; p++) {
        switch (*p) {
        case '\\': (void)fputs("\\\\", fp); break;
        case '\t': (void)fputs("\\t", fp); break;
        case '\n': (void)fputs("\\n", fp); break;
        case '\r': (void)fputs("\\r", fp); break;
        default: (void)fputc(*p, fp); break;
        }
    }
}

static void write_rows(FILE *fp, const manifest_t *m)
{
    (void)fputs(MANIFEST_MAGIC "\n" MANIFEST_HEADER "\n", fp);
    for (size_t i = 0; i < m->count; i++) {
        const manifest_row_t *r = &m->rows[i];
        write_escaped(fp, r->name);
        (void)fprintf(fp, "\t%s\t%s\t%s\n", r->input_sha256, manifest_status_name(r->status),
                      r->files[0] != '\0' ? r->files : "-");
    }
}

int manifest_write(const char *dir, const manifest_t *m, char *err, size_t err_len)
{
    out_set_t set;
    out_set_init(&set);
    FILE *fp = out_set_open(&set, dir, MANIFEST_NAME, err, err_len);
    if (fp == NULL) {
        return -1;
    }
    write_rows(fp, m);
    return out_set_commit(&set, err, err_len);
}

typedef struct reader {
    const char *path;
    int line;
    char *err;
    size_t err_len;
} reader_t;

static int bad(const reader_t *r, const char *column, const char *what)
{
    (void)snprintf(r->err, r->err_len, "%s:%d: %s: %s", r->path, r->line, column, what);
    return -1;
}

static int unescape_name(const reader_t *r, const char *s, char *out, size_t len)
{
    size_t n = 0;
    for (const char *p = s; *p != '\0'; p++) {
        char c = *p;
        if (c == '\\') {
            p++;
            switch (*p) {
            case '\\': c = '\\'; break;
            case 't': c = '\t'; break;
            case 'n': c = '\n'; break;
            case 'r': c = '\r'; break;
            default: return bad(r, "scenario", "bad escape (\\\\, \\t, \\n or \\r)");
            }
        }
        if (n + 1 >= len) {
            return bad(r, "scenario", "name too long");
        }
        out[n++] = c;
    }
    if (n == 0) {
        return bad(r, "scenario", "empty name");
    }
    out[n] = '\0';
    return 0;
}

static int parse_hash(const reader_t *r, const char *s, char *out)
{
    if (strlen(s) != SHA256_HEX_LEN - 1 || strspn(s, "0123456789abcdef") != SHA256_HEX_LEN - 1) {
        return bad(r, "input_sha256", "not 64 lower-case hex digits");
    }
    memcpy(out, s, SHA256_HEX_LEN);
    return 0;
}

static int parse_status(const reader_t *r, const char *s, manifest_status_t *out)
{
    for (unsigned k = 0; k < 3u; k++) {
        if (strcmp(s, status_names[k]) == 0) {
            *out = (manifest_status_t)k;
            return 0;
        }
    }
    return bad(r, "status", "not ok, failed or interrupted");
}

/* "trace.csv,summary.json" or "-": plain file names, no path. */
static int parse_files(const reader_t *r, const char *s, char *out, size_t len)
{
    if (strcmp(s, "-") == 0) {
        out[0] = '\0';
        return 0;
    }
    if (s[0] == '\0' || strlen(s) >= len || strpbrk(s, "/\\") != NULL || s[0] == ','
        || s[strlen(s) - 1] == ',' || strstr(s, ",,") != NULL) {
        return bad(r, "files", "not '-' or a comma-separated list of file names");
    }
    memcpy(out, s, strlen(s) + 1);
    return 0;
}

static int parse_row(const reader_t *r, char *line, manifest_t *m)
{
    char *col[4];
    col[0] = line;
    for (int k = 1; k < 4; k++) {
        char *tab = strchr(col[k - 1], '\t');
        if (tab == NULL) {
            return bad(r, "(row)", "expected 4 tab-separated columns");
        }
        *tab = '\0';
        col[k] = tab + 1;
    }
    if (strchr(col[3], '\t') != NULL) {
        return bad(r, "(row)", "expected 4 tab-separated columns");
    }
    if (m->count >= SCENARIO_LIST_MAX) {
        return bad(r, "(row)", "too many rows");
    }
    manifest_row_t *row = &m->rows[m->count];
    if (unescape_name(r, col[0], row->name, sizeof row->name) != 0
        || parse_hash(r, col[1], row->input_sha256) != 0
        || parse_status(r, col[2], &row->status) != 0
        || parse_files(r, col[3], row->files, sizeof row->files) != 0) {
        return -1;
    }
    if (manifest_find(m, row->name) != NULL) {
        return bad(r, "scenario", "duplicate row");
    }
    m->count++;
    return 0;
}

static int read_lines(FILE *fp, reader_t *r, manifest_t *m)
{
    char buf[MANIFEST_LINE_MAX];
    while (fgets(buf, sizeof buf, fp) != NULL) {
        r->line++;
        size_t len = strlen(buf);
        if (len == 0 || buf[len - 1] != '\n') {
            return bad(r, "(line)", feof(fp) ? "missing end of line" : "line too long");
        }
        buf[len - 1] = '\0';
        if (r->line == 1 && strcmp(buf, MANIFEST_MAGIC) != 0) {
            return bad(r, "(header)", "not a skidproof campaign manifest (want '" MANIFEST_MAGIC
                                      "')");
        }
        if (r->line == 2 && strcmp(buf, MANIFEST_HEADER) != 0) {
            return bad(r, "(header)", "columns are not scenario, input_sha256, status, files");
        }
        if (r->line > 2 && parse_row(r, buf, m) != 0) {
            return -1;
        }
    }
    if (r->line < 2) {
        return bad(r, "(header)", "truncated: no column header");
    }
    return 0;
}

int manifest_read(const char *path, manifest_t *m, char *err, size_t err_len)
{
    m->count = 0;
    FILE *fp = fopen(path, "r");
    if (fp == NULL) {
        if (errno == ENOENT) {
            return 1;
        }
        (void)snprintf(err, err_len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    reader_t r = {path, 0, err, err_len};
    int rc = read_lines(fp, &r, m);
    if (rc == 0 && ferror(fp) != 0) {
        (void)snprintf(err, err_len, "%s: read error", path);
        rc = -1;
    }
    (void)fclose(fp);
    if (rc != 0) {
        m->count = 0;
    }
    return rc;
}
