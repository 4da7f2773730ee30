/*
 * campaign_table.h -- the results of a campaign: the per-scenario table
 * (stdout and campaign.csv) and the per-group off / ideal / on comparison.
 */
#ifndef SKIDPROOF_CAMPAIGN_TABLE_H
#define SKIDPROOF_CAMPAIGN_TABLE_H

#include <stddef.h>
#include <stdio.h>

#include "run_one.h"
#include "scenario_ini.h"
#include "sha256.h"

typedef enum campaign_state {
    CAMPAIGN_PENDING,     /* not run (yet) */
    CAMPAIGN_DONE,        /* ran in this campaign: result holds its outcome */
    CAMPAIGN_SKIPPED,     /* --resume: complete on disk, result read back */
    CAMPAIGN_INTERRUPTED  /* killed when the campaign was stopped */
} campaign_state_t;

typedef struct campaign_entry {
    const char *path;      /* scenario file */
    scenario_file_t file;  /* as loaded */
    char input_sha256[SHA256_HEX_LEN]; /* of the file's bytes (with --out) */
    campaign_state_t state;
    run_result_t result;
} campaign_entry_t;

/* Human-readable results table. 0 ok, -1 write error. */
int campaign_print_table(FILE *fp, const campaign_entry_t *e, size_t n);

/* One row per group, stop distances of off / ideal / on side by side.
 * 0 ok, -1 write error. */
int campaign_print_comparison(FILE *fp, const campaign_entry_t *e, size_t n);

/* The results table as CSV (header with units). 0 ok, -1 write error. */
int campaign_write_csv(FILE *fp, const campaign_entry_t *e, size_t n);

#endif /* SKIDPROOF_CAMPAIGN_TABLE_H */
