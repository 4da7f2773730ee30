/*
 * test_io_hil_session.c -- a misbehaving peer on either side of the HIL
 * protocol has a defined outcome, and no wait is unbounded.
 *
 * Simulator side (hil_client as the sim's unit): a fake unit in a child
 * process answers HELLO and a few FRAMEs correctly, then sends garbage, a
 * reply out of sequence, an oversized frame, an ERROR, a reply of the wrong
 * type, closes the connection, or stalls. Each run must end with
 * SIM_ERR_UNIT and a message naming the outcome, the stall within a small
 * multiple of timeout_us (1 s).
 * Unit side (hil_serve_session): garbage, an oversized header, a FRAME
 * before HELLO, a wrong sequence number and silence are answered by ERROR
 * (where a reply is possible) and end the session with that outcome; a
 * well-behaved session ends with BYE.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <signal.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "hil_client.h"
#include "hil_fake.h"
#include "hil_params_id.h"
#include "hil_server.h"
#include "hil_transport.h"
#include "scenario.h"

/* A connected socket as a transport link, for one call. */
#define SOCK(d) (&(hil_link_t){.fd = (d)})

enum misbehaviour { GARBAGE, WRONG_SEQ, OVERSIZE, CLOSE, STALL, ERROR_REPLY, WRONG_TYPE };

#define GOOD_FRAMES 5u

static double now_s(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* The fake unit: correct for HELLO and GOOD_FRAMES frames, then `how`. */
static void fake_unit(int fd, enum misbehaviour how, uint32_t params_id)
{
    hil_msg_t req, rep;
    for (uint32_t n = 0;; n++) {
        if (hil_recv(SOCK(fd), &req, 5000000) != HIL_OK) {
            _exit(0);
        }
        if (hil_fake_reply(&req, params_id, &rep)) {
            (void)hil_send(SOCK(fd), &rep, 1000000);
            continue;
        }
        rep.type = HIL_MSG_OUTPUT;
        rep.out.situation = 1;
        if (n <= GOOD_FRAMES) {
            (void)hil_send(SOCK(fd), &rep, 1000000);
            continue;
        }
        uint8_t junk[40];
        switch (how) {
        case GARBAGE:
            memset(junk, 0xAA, sizeof junk);
            (void)hil_write_all(SOCK(fd), junk, sizeof junk, 1000000);
            break;
        case WRONG_SEQ:
            rep.seq++;
            (void)hil_send(SOCK(fd), &rep, 1000000);
            break;
        case OVERSIZE: {
            size_t k = hil_encode(&rep, junk, sizeof junk);
            junk[4] = 0x00;
            junk[5] = 0x40; /* 16 KiB announced */
            (void)hil_write_all(SOCK(fd), junk, k, 1000000);
            break;
        }
        case CLOSE:
            break;
        case STALL: {
            struct timespec t = {6, 0};
            (void)nanosleep(&t, NULL);
            break;
        }
        case ERROR_REPLY:
            rep.type = HIL_MSG_ERROR;
            rep.error_code = HIL_ERR_CRC;
            (void)hil_send(SOCK(fd), &rep, 1000000);
            break;
        case WRONG_TYPE:
            rep.type = HIL_MSG_CONFIG;
            (void)hil_send(SOCK(fd), &rep, 1000000);
            break;
        }
        (void)close(fd);
        _exit(0);
    }
}

static void run_against(enum misbehaviour how, const char *want)
{
    static scenario_t sc;
    scenario_default(&sc);
    int sv[2];
    assert_int_equal(socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        (void)close(sv[0]);
        fake_unit(sv[1], how, hil_params_id(&sc.abs));
    }
    (void)close(sv[1]);
    static hil_client_t c;
    sim_unit_ops_t ops;
    /* 1 s per reply: a loaded machine must not turn a slow child into a timeout */
    hil_client_attach(&c, hil_link_socket(sv[0]), 1000000, &ops);
    static sim_summary_t s;
    char err[512];
    double t0 = now_s();
    int rc = sim_run_with_unit(&sc, &ops, NULL, NULL, &s, err, sizeof err);
    double took = now_s() - t0;
    hil_client_close(&c);
    (void)kill(pid, SIGKILL);
    (void)waitpid(pid, NULL, 0);
    assert_int_equal(rc, SIM_ERR_UNIT);
    if (strstr(err, want) == NULL) {
        fail_msg("expected '%s' in: %s", want, err);
    }
    if (strstr(err, "control period 5") == NULL) { /* the period it happened in */
        fail_msg("no period in: %s", err);
    }
    assert_true(took < 4.0); /* bounded: timeout_us, never the fake unit's 6 s stall */
}

static void garbage_reply(void **state)
{
    (void)state;
    run_against(GARBAGE, hil_error_text(HIL_ERR_MAGIC));
}

static void reply_out_of_sequence(void **state)
{
    (void)state;
    run_against(WRONG_SEQ, hil_error_text(HIL_ERR_SEQUENCE));
}

static void oversized_reply(void **state)
{
    (void)state;
    run_against(OVERSIZE, hil_error_text(HIL_ERR_OVERSIZE));
}

static void connection_closed(void **state)
{
    (void)state;
    run_against(CLOSE, hil_error_text(HIL_ERR_CLOSED));
}

static void stalled_unit_times_out(void **state)
{
    (void)state;
    run_against(STALL, hil_error_text(HIL_ERR_TIMEOUT));
}

static void unit_reports_error(void **state)
{
    (void)state;
    run_against(ERROR_REPLY, "the unit reported: CRC-32 mismatch");
}

static void reply_of_wrong_type(void **state)
{
    (void)state;
    run_against(WRONG_TYPE, hil_error_text(HIL_ERR_UNEXPECTED));
}

/* ---- unit side ---- */

static pid_t g_server;

static int start_session(void)
{
    static scenario_t sc;
    scenario_default(&sc);
    int sv[2];
    assert_int_equal(socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
    (void)fflush(NULL); /* the child exits with exit(): nothing buffered twice */
    g_server = fork();
    assert_true(g_server >= 0);
    if (g_server == 0) {
        (void)close(sv[0]);
        hil_session_result_t r;
        hil_serve_session(SOCK(sv[1]), &sc.abs, 200000, &r);
        exit(r.end); /* exit, not _exit: the coverage build records the server's lines */
    }
    (void)close(sv[1]);
    return sv[0];
}

/* The session's end (its exit status) and that the unit hung up. */
static void expect_end(int fd, int end)
{
    hil_msg_t m;
    assert_int_equal(hil_recv(SOCK(fd), &m, 2000000), HIL_ERR_CLOSED);
    (void)close(fd);
    int st = 0;
    assert_int_equal(waitpid(g_server, &st, 0), g_server);
    assert_true(WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), end);
}

static void expect_error_reply(int fd, int code)
{
    hil_msg_t m;
    assert_int_equal(hil_recv(SOCK(fd), &m, 2000000), HIL_OK);
    assert_int_equal(m.type, HIL_MSG_ERROR);
    assert_int_equal(m.error_code, code);
}

static void send_msg(int fd, uint8_t type, uint32_t seq)
{
    static scenario_t sc;
    scenario_default(&sc);
    hil_msg_t m;
    memset(&m, 0, sizeof m);
    m.type = type;
    m.seq = seq;
    assert_int_equal(scenario_io_config(&sc, &m.io), 0);
    m.frame.pedal_adc = 500;
    m.frame.pedal_b_adc = 500;
    m.frame.weight_on_wheels = 1;
    m.frame.abs_switch = 1;
    assert_int_equal(hil_send(SOCK(fd), &m, 1000000), HIL_OK);
}

static void server_well_behaved_session(void **state)
{
    (void)state;
    int fd = start_session();
    hil_msg_t m;
    send_msg(fd, HIL_MSG_HELLO, 0);
    assert_int_equal(hil_recv(SOCK(fd), &m, 2000000), HIL_OK);
    assert_int_equal(m.type, HIL_MSG_CONFIG);
    assert_int_equal(m.config.init_rc, 0);
    send_msg(fd, HIL_MSG_FRAME, 1);
    assert_int_equal(hil_recv(SOCK(fd), &m, 2000000), HIL_OK);
    assert_int_equal(m.type, HIL_MSG_OUTPUT);
    assert_int_equal(m.seq, 1);
    send_msg(fd, HIL_MSG_RESET, 2);
    assert_int_equal(hil_recv(SOCK(fd), &m, 2000000), HIL_OK);
    assert_int_equal(m.type, HIL_MSG_CONFIG);
    send_msg(fd, HIL_MSG_BYE, 3);
    expect_end(fd, HIL_OK);
}

static void server_garbage(void **state)
{
    (void)state;
    int fd = start_session();
    uint8_t junk[20];
    memset(junk, 0xAA, sizeof junk);
    assert_int_equal(hil_write_all(SOCK(fd), junk, sizeof junk, 1000000), HIL_OK);
    expect_error_reply(fd, HIL_ERR_MAGIC);
    expect_end(fd, HIL_ERR_MAGIC);
}

static void server_oversized_header(void **state)
{
    (void)state;
    int fd = start_session();
    const uint8_t hdr[HIL_HEADER_SIZE] = {'S', 'K', HIL_VERSION, HIL_MSG_FRAME, 0xFF, 0xFF};
    assert_int_equal(hil_write_all(SOCK(fd), hdr, sizeof hdr, 1000000), HIL_OK);
    expect_error_reply(fd, HIL_ERR_OVERSIZE);
    expect_end(fd, HIL_ERR_OVERSIZE);
}

static void server_frame_before_hello(void **state)
{
    (void)state;
    int fd = start_session();
    send_msg(fd, HIL_MSG_FRAME, 0);
    expect_error_reply(fd, HIL_ERR_UNEXPECTED);
    expect_end(fd, HIL_ERR_UNEXPECTED);
}

static void server_wrong_sequence(void **state)
{
    (void)state;
    int fd = start_session();
    hil_msg_t m;
    send_msg(fd, HIL_MSG_HELLO, 0);
    assert_int_equal(hil_recv(SOCK(fd), &m, 2000000), HIL_OK);
    send_msg(fd, HIL_MSG_FRAME, 7);
    expect_error_reply(fd, HIL_ERR_SEQUENCE);
    expect_end(fd, HIL_ERR_SEQUENCE);
}

static void server_silence_ends_session(void **state)
{
    (void)state;
    int fd = start_session();
    double t0 = now_s();
    expect_end(fd, HIL_ERR_TIMEOUT); /* idle_timeout_us = 200 ms */
    assert_true(now_s() - t0 < 1.5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(garbage_reply),
        cmocka_unit_test(reply_out_of_sequence),
        cmocka_unit_test(oversized_reply),
        cmocka_unit_test(connection_closed),
        cmocka_unit_test(stalled_unit_times_out),
        cmocka_unit_test(unit_reports_error),
        cmocka_unit_test(reply_of_wrong_type),
        cmocka_unit_test(server_well_behaved_session),
        cmocka_unit_test(server_garbage),
        cmocka_unit_test(server_oversized_header),
        cmocka_unit_test(server_frame_before_hello),
        cmocka_unit_test(server_wrong_sequence),
        cmocka_unit_test(server_silence_ends_session),
    };
    return cmocka_run_group_tests_name("io_hil_session", tests, NULL, NULL);
}
