/*
 * abs_exec.h -- the unit's executive: the built-in tests around abs_step.
 *
 * abs_step trusts three things it cannot check itself: that each frame
 * covers one control period, that the parameters are the ones abs_init
 * accepted, and that its discretes reach the aircraft. The executive checks
 * them once per period, before and after the core:
 *   SR-23 frame timing: the sample timer (abs_exec_in_t.elapsed_us) of a
 *         frame outside 1/2..3/2 of the period marks a missed period or a
 *         double trigger; the frame is not given to the core (its counts
 *         span the wrong time) and the last output is held, never above
 *         the demand. Late frames charge a leaky count; a unit that keeps
 *         missing its deadline is declared failed.
 *   SR-24 parameter memory: the parameters in use are checked against
 *         the ranges of SR-11 again and compared, field by field, with
 *         their second copy (the loader writes the set twice, in two
 *         memory areas); an invalid set or any difference is a corrupted
 *         memory, declared at once.
 *   SR-25 output wrap-around: the aircraft side's reading of the inop line
 *         and of the fault word (abs_exec_in_t) is compared with what the
 *         unit drove in the last period; a disagreement for
 *         ABS_WRAP_FAULT_PERIODS periods declares the annunciation path
 *         failed, so that a failure the unit annunciates on the lost path
 *         goes out on the other one.
 * A timing or parameter failure (core failed) hands the brakes to the crew:
 * the pedal passes through (the demand needs no parameter), ANTISKID INOP
 * and the UNIT fault bit. An annunciation failure keeps the antiskid (it
 * still protects) and drives INOP and UNIT, each on the path still working.
 * The executive's latches are not retained over a restart (SR-22): a
 * restart reloads both copies of the parameters from their non-volatile
 * store, and a
 * failed path or a late unit is declared again within the same times.
 */
#ifndef SKIDPROOF_ABS_EXEC_H
#define SKIDPROOF_ABS_EXEC_H

#include <stdint.h>

#include "abs_exec_in.h"
#include "abs_unit.h"

/* SR-23: one late frame charges the leaky count by ABS_LATE_CHARGE, each
 * on-time frame discharges it by 1; the unit is declared failed at
 * ABS_LATE_FAULT_LEVEL. So 8 late frames in a row declare it, and so does
 * any rate of late frames above 1 in 9; an isolated missed period (a long
 * interrupt) is ridden through. */
#define ABS_LATE_CHARGE 8u
#define ABS_LATE_FAULT_LEVEL 64u

/* SR-25: consecutive disagreeing read-backs that declare the annunciation
 * path failed: the read-back is of the last period, so one period of
 * latency is normal and the rest debounces a line transient. */
#define ABS_WRAP_FAULT_PERIODS 3u

/* Every field is 64-bit, the one field width of its kind among the unit's
 * records (abs_state_t, abs_params_t, the frame and the output have none),
 * so that WP's typed memory model keeps the executive in a memory chunk of
 * its own, as abs_state_t's int16 rings: the proof that a store to the
 * executive leaves the core's state invariant (a hundred fields) and the
 * parameters as they were then needs no separation argument. */
typedef struct abs_exec {
    uint64_t last_valve;     /* the output driven in the last period: valve_dac */
    uint64_t last_situation; /* situation */
    uint64_t last_faults;    /* faults */
    uint64_t last_inop;      /* antiskid_inop */
    uint64_t late_level;     /* leaky count of late frames, 0..ABS_LATE_FAULT_LEVEL (SR-23) */
    uint64_t wrap_bad;       /* consecutive read-back disagreements, saturating (SR-25) */
    uint64_t timing_dead;    /* SR-23 declared (latched until abs_exec_init) */
    uint64_t params_dead;    /* SR-24 declared (latched) */
    uint64_t wrap_dead;      /* SR-25 declared (latched) */
    uint64_t known;          /* last_* hold an output the unit drove since init */
    uint64_t initialized;    /* 1 after abs_exec_init */
} abs_exec_t;

#include "../../spec/abs_exec_logic.h"

/* Starts the executive (after abs_init or abs_restart): no failure
 * declared, outputs released, nothing driven yet. [SR-23, SR-24, SR-25] */
/*@ requires \valid(e);
    assigns *e;
    ensures abs_exec_ok(e);
    ensures e->known == 0 && e->timing_dead == 0 && e->params_dead == 0 && e->wrap_dead == 0;
    ensures e->late_level == 0 && e->wrap_bad == 0;
*/
void abs_exec_init(abs_exec_t *e);

/* One control period of the unit: the executive's checks around abs_step,
 * with *p the parameters in use and *p_shadow their second copy; the
 * output. Neither copy need be valid (that is what SR-24 checks); the
 * core's state is, until a core failure hands the brakes to the crew
 * (then only its pedal latches are read, for the demand). The output is
 * returned by value: the executive's own outputs (a held frame, the
 * pass-through) then never share memory with the core's state, whose
 * invariant needs no argument that they missed it. */
/*@ requires \valid(e) && \valid(s) && \valid_read(p) && \valid_read(p_shadow) && \valid_read(in) &&
             \valid_read(x);
    requires \separated(e, s, p, in, x) && \separated(p_shadow, e, s);
    requires abs_exec_ok(e);
    requires abs_core_pedals_ok(s);
    requires !abs_exec_core_failed(e) ==> abs_core_state_ok(s);
    assigns *e, *s;
    ensures abs_exec_ok(e);
    ensures abs_core_pedals_ok(s);
    ensures SR_09_state_invariant: !abs_exec_core_failed(e) ==> abs_core_state_ok(s);
    ensures SR_23_late_count: e->late_level ==
              abs_leak(abs_frame_late(\old(x->elapsed_us), \old(p->io.period_us)), \old(e->late_level),
                       ABS_LATE_CHARGE, ABS_LATE_FAULT_LEVEL);
    ensures SR_23_declared: e->timing_dead == 1 <==>
              (\old(e->timing_dead) == 1 || e->late_level == ABS_LATE_FAULT_LEVEL);
    ensures SR_24_declared: e->params_dead == 1 <==>
              (\old(e->params_dead) == 1 || !\old(abs_params_ok(p)) || !\old(abs_params_same(p, p_shadow)));
    ensures SR_25_count: e->wrap_bad ==
              abs_count(abs_wrap_mismatch(\old(e->known), \old(x->inop_readback), \old(x->faults_readback),
                                          \old(e->last_inop), \old(e->last_faults)),
                        \old(e->wrap_bad), ABS_WRAP_FAULT_PERIODS);
    ensures SR_25_declared: e->wrap_dead == 1 <==>
              (\old(e->wrap_dead) == 1 || e->wrap_bad == ABS_WRAP_FAULT_PERIODS);
    ensures SR_23_SR_24_manual_braking: abs_exec_core_failed(e) ==>
              \result.valve_dac == \old(abs_demand_of(in, s)) && \result.situation == ABS_SIT_INCREASE &&
              \result.antiskid_inop == 1;
    ensures SR_23_late_held: !abs_exec_core_failed(e) &&
              abs_frame_late(\old(x->elapsed_us), \old(p->io.period_us)) == 1 ==>
              s->head == \old(s->head) && s->cmd_q8 == \old(s->cmd_q8) &&
              \result.situation == \old(e->last_situation) &&
              \result.valve_dac == (\old(e->last_valve) <= \old(abs_demand_of(in, s))
                                   ? \old(e->last_valve) : \old(abs_demand_of(in, s)));
    ensures SR_23_core_ran: !abs_exec_core_failed(e) &&
              abs_frame_late(\old(x->elapsed_us), \old(p->io.period_us)) == 0 ==>
              \result.valve_dac == s->cmd_q8 / 256 && \result.situation == s->situation;
    ensures SR_25_annunciated: abs_exec_failed(e) ==> \result.antiskid_inop == 1;
    ensures SR_23_SR_24_SR_25_unit_bit: abs_fault_set(\result.faults, ABS_FAULT_UNIT) <==> abs_exec_failed(e);
    ensures SR_02_not_above_demand: \result.valve_dac <= \old(abs_demand_of(in, s));
    ensures SR_01_no_demand_no_brake: \old(abs_demand_of(in, s)) == 0 ==> \result.valve_dac == 0;
    ensures SR_09_one_situation: 1 <= \result.situation <= 10;
    ensures SR_25_recorded: e->known == 1 && e->last_valve == \result.valve_dac &&
              e->last_situation == \result.situation && e->last_faults == \result.faults &&
              e->last_inop == \result.antiskid_inop;
*/
abs_output_t abs_exec_step(abs_exec_t *e, abs_state_t *s, const abs_params_t *p,
                           const abs_params_t *p_shadow, const abs_frame_t *in, const abs_exec_in_t *x);

#endif /* SKIDPROOF_ABS_EXEC_H */
