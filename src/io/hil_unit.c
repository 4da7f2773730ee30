/* hil_unit.c -- see hil_unit.h. */
#include "hil_unit.h"

#include <string.h>

#include "hil_params_id.h"

void hil_unit_start(hil_unit_t *u)
{
    uint32_t (*clock)(void) = u->clock;
    memset(u, 0, sizeof *u);
    u->clock = clock;
}

void hil_unit_error(const hil_msg_t *req, int code, hil_msg_t *rep)
{
    memset(rep, 0, sizeof *rep);
    rep->type = HIL_MSG_ERROR;
    rep->seq = req != NULL ? req->seq : 0;
    rep->period = req != NULL ? req->period : 0;
    rep->error_code = (uint16_t)code;
}

/* HELLO powers the unit up (abs_init); RESET is a warm restart that keeps
 * the failures latched before it, as the linked unit's injected reset. */
static void configure(hil_unit_t *u, hil_msg_t *rep, int warm)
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
}

static void step(hil_unit_t *u, const hil_msg_t *req, hil_msg_t *rep)
{
    if (u->clock != NULL) {
        u->step_start = u->clock();
    }
    rep->out = abs_exec_step(&u->e, &u->s, &u->p, &u->p_shadow, &req->frame, &req->exec);
    if (u->clock != NULL) {
        u->step_end = u->clock();
    }
    abs_retain(&u->s, &u->kept);
    rep->type = HIL_MSG_OUTPUT;
    rep->view.decel_mmps2 = u->s.decel_mmps2;
    rep->view.ref_mmps = u->s.ref_mmps;
    rep->view.wheel_mmps = u->s.wheel_mmps;
    rep->view.decel_flag = u->s.decel_flag;
    rep->view.slip_flag = u->s.slip_flag;
    rep->view.modulating = u->s.modulating;
}

int hil_unit_answer(hil_unit_t *u, const abs_params_t *flashed, const hil_msg_t *req,
                    hil_msg_t *rep)
{
    memset(rep, 0, sizeof *rep);
    rep->seq = req->seq;
    rep->period = req->period;
    if (req->seq != u->next_seq) {
        return HIL_ERR_SEQUENCE;
    }
    u->next_seq++;
    switch (req->type) {
    case HIL_MSG_HELLO:
        u->p = *flashed;
        u->p.io = req->io;
        configure(u, rep, 0);
        return HIL_OK;
    case HIL_MSG_RESET:
        if (!u->ready) {
            return HIL_ERR_UNEXPECTED;
        }
        configure(u, rep, 1);
        return HIL_OK;
    case HIL_MSG_FRAME:
        if (!u->ready) {
            return HIL_ERR_UNEXPECTED; /* no accepted HELLO yet */
        }
        step(u, req, rep);
        return HIL_OK;
    case HIL_MSG_BYE:
        rep->type = 0;
        return HIL_OK;
    default: /* CONFIG, OUTPUT, ERROR travel the other way */
        return HIL_ERR_UNEXPECTED;
    }
}
