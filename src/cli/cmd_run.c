/* cmd_run.c -- `skidproof run SCENARIO.ini [--out DIR]`: one scenario; the
 * summary goes to stdout as JSON, and with --out to DIR/summary.json beside
 * DIR/trace.csv. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "run_one.h"
#include "scenario_ini.h"
#include "summary_json.h"

int cli_cmd_run(int argc, char **argv)
{
    static scenario_file_t f;
    static run_result_t r;
    const char *path = NULL;
    const char *out_dir = NULL;
    for (int i = 1; i < argc; i++) {
        int took = cli_take_out_option(argc, argv, &i, &out_dir);
        if (took < 0) {
            return CLI_EXIT_USAGE;
        }
        if (took > 0) {
            continue;
        }
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            cli_print_help();
            return CLI_EXIT_OK;
        }
        if (argv[i][0] == '-' || path != NULL) {
            (void)fprintf(stderr, "skidproof run: unexpected argument '%s' (try --help)\n",
                          argv[i]);
            return CLI_EXIT_USAGE;
        }
        path = argv[i];
    }
    if (path == NULL) {
        (void)fprintf(stderr, "skidproof run: missing SCENARIO.ini (try --help)\n");
        return CLI_EXIT_USAGE;
    }
    char err[RUN_ERR_MAX];
    if (scenario_file_load(path, &f, err, sizeof err) != 0) {
        (void)fprintf(stderr, "skidproof: %s\n", err);
        return CLI_EXIT_USAGE;
    }
    if (run_one(&f, path, out_dir, &r) != CLI_EXIT_OK) {
        (void)fprintf(stderr, "skidproof: %s\n", r.err);
        return r.status;
    }
    if (r.summary.unit_lost_time_s >= 0.0) {
        (void)fprintf(stderr,
                      "skidproof: warning: the external unit was lost at t = %.4f s (%d missed "
                      "deadlines in a row): the brake in manual braking, antiskid inop, from "
                      "then on\n",
                      r.summary.unit_lost_time_s, r.rt != NULL ? r.rt->lost_after : 0);
    }
    if (summary_json_write_rt(stdout, &f, path, &r.summary, r.rt) != 0 || fflush(stdout) != 0) {
        (void)fprintf(stderr, "skidproof: stdout: write error\n");
        return CLI_EXIT_OUTPUT;
    }
    return CLI_EXIT_OK;
}
