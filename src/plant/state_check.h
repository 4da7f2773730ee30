/*
 * state_check.h -- the declared state ranges of plant.h as one check (plant
 * internal: plant_step's acceptance test and plant_state_out_of_range).
 */
#ifndef SKIDPROOF_STATE_CHECK_H
#define SKIDPROOF_STATE_CHECK_H

#include "plant.h"


/* Name of the first field of *s non-finite or outside its declared range
 * (*nonfinite = 1 when it is NaN/inf), or NULL when the state is valid. */
/*@ requires \valid_read(s) && \valid_read(p) && \valid(nonfinite);
    requires \separated(nonfinite, s) && \separated(nonfinite, p);
    assigns *nonfinite;
    ensures PR_13_state_check_sound: \result == \null ==> plant_state_ok(s, &p->hydraulics);
*/
const char *plant_state_first_violation(const plant_state_t *s, const plant_params_t *p,
                                        int *nonfinite);

#endif /* SKIDPROOF_STATE_CHECK_H */
