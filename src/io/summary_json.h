/*
 * summary_json.h -- DIR/summary.json of one run: the metrics of
 * sim_summary_t plus the scenario labels and the metric definitions'
 * parameters (stop speed), so the file is self-describing.
 *
 * Distances and times are measured from main-gear touchdown to the moment
 * the ground speed falls below [sim] stop_speed_mps (recorded as
 * stop_speed_mps). A non-finite metric (e.g. no ideal reference) is null.
 */
#ifndef SKIDPROOF_SUMMARY_JSON_H
#define SKIDPROOF_SUMMARY_JSON_H

#include <stdio.h>

#include "hil_client.h"
#include "scenario_ini.h"
#include "sim.h"

/* Name of the unit as written in scenario files: "off", "ideal", "on". */
const char *summary_abs_unit_name(sim_abs_kind_t kind);

/* 0 ok, -1 on write error. source_path may be NULL. */
int summary_json_write(FILE *fp, const scenario_file_t *f, const char *source_path,
                       const sim_summary_t *s);

/* The same, with an "external" record of a real-time run of an external
 * unit when rt is not NULL and rt->on (a lock-step run has none: its
 * summary is byte-identical to the linked unit's). */
int summary_json_write_rt(FILE *fp, const scenario_file_t *f, const char *source_path,
                          const sim_summary_t *s, const hil_rt_t *rt);

#endif /* SKIDPROOF_SUMMARY_JSON_H */
