/* cmd_search.c -- `skidproof search SPEC.ini --out DIR [--evals N]
 * [--seed S] [-j N]`: options, the spec, and the output directory's lock
 * (the campaign's: one writer per directory), then search_run_all
 * (search_cli.h). */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "out_file.h"
#include "out_guard.h"
#include "run_one.h"
#include "search_cli.h"

#define CMD "search"

/* The numeric options; 1 consumed, 0 not one of them, -1 bad. */
static int take_number(int argc, char **argv, int *i, search_options_t *opt)
{
    const char *v = NULL;
    unsigned long n = 0;
    int took = cli_take_value(CMD, argc, argv, i, "--evals", &v);
    if (took != 0) {
        if (took < 0 || cli_take_whole(CMD, "--evals", v, SEARCH_EVALS_MAX, &n) != 0) {
            return -1;
        }
        if (n == 0) {
            return -cli_usage(CMD, "--evals: %s: need at least 1", v);
        }
        opt->evals = n;
        return 1;
    }
    if ((took = cli_take_value(CMD, argc, argv, i, "--seed", &v)) != 0) {
        if (took < 0 || cli_take_whole(CMD, "--seed", v, 4294967295UL, &n) != 0) {
            return -1;
        }
        opt->seed = (uint32_t)n;
        return 1;
    }
    return 0;
}

static int parse_args(int argc, char **argv, search_options_t *opt)
{
    for (int i = 1; i < argc; i++) {
        int took = cli_take_out_option(argc, argv, &i, &opt->out_dir);
        if (took == 0) {
            took = cli_take_jobs(CMD, argc, argv, &i, &opt->jobs);
        }
        if (took == 0) {
            took = take_number(argc, argv, &i, opt);
        }
        if (took < 0) {
            return CLI_EXIT_USAGE;
        }
        if (took > 0) {
            continue;
        }
        if (argv[i][0] == '-' || opt->spec_path != NULL) {
            return cli_usage(CMD, "unexpected argument '%s'", argv[i]);
        }
        opt->spec_path = argv[i];
    }
    if (opt->spec_path == NULL) {
        return cli_usage(CMD, "%smissing SPEC.ini", "");
    }
    if (opt->out_dir == NULL) {
        return cli_usage(CMD, "%s--out DIR is required", "");
    }
    return CLI_EXIT_OK;
}

int cli_cmd_search(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            cli_print_help();
            return CLI_EXIT_OK;
        }
    }
    search_options_t opt = {NULL, NULL, 0, 1, cli_default_jobs()};
    int status = parse_args(argc, argv, &opt);
    if (status != CLI_EXIT_OK) {
        return status;
    }
    static search_spec_t spec;
    char err[RUN_ERR_MAX];
    if (search_spec_load(opt.spec_path, &spec, err, sizeof err) != 0
        || search_check_algorithms(&spec, err, sizeof err) != 0) {
        (void)fprintf(stderr, "skidproof: %s\n", err);
        return CLI_EXIT_USAGE;
    }
    if (opt.evals > 0) {
        spec.max_evals = opt.evals;
    }
    if (spec.starts > spec.max_evals) {
        char starts[32];
        (void)snprintf(starts, sizeof starts, "%zu", spec.starts);
        return cli_usage(CMD, "--evals: fewer evaluations than the spec's %s starts", starts);
    }
    int lock_fd = -1;
    status = cli_open_out(opt.out_dir, &lock_fd);
    if (status == CLI_EXIT_OK) {
        status = search_run_all(&spec, &opt);
    }
    out_dir_unlock(lock_fd);
    return status;
}
