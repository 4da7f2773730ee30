/* cli_jobs.c -- see cli.h (cli_default_jobs, cli_take_jobs). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "campaign_pool.h"
#include "cli.h"

unsigned cli_default_jobs(void)
{
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    if (cores < 1) {
        return 1;
    }
    return cores > CAMPAIGN_POOL_MAX_WORKERS ? CAMPAIGN_POOL_MAX_WORKERS : (unsigned)cores;
}

int cli_take_jobs(const char *cmd, int argc, char **argv, int *i, unsigned *jobs)
{
    const char *arg = argv[*i];
    const char *value = NULL;
    if (strcmp(arg, "-j") == 0 || strcmp(arg, "--jobs") == 0) {
        if (*i + 1 >= argc) {
            (void)fprintf(stderr, "skidproof %s: %s needs a number of jobs\n", cmd, arg);
            return -1;
        }
        value = argv[++(*i)];
    } else if (strncmp(arg, "-j", 2) == 0) { /* -jN: "-j" alone was taken above */
        value = arg + 2;
    } else if (strncmp(arg, "--jobs=", 7) == 0) {
        value = arg + 7;
    } else {
        return 0;
    }
    char *end = NULL;
    long n = strtol(value, &end, 10);
    if (end == value || *end != '\0' || n < 1 || n > CAMPAIGN_POOL_MAX_WORKERS) {
        (void)fprintf(stderr, "skidproof %s: -j: value '%s': not a whole number in [1, %d]\n",
                      cmd, value, CAMPAIGN_POOL_MAX_WORKERS);
        return -1;
    }
    *jobs = (unsigned)n;
    return 1;
}
