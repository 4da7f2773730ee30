/*
 * summary_read.h -- read back the metrics of a summary.json written by
 * summary_json_write.
 *
 * The campaign builds its results table and campaign.csv from the
 * summaries on disk, not from memory, so that a resumed campaign (whose
 * skipped runs exist only on disk) and a fresh one produce the same bytes
 * and campaign.csv can never disagree with the scenario folders. The
 * reader knows the writer's layout (one member per line, json_writer.h)
 * and is not a general JSON parser; numbers are read back exactly (the
 * writer uses 17 significant digits), null as NAN.
 */
#ifndef SKIDPROOF_SUMMARY_READ_H
#define SKIDPROOF_SUMMARY_READ_H

#include <stddef.h>

#include "sim.h"

/* Fill *s (zeroed first) with the fields the campaign tables use: unit,
 * stopped, distances, times, efficiency, slip, locked time, pressure,
 * energy, runway mu, touchdown speed and sink rate, violations. 0 ok; -1
 * with "path:line: key: ..." (or "path: missing key 'k'") in err. */
int summary_json_read(const char *path, sim_summary_t *s, char *err, size_t err_len);

#endif /* SKIDPROOF_SUMMARY_READ_H */
