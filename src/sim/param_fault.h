/*
 * param_fault.h -- FM-37: a corrupted word of the unit's parameter memory.
 * The simulator's copy of the unit's parameters stands for the unit's RAM;
 * the fault flips bits of one field after abs_init accepted the set, which
 * the unit's executive must find (spec/fmea.md FM-37).
 */
#ifndef SKIDPROOF_PARAM_FAULT_H
#define SKIDPROOF_PARAM_FAULT_H

#include <stdint.h>

#include "abs_params.h"

/* Field `row` of abs_param_table.h (0-based, table order) ^= xor_mask, in
 * the field's own width. A row outside the table changes nothing (the
 * scenario loader's range keeps it inside). */
void param_fault_apply(abs_params_t *p, int row, uint32_t xor_mask);

#endif /* SKIDPROOF_PARAM_FAULT_H */
