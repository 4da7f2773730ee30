/* cli_args.c -- see cli.h (cli_usage, cli_take_value, cli_take_whole):
 * the option parsing that mc and search share. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

int cli_usage(const char *cmd, const char *fmt, const char *arg)
{
    (void)fprintf(stderr, "skidproof %s: ", cmd);
    (void)fprintf(stderr, fmt, arg);
    (void)fputs(" (try --help)\n", stderr);
    return CLI_EXIT_USAGE;
}

int cli_take_value(const char *cmd, int argc, char **argv, int *i, const char *name,
                   const char **value)
{
    size_t len = strlen(name);
    const char *arg = argv[*i];
    if (strncmp(arg, name, len) != 0 || (arg[len] != '\0' && arg[len] != '=')) {
        return 0;
    }
    if (arg[len] == '=') {
        *value = arg + len + 1;
    } else if (*i + 1 < argc) {
        *value = argv[++(*i)];
    } else {
        *value = "";
    }
    return **value != '\0' ? 1 : -cli_usage(cmd, "%s needs a value", name);
}

int cli_take_whole(const char *cmd, const char *name, const char *text, unsigned long max,
                   unsigned long *out)
{
    char *end = NULL;
    /* strtoul would take "-1" as ULONG_MAX */
    unsigned long v = text[0] == '-' ? 0 : strtoul(text, &end, 10);
    if (end == NULL || end == text || *end != '\0' || v > max) {
        (void)fprintf(stderr, "skidproof %s: %s: value '%s': not a whole number in [0, %lu]\n",
                      cmd, name, text, max);
        return -1;
    }
    *out = v;
    return 0;
}
