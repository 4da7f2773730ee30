/* hil_client.c -- see hil_client.h. */
#include "hil_client.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/prctl.h>
#include <time.h>

#include "abs_unit.h"
#include "hil_params_id.h"
#include "hil_transport.h"

static int failed(char *err, size_t len, const char *what, int code)
{
    (void)snprintf(err, len, "%s: %s", what, hil_error_text(code));
    return -1;
}

static int64_t now_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000 + (int64_t)ts.tv_nsec;
}

static void sleep_until(int64_t t_ns)
{
    struct timespec ts = {(time_t)(t_ns / 1000000000), (long)(t_ns % 1000000000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
    }
}

/* A real-time reply to an earlier request, come after its deadline: its
 * response time is counted and it is dropped. */
static int stale(hil_client_t *c, const hil_msg_t *req, const hil_msg_t *rep)
{
    if (!c->rt.on || rep->type != HIL_MSG_OUTPUT || rep->seq >= req->seq) {
        return 0;
    }
    if (req->seq - rep->seq < HIL_RT_RING) {
        hil_hist_add(&c->rt.response_us, (now_ns() - c->rt.sent_ns[rep->seq % HIL_RT_RING]) / 1000);
    }
    c->rt.late_replies++;
    return 1;
}

/* The reply to *req, of type `want`, with the same sequence number and
 * period, complete before deadline_ns: 0, HIL_ERR_TIMEOUT (nothing else
 * written), or -1 with why. */
static int await_reply(hil_client_t *c, const hil_msg_t *req, uint8_t want, hil_msg_t *rep,
                       int64_t deadline_ns, const char *what, char *err, size_t len)
{
    for (;;) {
        int64_t left_us = (deadline_ns - now_ns()) / 1000;
        int rc = left_us > 0 ? hil_recv(&c->link, rep, left_us) : HIL_ERR_TIMEOUT;
        if (rc == HIL_ERR_TIMEOUT) {
            return HIL_ERR_TIMEOUT;
        }
        if (rc != HIL_OK) {
            return failed(err, len, what, rc);
        }
        if (!stale(c, req, rep)) {
            break;
        }
    }
    if (rep->type == HIL_MSG_ERROR) {
        (void)snprintf(err, len, "%s: the unit reported: %s", what,
                       hil_error_text(rep->error_code));
        return -1;
    }
    if (rep->type != want) {
        return failed(err, len, what, HIL_ERR_UNEXPECTED);
    }
    if (rep->seq != req->seq || rep->period != req->period) {
        (void)snprintf(err, len, "%s: %s (sent sequence %lu period %lu, got %lu %lu)", what,
                       hil_error_text(HIL_ERR_SEQUENCE), (unsigned long)req->seq,
                       (unsigned long)req->period, (unsigned long)rep->seq,
                       (unsigned long)rep->period);
        return -1;
    }
    return 0;
}

/* One request and its reply of type `want` within timeout_us. */
static int exchange(hil_client_t *c, hil_msg_t *req, uint8_t want, hil_msg_t *rep,
                    const char *what, char *err, size_t len)
{
    if (c->link.fd < 0) {
        (void)snprintf(err, len, "%s: connection to the unit already closed", what);
        return -1;
    }
    req->seq = c->seq++;
    int rc = hil_send(&c->link, req, c->timeout_us);
    if (rc != HIL_OK) {
        return failed(err, len, what, rc);
    }
    rc = await_reply(c, req, want, rep, now_ns() + c->timeout_us * 1000, what, err, len);
    return rc == HIL_ERR_TIMEOUT ? failed(err, len, what, rc) : rc;
}

/* A deadline missed: the valve keeps its command, or the unit is lost. */
static int missed(hil_rt_t *rt)
{
    rt->missed++;
    rt->consecutive++;
    if (rt->consecutive > rt->max_consecutive) {
        rt->max_consecutive = rt->consecutive;
    }
    if (rt->consecutive >= rt->lost_after) {
        rt->lost = 1;
        return SIM_UNIT_LOST;
    }
    return SIM_UNIT_MISSED;
}

/* FRAME at its release time, OUTPUT by the next one (hil_client.h). */
static int rt_exchange(hil_client_t *c, hil_msg_t *req, hil_msg_t *rep, char *err, size_t len)
{
    hil_rt_t *rt = &c->rt;
    if (!rt->started) {
        rt->started = 1;
        rt->period0 = req->period;
        rt->t0_ns = now_ns();
    }
    /* from the period index: a period the unit misses (FM-35) keeps its slot */
    const int64_t release = rt->t0_ns + (int64_t)(req->period - rt->period0) * rt->period_ns;
    sleep_until(release);
    const int64_t woke = now_ns();
    hil_hist_add(&rt->jitter_us, (woke - release) / 1000);
    if (woke >= release + rt->period_ns) {
        rt->overruns++; /* the bench itself late by a period: its miss, not the unit's */
    }
    req->seq = c->seq++;
    rt->sent_ns[req->seq % HIL_RT_RING] = woke;
    rt->periods++;
    /* bounded by timeout_us, not by the deadline: a frame cut off half way
     * would put the stream out of step; a late send is a late reply */
    int rc = hil_send(&c->link, req, c->timeout_us);
    if (rc != HIL_OK) {
        return failed(err, len, "FRAME", rc);
    }
    rc = await_reply(c, req, HIL_MSG_OUTPUT, rep, release + rt->period_ns, "FRAME", err, len);
    if (rc == HIL_ERR_TIMEOUT) {
        return missed(rt);
    }
    if (rc == 0) {
        hil_hist_add(&rt->response_us, (now_ns() - woke) / 1000);
        rt->consecutive = 0;
    }
    return rc;
}

static int check_config(const hil_client_t *c, const hil_msg_t *rep, const char *what,
                        char *err, size_t len)
{
    if (rep->config.init_rc != 0) {
        (void)snprintf(err, len, "%s: the unit's abs_init refused the configuration: %s", what,
                       abs_param_error_text(rep->config.init_rc));
        return -1;
    }
    if (rep->config.params_id != c->params_id || rep->config.param_count != hil_param_count()) {
        (void)snprintf(err, len,
                       "%s: the unit runs another parameter set (identity 0x%08lx, %u rows; "
                       "the scenario's is 0x%08lx, %u rows): start it with the scenario's [abs] "
                       "(skidproof unit --params SCENARIO.ini)",
                       what, (unsigned long)rep->config.params_id, rep->config.param_count,
                       (unsigned long)c->params_id, hil_param_count());
        return -1;
    }
    return 0;
}

static int client_init(void *ctx, const abs_params_t *p, char *err, size_t len)
{
    hil_client_t *c = ctx;
    hil_msg_t req, rep;
    memset(&req, 0, sizeof req);
    req.type = HIL_MSG_HELLO;
    req.io = p->io;
    c->params_id = hil_params_id(p);
    if (exchange(c, &req, HIL_MSG_CONFIG, &rep, "HELLO", err, len) != 0) {
        return -1;
    }
    return check_config(c, &rep, "HELLO", err, len);
}

static int client_reset(void *ctx, uint32_t period, char *err, size_t len)
{
    hil_client_t *c = ctx;
    hil_msg_t req, rep;
    memset(&req, 0, sizeof req);
    req.type = HIL_MSG_RESET;
    req.period = period;
    if (exchange(c, &req, HIL_MSG_CONFIG, &rep, "RESET", err, len) != 0) {
        return -1;
    }
    return check_config(c, &rep, "RESET", err, len);
}

static int client_step(void *ctx, uint32_t period, const abs_frame_t *in, const abs_exec_in_t *x,
                       abs_output_t *out, sim_unit_view_t *view, char *err, size_t len)
{
    hil_client_t *c = ctx;
    hil_msg_t req, rep;
    memset(&req, 0, sizeof req);
    req.type = HIL_MSG_FRAME;
    req.period = period;
    req.frame = *in;
    req.exec = *x;
    int rc = c->rt.on ? rt_exchange(c, &req, &rep, err, len)
                      : exchange(c, &req, HIL_MSG_OUTPUT, &rep, "FRAME", err, len);
    if (rc != 0) {
        return rc; /* missed, lost, or failed */
    }
    *out = rep.out;
    view->decel_mmps2 = rep.view.decel_mmps2;
    view->ref_mmps = rep.view.ref_mmps;
    view->wheel_mmps = rep.view.wheel_mmps;
    view->decel_flag = rep.view.decel_flag;
    view->slip_flag = rep.view.slip_flag;
    view->modulating = rep.view.modulating;
    return 0;
}

void hil_client_attach(hil_client_t *c, hil_link_t link, int64_t timeout_us,
                       sim_unit_ops_t *ops)
{
    memset(c, 0, sizeof *c);
    c->link = link;
    c->timeout_us = timeout_us;
    hil_hist_clear(&c->rt.jitter_us);
    hil_hist_clear(&c->rt.response_us);
    ops->ctx = c;
    ops->init = client_init;
    ops->step = client_step;
    ops->reset = client_reset;
}

int hil_client_open(hil_client_t *c, const hil_external_t *x, double control_period_s,
                    sim_unit_ops_t *ops, char *err, size_t err_len)
{
    memset(c, 0, sizeof *c);
    c->link.fd = -1;
    hil_link_t l;
    if (hil_connect(x->transport, x->address, x->baud, x->timeout_us, &l, err, err_len) !=
        HIL_OK) {
        return -1;
    }
    hil_client_attach(c, l, x->timeout_us, ops);
    if (x->mode == HIL_MODE_REALTIME) {
        c->rt.on = 1;
        c->rt.period_ns = (int64_t)(control_period_s / x->pace * 1e9 + 0.5);
        c->rt.lost_after = x->lost_after;
        /* the default 50 us timer slack of Linux would be jitter of its own */
        (void)prctl(PR_SET_TIMERSLACK, 1000UL, 0UL, 0UL, 0UL);
    }
    return 0;
}

void hil_client_close(hil_client_t *c)
{
    if (c->link.fd < 0) {
        return;
    }
    hil_msg_t bye;
    memset(&bye, 0, sizeof bye);
    bye.type = HIL_MSG_BYE;
    bye.seq = c->seq++;
    if (hil_send(&c->link, &bye, c->timeout_us) == HIL_OK) { /* the unit may be gone already */
        hil_link_drain(&c->link, 1000000);
    }
    hil_link_close(&c->link);
}
