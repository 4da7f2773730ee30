/* main.c -- skidproof entry point: dispatch to the subcommands (cli.h). */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

void cli_print_help(void)
{
    (void)fputs(
        "usage: skidproof COMMAND [ARGS]\n"
        "\n"
        "Closed-loop landing/braking simulator for an aircraft anti-skid (ABS) unit.\n"
        "\n"
        "commands:\n"
        "  run SCENARIO.ini [--out DIR]      simulate one scenario; with --out write\n"
        "                                    DIR/trace.csv and DIR/summary.json\n"
        "  campaign DIR|FILES... [--out DIR] simulate every DIR/*.ini (sorted) or the\n"
        "                                    given files; print a results table and a\n"
        "                                    per-runway off/ideal/on comparison; with\n"
        "                                    --out write DIR/campaign.csv, one\n"
        "                                    DIR/<scenario>/ folder per scenario and\n"
        "                                    DIR/manifest.tsv (the DIR is locked)\n"
        "    -j N, --jobs N                  N runs at a time (default: online cores);\n"
        "                                    the results do not depend on N\n"
        "    --progress | --quiet            progress line on stderr: forced | never\n"
        "                                    (default: when stderr is a terminal)\n"
        "    --resume                        skip runs the manifest lists as complete\n"
        "                                    for an unchanged scenario file\n"
        "  mc SPEC.ini --samples N --out DIR Monte-Carlo: N samples of SPEC.ini, its\n"
        "                                    [dispersion] keys drawn from (seed, sample);\n"
        "                                    write DIR/samples.csv (a row per sample) and\n"
        "                                    DIR/stats.json (the DIR is locked)\n"
        "    --seed S                        the run's seed, 0..4294967295 (default 1)\n"
        "    --runway-m M                    runway available: P(stop beyond M) in stats\n"
        "    -j N, --progress | --quiet      as for campaign; results do not depend on N\n"
        "    --sample K                      sample K alone: DIR/sample_K/scenario.ini,\n"
        "                                    trace.csv, summary.json; its row on stdout\n"
        "  search SPEC.ini --out DIR         worst-case search: NLopt minimises the\n"
        "                                    [search] objective over its key ranges;\n"
        "                                    write DIR/evals.csv (a row per evaluation),\n"
        "                                    DIR/search.json and DIR/worst.ini (runnable)\n"
        "    --evals N                       evaluations over all starts (default: the\n"
        "                                    spec's max_evals)\n"
        "    --seed S                        the optimisers' seed, 0..4294967295 (default 1)\n"
        "    -j N                            starts at a time; results do not depend on N\n"
        "  keys                              print the scenario key reference (Markdown)\n"
        "  unit --listen unix:PATH|tcp:HOST:PORT|serial:DEVICE\n"
        "                                    serve the controller as a unit of its own\n"
        "                                    (docs/protocol.md) for abs_unit = external;\n"
        "                                    serial: a tty device, or else a new pty\n"
        "                                    with DEVICE made a link to its slave\n"
        "    --baud B                        serial line rate, 8N1 (default 115200)\n"
        "    --params SCENARIO.ini           the unit's parameters: that file's [abs]\n"
        "                                    (default: the built-in defaults)\n"
        "    --sessions N                    exit after N runs (default: until SIGTERM)\n"
        "    --timeout-us T                  close a session silent for T us (default 10 s)\n"
        "  --help, -h                        this text\n"
        "  --version                         print the version\n"
        "\n"
        "Outputs are written to temporary files and renamed into place only when\n"
        "complete: a failed run leaves earlier outputs untouched.\n"
        "\n"
        "exit status:\n"
        "  0  success\n"
        "  1  a scenario was read but its simulation failed\n"
        "  2  usage error or bad input (scenario file unreadable, unknown key,\n"
        "     malformed or out-of-range value; the message names file:line: [section] key)\n"
        "  3  output error (cannot create or write under --out, or another\n"
        "     campaign holds its lock)\n"
        "  a campaign exits with the highest status of its scenarios; mc exits 1\n"
        "  when a sample failed (its row says INVALID or SIM-FAIL; outputs written),\n"
        "  search likewise for an evaluation;\n"
        "  130 / 143 when stopped by SIGINT / SIGTERM.\n"
        "\n"
        "Scenario keys: docs/scenarios.md (or `skidproof keys`).\n",
        stdout);
}

void cli_set_msg(char *buf, size_t len, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    /* clang-analyzer reports ap as uninitialised right after va_start (a
     * false positive of its valist checker on x86-64's array-typed va_list). */
    int n = vsnprintf(buf, len, fmt, ap); // NOLINT(clang-analyzer-valist.Uninitialized)
    va_end(ap);
    if (n >= 0 && (size_t)n >= len && len > 4) {
        memcpy(buf + len - 4, "...", 4);
    }
}

int cli_worse_exit(int a, int b)
{
    return a > b ? a : b;
}

int cli_take_out_option(int argc, char **argv, int *i, const char **out_dir)
{
    const char *arg = argv[*i];
    if (strncmp(arg, "--out=", 6) == 0) {
        if (arg[6] == '\0') {
            (void)fprintf(stderr, "skidproof: --out needs a directory\n");
            return -1;
        }
        *out_dir = arg + 6;
        return 1;
    }
    if (strcmp(arg, "--out") != 0) {
        return 0;
    }
    if (*i + 1 >= argc || argv[*i + 1][0] == '\0') {
        (void)fprintf(stderr, "skidproof: --out needs a directory\n");
        return -1;
    }
    *out_dir = argv[*i + 1];
    (*i)++;
    return 1;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        cli_print_help();
        return CLI_EXIT_USAGE;
    }
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
        cli_print_help();
        return CLI_EXIT_OK;
    }
    if (strcmp(cmd, "--version") == 0) {
        (void)printf("skidproof %s\n", SKIDPROOF_VERSION);
        return CLI_EXIT_OK;
    }
    if (strcmp(cmd, "run") == 0) {
        return cli_cmd_run(argc - 1, argv + 1);
    }
    if (strcmp(cmd, "campaign") == 0) {
        return cli_cmd_campaign(argc - 1, argv + 1);
    }
    if (strcmp(cmd, "mc") == 0) {
        return cli_cmd_mc(argc - 1, argv + 1);
    }
    if (strcmp(cmd, "search") == 0) {
        return cli_cmd_search(argc - 1, argv + 1);
    }
    if (strcmp(cmd, "unit") == 0) {
        return cli_cmd_unit(argc - 1, argv + 1);
    }
    if (strcmp(cmd, "keys") == 0) {
        return cli_cmd_keys(argc - 1, argv + 1);
    }
    (void)fprintf(stderr, "skidproof: unknown command '%s' (try --help)\n", cmd);
    return CLI_EXIT_USAGE;
}
