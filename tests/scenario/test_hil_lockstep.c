/*
 * test_hil_lockstep.c -- abs_unit = external in lock-step against the unit
 * server gives trace.csv and summary.json byte-identical to abs_unit = on.
 *
 * The unit runs in a child process (fork, then hil_serve: the function
 * `skidproof unit --listen` calls, linked from the same controller archive
 * as abs_unit = on), so every frame really crosses a socket between two
 * processes. Every abs=on scenario of the default campaign (the top-level
 * scenarios/ files named _on.ini) runs twice in this process: once with the
 * linked controller, once through hil_client. The trace rows and the
 * summary are written with the same writers as `skidproof run --out`
 * (trace_csv, summary_json; "source" left out, the one line that names the
 * file) and compared byte for byte, over a Unix socket, over TCP
 * loopback and over a serial line (a pty pair at 4 Mbaud, each frame held
 * for its line time). One more run adds the injected unit reset (FM-36, the RESET
 * message) and a missed period (FM-35, a period index skipped on the wire).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>
#include <glob.h>

#include "hil_client.h"
#include "hil_fake.h"
#include "hil_server.h"
#include "scenario_ini.h"
#include "summary_json.h"
#include "test_files.h"
#include "trace_csv.h"

static char g_dir[TEST_PATH_MAX];

/* trace.csv and summary.json of one run, in memory. */
typedef struct run_bytes {
    char *trace;
    size_t trace_len;
    char *summary;
    size_t summary_len;
} run_bytes_t;

static void run_to_bytes(const scenario_file_t *f, const sim_unit_ops_t *unit, run_bytes_t *out)
{
    static sim_summary_t s;
    char err[512];
    FILE *tr = open_memstream(&out->trace, &out->trace_len);
    assert_non_null(tr);
    assert_int_equal(trace_csv_header(tr), 0);
    int rc = sim_run_with_unit(&f->sc, unit, trace_csv_on_row, tr, &s, err, sizeof err);
    if (rc != SIM_OK) {
        fail_msg("%s: %s", f->name, err);
    }
    assert_int_equal(fclose(tr), 0);
    FILE *sj = open_memstream(&out->summary, &out->summary_len);
    assert_non_null(sj);
    assert_int_equal(summary_json_write(sj, f, NULL, &s), 0);
    assert_int_equal(fclose(sj), 0);
}

/* The linked controller's run of a scenario file, made once and kept for
 * the other transports (the process ends after the tests). */
static const run_bytes_t *linked_run(const char *path, const scenario_file_t *f)
{
    static struct {
        char path[256];
        run_bytes_t bytes;
    } cache[32];
    static size_t n;
    for (size_t i = 0; i < n; i++) {
        if (strcmp(cache[i].path, path) == 0) {
            return &cache[i].bytes;
        }
    }
    assert_true(n < sizeof cache / sizeof cache[0]);
    assert_true(strlen(path) < sizeof cache[n].path);
    (void)strcpy(cache[n].path, path);
    run_to_bytes(f, NULL, &cache[n].bytes);
    return &cache[n++].bytes;
}

/* Socket paths live in the scratch dir: they must fit sun_path. */
static void set_address(hil_external_t *x, const char *a)
{
    size_t n = strlen(a);
    assert_true(n < sizeof x->address);
    memcpy(x->address, a, n + 1);
}

static pid_t start_unit_baud(hil_transport_kind_t kind, const char *address, long baud,
                             const abs_params_t *p, long sessions)
{
    pid_t pid = hil_fake_start_unit(kind, address, baud, p, sessions);
    assert_true(pid >= 0);
    return pid;
}

/* A unit process serving `sessions` runs on the endpoint. */
static pid_t start_unit(hil_transport_kind_t kind, const char *address, const abs_params_t *p,
                        long sessions)
{
    return start_unit_baud(kind, address, 0, p, sessions);
}

static void wait_unit(pid_t pid)
{
    int st = 0;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_true(WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), 0);
}

static void compare_one(const char *path, hil_transport_kind_t kind, const char *address,
                        long baud, int with_unit_faults)
{
    static scenario_file_t f;
    char err[512];
    if (scenario_file_load(path, &f, err, sizeof err) != 0) {
        fail_msg("%s", err);
    }
    assert_int_equal(f.sc.abs_unit, SIM_ABS_ON);
    if (with_unit_faults) {
        f.sc.faults.unit_reset_time_s = 3.0;
        f.sc.faults.missed_period_time_s = 2.5;
        /* a failure latched before the reset: both units keep it (SR-22) */
        f.sc.faults.pressure_zero_time_s = 1.0;
    }
    run_bytes_t on, ext;
    const run_bytes_t *linked = &on;
    if (with_unit_faults) {
        run_to_bytes(&f, NULL, &on);
    } else {
        linked = linked_run(path, &f); /* the same for every transport */
    }

    pid_t pid = start_unit_baud(kind, address, baud, &f.sc.abs, 1);
    hil_external_t x;
    hil_external_default(&x);
    x.enabled = 1;
    x.transport = kind;
    x.baud = baud;
    set_address(&x, address);
    x.timeout_us = 2000000;
    static hil_client_t c;
    sim_unit_ops_t ops;
    if (hil_client_open(&c, &x, f.sc.sim.control_period_s, &ops, err, sizeof err) != 0) {
        (void)kill(pid, SIGKILL);
        fail_msg("connect: %s", err);
    }
    run_to_bytes(&f, &ops, &ext);
    hil_client_close(&c);
    wait_unit(pid);

    assert_true(linked->trace_len > 1000);
    assert_int_equal(linked->trace_len, ext.trace_len);
    assert_memory_equal(linked->trace, ext.trace, linked->trace_len);
    assert_int_equal(linked->summary_len, ext.summary_len);
    assert_memory_equal(linked->summary, ext.summary, linked->summary_len);
    if (with_unit_faults) {
        free(on.trace);
        free(on.summary);
    }
    free(ext.trace);
    free(ext.summary);
}

/* Every abs=on scenario of the default campaign (the top-level scenarios/ files named _on.ini). */
static void compare_campaign(hil_transport_kind_t kind, const char *address, long baud)
{
    glob_t g;
    assert_int_equal(glob("scenarios/*_on.ini", 0, NULL, &g), 0);
    assert_true(g.gl_pathc >= 5);
    for (size_t i = 0; i < g.gl_pathc; i++) {
        compare_one(g.gl_pathv[i], kind, address, baud, 0);
    }
    globfree(&g);
}

static void unix_socket_identical(void **state)
{
    (void)state;
    char sock[TEST_PATH_MAX + 16];
    (void)snprintf(sock, sizeof sock, "%s/u.sock", g_dir);
    compare_campaign(HIL_TRANSPORT_UNIX, sock, 0);
    compare_one("scenarios/wet_on.ini", HIL_TRANSPORT_UNIX, sock, 0, 1); /* RESET, skipped period */
}

static void tcp_loopback_identical(void **state)
{
    (void)state;
    char addr[64];
    (void)snprintf(addr, sizeof addr, "127.0.0.1:%d", 20000 + (int)(getpid() % 20000));
    compare_campaign(HIL_TRANSPORT_TCP, addr, 0);
}

/* The unit makes a pty pair and links it at the path; the simulator opens
 * the link as it would a bench's serial port. 4 Mbaud: the fastest termios
 * rate, the line time of a frame about 85 us. The line time makes a run
 * wait, not compute: the scenarios are shared out to SERIAL_SHARES
 * processes at once, each with its own unit and line (this binary again,
 * with --serial-share k, in a process of its own so that its cmocka state
 * and its report are its own). */
#define SERIAL_SHARES 6

static int g_share = -1; /* the share a --serial-share process runs */

static void serial_share(void **state)
{
    (void)state;
    char tty[TEST_PATH_MAX + 32];
    (void)snprintf(tty, sizeof tty, "%s/unit%d.tty", g_dir, g_share);
    glob_t g;
    assert_int_equal(glob("scenarios/*_on.ini", 0, NULL, &g), 0);
    for (size_t i = (size_t)g_share; i < g.gl_pathc; i += SERIAL_SHARES) {
        compare_one(g.gl_pathv[i], HIL_TRANSPORT_SERIAL, tty, 4000000L, 0);
    }
    globfree(&g);
    if (g_share == 0) {
        compare_one("scenarios/wet_on.ini", HIL_TRANSPORT_SERIAL, tty, 4000000L, 1);
    }
}

static void serial_line_identical(void **state)
{
    (void)state;
    glob_t g;
    assert_int_equal(glob("scenarios/*_on.ini", 0, NULL, &g), 0);
    assert_true(g.gl_pathc >= SERIAL_SHARES);
    globfree(&g);
    pid_t kids[SERIAL_SHARES];
    (void)fflush(NULL);
    for (int k = 0; k < SERIAL_SHARES; k++) {
        kids[k] = fork();
        assert_true(kids[k] >= 0);
        if (kids[k] == 0) {
            char arg[16];
            (void)snprintf(arg, sizeof arg, "%d", k);
            /* its report on stdout, not over the parent's JUnit file */
            (void)setenv("CMOCKA_MESSAGE_OUTPUT", "stdout", 1);
            (void)unsetenv("CMOCKA_XML_FILE");
            (void)execl("/proc/self/exe", "test_hil_lockstep", "--serial-share", arg, g_dir,
                        (char *)NULL);
            _exit(127);
        }
    }
    int failed = 0;
    for (int k = 0; k < SERIAL_SHARES; k++) {
        int st = 0;
        assert_int_equal(waitpid(kids[k], &st, 0), kids[k]);
        failed += !(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    }
    assert_int_equal(failed, 0);
}

/* A unit with other parameters is refused at HELLO with a clear message. */
static void other_parameter_set_refused(void **state)
{
    (void)state;
    static scenario_file_t f;
    char err[512];
    assert_int_equal(scenario_file_load("scenarios/dry_on.ini", &f, err, sizeof err), 0);
    char sock[TEST_PATH_MAX + 16];
    (void)snprintf(sock, sizeof sock, "%s/p.sock", g_dir);
    abs_params_t other = f.sc.abs;
    other.slip_enter_q10++;
    pid_t pid = start_unit(HIL_TRANSPORT_UNIX, sock, &other, 1);
    hil_external_t x;
    hil_external_default(&x);
    set_address(&x, sock);
    static hil_client_t c;
    sim_unit_ops_t ops;
    assert_int_equal(hil_client_open(&c, &x, f.sc.sim.control_period_s, &ops, err, sizeof err), 0);
    static sim_summary_t s;
    int rc = sim_run_with_unit(&f.sc, &ops, NULL, NULL, &s, err, sizeof err);
    hil_client_close(&c);
    wait_unit(pid);
    assert_int_equal(rc, SIM_ERR_UNIT);
    assert_non_null(strstr(err, "another parameter set"));
}

/* Nobody listening: the connect gives up after timeout_us. */
static void no_unit_times_out(void **state)
{
    (void)state;
    hil_external_t x;
    hil_external_default(&x);
    char sock[TEST_PATH_MAX + 16];
    (void)snprintf(sock, sizeof sock, "%s/nobody.sock", g_dir);
    set_address(&x, sock);
    x.timeout_us = 50000;
    static hil_client_t c;
    sim_unit_ops_t ops;
    char err[256];
    assert_int_equal(hil_client_open(&c, &x, 0.002, &ops, err, sizeof err), -1);
    assert_non_null(strstr(err, "no unit listening"));
}

static int setup(void **state)
{
    (void)state;
    test_make_scratch_dir(g_dir, sizeof g_dir);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    test_remove_tree(g_dir);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 4 && strcmp(argv[1], "--serial-share") == 0) {
        g_share = atoi(argv[2]);
        (void)snprintf(g_dir, sizeof g_dir, "%s", argv[3]); /* the parent's scratch dir */
        const struct CMUnitTest share[] = {cmocka_unit_test(serial_share)};
        return cmocka_run_group_tests_name("hil_lockstep_serial_share", share, NULL, NULL);
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(unix_socket_identical),
        cmocka_unit_test(tcp_loopback_identical),
        cmocka_unit_test(serial_line_identical),
        cmocka_unit_test(other_parameter_set_refused),
        cmocka_unit_test(no_unit_times_out),
    };
    return cmocka_run_group_tests_name("hil_lockstep", tests, setup, teardown);
}
