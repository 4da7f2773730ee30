/*
 * hil_client.h -- the simulator's side of the HIL protocol: a
 * sim_unit_ops_t (sim.h) that runs each control period on an external unit.
 *
 * Lock-step (one FRAME, then wait for its OUTPUT): every failure ends the
 * run (SIM_ERR_UNIT) with a message naming the outcome (docs/protocol.md
 * "Outcomes"): a reply that is garbage, out of sequence, oversized, late
 * (timeout_us) or missing (connection closed), an ERROR from the unit, or
 * a unit whose parameter set differs from the scenario's. There is no
 * "missed deadline": a late reply is a failed run, never a silent wait
 * (every wait is bounded by timeout_us).
 *
 * Real time: FRAME k is released at t0 + k P on CLOCK_MONOTONIC (an
 * absolute sleep, so that lateness does not accumulate), P = control
 * period / pace, and its OUTPUT is due by the next release. A reply not
 * complete by then is a missed deadline (SIM_UNIT_MISSED: the valve keeps
 * the last command); lost_after misses in a row declare the unit lost
 * (SIM_UNIT_LOST). A reply that comes after its deadline is read and
 * dropped when it arrives (its response time counted), so the stream stays
 * in step. The rest still ends the run as in lock-step.
 */
#ifndef SKIDPROOF_HIL_CLIENT_H
#define SKIDPROOF_HIL_CLIENT_H

#include <stddef.h>
#include <stdint.h>

#include "hil_external.h"
#include "hil_stats.h"
#include "sim.h"

#define HIL_RT_RING 256 /* send times kept, for the response time of a late reply */

/* Real-time pacing and its record. */
typedef struct hil_rt {
    int on;                 /* mode = realtime */
    int64_t period_ns;      /* wall-clock period: control period / pace */
    int lost_after;         /* misses in a row that declare the unit lost */
    int started;            /* the first FRAME fixed t0 */
    int64_t t0_ns;          /* release of the first FRAME */
    uint32_t period0;       /* its control-period index */
    int consecutive;        /* misses in a row now */
    int max_consecutive;    /* the longest run of misses */
    long periods;           /* FRAMEs sent */
    long missed;            /* deadlines missed */
    long late_replies;      /* replies that came after their deadline (dropped) */
    long overruns;          /* FRAMEs the bench itself released a period or more late */
    int lost;               /* declared lost */
    int64_t sent_ns[HIL_RT_RING]; /* release of FRAME by sequence number mod the ring */
    hil_hist_t jitter_us;   /* wake-up after each release */
    hil_hist_t response_us; /* FRAME write to its OUTPUT read (late replies too) */
} hil_rt_t;

typedef struct hil_client {
    hil_link_t link;     /* link.fd -1 when closed */
    uint32_t seq;        /* sequence number of the next request */
    int64_t timeout_us;  /* bound of each wait for a reply */
    uint32_t params_id;  /* identity of the scenario's parameter set */
    hil_rt_t rt;         /* real-time mode */
} hil_client_t;

/* Connects to the unit of *x (within x->timeout_us) and fills *ops with
 * the client's functions; control_period_s paces real-time mode. 0, or -1
 * with why. */
int hil_client_open(hil_client_t *c, const hil_external_t *x, double control_period_s,
                    sim_unit_ops_t *ops, char *err, size_t err_len);

/* The same over an already connected link (a socketpair in the tests; c
 * then owns it). */
void hil_client_attach(hil_client_t *c, hil_link_t link, int64_t timeout_us,
                       sim_unit_ops_t *ops);

/* Sends BYE (best effort) and closes the connection. */
void hil_client_close(hil_client_t *c);

#endif /* SKIDPROOF_HIL_CLIENT_H */
