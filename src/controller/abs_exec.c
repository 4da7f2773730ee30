/*
 * abs_exec.c -- the unit's executive (SR-23..SR-25): frame timing,
 * parameter memory and output wrap-around around abs_step. Contracts:
 * abs_exec.h.
 */
#include "abs_exec.h"

/* SR-24: every field of the table compared, expanded from its rows so
 * that a parameter added to the table is compared without an edit here. */
#define ABS_SAME_IO(g, f, ...) &&(a->io.f == b->io.f)
#define ABS_SAME_PARAM(g, f, ...) &&(a->f == b->f)
#define ABS_COPY_IO(g, f, ...) e->params.io.f = p->io.f;
#define ABS_COPY_PARAM(g, f, ...) e->params.f = p->f;

/*@ requires \valid_read(a) && \valid_read(b);
    assigns \nothing;
    ensures \result <= 1;
    ensures \result == 1 <==> abs_params_same(a, b);
*/
static uint8_t params_same(const abs_params_t *a, const abs_params_t *b)
{
    const int same = 1 ABS_IO_TABLE(ABS_SAME_IO) ABS_PARAM_TABLE(ABS_SAME_PARAM);
    return (same != 0) ? 1u : 0u;
}

/* SR-23 */
/*@ assigns \nothing;
    ensures \result == abs_frame_late(elapsed_us, period_us);
*/
static uint8_t frame_late(uint16_t elapsed_us, uint16_t period_us)
{
    const uint32_t twice = 2u * (uint32_t)elapsed_us;
    const uint32_t period = period_us;
    return (twice > 3u * period || twice < period) ? 1u : 0u;
}

/* SR-23, SR-24: the pass-through demand, as the core computes it (the
 * lower usable pedal channel under its latches): it needs no parameter */
/*@ requires \valid_read(s) && \valid_read(in);
    requires abs_pedal_state_ok(s);
    assigns \nothing;
    ensures \result == abs_demand_of(in, s) && \result <= ABS_DAC_MAX;
*/
static uint16_t demand_of(const abs_state_t *s, const abs_frame_t *in)
{
    const uint16_t a = in->pedal_adc;
    const uint16_t b = in->pedal_b_adc;
    const uint8_t a_ok =
        (s->pedal_a_dead == 0u && a >= ABS_PEDAL_OPEN_ADC && a <= ABS_ADC_MAX) ? 1u : 0u;
    const uint8_t b_ok =
        (s->pedal_b_dead == 0u && b >= ABS_PEDAL_OPEN_ADC && b <= ABS_ADC_MAX) ? 1u : 0u;
    return abs_pedal_to_dac(abs_pedal_count(a, a_ok, b, b_ok));
}

void abs_exec_init(abs_exec_t *e, const abs_params_t *p)
{
    e->last.valve_dac = 0u;
    e->last.situation = ABS_SIT_AIRBORNE;
    e->last.faults = 0u;
    e->last.antiskid_inop = 0u;
    e->late_level = 0u;
    e->wrap_bad = 0u;
    e->timing_dead = 0u;
    e->params_dead = 0u;
    e->wrap_dead = 0u;
    e->known = 0u;
    e->initialized = 1u;
    /* field by field from the table (a struct copy left WP's provers
     * without the fields' equalities), and last: the postcondition then
     * reads the copy with no store after it */
    ABS_IO_TABLE(ABS_COPY_IO)
    ABS_PARAM_TABLE(ABS_COPY_PARAM)
}

/* The facts of abs_step that the executive's contract uses, as a contract
 * of their own: each goal of abs_exec_step then carries these lines, not
 * the step's hundred postconditions (with them, Qed spent 12 s on each goal
 * and the provers timed out). */
/*@ requires \valid(s) && \valid_read(p) && \valid_read(in) && \valid(out);
    requires \separated(s, p, in, out);
    requires abs_params_ok(p);
    requires abs_state_ok(s);
    assigns *s, *out;
    ensures abs_state_ok(s);
    ensures out->valve_dac == s->cmd_q8 / 256 && out->situation == s->situation;
    ensures 1 <= out->situation <= 10;
    ensures out->valve_dac <= \old(abs_demand_of(in, s));
*/
static void run_core(abs_state_t *s, const abs_params_t *p, const abs_frame_t *in, abs_output_t *out)
{
    abs_step(s, p, in, out);
}

void abs_exec_step(abs_exec_t *e, abs_state_t *s, const abs_params_t *p, const abs_frame_t *in,
                   const abs_exec_in_t *x, abs_output_t *out)
{
    const abs_output_t last = e->last;
    const uint8_t late = frame_late(x->elapsed_us, e->params.io.period_us);
    uint16_t level = (e->late_level > 0u) ? (uint16_t)(e->late_level - 1u) : 0u;
    if (late == 1u) {
        level = (e->late_level + ABS_LATE_CHARGE < ABS_LATE_FAULT_LEVEL)
                    ? (uint16_t)(e->late_level + ABS_LATE_CHARGE)
                    : (uint16_t)ABS_LATE_FAULT_LEVEL;
    }
    e->late_level = level;
    if (level == ABS_LATE_FAULT_LEVEL) {
        e->timing_dead = 1u;
    }
    if (params_same(p, &e->params) == 0u) {
        e->params_dead = 1u;
    }
    const uint8_t mismatch = (e->known == 1u && (x->inop_readback != last.antiskid_inop ||
                                                 x->faults_readback != last.faults))
                                 ? 1u
                                 : 0u;
    uint16_t bad = 0u;
    if (mismatch == 1u) {
        bad = (e->wrap_bad < ABS_WRAP_FAULT_PERIODS) ? (uint16_t)(e->wrap_bad + 1u) : e->wrap_bad;
    }
    e->wrap_bad = bad;
    if (bad == ABS_WRAP_FAULT_PERIODS) {
        e->wrap_dead = 1u;
    }
    const uint16_t demand = demand_of(s, in);
    uint8_t core_faults = last.faults;
    uint8_t inop = 1u;
    if (e->timing_dead == 1u || e->params_dead == 1u) {
        /* the parameters in use may be invalid: not one of them is read */
        out->valve_dac = demand;
        out->situation = ABS_SIT_INCREASE;
    } else if (late == 1u) {
        /* the counts span the wrong time: the core keeps its state */
        out->valve_dac = (last.valve_dac <= demand) ? last.valve_dac : demand;
        out->situation = last.situation;
        inop = last.antiskid_inop;
    } else {
        /* the copy, which equals *p field by field here (SR-24): its
         * validity is the executive's invariant */
        run_core(s, &e->params, in, out);
        core_faults = out->faults;
        inop = (out->antiskid_inop != 0u) ? 1u : 0u;
    }
    const uint8_t failed =
        (e->timing_dead == 1u || e->params_dead == 1u || e->wrap_dead == 1u) ? 1u : 0u;
    /* the core's bits never reach ABS_FAULT_UNIT; % keeps that explicit */
    out->faults = (uint8_t)(core_faults % ABS_FAULT_UNIT + ((failed == 1u) ? ABS_FAULT_UNIT : 0u));
    out->antiskid_inop = (failed == 1u) ? 1u : inop;
    e->last = *out;
    e->known = 1u;
}
