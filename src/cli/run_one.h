/*
 * run_one.h -- simulate one loaded scenario and (optionally) write its
 * outputs atomically: DIR/trace.csv and DIR/summary.json appear together
 * or not at all.
 */
#ifndef SKIDPROOF_RUN_ONE_H
#define SKIDPROOF_RUN_ONE_H

#include <stddef.h>

#include "hil_client.h"
#include "scenario_ini.h"
#include "sim.h"

#define RUN_ERR_MAX 1024
/* What a successful run writes into its folder (the manifest's files). */
#define RUN_ONE_TRACE "trace.csv"
#define RUN_ONE_SUMMARY "summary.json"
#define RUN_ONE_FILES RUN_ONE_TRACE "," RUN_ONE_SUMMARY

typedef struct run_result {
    int status;            /* CLI_EXIT_* */
    sim_summary_t summary; /* valid when status is CLI_EXIT_OK */
    const hil_rt_t *rt;    /* an external unit's real-time record (rt->on), else NULL */
    char err[RUN_ERR_MAX]; /* message when status != 0 */
} run_result_t;

/* Run f (loaded from source_path). out_dir NULL: no files. Fills *r and
 * returns r->status. */
int run_one(const scenario_file_t *f, const char *source_path, const char *out_dir,
            run_result_t *r);

#endif /* SKIDPROOF_RUN_ONE_H */
