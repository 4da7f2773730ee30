/*
 * hil_params_id.h -- the identity of a unit's parameter set.
 *
 * A unit on a bench carries its own parameters (flashed, or given on its
 * command line); the simulator carries the scenario's. Lock-step results
 * are only comparable when the two are the same set, so the unit reports
 * this identity in CONFIG and the simulator refuses a different one.
 * Identity: CRC-32 of every row of abs_param_table.h, in table order, each
 * field little-endian in its own width (2 or 4 bytes). abs_params_t.io is
 * not part of it: the simulator sends it in HELLO.
 */
#ifndef SKIDPROOF_HIL_PARAMS_ID_H
#define SKIDPROOF_HIL_PARAMS_ID_H

#include <stdint.h>

#include "abs_params.h"

/* Rows of abs_param_table.h (the param_count of CONFIG). */
uint16_t hil_param_count(void);

/* CRC-32 of the serialized table fields of *p (see above). */
uint32_t hil_params_id(const abs_params_t *p);

#endif /* SKIDPROOF_HIL_PARAMS_ID_H */
