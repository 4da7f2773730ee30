/*
 * test_io_hil_serial.c -- the serial line of the HIL protocol
 * (src/io/hil_serial.c): the termios rates and their byte time; the unit's
 * pty pair linked at a path (a stale link replaced, the link removed on
 * close, a path that is something else refused); the simulator's open
 * (raw 8N1, retried until the link exists, then given up); frames both
 * ways; each write held for its line time at the baud rate; a unit that
 * went away is HIL_ERR_CLOSED.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "hil_serial.h"
#include "hil_transport.h"
#include "test_files.h"

static int64_t now_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000 + (int64_t)ts.tv_nsec;
}

static void path_in_scratch(char *p, size_t n, const char *name)
{
    (void)snprintf(p, n, "%s/%s", test_scratch_dir, name);
}

static void rates_and_byte_time(void **state)
{
    (void)state;
    assert_true(hil_baud_supported(9600));
    assert_true(hil_baud_supported(115200));
    assert_true(hil_baud_supported(4000000));
    assert_false(hil_baud_supported(0));
    assert_false(hil_baud_supported(100000));
    assert_false(hil_baud_supported(8000000));
    /* 10 bits a byte: start, 8 data, stop */
    assert_int_equal(hil_byte_ns(9600), 1041667);
    assert_int_equal(hil_byte_ns(115200), 86806);
    assert_int_equal(hil_byte_ns(4000000), 2500);
    hil_transport_kind_t k;
    char a[HIL_ADDRESS_MAX], err[256];
    assert_int_equal(hil_endpoint_parse("serial:/dev/ttyUSB0", &k, a, sizeof a, err, sizeof err),
                     0);
    assert_int_equal(k, HIL_TRANSPORT_SERIAL);
    assert_string_equal(a, "/dev/ttyUSB0");
}

static void unit_links_a_pty_and_removes_it(void **state)
{
    (void)state;
    char p[TEST_PATH_MAX + 16], err[256];
    path_in_scratch(p, sizeof p, "u.tty");
    assert_int_equal(symlink("/nonexistent/old-pty", p), 0); /* a stale link of an earlier unit */
    static hil_serial_unit_t u;
    assert_int_equal(hil_serial_unit_open(p, 115200, &u, err, sizeof err), 0);
    char target[HIL_ADDRESS_MAX];
    ssize_t n = readlink(p, target, sizeof target - 1);
    assert_true(n > 0);
    target[n] = '\0';
    assert_string_equal(target, u.slave);
    /* the simulator's end is a tty in raw 8N1 at the rate */
    hil_link_t l;
    assert_int_equal(hil_serial_open(p, 115200, 100000, &l, err, sizeof err), HIL_OK);
    assert_true(isatty(l.fd));
    struct termios t;
    assert_int_equal(tcgetattr(l.fd, &t), 0);
    assert_int_equal(cfgetospeed(&t), B115200);
    assert_int_equal(t.c_cflag & CSIZE, CS8);
    assert_int_equal(t.c_cflag & (PARENB | CSTOPB), 0);
    assert_int_equal(t.c_lflag & (ECHO | ICANON | ISIG), 0);
    hil_link_close(&l);
    /* a unit on a character device that is a tty (another unit's slave,
     * as a real port would be): opened as it is, no link made */
    static hil_serial_unit_t dev;
    assert_int_equal(hil_serial_unit_open(u.slave, 115200, &dev, err, sizeof err), 0);
    assert_int_equal(dev.slave_fd, -1);
    assert_string_equal(dev.path, "");
    hil_serial_unit_close(&dev);
    hil_serial_unit_close(&u);
    struct stat st;
    assert_int_equal(lstat(p, &st), -1);
}

static void refused_paths_and_rates(void **state)
{
    (void)state;
    char p[TEST_PATH_MAX + 16], err[256];
    static hil_serial_unit_t u;
    path_in_scratch(p, sizeof p, "plain-file");
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    assert_int_equal(fclose(f), 0);
    assert_int_equal(hil_serial_unit_open(p, 115200, &u, err, sizeof err), -1);
    assert_non_null(strstr(err, "neither a character device"));
    hil_link_t l;
    assert_int_equal(hil_serial_open(p, 115200, 10000, &l, err, sizeof err), HIL_ERR_IO);
    assert_non_null(strstr(err, "not a tty"));
    assert_int_equal(hil_serial_unit_open(p, 100000, &u, err, sizeof err), -1);
    assert_non_null(strstr(err, "baud rate"));
    assert_int_equal(hil_serial_open(p, 100000, 10000, &l, err, sizeof err), HIL_ERR_IO);
    assert_non_null(strstr(err, "baud rate"));
    /* a character device that is not a tty; an empty or too long path; a
     * link that cannot be made */
    assert_int_equal(hil_serial_unit_open("/dev/null", 115200, &u, err, sizeof err), -1);
    assert_non_null(strstr(err, "not a tty"));
    assert_int_equal(hil_serial_unit_open("", 115200, &u, err, sizeof err), -1);
    assert_non_null(strstr(err, "path empty or longer"));
    char longer[300];
    memset(longer, 'x', sizeof longer - 1);
    longer[sizeof longer - 1] = '\0';
    assert_int_equal(hil_serial_unit_open(longer, 115200, &u, err, sizeof err), -1);
    assert_int_equal(hil_serial_unit_open("/no/such/dir/u.tty", 115200, &u, err, sizeof err), -1);
    assert_non_null(strstr(err, "cannot link"));
    /* no unit made the link: retried until the timeout, then given up */
    path_in_scratch(p, sizeof p, "nobody.tty");
    int64_t t0 = now_ns();
    assert_int_equal(hil_connect(HIL_TRANSPORT_SERIAL, p, 115200, 30000, &l, err, sizeof err),
                     HIL_ERR_TIMEOUT);
    assert_true(now_ns() - t0 >= 30000000);
    assert_non_null(strstr(err, "no unit listening"));
}

/* A frame each way; at 9600 baud a FRAME of 34 bytes is held 35.4 ms. */
static void frames_take_their_line_time(void **state)
{
    (void)state;
    char p[TEST_PATH_MAX + 16], err[256];
    path_in_scratch(p, sizeof p, "slow.tty");
    static hil_serial_unit_t u;
    assert_int_equal(hil_serial_unit_open(p, 9600, &u, err, sizeof err), 0);
    hil_link_t l;
    assert_int_equal(hil_serial_open(p, 9600, 100000, &l, err, sizeof err), HIL_OK);
    hil_msg_t m, r;
    memset(&m, 0, sizeof m);
    m.type = HIL_MSG_FRAME;
    m.seq = 3;
    m.period = 7;
    int64_t t0 = now_ns();
    assert_int_equal(hil_send(&l, &m, 1000000), HIL_OK);
    int64_t took = now_ns() - t0;
    assert_true(took >= 34 * hil_byte_ns(9600));
    assert_int_equal(hil_recv(&u.link, &r, 1000000), HIL_OK);
    assert_int_equal(r.type, HIL_MSG_FRAME);
    assert_int_equal(r.seq, 3);
    assert_int_equal(r.period, 7);
    /* back the other way; two frames queue on the line one after the other */
    m.type = HIL_MSG_BYE;
    t0 = now_ns();
    assert_int_equal(hil_send(&u.link, &m, 1000000), HIL_OK);
    assert_int_equal(hil_send(&u.link, &m, 1000000), HIL_OK);
    assert_true(now_ns() - t0 >= 2 * 18 * hil_byte_ns(9600));
    assert_int_equal(hil_recv(&l, &r, 1000000), HIL_OK);
    assert_int_equal(r.type, HIL_MSG_BYE);
    assert_int_equal(hil_recv(&l, &r, 1000000), HIL_OK);
    /* a frame that cannot leave within the timeout is not sent */
    assert_int_equal(hil_send(&l, &m, 10000), HIL_ERR_TIMEOUT);
    /* the unit dropped what the line held: nothing left to read */
    assert_int_equal(hil_send(&l, &m, 1000000), HIL_OK);
    hil_serial_drop_input(&u.link);
    assert_int_equal(hil_wait_readable(&u.link, 20000), HIL_ERR_TIMEOUT);
    /* the unit goes away: the simulator's read ends as closed (waiting out
     * the timeout would end as HIL_ERR_TIMEOUT) */
    hil_serial_unit_close(&u);
    assert_int_equal(hil_recv(&l, &r, 30000000), HIL_ERR_CLOSED);
    hil_link_close(&l);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rates_and_byte_time),
        cmocka_unit_test(unit_links_a_pty_and_removes_it),
        cmocka_unit_test(refused_paths_and_rates),
        cmocka_unit_test(frames_take_their_line_time),
    };
    return cmocka_run_group_tests_name("io_hil_serial", tests, test_scratch_setup,
                                       test_scratch_teardown);
}
