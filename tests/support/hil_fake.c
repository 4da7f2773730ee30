/* hil_fake.c -- see hil_fake.h. */
#include "hil_fake.h"

#include <string.h>

#include "hil_params_id.h"

int hil_fake_reply(const hil_msg_t *req, uint32_t params_id, hil_msg_t *rep)
{
    memset(rep, 0, sizeof *rep);
    rep->seq = req->seq;
    rep->period = req->period;
    if (req->type != HIL_MSG_HELLO) {
        return 0;
    }
    rep->type = HIL_MSG_CONFIG;
    rep->config.param_count = hil_param_count();
    rep->config.params_id = params_id;
    return 1;
}
