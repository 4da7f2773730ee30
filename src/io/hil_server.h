/*
 * hil_server.h -- the unit's side of the HIL protocol: the controller
 * (abs_init/abs_step, the same object code as abs_unit = on) served to one
 * simulator connection at a time.
 *
 * Per connection (a "session"): HELLO sets the I/O configuration and runs
 * abs_init (CONFIG answers with its result and the parameter-set
 * identity); each FRAME runs abs_step once and is answered by OUTPUT with
 * the same sequence number and period; RESET runs abs_init again; BYE ends
 * the session. A request that does not decode, is out of sequence or comes
 * before HELLO is answered by ERROR and the connection is closed (the
 * stream can no longer be trusted to be in step); silence longer than
 * idle_timeout_us closes it too. The server then waits for the next one
 * (on a serial line: the next byte, after dropping what the line holds).
 */
#ifndef SKIDPROOF_HIL_SERVER_H
#define SKIDPROOF_HIL_SERVER_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "abs_params.h"
#include "hil_transport.h"

typedef struct hil_server_opts {
    hil_transport_kind_t kind;
    const char *address;
    long baud;               /* serial: the line's rate (hil_serial.h) */
    abs_params_t params;     /* the unit's parameter set; io comes from HELLO */
    int64_t idle_timeout_us; /* longest silence inside a session */
    long sessions;           /* return after this many sessions; 0 = serve until signalled */
} hil_server_opts_t;

/* Outcome of one session (for the log and the tests). */
typedef struct hil_session_result {
    long requests;  /* requests answered */
    int end;        /* HIL_OK (BYE) or the HIL_ERR_* that ended it */
} hil_session_result_t;

/* Serves one connection until BYE, an error, or silence. */
void hil_serve_session(hil_link_t *l, const abs_params_t *params, int64_t idle_timeout_us,
                       hil_session_result_t *r);

/* Listens on the endpoint and serves sessions one after the other, a line
 * per session on log (may be NULL). Returns 0 after o->sessions sessions,
 * or -1 with why (listen failed). hil_server_stop (e.g. from a signal
 * handler) makes it return 0 within a second. */
int hil_serve(const hil_server_opts_t *o, FILE *log, char *err, size_t err_len);

/* Async-signal-safe: ask hil_serve to return. */
void hil_server_stop(void);

#endif /* SKIDPROOF_HIL_SERVER_H */
