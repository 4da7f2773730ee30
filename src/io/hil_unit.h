/*
 * hil_unit.h -- the unit's side of one HIL session as pure logic: a
 * decoded request in, the reply to encode out. No I/O, no clock, no heap,
 * no libc beyond memset, so that the same source runs behind the host's
 * transports (hil_server.c, `skidproof unit`) and in the bare-metal
 * firmware of processor-in-the-loop (src/pil/, cross-built for Cortex-M).
 *
 * HELLO powers the unit up (abs_init with the flashed parameters and the
 * I/O configuration it carries; CONFIG answers with the result and the
 * parameter-set identity); FRAME runs abs_exec_step once and is answered by
 * OUTPUT with the unit's view; RESET is a warm restart that keeps the
 * failures latched before it (SR-22); BYE ends the session. A request out
 * of sequence, a FRAME or RESET before an accepted HELLO, or a message
 * that travels the other way is refused with its HIL_ERR_* code.
 */
#ifndef SKIDPROOF_HIL_UNIT_H
#define SKIDPROOF_HIL_UNIT_H

#include <stdint.h>

#include "abs_exec.h"
#include "abs_unit.h"
#include "hil_codec.h"

typedef struct hil_unit {
    abs_params_t p;
    abs_state_t s;
    abs_retained_t kept;   /* the latched failures a RESET keeps (SR-22) */
    abs_exec_t e;          /* the unit's executive (SR-23..SR-25) */
    abs_params_t p_shadow; /* the second copy of p the executive compares it with (SR-24) */
    int ready;             /* abs_init accepted the configuration */
    uint32_t next_seq;     /* sequence number the next request must carry */
    /* optional: a free-running counter read just before and after
     * abs_exec_step (the firmware's SysTick), for its cost; NULL: none */
    uint32_t (*clock)(void);
    uint32_t step_start;   /* clock before the last abs_exec_step */
    uint32_t step_end;     /* clock after it */
} hil_unit_t;

/* A new session: nothing configured, sequence 0 expected. The clock is
 * kept. */
void hil_unit_start(hil_unit_t *u);

/* The answer to one decoded request, with `flashed` the unit's own
 * parameter set (its io replaced by HELLO's): HIL_OK with *rep to send;
 * HIL_OK with rep->type 0 for BYE (nothing to send, the session ends); or
 * the HIL_ERR_* to answer with ERROR (the session ends). */
int hil_unit_answer(hil_unit_t *u, const abs_params_t *flashed, const hil_msg_t *req,
                    hil_msg_t *rep);

/* The ERROR reply to req (NULL: a request that did not decode). */
void hil_unit_error(const hil_msg_t *req, int code, hil_msg_t *rep);

#endif /* SKIDPROOF_HIL_UNIT_H */
