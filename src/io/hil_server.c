/* hil_server.c -- see hil_server.h. */
#include "hil_server.h"

#include <signal.h>
#include <string.h>
#include <unistd.h>

#include "hil_codec.h"
#include "hil_serial.h"
#include "hil_unit.h"

static volatile sig_atomic_t g_stop;

void hil_server_stop(void)
{
    g_stop = 1;
}

static void reply_error(hil_link_t *l, const hil_msg_t *req, int code, int64_t timeout_us)
{
    hil_msg_t e;
    hil_unit_error(req, code, &e);
    (void)hil_send(l, &e, timeout_us);
}

void hil_serve_session(hil_link_t *l, const abs_params_t *params, int64_t idle_timeout_us,
                       hil_session_result_t *r)
{
    static hil_unit_t u; /* static: no heap, not on the stack of a signal-prone loop */
    hil_unit_start(&u);
    memset(r, 0, sizeof *r);
    for (;;) {
        hil_msg_t req, rep;
        int rc = hil_recv(l, &req, idle_timeout_us);
        if (rc != HIL_OK) {
            if (rc >= HIL_ERR_SHORT && rc <= HIL_ERR_CRC) {
                reply_error(l, NULL, rc, idle_timeout_us); /* garbage: say so, then hang up */
            }
            r->end = rc;
            return;
        }
        rc = hil_unit_answer(&u, params, &req, &rep);
        if (rc != HIL_OK) {
            reply_error(l, &req, rc, idle_timeout_us);
            r->end = rc;
            return;
        }
        if (rep.type == 0) {
            r->end = HIL_OK; /* BYE */
            return;
        }
        rc = hil_send(l, &rep, idle_timeout_us);
        if (rc != HIL_OK) {
            r->end = rc;
            return;
        }
        r->requests++;
    }
}

static const char *kind_name(hil_transport_kind_t k)
{
    return k == HIL_TRANSPORT_UNIX ? "unix" : (k == HIL_TRANSPORT_TCP ? "tcp" : "serial");
}

static void log_session(FILE *log, long served, const hil_session_result_t *r)
{
    if (log != NULL) {
        (void)fprintf(log, "skidproof unit: session %ld: %ld requests, ended: %s\n", served,
                      r->requests, r->end == HIL_OK ? "BYE" : hil_error_text(r->end));
        (void)fflush(log);
    }
}

/* A serial line has no connections: a session starts with the first byte
 * after the last one ended, and the input is dropped after each, so a
 * session that ended out of step leaves nothing behind for the next. */
static int serve_serial(const hil_server_opts_t *o, FILE *log, char *err, size_t err_len)
{
    static hil_serial_unit_t u;
    if (hil_serial_unit_open(o->address, o->baud, &u, err, err_len) != 0) {
        return -1;
    }
    if (log != NULL) {
        (void)fprintf(log, "skidproof unit: listening on serial:%s (%s, %ld baud 8N1)\n",
                      o->address, u.slave_fd >= 0 ? u.slave : "device", o->baud);
        (void)fflush(log);
    }
    long served = 0;
    while (!g_stop && (o->sessions == 0 || served < o->sessions)) {
        int rc = hil_wait_readable(&u.link, 1000000); /* a second at a time: see a stop */
        if (rc == HIL_ERR_TIMEOUT) {
            continue;
        }
        if (rc != HIL_OK) {
            break;
        }
        hil_session_result_t r;
        hil_serve_session(&u.link, &o->params, o->idle_timeout_us, &r);
        hil_serial_drop_input(&u.link);
        served++;
        log_session(log, served, &r);
    }
    hil_serial_unit_close(&u);
    return 0;
}

int hil_serve(const hil_server_opts_t *o, FILE *log, char *err, size_t err_len)
{
    if (o->kind == HIL_TRANSPORT_SERIAL) {
        return serve_serial(o, log, err, err_len);
    }
    int lfd = hil_listen(o->kind, o->address, err, err_len);
    if (lfd < 0) {
        return -1;
    }
    if (log != NULL) {
        (void)fprintf(log, "skidproof unit: listening on %s:%s\n", kind_name(o->kind),
                      o->address);
        (void)fflush(log);
    }
    long served = 0;
    while (!g_stop && (o->sessions == 0 || served < o->sessions)) {
        hil_link_t l;
        /* one second at a time, so that a stop request is seen */
        int rc = hil_accept(lfd, 1000000, &l);
        if (rc == HIL_ERR_TIMEOUT) {
            continue;
        }
        if (rc != HIL_OK) {
            break;
        }
        hil_session_result_t r;
        hil_serve_session(&l, &o->params, o->idle_timeout_us, &r);
        hil_link_close(&l);
        served++;
        log_session(log, served, &r);
    }
    (void)close(lfd);
    if (o->kind == HIL_TRANSPORT_UNIX) {
        (void)unlink(o->address);
    }
    return 0;
}
