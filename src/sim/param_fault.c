/*
 * param_fault.c -- FM-37 injection (param_fault.h).
 */
#include "param_fault.h"

/* one arm per row of the table, so that a new parameter is corruptible
 * without an edit here */
#define PARAM_FAULT_ROW(g, f, t, ...)            \
    if (row == index) {                          \
        p->f = (t)(p->f ^ (t)xor_mask);          \
    }                                            \
    ++index;

void param_fault_apply(abs_params_t *p, int row, uint32_t xor_mask)
{
    int index = 0;
    ABS_PARAM_TABLE(PARAM_FAULT_ROW)
}
