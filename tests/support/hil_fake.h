/*
 * hil_fake.h -- the part every fake unit of the HIL tests shares: the
 * reply to a request starts with its sequence number and period, and
 * HELLO is answered by a CONFIG that accepts the configuration with the
 * given parameter-set identity.
 */
#ifndef SKIDPROOF_TEST_HIL_FAKE_H
#define SKIDPROOF_TEST_HIL_FAKE_H

#include <stdint.h>
#include <sys/types.h>

#include "abs_params.h"
#include "hil_codec.h"
#include "hil_transport.h"

/* *rep zeroed, with req's sequence number and period; when req is HELLO,
 * the accepting CONFIG, and 1 is returned (else 0). */
int hil_fake_reply(const hil_msg_t *req, uint32_t params_id, hil_msg_t *rep);

/* A child process serving `sessions` runs on the endpoint with hil_serve
 * (the function of `skidproof unit --listen`; baud: a serial line's rate,
 * unused for sockets); it exits 0, or 3 when it cannot listen. -1 when
 * the fork failed. */
pid_t hil_fake_start_unit(hil_transport_kind_t kind, const char *address, long baud,
                          const abs_params_t *p, long sessions);

#endif /* SKIDPROOF_TEST_HIL_FAKE_H */
