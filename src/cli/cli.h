/*
 * cli.h -- the skidproof command: subcommands and exit codes.
 *
 * Exit codes (also in --help and docs/scenarios.md):
 *   0  success
 *   1  a scenario was read but its simulation failed (plant or sim error)
 *   2  usage error or bad input (unknown option, bad or missing scenario file)
 *   3  output error (cannot create or write the --out directory's files)
 * A campaign returns the highest code over its scenarios.
 */
#ifndef SKIDPROOF_CLI_H
#define SKIDPROOF_CLI_H

#include <stddef.h>

#define CLI_EXIT_OK 0
#define CLI_EXIT_SIM 1
#define CLI_EXIT_USAGE 2
#define CLI_EXIT_OUTPUT 3

#define SKIDPROOF_VERSION "0.1.0"

int cli_cmd_run(int argc, char **argv);
int cli_cmd_campaign(int argc, char **argv);
int cli_cmd_keys(int argc, char **argv);
int cli_cmd_mc(int argc, char **argv);
int cli_cmd_search(int argc, char **argv);
int cli_cmd_unit(int argc, char **argv);
void cli_print_help(void);

/* Parse "--out DIR" / "--out=DIR" at argv[*i]; returns 1 if consumed (and
 * advances *i past the value), 0 if argv[*i] is not --out, -1 if the value
 * is missing (message printed). */
int cli_take_out_option(int argc, char **argv, int *i, const char **out_dir);

/* Create and lock --out DIR and remove the temporaries a killed run left
 * there: CLI_EXIT_OK, or CLI_EXIT_OUTPUT with the reason printed. The lock
 * is held while *lock_fd stays open. */
int cli_open_out(const char *dir, int *lock_fd);

/* Worker processes by default: the online cores (at most the pool's limit). */
unsigned cli_default_jobs(void);

/* -j N, -jN, --jobs N, --jobs=N at argv[*i] of command cmd: 1 consumed
 * (*i advanced past a separate value), 0 not this option, -1 bad value
 * (message printed). */
int cli_take_jobs(const char *cmd, int argc, char **argv, int *i, unsigned *jobs);

/* "skidproof CMD: " + fmt with arg + " (try --help)" on stderr; returns
 * CLI_EXIT_USAGE. */
int cli_usage(const char *cmd, const char *fmt, const char *arg);

/* "--name V" or "--name=V" at argv[*i] of command cmd: 1 with *value set
 * (*i advanced past a separate value), 0 not this option, -1 value
 * missing (message printed). */
int cli_take_value(const char *cmd, int argc, char **argv, int *i, const char *name,
                   const char **value);

/* text as a whole number in [0, max] into *out: 0 ok, -1 (message naming
 * the option printed). */
int cli_take_whole(const char *cmd, const char *name, const char *text, unsigned long max,
                   unsigned long *out);

/* snprintf into buf; on truncation the text ends in "..." so a cut
 * message is recognisable. */
void cli_set_msg(char *buf, size_t len, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Larger of two exit codes (campaign aggregation). */
int cli_worse_exit(int a, int b);

#endif /* SKIDPROOF_CLI_H */
