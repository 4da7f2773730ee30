/*
 * abs_exec.c -- the unit's executive (SR-23..SR-25): frame timing,
 * parameter memory and output wrap-around around abs_step. Contracts:
 * abs_exec.h.
 */
#include "abs_exec.h"

/* SR-24: every field of the table compared, expanded from its rows so
 * that a parameter added to the table is compared without an edit here.
 * A count of the fields that differ rather than a chain of &&: one
 * expression with no branch per field (each branch would be a dead-code
 * smoke test of its own for the proof), and the same time whatever differs. */
#define ABS_DIFF_IO(g, f, ...) +(uint32_t)(a->io.f != b->io.f)
#define ABS_DIFF_PARAM(g, f, ...) +(uint32_t)(a->f != b->f)

/*@ requires \valid_read(a) && \valid_read(b);
    assigns \nothing;
    ensures \result <= 1;
    ensures \result == 1 <==> abs_params_same(a, b);
*/
static uint8_t params_same(const abs_params_t *a, const abs_params_t *b)
{
    const uint32_t differ = 0u ABS_IO_TABLE(ABS_DIFF_IO) ABS_PARAM_TABLE(ABS_DIFF_PARAM);
    return (differ == 0u) ? 1u : 0u;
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
    requires abs_core_pedals_ok(s);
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

void abs_exec_init(abs_exec_t *e)
{
    e->last_valve = 0u;
    e->last_situation = ABS_SIT_AIRBORNE;
    e->last_faults = 0u;
    e->last_inop = 0u;
    e->late_level = 0u;
    e->wrap_bad = 0u;
    e->timing_dead = 0u;
    e->params_dead = 0u;
    e->wrap_dead = 0u;
    e->known = 0u;
    e->initialized = 1u;
}

/* The facts of abs_step that the executive's contract uses, as a contract
 * of their own: each goal of abs_exec_step then carries these lines, not
 * the step's hundred postconditions (with them, Qed spent 12 s on each goal
 * and the provers timed out). */
/*@ requires \valid(s) && \valid_read(p) && \valid_read(in) && \valid(out);
    requires \separated(s, p, in, out);
    requires abs_params_ok(p);
    requires abs_core_state_ok(s);
    assigns *s, *out;
    ensures abs_core_state_ok(s) && abs_core_pedals_ok(s);
    ensures out->valve_dac == s->cmd_q8 / 256 && out->situation == s->situation;
    ensures 1 <= out->situation <= 10;
    ensures out->valve_dac <= \old(abs_demand_of(in, s));
    ensures out->faults < ABS_FAULT_UNIT;
*/
static void run_core(abs_state_t *s, const abs_params_t *p, const abs_frame_t *in, abs_output_t *out)
{
    abs_step(s, p, in, out);
}

abs_output_t abs_exec_step(abs_exec_t *e, abs_state_t *s, const abs_params_t *p,
                           const abs_params_t *p_shadow, const abs_frame_t *in, const abs_exec_in_t *x)
{
    /* every input read before the first store: the facts about *p, *x
     * and *in then need no argument that the stores to *e missed them */
    const uint8_t late = frame_late(x->elapsed_us, p->io.period_us);
    /* the ranges of SR-11 again (what the core's proof assumes of *p),
     * and the second copy (a change inside the ranges) */
    const int rc = abs_params_check(p);
    const uint8_t same = params_same(p, p_shadow);
    const uint16_t demand = demand_of(s, in);
    /* in range by the invariant (abs_exec_ok) */
    const uint16_t last_valve = (uint16_t)e->last_valve;
    const uint8_t last_situation = (uint8_t)e->last_situation;
    const uint8_t last_faults = (uint8_t)e->last_faults;
    const uint8_t last_inop = (uint8_t)e->last_inop;
    const uint8_t mismatch = (e->known == 1u && (x->inop_readback != last_inop ||
                                                 x->faults_readback != last_faults))
                                 ? 1u
                                 : 0u;

    uint64_t level = (e->late_level > 0u) ? e->late_level - 1u : 0u;
    if (late == 1u) {
        level = (e->late_level + ABS_LATE_CHARGE < ABS_LATE_FAULT_LEVEL)
                    ? e->late_level + ABS_LATE_CHARGE
                    : ABS_LATE_FAULT_LEVEL;
    }
    uint64_t bad = 0u;
    if (mismatch == 1u) {
        bad = (e->wrap_bad < ABS_WRAP_FAULT_PERIODS) ? e->wrap_bad + 1u : e->wrap_bad;
    }
    const uint8_t timing_dead = (e->timing_dead == 1u || level == ABS_LATE_FAULT_LEVEL) ? 1u : 0u;
    const uint8_t params_dead =
        (e->params_dead == 1u || rc != ABS_PARAM_OK || same == 0u) ? 1u : 0u;
    const uint8_t wrap_dead = (e->wrap_dead == 1u || bad == ABS_WRAP_FAULT_PERIODS) ? 1u : 0u;
    const uint8_t failed = (timing_dead == 1u || params_dead == 1u || wrap_dead == 1u) ? 1u : 0u;
    const uint8_t unit_bit = (failed == 1u) ? (uint8_t)ABS_FAULT_UNIT : 0u;

    abs_output_t r;
    if (timing_dead == 1u || params_dead == 1u) {
        /* the parameters in use may be invalid: not one of them is read */
        r.valve_dac = demand;
        r.situation = ABS_SIT_INCREASE;
        r.faults = (uint8_t)(last_faults % ABS_FAULT_UNIT + unit_bit);
        r.antiskid_inop = 1u;
    } else if (late == 1u) {
        /* the counts span the wrong time: the core keeps its state */
        r.valve_dac = (last_valve <= demand) ? last_valve : demand;
        r.situation = last_situation;
        r.faults = (uint8_t)(last_faults % ABS_FAULT_UNIT + unit_bit);
        r.antiskid_inop = (failed == 1u) ? 1u : last_inop;
    } else {
        abs_output_t core;
        run_core(s, p, in, &core);
        r.valve_dac = core.valve_dac;
        r.situation = core.situation;
        r.faults = (uint8_t)(core.faults + unit_bit);
        r.antiskid_inop = (failed == 1u) ? 1u : core.antiskid_inop;
    }
    e->late_level = level;
    e->wrap_bad = bad;
    e->timing_dead = timing_dead;
    e->params_dead = params_dead;
    e->wrap_dead = wrap_dead;
    e->last_valve = r.valve_dac;
    e->last_situation = r.situation;
    e->last_faults = r.faults;
    e->last_inop = r.antiskid_inop;
    e->known = 1u;
    return r;
}
