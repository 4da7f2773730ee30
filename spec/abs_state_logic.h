/*
 * abs_state_logic.h -- ACSL predicates over abs_state_t: the derived
 * constants abs_init establishes (SR-11) and the state invariant abs_step
 * preserves. Included by abs_unit.h after the type definitions; the
 * parameter ranges are in abs_params_logic.h.
 */
#ifndef SKIDPROOF_ABS_STATE_LOGIC_H
#define SKIDPROOF_ABS_STATE_LOGIC_H

/*@
    // sensor scaling derived at init: the 32-bit step arithmetic stays in range
    predicate abs_scaling_vals(integer window, integer wmax, integer nmax, integer wsum,
                               integer nsum, integer wscale, integer nscale, integer dk) =
      4 <= window <= ABS_WINDOW_MAX &&
      1 <= wmax <= 4096 && 1 <= nmax <= 4096 &&
      wsum == window * wmax && nsum == window * nmax &&
      wsum <= ABS_WINDOW_MAX * 4096 && nsum <= ABS_WINDOW_MAX * 4096 &&
      wscale <= 0xFFFFFF && nscale <= 0xFFFFFF && dk <= 2147483647 &&
      wsum * wscale < 256 * (ABS_SPEED_MAX + 1) &&
      nsum * nscale < 256 * (ABS_SPEED_MAX + 1) &&
      wsum * dk <= 2147483647;

    // SR-11: one sensor count must be fine against the detector thresholds it
    // feeds, and the estimate recent enough. The deceleration is the
    // difference of two windowed pulse sums: its quantization noise reached
    // decel_enter at three counts (1 ms period: 3 x 13.4 m/s^2, the wet stop
    // 1.142 x ideal), so decel_enter must span four counts, and two counts
    // (the swing of two sums quantized to one count each) must stay inside
    // the 4E band; the lock-entry speed at lock_min_speed and the spin-up
    // speed must each span four counts of the windowed speed (scale_q8 / 256
    // mm/s each); the window must span at most 40 ms (80 ms: wet 1.119 x
    // ideal). (Over values, not the struct: see abs_quant_ok below.)
    predicate abs_quant_vals(integer dk, integer wscale, integer nscale, integer decel_enter,
                             integer decel_exit, integer lock_enter_q10, integer lock_min,
                             integer spinup, integer window, integer period_us) =
      4 * dk <= decel_enter && 2 * dk < decel_enter - decel_exit &&
      16 * wscale <= lock_enter_q10 * lock_min && 16 * nscale <= lock_enter_q10 * lock_min &&
      wscale <= 64 * spinup && window * period_us <= 40000;

    // rates, pressure scale and ramp derived at init
    predicate abs_rates_vals(integer ramp, integer press, integer drop, integer release,
                             integer reapply, integer apply) =
      1 <= ramp <= 1000 && press <= 65600 &&
      1 <= drop <= ABS_CMD_Q8_MAX && 1 <= release <= ABS_CMD_Q8_MAX &&
      1 <= reapply <= ABS_CMD_Q8_MAX && 1 <= apply <= ABS_CMD_Q8_MAX;

    // SR-10: the fault discretes of a frame (ABS_FAULT_* bits)
    logic integer abs_fault_bits(abs_frame_t *in, integer wheel_max, integer nose_max) =
      (in->wheel_pulses > wheel_max ? 1 : 0) + (in->nose_pulses > nose_max ? 2 : 0) +
      (in->brake_pressure_adc >= ABS_ADC_MAX ? 4 : 0) +
      (in->weight_on_wheels > 1 || in->abs_switch > 1 ? 8 : 0);

    // SR-10: bit `bit` (a power of two) of a fault word is set; the same as
    // (faults & bit) != 0 for faults >= 0, stated with division so that the
    // provers need no bitwise theory
    predicate abs_fault_set(integer faults, integer bit) = (faults / bit) % 2 == 1;

    logic integer abs_slip(integer ref, integer wheel) =
      ref > wheel ? ((ref - wheel) * 1024) / ref : 0;

    // SR-16: ring slot of the count of age a (1 = the newest stored count)
    logic integer abs_ring_idx(integer head, integer a) = (head + ABS_RING_SIZE + 1 - a) % ABS_RING_SIZE;

    // SR-16: sum of the ring counts of ages from .. to - 1 (well-founded:
    // to - from decreases)
    logic integer abs_ring_sum{L}(int16_t *ring, integer head, integer from, integer to) =
      to <= from ? 0 : abs_ring_sum{L}(ring, head, from, to - 1) + ring[abs_ring_idx(head, to - 1)];
*/

/* The state invariant abs_step preserves (SR-09) and its parts, over the
 * fields of an abs_state_t *s.
 *
 * They are C macros that expand inside the annotations, not ACSL predicates,
 * on purpose: WP's simplifier (Qed) resolves a field read through the stores
 * of a function (a store to one field leaves another unchanged) only where
 * the read stands in the goal itself, not inside an applied predicate, and
 * z3, cvc4 and cvc5 time out on those frame arguments once the invariant's
 * non-linear bounds are involved (docs/controller.md "Proofs"). Expanded,
 * every unchanged field reads back as the same term and the non-linear
 * bounds stay folded in the value predicates abs_scaling_vals and
 * abs_rates_vals. The names are lower case because they stand for
 * predicates in the contracts; they are never used in C code. */
#define abs_scaling_ok(s)                                                                 \
    abs_scaling_vals((s)->window, (s)->wheel_max_pulses, (s)->nose_max_pulses,            \
                     (s)->wheel_sum_max, (s)->nose_sum_max, (s)->wheel_scale_q8,          \
                     (s)->nose_scale_q8, (s)->wheel_decel_k)

#define abs_rates_ok(s)                                                                   \
    abs_rates_vals((s)->ref_ramp_mmps, (s)->press_scale_q12, (s)->drop_q8, (s)->release_q8, \
                   (s)->reapply_q8, (s)->apply_q8)

#define abs_ring_ok(s)                                                                    \
    (\forall integer ring_i; 0 <= ring_i < ABS_RING_SIZE ==>                               \
       0 <= (s)->wheel_ring[ring_i] <= (s)->wheel_max_pulses &&                           \
       0 <= (s)->nose_ring[ring_i] <= (s)->nose_max_pulses)

#define abs_speeds_ok(s)                                                                  \
    (0 <= (s)->wheel_mmps <= ABS_SPEED_MAX && 0 <= (s)->nose_mmps <= ABS_SPEED_MAX &&     \
     0 <= (s)->ref_mmps <= ABS_SPEED_MAX)

/* SR-11: the quantization relations of derived constants dk, wscale, nscale
 * against the thresholds of parameters p (expanded in the contract, so that
 * the field reads stand in the goal: the reason given above) */
#define abs_quant_ok(dk, wscale, nscale, p)                                               \
    abs_quant_vals(dk, wscale, nscale, (p)->decel_enter_mmps2, (p)->decel_exit_mmps2,      \
                   (p)->lock_enter_ratio_q10, (p)->lock_min_speed_mmps, (p)->spinup_speed_mmps, \
                   (p)->window_periods, (p)->io.period_us)

/* the same with the parameters read at entry (postconditions of functions
 * that store into the state: no frame argument for *p) */
#define abs_quant_ok_old(dk, wscale, nscale, p)                                           \
    abs_quant_vals(dk, wscale, nscale, \old((p)->decel_enter_mmps2),                      \
                   \old((p)->decel_exit_mmps2), \old((p)->lock_enter_ratio_q10),          \
                   \old((p)->lock_min_speed_mmps), \old((p)->spinup_speed_mmps),          \
                   \old((p)->window_periods), \old((p)->io.period_us))

/* SR-15: the wheel-sensor monitor's constant and counters */
#define abs_wheel_ok(s)                                                                   \
    (1 <= (s)->wheel_dead_periods <= 20000 && (s)->wheel_bad <= (s)->wheel_dead_periods && \
     (s)->wheel_dead <= 1)

/* SR-14: the nose-sensor monitor's constants and counters */
#define abs_nose_ok(s)                                                                    \
    (1 <= (s)->ref_fault_ramp_mmps <= (s)->ref_ramp_mmps &&                               \
     1 <= (s)->nose_dead_periods <= 20000 && (s)->nose_quiet <= (s)->nose_dead_periods && \
     (s)->nose_dead <= 1 && 1 <= (s)->nose_drop_periods <= 20000 && (s)->nose_rolled <= 1)

/* SR-17, SR-18, SR-19: the FMEA monitors' constants and counters */
#define abs_fmea_ok(s)                                                                    \
    (1 <= (s)->stuck_periods <= 20000 && (s)->nose_same <= (s)->stuck_periods && \
     1 <= (s)->wow_dead_periods <= 20000 && (s)->wow_bad <= (s)->wow_dead_periods &&       \
     (s)->wow_dead <= 1 &&                                                                \
     1 <= (s)->press_fault_periods <= 20000 && (s)->press_bad <= (s)->press_fault_periods && \
     (s)->press_dead <= 1 && (s)->wheel_same <= (s)->stuck_periods &&                     \
     (s)->wheel_drop_mmps <= ABS_SPEED_MAX && (s)->wheel_seen <= 1 && (s)->wheel_drop <= 1 && \
     (s)->press_still <= (s)->press_fault_periods && (s)->press_freeze_dac <= ABS_DAC_MAX)

/* SR-20: the count-plausibility monitors' constants and levels */
#define abs_jerk_ok(s)                                                                    \
    (4 <= (s)->wheel_jerk_pulses <= 8192 && 4 <= (s)->nose_jerk_pulses <= 8192 &&         \
     1 <= (s)->jerk_charge <= 64 && 1 <= (s)->jerk_fault_periods <= 20000 &&              \
     (s)->wheel_jerk <= (s)->jerk_fault_periods && (s)->nose_jerk <= (s)->jerk_fault_periods)

/* SR-01, SR-02, SR-21: the pilot demand of frame in under the channel
 * latches of state s, DAC counts */
#define abs_demand_of(in, s) \
    abs_demand((in)->pedal_adc, (in)->pedal_b_adc, (s)->pedal_a_dead, (s)->pedal_b_dead)

/* SR-21: the pedal monitor's constants and latches */
#define abs_pedal_state_ok(s)                                                             \
    (1 <= (s)->pedal_tol_adc <= ABS_ADC_MAX && 1 <= (s)->pedal_fault_periods <= 20000 &&  \
     (s)->pedal_bad <= (s)->pedal_fault_periods && (s)->pedal_dead <= 1 &&                \
     (s)->pedal_a_dead <= 1 && (s)->pedal_b_dead <= 1)

#define abs_state_ok(s)                                                                   \
    ((s)->initialized == 1 && abs_scaling_ok(s) && abs_rates_ok(s) &&                     \
     (s)->head < ABS_RING_SIZE && (s)->last_wheel_pulses <= (s)->wheel_max_pulses &&      \
     abs_ring_ok(s) && abs_speeds_ok(s) &&                                                \
     (s)->cmd_q8 <= ABS_CMD_Q8_MAX && (s)->onset_dac <= ABS_DAC_MAX &&                    \
     (s)->reapply_target_dac <= ABS_DAC_MAX && (s)->hold_left <= (s)->hold_periods &&     \
     (s)->wow <= 1 && (s)->spun_up <= 1 && (s)->td_armed <= 1 &&                           \
     (s)->decel_flag <= 1 && (s)->slip_flag <= 1 &&                                         \
     (s)->lock_flag <= 1 && (s)->recovering <= 1 && (s)->modulating <= 1 &&               \
     1 <= (s)->situation <= 10 && abs_nose_ok(s) && abs_wheel_ok(s) && abs_fmea_ok(s) &&   \
     abs_jerk_ok(s) && abs_pedal_state_ok(s))

#endif /* SKIDPROOF_ABS_STATE_LOGIC_H */
