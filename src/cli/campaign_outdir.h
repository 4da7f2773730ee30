/*
 * campaign_outdir.h -- the --out directory of a campaign: lock, cleanup
 * of what a killed campaign left, the manifest (campaign_manifest.h),
 * --resume, and campaign.csv built from the summaries on disk.
 *
 * Order of events, all under the lock:
 *   open:   lock DIR; remove stale temporaries (DIR and this campaign's
 *           scenario folders); remove the old campaign.csv (it would
 *           disagree with folders this campaign rewrites); with --resume
 *           mark the runs the old manifest lists as ok with an unchanged
 *           input hash and whose files exist and read back; write the
 *           manifest with those rows only;
 *   record: after every finished run, rewrite the manifest;
 *   reload: read every ok run's summary.json back (the tables are built
 *           from what is on disk, resumed or not);
 *   csv:    write campaign.csv last, atomically.
 */
#ifndef SKIDPROOF_CAMPAIGN_OUTDIR_H
#define SKIDPROOF_CAMPAIGN_OUTDIR_H

#include <stddef.h>

#include "campaign_manifest.h"
#include "campaign_table.h"

typedef struct campaign_outdir {
    const char *dir;
    int lock_fd;
    int quiet;           /* no note about removed temporaries */
    manifest_t manifest; /* scratch: the rows being written */
} campaign_outdir_t;

/* Everything up to the first run (above). CLI_EXIT_OK, or an exit code
 * with the message printed: CLI_EXIT_OUTPUT (cannot create, locked by
 * another campaign), CLI_EXIT_USAGE (--resume and a malformed manifest). */
int campaign_outdir_open(campaign_outdir_t *o, const char *dir, campaign_entry_t *e, size_t n,
                         int resume, int quiet);

/* Rewrite the manifest from the entries' states. CLI_EXIT_OK or
 * CLI_EXIT_OUTPUT (message printed). */
int campaign_outdir_record(campaign_outdir_t *o, const campaign_entry_t *e, size_t n);

/* Remove what a killed run left in its folder. */
void campaign_outdir_discard_run(const campaign_outdir_t *o, const campaign_entry_t *e);

/* Replace the summary of every ok run by its summary.json. A run whose
 * summary cannot be read becomes an output failure. Returns the worst
 * exit code (message printed). */
int campaign_outdir_reload(const campaign_outdir_t *o, campaign_entry_t *e, size_t n);

/* campaign.csv, atomically. CLI_EXIT_OK or CLI_EXIT_OUTPUT. */
int campaign_outdir_write_csv(const campaign_outdir_t *o, const campaign_entry_t *e, size_t n);

/* Release the lock. */
void campaign_outdir_close(campaign_outdir_t *o);

#endif /* SKIDPROOF_CAMPAIGN_OUTDIR_H */
