/*
 * abs_exec.c -- the unit's executive (SR-23..SR-25): frame timing,
 * parameter memory and output wrap-around around abs_step. Contracts:
 * abs_exec.h.
 */
#include "abs_exec.h"

/* SR-24: every field of the table compared, expanded from its rows so
 * that a parameter added to the table is compared without an edit here.
 * (A count of the differing fields, with no branch per field, left the
 * provers bounding 52 partial sums.) */
#define ABS_SAME_IO(g, f, ...) &&(a->io.f == b->io.f)
#define ABS_SAME_PARAM(g, f, ...) &&(a->f == b->f)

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
    requires abs_core_pedals_ok(s);
    assigns \nothing;
    ensures \result == abs_demand_of(in, s) && \result <= ABS_DAC_MAX;
*/
static uint16_t demand_of(const abs_state_t *s, const abs_frame_t *in)
{
    const uint16_t a = in->pedal_adc;
    const uint16_t b = in->pedal_b_adc;
    const uint8_t a_ok = abs_pedal_channel_ok(a, s->pedal_a_dead);
    const uint8_t b_ok = abs_pedal_channel_ok(b, s->pedal_b_dead);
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

/* The core's invariant as the executive's contracts name it (one predicate
 * instead of its hundred conjuncts): a proof step with no effect, out of
 * run_core so that its goal does not carry abs_step's postconditions
 * (there cvc4 and cvc5 timed out on unfolding the predicate). */
/*@ requires \valid_read(s);
    requires abs_state_ok(s);
    assigns \nothing;
    ensures abs_core_state_ok(s) && abs_core_pedals_ok(s);
*/
static void core_state_folded(const abs_state_t *s)
{
    (void)s;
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
    core_state_folded(s);
}

/* The executive's latches of the coming period, from the last ones and the
 * period's checks: values in, values out, so that abs_exec_step's goals
 * carry these equations and not the branches that compute them (with the
 * branches inline, each of its 200 goals cost Qed about a second). */
typedef struct exec_next {
    uint64_t level;      /* SR-23 leaky count */
    uint64_t bad;        /* SR-25 consecutive disagreements */
    uint8_t timing_dead; /* SR-23 */
    uint8_t params_dead; /* SR-24 */
    uint8_t wrap_dead;   /* SR-25 */
} exec_next_t;

/*@ requires level <= ABS_LATE_FAULT_LEVEL && bad <= ABS_WRAP_FAULT_PERIODS;
    requires late <= 1 && mismatch <= 1;
    assigns \nothing;
    ensures \result.level == abs_leak(late, level, ABS_LATE_CHARGE, ABS_LATE_FAULT_LEVEL);
    ensures \result.bad == abs_count(mismatch, bad, ABS_WRAP_FAULT_PERIODS);
    ensures \result.timing_dead == (timing_dead == 1 || \result.level == ABS_LATE_FAULT_LEVEL ? 1 : 0);
    ensures \result.params_dead == (params_dead == 1 || intact == 0 ? 1 : 0);
    ensures \result.wrap_dead == (wrap_dead == 1 || \result.bad == ABS_WRAP_FAULT_PERIODS ? 1 : 0);
    ensures \result.level <= ABS_LATE_FAULT_LEVEL && \result.bad <= ABS_WRAP_FAULT_PERIODS;
*/
static exec_next_t latches_next(uint64_t level, uint64_t bad, uint64_t timing_dead,
                                uint64_t params_dead, uint64_t wrap_dead, uint8_t late,
                                uint8_t intact, uint8_t mismatch)
{
    exec_next_t n;
    n.level = (level > 0u) ? level - 1u : 0u;
    if (late == 1u) {
        n.level = (level + ABS_LATE_CHARGE < ABS_LATE_FAULT_LEVEL) ? level + ABS_LATE_CHARGE
                                                                  : ABS_LATE_FAULT_LEVEL;
    }
    n.bad = 0u;
    if (mismatch == 1u) {
        n.bad = (bad < ABS_WRAP_FAULT_PERIODS) ? bad + 1u : bad;
    }
    n.timing_dead = (timing_dead == 1u || n.level == ABS_LATE_FAULT_LEVEL) ? 1u : 0u;
    n.params_dead = (params_dead == 1u || intact == 0u) ? 1u : 0u;
    n.wrap_dead = (wrap_dead == 1u || n.bad == ABS_WRAP_FAULT_PERIODS) ? 1u : 0u;
    return n;
}

/* SR-25 */
/*@ assigns \nothing;
    ensures \result == abs_wrap_mismatch(known, inop_read, faults_read, inop_driven, faults_driven);
*/
static uint8_t wrap_mismatch(uint64_t known, uint8_t inop_read, uint8_t faults_read,
                             uint64_t inop_driven, uint64_t faults_driven)
{
    return (known == 1u && (inop_read != inop_driven || faults_read != faults_driven)) ? 1u : 0u;
}

/* SR-23, SR-24: the output of a period the core does not run: the pedal
 * passed through (core failed) or the last output held, never above the
 * demand (a late frame). */
/*@ requires demand <= ABS_DAC_MAX && last_valve <= ABS_DAC_MAX && 1 <= last_situation <= 10;
    requires last_faults <= 255 && last_inop <= 255 && core_failed <= 1 && failed <= 1;
    assigns \nothing;
    ensures core_failed == 1 ==> \result.valve_dac == demand && \result.situation == ABS_SIT_INCREASE &&
              \result.antiskid_inop == 1;
    ensures core_failed == 0 ==>
              \result.valve_dac == (last_valve <= demand ? last_valve : demand) &&
              \result.situation == last_situation &&
              \result.antiskid_inop == (failed == 1 ? 1 : last_inop);
    ensures \result.faults == abs_exec_faults(last_faults, failed);
*/
static abs_output_t output_without_core(uint8_t core_failed, uint8_t failed, uint16_t demand,
                                        uint64_t last_valve, uint64_t last_situation,
                                        uint64_t last_faults, uint64_t last_inop)
{
    abs_output_t r;
    r.faults = (uint8_t)(last_faults % ABS_FAULT_UNIT + ((failed == 1u) ? ABS_FAULT_UNIT : 0u));
    if (core_failed == 1u) {
        /* the parameters in use may be invalid: not one of them is read */
        r.valve_dac = demand;
        r.situation = ABS_SIT_INCREASE;
        r.antiskid_inop = 1u;
    } else {
        /* the counts span the wrong time: the core keeps its state */
        r.valve_dac = (last_valve <= demand) ? (uint16_t)last_valve : demand;
        r.situation = (uint8_t)last_situation;
        r.antiskid_inop = (failed == 1u) ? 1u : (uint8_t)last_inop;
    }
    return r;
}

/* SR-25: the core's output with the executive's annunciation. */
/*@ requires core.faults < ABS_FAULT_UNIT && failed <= 1;
    assigns \nothing;
    ensures \result.valve_dac == core.valve_dac && \result.situation == core.situation;
    ensures \result.faults == abs_exec_faults(core.faults, failed);
    ensures \result.antiskid_inop == (failed == 1 ? 1 : core.antiskid_inop);
*/
static abs_output_t output_with_core(abs_output_t core, uint8_t failed)
{
    abs_output_t r = core;
    if (failed == 1u) {
        r.faults = (uint8_t)(core.faults + ABS_FAULT_UNIT);
        r.antiskid_inop = 1u;
    }
    return r;
}

abs_output_t abs_exec_step(abs_exec_t *e, abs_state_t *s, const abs_params_t *p,
                           const abs_params_t *p_shadow, const abs_frame_t *in, const abs_exec_in_t *x)
{
    /* every input read before the first store: the facts about *p, *x
     * and *in then need no argument that the stores to *e missed them */
    const uint8_t late = frame_late(x->elapsed_us, p->io.period_us);
    /* the ranges abs_init checks again (what the core's proof assumes of
     * *p), and the second copy (a change inside the ranges) */
    const int rc = abs_params_check(p);
    const uint8_t same = params_same(p, p_shadow);
    const uint8_t intact = (rc == ABS_PARAM_OK && same == 1u) ? 1u : 0u;
    const uint16_t demand = demand_of(s, in);
    const uint8_t mismatch =
        wrap_mismatch(e->known, x->inop_readback, x->faults_readback, e->last_inop, e->last_faults);
    const exec_next_t n = latches_next(e->late_level, e->wrap_bad, e->timing_dead, e->params_dead,
                                       e->wrap_dead, late, intact, mismatch);
    const uint8_t core_failed = (n.timing_dead == 1u || n.params_dead == 1u) ? 1u : 0u;
    const uint8_t failed = (core_failed == 1u || n.wrap_dead == 1u) ? 1u : 0u;
    abs_output_t r;
    if (core_failed == 1u || late == 1u) {
        r = output_without_core(core_failed, failed, demand, e->last_valve, e->last_situation,
                                e->last_faults, e->last_inop);
    } else {
        abs_output_t core;
        run_core(s, p, in, &core);
        r = output_with_core(core, failed);
    }
    e->late_level = n.level;
    e->wrap_bad = n.bad;
    e->timing_dead = n.timing_dead;
    e->params_dead = n.params_dead;
    e->wrap_dead = n.wrap_dead;
    e->last_valve = r.valve_dac;
    e->last_situation = r.situation;
    e->last_faults = r.faults;
    e->last_inop = r.antiskid_inop;
    e->known = 1u;
    return r;
}
