/*
 * test_io_hil_cli.c -- `skidproof unit` and `skidproof run` with
 * abs_unit = external, end to end (build/skidproof, two processes): usage
 * errors exit 2; a run against `skidproof unit --listen unix:PATH` exits 0
 * with trace.csv byte-identical to abs_unit = on and summary.json identical
 * but for its "source" line; with no unit listening the run exits 1 with a
 * message naming the problem and writes nothing under --out.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "test_files.h"

static void path_of(char *buf, size_t len, const char *name)
{
    int n = snprintf(buf, len, "%s/%s", test_scratch_dir, name);
    assert_true(n > 0 && (size_t)n < len);
}

static void unit_usage_errors(void **state)
{
    (void)state;
    const char *none[] = {"unit", NULL};
    test_expect_cli(none, 2, "missing --listen");
    const char *bad[] = {"unit", "--listen", "udp:127.0.0.1:5017", NULL};
    test_expect_cli(bad, 2, "expected unix:PATH, tcp:HOST:PORT or serial:DEVICE");
    const char *baud[] = {"unit", "--listen", "serial:/tmp/x.tty", "--baud", "100000", NULL};
    test_expect_cli(baud, 2, "--baud");
    /* a serial path that is neither a device nor a link: refused, exit 3 */
    char plain[TEST_PATH_MAX + 32];
    assert_int_equal(test_write_file(test_scratch_dir, "plain.txt", "x", plain, sizeof plain), 0);
    char listen[TEST_PATH_MAX + 48];
    (void)snprintf(listen, sizeof listen, "serial:%s", plain);
    const char *file[] = {"unit", "--listen", listen, NULL};
    test_expect_cli(file, 3, "neither a character device");
    const char *sessions[] = {"unit", "--listen", "unix:/tmp/x.sock", "--sessions", "0", NULL};
    test_expect_cli(sessions, 2, "--sessions");
}

/* scenarios/dry_on.ini with abs_unit = external on the socket, as dir/name. */
static void write_external(const char *dir, const char *sock, int timeout_us)
{
    char *text = test_read_file("scenarios/dry_on.ini");
    assert_non_null(text);
    char *at = strstr(text, "abs_unit = on");
    assert_non_null(at);
    static char out[16384];
    int n = snprintf(out, sizeof out, "%.*sabs_unit = external%s\n[external]\ntransport = unix\n"
                     "address = %s\ntimeout_us = %d\nmode = lockstep\n",
                     (int)(at - text), text, at + strlen("abs_unit = on"), sock, timeout_us);
    assert_true(n > 0 && (size_t)n < sizeof out);
    assert_int_equal(mkdir(dir, 0755), 0);
    assert_int_equal(test_write_file(dir, "dry_on.ini", out, NULL, 0), 0);
    free(text);
}

/* summary.json without its "source" line. */
static char *summary_without_source(const char *path)
{
    char *s = test_read_file(path);
    assert_non_null(s);
    char *line = strstr(s, "\"source\"");
    assert_non_null(line);
    char *end = strchr(line, '\n');
    assert_non_null(end);
    memmove(line, end + 1, strlen(end + 1) + 1);
    return s;
}

static void run_against_unit_process(void **state)
{
    (void)state;
    char sock[512], dir[512], ini[600], out_ext[512], out_on[512], a[700], b[700];
    path_of(sock, sizeof sock, "u.sock");
    path_of(dir, sizeof dir, "ext");
    path_of(out_ext, sizeof out_ext, "out_ext");
    path_of(out_on, sizeof out_on, "out_on");
    write_external(dir, sock, 2000000);
    (void)snprintf(ini, sizeof ini, "%s/dry_on.ini", dir);
    char listen[600];
    (void)snprintf(listen, sizeof listen, "unix:%s", sock);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        execl(test_cli_binary(), test_cli_binary(), "unit", "--listen", listen, "--sessions",
              "1", (char *)NULL);
        _exit(127);
    }
    const char *ext[] = {"run", ini, "--out", out_ext, NULL};
    test_expect_cli(ext, 0, NULL); /* the connect waits for the unit to listen */
    int st = 0;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    const char *on[] = {"run", "scenarios/dry_on.ini", "--out", out_on, NULL};
    test_expect_cli(on, 0, NULL);
    (void)snprintf(a, sizeof a, "%s/trace.csv", out_ext);
    (void)snprintf(b, sizeof b, "%s/trace.csv", out_on);
    char *ta = test_read_file(a), *tb = test_read_file(b);
    assert_non_null(ta);
    assert_non_null(tb);
    assert_true(strlen(ta) > 1000);
    assert_string_equal(ta, tb);
    free(ta);
    free(tb);
    (void)snprintf(a, sizeof a, "%s/summary.json", out_ext);
    (void)snprintf(b, sizeof b, "%s/summary.json", out_on);
    char *sa = summary_without_source(a), *sb = summary_without_source(b);
    assert_string_equal(sa, sb);
    free(sa);
    free(sb);
}

static void run_without_unit_exits_1(void **state)
{
    (void)state;
    char sock[512], dir[512], ini[600], out[512];
    path_of(sock, sizeof sock, "nobody.sock");
    path_of(dir, sizeof dir, "ext2");
    path_of(out, sizeof out, "out_none");
    write_external(dir, sock, 50000);
    (void)snprintf(ini, sizeof ini, "%s/dry_on.ini", dir);
    const char *args[] = {"run", ini, "--out", out, NULL};
    test_expect_cli(args, 1, "no unit listening within timeout_us");
    struct stat st;
    assert_int_not_equal(stat(out, &st), 0); /* nothing written */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(unit_usage_errors),
        cmocka_unit_test(run_against_unit_process),
        cmocka_unit_test(run_without_unit_exits_1),
    };
    return cmocka_run_group_tests_name("io_hil_cli", tests, test_scratch_setup,
                                       test_scratch_teardown);
}
