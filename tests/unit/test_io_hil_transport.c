/*
 * test_io_hil_transport.c -- the HIL byte streams (src/io/hil_transport.c):
 * endpoints parse or are refused with a reason; listen, accept and connect
 * fail cleanly on bad addresses and end on their timeouts; a frame cut
 * short by a closed peer is HIL_ERR_CLOSED, one that stops half way is
 * HIL_ERR_TIMEOUT; writing to a vanished peer is HIL_ERR_CLOSED, not
 * SIGPIPE; a message of unknown type is not sent.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmocka.h>

#include "hil_transport.h"
#include "test_files.h"

/* A connected socket as a transport link, for one call. */
#define SOCK(d) (&(hil_link_t){.fd = (d)})

static void endpoints(void **state)
{
    (void)state;
    hil_transport_kind_t k;
    char a[HIL_ADDRESS_MAX], err[256];
    assert_int_equal(hil_endpoint_parse("unix:/tmp/u.sock", &k, a, sizeof a, err, sizeof err), 0);
    assert_int_equal(k, HIL_TRANSPORT_UNIX);
    assert_string_equal(a, "/tmp/u.sock");
    assert_int_equal(hil_endpoint_parse("tcp:127.0.0.1:5017", &k, a, sizeof a, err, sizeof err), 0);
    assert_int_equal(k, HIL_TRANSPORT_TCP);
    assert_string_equal(a, "127.0.0.1:5017");
    assert_int_equal(hil_endpoint_parse("udp:1", &k, a, sizeof a, err, sizeof err), -1);
    assert_non_null(strstr(err, "expected unix:PATH"));
    assert_int_equal(hil_endpoint_parse("unix:", &k, a, sizeof a, err, sizeof err), -1);
    char longer[300];
    memset(longer, 'x', sizeof longer);
    memcpy(longer, "unix:", 5);
    longer[sizeof longer - 1] = '\0';
    assert_int_equal(hil_endpoint_parse(longer, &k, a, sizeof a, err, sizeof err), -1);
    assert_non_null(strstr(err, "longer than"));
}

static void bad_listen_addresses(void **state)
{
    (void)state;
    char err[256];
    const char *tcp_bad[] = {"nohost", ":5017", "127.0.0.1:", "127.0.0.1:0", "127.0.0.1:70000",
                             "127.0.0.1:12x", "999.1.1.1:5017", "a-very-long-host-name-that-does-not-"
                             "fit-in-sixty-four-bytes-of-buffer-at-all:5017"};
    for (size_t i = 0; i < sizeof tcp_bad / sizeof tcp_bad[0]; i++) {
        assert_int_equal(hil_listen(HIL_TRANSPORT_TCP, tcp_bad[i], err, sizeof err), -1);
        assert_non_null(strstr(err, "does not parse"));
    }
    assert_int_equal(hil_listen(HIL_TRANSPORT_UNIX, "", err, sizeof err), -1);
    assert_int_equal(hil_listen(HIL_TRANSPORT_UNIX, "/no/such/dir/u.sock", err, sizeof err), -1);
    assert_non_null(strstr(err, "listen on"));
    hil_link_t fd;
    assert_int_equal(hil_connect(HIL_TRANSPORT_TCP, "nohost", 0, 10000, &fd, err, sizeof err),
                     HIL_ERR_IO);
    assert_non_null(strstr(err, "does not parse"));
}

static void accept_and_connect_time_out(void **state)
{
    (void)state;
    char sock[TEST_PATH_MAX + 16], err[256];
    (void)snprintf(sock, sizeof sock, "%s/t.sock", test_scratch_dir);
    int lfd = hil_listen(HIL_TRANSPORT_UNIX, sock, err, sizeof err);
    assert_true(lfd >= 0);
    hil_link_t fd, c;
    assert_int_equal(hil_accept(lfd, 10000, &fd), HIL_ERR_TIMEOUT);
    assert_int_equal(hil_connect(HIL_TRANSPORT_UNIX, sock, 0, 100000, &c, err, sizeof err),
                     HIL_OK);
    assert_int_equal(hil_accept(lfd, 100000, &fd), HIL_OK);
    hil_link_close(&c);
    hil_link_close(&fd);
    (void)close(lfd);
    (void)unlink(sock);
    /* nobody listening any more: retried until the timeout */
    assert_int_equal(hil_connect(HIL_TRANSPORT_UNIX, sock, 0, 30000, &c, err, sizeof err),
                     HIL_ERR_TIMEOUT);
    assert_non_null(strstr(err, "no unit listening"));
    /* TCP: a loopback port with no listener is refused, retried, then given up */
    assert_int_equal(hil_connect(HIL_TRANSPORT_TCP, "localhost:1", 0, 30000, &c, err, sizeof err),
                     HIL_ERR_TIMEOUT);
}

static void tcp_listen_accept(void **state)
{
    (void)state;
    char addr[64], err[256];
    (void)snprintf(addr, sizeof addr, "127.0.0.1:%d", 40000 + (int)(getpid() % 20000));
    int lfd = hil_listen(HIL_TRANSPORT_TCP, addr, err, sizeof err);
    assert_true(lfd >= 0);
    hil_link_t c, s;
    assert_int_equal(hil_connect(HIL_TRANSPORT_TCP, addr, 0, 1000000, &c, err, sizeof err),
                     HIL_OK);
    assert_int_equal(hil_accept(lfd, 1000000, &s), HIL_OK);
    hil_msg_t m, r;
    memset(&m, 0, sizeof m);
    m.type = HIL_MSG_BYE;
    m.seq = 9;
    assert_int_equal(hil_send(&c, &m, 1000000), HIL_OK);
    assert_int_equal(hil_recv(&s, &r, 1000000), HIL_OK);
    assert_int_equal(r.seq, 9);
    hil_link_close(&c);
    hil_link_close(&s);
    (void)close(lfd);
}

static void cut_short_stalled_and_vanished(void **state)
{
    (void)state;
    int sv[2];
    assert_int_equal(socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
    hil_msg_t m;
    memset(&m, 0, sizeof m);
    m.type = HIL_MSG_FRAME;
    uint8_t b[HIL_MAX_FRAME];
    size_t n = hil_encode(&m, b, sizeof b);
    /* half a frame, then nothing: the whole-frame deadline passes */
    assert_int_equal(hil_write_all(SOCK(sv[0]), b, n / 2, 100000), HIL_OK);
    assert_int_equal(hil_recv(SOCK(sv[1]), &m, 50000), HIL_ERR_TIMEOUT);
    /* the rest never comes: the peer closes */
    (void)close(sv[0]);
    assert_int_equal(hil_recv(SOCK(sv[1]), &m, 100000), HIL_ERR_CLOSED);
    /* a frame of no known type is not sent; writing to a vanished peer */
    m.type = 0;
    assert_int_equal(hil_send(SOCK(sv[1]), &m, 100000), HIL_ERR_TYPE);
    m.type = HIL_MSG_BYE;
    int rc = hil_send(SOCK(sv[1]), &m, 100000);
    assert_true(rc == HIL_ERR_CLOSED);
    (void)close(sv[1]);
    /* header alone, closed: short read of a header */
    assert_int_equal(socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
    assert_int_equal(hil_write_all(SOCK(sv[0]), b, 5, 100000), HIL_OK);
    (void)close(sv[0]);
    assert_int_equal(hil_recv(SOCK(sv[1]), &m, 100000), HIL_ERR_CLOSED);
    (void)close(sv[1]);
}

static void every_outcome_has_a_text(void **state)
{
    (void)state;
    for (int c = 0; c < HIL_ERR_COUNT; c++) {
        assert_true(strlen(hil_error_text(c)) > 1);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(endpoints),
        cmocka_unit_test(bad_listen_addresses),
        cmocka_unit_test(accept_and_connect_time_out),
        cmocka_unit_test(tcp_listen_accept),
        cmocka_unit_test(cut_short_stalled_and_vanished),
        cmocka_unit_test(every_outcome_has_a_text),
    };
    return cmocka_run_group_tests_name("io_hil_transport", tests, test_scratch_setup,
                                       test_scratch_teardown);
}
