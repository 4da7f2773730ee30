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

/* plant_step's acceptance of the new state n: *s = *n when n is valid (every
 * field in range) and both strut strokes extrapolated to the end of the step
 * are below their usable stroke; otherwise *s is left as it was and the
 * error code is returned. *field names the offending state field (NULL
 * when none, also for a bottomed strut). */
/*@ requires \valid(s) && \valid_read(n) && \valid_read(p) && \valid(field);
    requires \separated(s, n) && \separated(s, p) && \separated(field, s) &&
             \separated(field, n) && \separated(field, p);
    assigns *s, *field;
    ensures PR_13_commit_status: \result == PLANT_OK || \result == PLANT_ERR_NONFINITE ||
        \result == PLANT_ERR_RANGE || \result == PLANT_ERR_STRUT_BOTTOMED;
    ensures PR_13_commit_copies: \result == PLANT_OK ==> *s == *n;
    ensures PR_13_commit_valid: \result == PLANT_OK ==> \at(plant_state_ok(n, &p->hydraulics), Pre);
    ensures PR_13_commit_unchanged: \result != PLANT_OK ==> *s == \old(*s);
*/
int plant_state_commit(plant_state_t *s, const plant_state_t *n, const plant_params_t *p,
                       double nose_stroke_m, double main_stroke_m, const char **field);

#endif /* SKIDPROOF_STATE_CHECK_H */
