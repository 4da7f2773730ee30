/*
 * abs_restart.c -- warm restart of the unit (SR-22): the latched failures
 * kept across a reset during the rollout. Contracts: abs_unit.h.
 */
#include "abs_unit.h"

/* one byte of the record as a latch: any non-zero value is a failure */
/*@ assigns \nothing;
    ensures \result == (b != 0 ? 1 : 0);
*/
static uint8_t latch_of(uint8_t b)
{
    return (b != 0u) ? 1u : 0u;
}

void abs_retain(const abs_state_t *s, abs_retained_t *r)
{
    r->wheel_dead = s->wheel_dead;
    r->nose_dead = s->nose_dead;
    r->wow_dead = s->wow_dead;
    r->press_dead = s->press_dead;
    r->pedal_dead = s->pedal_dead;
    r->pedal_a_dead = s->pedal_a_dead;
    r->pedal_b_dead = s->pedal_b_dead;
}

int abs_restart(abs_state_t *s, const abs_params_t *p, const abs_retained_t *r)
{
    /* the record whole before abs_init stores: no aliasing argument */
    const abs_retained_t kept = *r;
    const int rc = abs_init(s, p);
    if (rc != ABS_PARAM_OK) {
        return rc;
    }
    s->wheel_dead = latch_of(kept.wheel_dead);
    s->nose_dead = latch_of(kept.nose_dead);
    s->wow_dead = latch_of(kept.wow_dead);
    s->press_dead = latch_of(kept.press_dead);
    s->pedal_dead = latch_of(kept.pedal_dead);
    s->pedal_a_dead = latch_of(kept.pedal_a_dead);
    s->pedal_b_dead = latch_of(kept.pedal_b_dead);
    return ABS_PARAM_OK;
}
