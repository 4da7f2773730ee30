/*
 * cli_out.c -- the --out directory of the commands that own one (mc,
 * search): created, locked against a second run, swept of what a killed run
 * left. Contract: cli.h.
 */
#include <stdio.h>

#include "cli.h"
#include "out_file.h"
#include "out_guard.h"
#include "run_one.h"

int cli_open_out(const char *dir, int *lock_fd)
{
    char err[RUN_ERR_MAX];
    size_t removed = 0;
    size_t left = 0;
    if (out_dir_make(dir, err, sizeof err) != 0 || out_dir_lock(dir, lock_fd, err, sizeof err) != 0
        || out_sweep_temporaries(dir, &removed, &left, err, sizeof err) != 0) {
        (void)fprintf(stderr, "skidproof: %s\n", err);
        return CLI_EXIT_OUTPUT;
    }
    return CLI_EXIT_OK;
}
