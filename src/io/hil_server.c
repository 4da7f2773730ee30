/* hil_server.c -- see hil_server.h. */
#include "hil_server.h"

#include <signal.h>
#include <string.h>
#include <unistd.h>

#include "abs_exec.h"
#include "abs_unit.h"
#include "hil_codec.h"
#include "hil_params_id.h"
#include "hil_serial.h"

static volatile sig_atomic_t g_stop;

void hil_server_stop(void)
{
    g_stop = 1;
}

/* One session's controller: static, not on the stack of a signal-prone
 * loop, and no heap (one session at a time). */
typedef struct unit_session {
    abs_params_t p;
    abs_state_t s;
    abs_retained_t kept; /* the latched failures a RESET keeps (SR-22) */
    abs_exec_t e;        /* the unit's executive (SR-23..SR-25) */
    abs_params_t p_shadow; /* the second copy of p the executive compares it with (SR-24) */
    int ready;         /* abs_init accepted the configuration */
    uint32_t next_seq; /* sequence number the next request must carry */
} unit_session_t;

static void reply_error(hil_link_t *l, const hil_msg_t *req, int code, int64_t timeout_us)
{
    hil_msg_t e;
    memset(&e, 0, sizeof e);
    e.type = HIL_MSG_ERROR;
    e.seq = req != NULL ? req->seq : 0;
    e.period = req != NULL ? req->period : 0;
    e.error_code = (uint16_t)code;
    (void)hil_send(l, &e, timeout_us);
}

/* HELLO powers the unit up (abs_init); RESET is a warm restart that keeps
 * the failures latched before it, as the linked unit's injected reset. */
static void configure(unit_session_t *u, const hil_msg_t *req, hil_msg_t *rep, int warm)
{
    int rc = warm ? abs_restart(&u->s, &u->p, &u->kept) : abs_init(&u->s, &u->p);
    abs_retain(&u->s, &u->kept);
    u->ready = rc == ABS_PARAM_OK;
    if (u->ready) {
        u->p_shadow = u->p;
        abs_exec_init(&u->e);
    }
    rep->type = HIL_MSG_CONFIG;
    rep->config.init_rc = (uint16_t)rc;
    rep->config.param_count = hil_param_count();
    rep->config.params_id = hil_params_id(&u->p);
    (void)req;
}

/* The answer to one decoded request: HIL_OK with *rep to send, HIL_OK with
 * rep->type 0 for BYE, or the HIL_ERR_* to answer with ERROR. */
static int answer(unit_session_t *u, const abs_params_t *base, const hil_msg_t *req,
                  hil_msg_t *rep)
{
    memset(rep, 0, sizeof *rep);
    rep->seq = req->seq;
    rep->period = req->period;
    switch (req->type) {
    case HIL_MSG_HELLO:
        u->p = *base;
        u->p.io = req->io;
        configure(u, req, rep, 0);
        return HIL_OK;
    case HIL_MSG_RESET:
        if (!u->ready) {
            return HIL_ERR_UNEXPECTED;
        }
        configure(u, req, rep, 1);
        return HIL_OK;
    case HIL_MSG_FRAME:
        if (!u->ready) {
            return HIL_ERR_UNEXPECTED; /* no accepted HELLO yet */
        }
        rep->out = abs_exec_step(&u->e, &u->s, &u->p, &u->p_shadow, &req->frame, &req->exec);
        abs_retain(&u->s, &u->kept);
        rep->type = HIL_MSG_OUTPUT;
        rep->view.decel_mmps2 = u->s.decel_mmps2;
        rep->view.ref_mmps = u->s.ref_mmps;
        rep->view.wheel_mmps = u->s.wheel_mmps;
        rep->view.decel_flag = u->s.decel_flag;
        rep->view.slip_flag = u->s.slip_flag;
        rep->view.modulating = u->s.modulating;
        return HIL_OK;
    case HIL_MSG_BYE:
        rep->type = 0;
        return HIL_OK;
    default: /* CONFIG, OUTPUT, ERROR travel the other way */
        return HIL_ERR_UNEXPECTED;
    }
}

void hil_serve_session(hil_link_t *l, const abs_params_t *params, int64_t idle_timeout_us,
                       hil_session_result_t *r)
{
    static unit_session_t u;
    memset(&u, 0, sizeof u);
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
        if (req.seq != u.next_seq) {
            reply_error(l, &req, HIL_ERR_SEQUENCE, idle_timeout_us);
            r->end = HIL_ERR_SEQUENCE;
            return;
        }
        u.next_seq++;
        rc = answer(&u, params, &req, &rep);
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
