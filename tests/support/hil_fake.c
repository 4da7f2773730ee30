/* hil_fake.c -- see hil_fake.h. */
#include "hil_fake.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hil_params_id.h"
#include "hil_server.h"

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

pid_t hil_fake_start_unit(hil_transport_kind_t kind, const char *address, long baud,
                          const abs_params_t *p, long sessions)
{
    (void)fflush(NULL); /* the child exits with exit(): nothing buffered twice */
    pid_t pid = fork();
    if (pid == 0) {
        static hil_server_opts_t o;
        char err[256];
        o.kind = kind;
        o.address = address;
        o.baud = baud;
        o.params = *p;
        o.idle_timeout_us = 5000000;
        o.sessions = sessions;
        /* exit, not _exit: the coverage build records the server's lines */
        exit(hil_serve(&o, NULL, err, sizeof err) == 0 ? 0 : 3);
    }
    return pid;
}
