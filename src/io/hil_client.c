/* hil_client.c -- see hil_client.h. */
#include "hil_client.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "abs_unit.h"
#include "hil_params_id.h"
#include "hil_transport.h"

static int failed(char *err, size_t len, const char *what, int code)
{
    (void)snprintf(err, len, "%s: %s", what, hil_error_text(code));
    return -1;
}

/* One request and its reply of type `want`, with the same sequence number
 * and period. */
static int exchange(hil_client_t *c, hil_msg_t *req, uint8_t want, hil_msg_t *rep,
                    const char *what, char *err, size_t len)
{
    if (c->fd < 0) {
        (void)snprintf(err, len, "%s: connection to the unit already closed", what);
        return -1;
    }
    req->seq = c->seq++;
    int rc = hil_send(c->fd, req, c->timeout_us);
    if (rc != HIL_OK) {
        return failed(err, len, what, rc);
    }
    rc = hil_recv(c->fd, rep, c->timeout_us);
    if (rc != HIL_OK) {
        return failed(err, len, what, rc);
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
    if (exchange(c, &req, HIL_MSG_OUTPUT, &rep, "FRAME", err, len) != 0) {
        return -1;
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

void hil_client_attach(hil_client_t *c, int fd, int64_t timeout_us, sim_unit_ops_t *ops)
{
    memset(c, 0, sizeof *c);
    c->fd = fd;
    c->timeout_us = timeout_us;
    ops->ctx = c;
    ops->init = client_init;
    ops->step = client_step;
    ops->reset = client_reset;
}

int hil_client_open(hil_client_t *c, const hil_external_t *x, sim_unit_ops_t *ops, char *err,
                    size_t err_len)
{
    memset(c, 0, sizeof *c);
    c->fd = -1;
    int fd = -1;
    if (hil_connect(x->transport, x->address, x->timeout_us, &fd, err, err_len) != HIL_OK) {
        return -1;
    }
    hil_client_attach(c, fd, x->timeout_us, ops);
    return 0;
}

void hil_client_close(hil_client_t *c)
{
    if (c->fd < 0) {
        return;
    }
    hil_msg_t bye;
    memset(&bye, 0, sizeof bye);
    bye.type = HIL_MSG_BYE;
    bye.seq = c->seq++;
    (void)hil_send(c->fd, &bye, c->timeout_us); /* the unit may be gone already */
    (void)close(c->fd);
    c->fd = -1;
}
