/*
 * campaign_manifest.h -- DIR/manifest.tsv of `campaign --out DIR`: what
 * the output directory holds, one row per run.
 *
 *   # skidproof campaign manifest 1
 *   scenario<TAB>input_sha256<TAB>status<TAB>files
 *   dry_on<TAB>9f86d0...<TAB>ok<TAB>trace.csv,summary.json
 *
 * input_sha256 is the SHA-256 of the scenario file's bytes; status is ok,
 * failed (simulation or output error: no files) or interrupted (running
 * when the campaign was stopped: no files); files are the outputs in
 * DIR/<scenario>/, comma-separated, "-" for none. The scenario name is
 * written with \\, \t, \n and \r escaped, as in the usual TSV text form.
 *
 * The campaign rewrites the whole file atomically (temporary + rename)
 * after every run it completes, so the manifest on disk only ever lists
 * runs whose outputs are complete; `campaign --resume` reads it back.
 */
#ifndef SKIDPROOF_CAMPAIGN_MANIFEST_H
#define SKIDPROOF_CAMPAIGN_MANIFEST_H

#include <stddef.h>

#include "scenario_ini.h"
#include "scenario_list.h"
#include "sha256.h"

#define MANIFEST_NAME "manifest.tsv"
#define MANIFEST_FILES_MAX 128

typedef enum manifest_status {
    MANIFEST_OK,
    MANIFEST_FAILED,
    MANIFEST_INTERRUPTED
} manifest_status_t;

typedef struct manifest_row {
    char name[SCENARIO_NAME_MAX];
    char input_sha256[SHA256_HEX_LEN];
    manifest_status_t status;
    char files[MANIFEST_FILES_MAX]; /* "trace.csv,summary.json", "" for none */
} manifest_row_t;

typedef struct manifest {
    manifest_row_t rows[SCENARIO_LIST_MAX];
    size_t count;
} manifest_t;

/* "ok", "failed", "interrupted". */
const char *manifest_status_name(manifest_status_t status);

/* Read path into *m. 0 ok; 1 when the file does not exist (*m empty); -1
 * with "path:line: column: ..." in err for anything else. */
int manifest_read(const char *path, manifest_t *m, char *err, size_t err_len);

/* Write *m to dir/manifest.tsv atomically. 0 ok, -1 with a message. */
int manifest_write(const char *dir, const manifest_t *m, char *err, size_t err_len);

/* The row named name, or NULL. */
const manifest_row_t *manifest_find(const manifest_t *m, const char *name);

#endif /* SKIDPROOF_CAMPAIGN_MANIFEST_H */
