/*
 * hil_client.h -- the simulator's side of the HIL protocol: a
 * sim_unit_ops_t (sim.h) that runs each control period on an external unit
 * in lock-step (one FRAME, then wait for its OUTPUT).
 *
 * Every failure ends the run (SIM_ERR_UNIT) with a message naming the
 * outcome (docs/protocol.md "Outcomes"): a reply that is garbage, out of
 * sequence, oversized, late (timeout_us) or missing (connection closed),
 * an ERROR from the unit, or a unit whose parameter set differs from the
 * scenario's. Lock-step has no "missed deadline": a late reply is a failed
 * run, never a silent wait (every wait is bounded by timeout_us).
 */
#ifndef SKIDPROOF_HIL_CLIENT_H
#define SKIDPROOF_HIL_CLIENT_H

#include <stddef.h>
#include <stdint.h>

#include "hil_external.h"
#include "sim.h"

typedef struct hil_client {
    int fd;              /* -1 when closed */
    uint32_t seq;        /* sequence number of the next request */
    int64_t timeout_us;  /* bound of each wait for a reply */
    uint32_t params_id;  /* identity of the scenario's parameter set */
} hil_client_t;

/* Connects to the unit of *x (within x->timeout_us) and fills *ops with
 * the client's functions. 0, or -1 with why. */
int hil_client_open(hil_client_t *c, const hil_external_t *x, sim_unit_ops_t *ops, char *err,
                    size_t err_len);

/* The same over an already connected descriptor (a socketpair in the
 * tests; c then owns fd). */
void hil_client_attach(hil_client_t *c, int fd, int64_t timeout_us, sim_unit_ops_t *ops);

/* Sends BYE (best effort) and closes the connection. */
void hil_client_close(hil_client_t *c);

#endif /* SKIDPROOF_HIL_CLIENT_H */
