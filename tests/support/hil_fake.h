/*
 * hil_fake.h -- the part every fake unit of the HIL tests shares: the
 * reply to a request starts with its sequence number and period, and
 * HELLO is answered by a CONFIG that accepts the configuration with the
 * given parameter-set identity.
 */
#ifndef SKIDPROOF_TEST_HIL_FAKE_H
#define SKIDPROOF_TEST_HIL_FAKE_H

#include <stdint.h>

#include "hil_codec.h"

/* *rep zeroed, with req's sequence number and period; when req is HELLO,
 * the accepting CONFIG, and 1 is returned (else 0). */
int hil_fake_reply(const hil_msg_t *req, uint32_t params_id, hil_msg_t *rep);

#endif /* SKIDPROOF_TEST_HIL_FAKE_H */
