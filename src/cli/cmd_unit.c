/* cmd_unit.c -- `skidproof unit --listen unix:PATH|tcp:HOST:PORT|serial:DEVICE`:
 * the controller served behind the HIL protocol (src/io/hil_server.h) as a
 * process of its own, for scenarios with abs_unit = external. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "hil_serial.h"
#include "hil_server.h"
#include "scenario_ini.h"

static void on_signal(int sig)
{
    (void)sig;
    hil_server_stop();
}

static int usage(const char *what, const char *arg)
{
    (void)fprintf(stderr, "skidproof unit: %s%s%s (try --help)\n", what, arg ? " " : "",
                  arg ? arg : "");
    return CLI_EXIT_USAGE;
}

/* A whole number in [lo, hi], or -1. */
static long long number(const char *s, long long lo, long long hi)
{
    char *end = NULL;
    long long v = strtoll(s, &end, 10);
    return (end == s || *end != '\0' || v < lo || v > hi) ? -1 : v;
}

int cli_cmd_unit(int argc, char **argv)
{
    static hil_server_opts_t o;
    static scenario_file_t f;
    static char address[HIL_ADDRESS_MAX];
    const char *listen = NULL;
    const char *params = NULL;
    memset(&o, 0, sizeof o);
    o.idle_timeout_us = 10000000;
    o.baud = HIL_BAUD_DEFAULT;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            cli_print_help();
            return CLI_EXIT_OK;
        }
        if (v == NULL) {
            return usage("missing value or unexpected argument:", a);
        }
        if (strcmp(a, "--listen") == 0) {
            listen = v;
        } else if (strcmp(a, "--params") == 0) {
            params = v;
        } else if (strcmp(a, "--sessions") == 0) {
            long long n = number(v, 1, 1000000000);
            if (n < 0) {
                return usage("--sessions needs a whole number >= 1, got", v);
            }
            o.sessions = (long)n;
        } else if (strcmp(a, "--baud") == 0) {
            long long n = number(v, 1200, 4000000);
            if (n < 0 || !hil_baud_supported((long)n)) {
                return usage("--baud needs a termios rate (1200 .. 4000000, e.g. 115200), got", v);
            }
            o.baud = (long)n;
        } else if (strcmp(a, "--timeout-us") == 0) {
            long long n = number(v, 1000, 3600000000LL);
            if (n < 0) {
                return usage("--timeout-us needs a whole number in [1000, 3600000000], got", v);
            }
            o.idle_timeout_us = n;
        } else {
            return usage("unexpected argument", a);
        }
        i++;
    }
    if (listen == NULL) {
        return usage("missing --listen unix:PATH|tcp:HOST:PORT|serial:DEVICE", NULL);
    }
    char err[256];
    if (hil_endpoint_parse(listen, &o.kind, address, sizeof address, err, sizeof err) != 0) {
        return usage(err, NULL);
    }
    o.address = address;
    /* the parameters a scenario would give abs_unit = on; io comes from HELLO */
    scenario_file_default(&f);
    if (params != NULL && scenario_file_load(params, &f, err, sizeof err) != 0) {
        (void)fprintf(stderr, "skidproof unit: %s\n", err);
        return CLI_EXIT_USAGE;
    }
    o.params = f.sc.abs;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    (void)sigaction(SIGINT, &sa, NULL);
    (void)sigaction(SIGTERM, &sa, NULL);
    if (hil_serve(&o, stderr, err, sizeof err) != 0) {
        (void)fprintf(stderr, "skidproof unit: %s\n", err);
        return CLI_EXIT_OUTPUT;
    }
    return CLI_EXIT_OK;
}
