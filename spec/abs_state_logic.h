/*
 * abs_state_logic.h -- ACSL predicates over abs_params_t and abs_state_t:
 * the parameter ranges abs_init accepts (SR-11) and the state invariant
 * abs_step preserves. Included by abs_unit.h after the type definitions.
 */
#ifndef SKIDPROOF_ABS_STATE_LOGIC_H
#define SKIDPROOF_ABS_STATE_LOGIC_H

/*@ predicate abs_io_ok(abs_io_config_t *io) =
      500 <= io->period_us <= 10000 &&
      1 <= io->wheel_pulses_per_rev <= 4096 && 1 <= io->nose_pulses_per_rev <= 4096 &&
      100 <= io->wheel_radius_mm <= 2000 && 100 <= io->nose_radius_mm <= 2000 &&
      1000 <= io->pressure_full_scale_kpa && 1000 <= io->supply_kpa &&
      io->pressure_full_scale_kpa <= 4 * io->supply_kpa;

    // SR-11: the ranges documented in abs_params.h
    predicate abs_thresholds_ok(abs_params_t *p) =
      4 <= p->window_periods <= ABS_WINDOW_MAX &&
      50000 <= p->sensor_max_mmps <= 250000 &&
      1000 <= p->ref_decel_limit_mmps2 <= 30000 &&
      p->low_speed_mmps <= 30000 &&
      1000 <= p->spinup_speed_mmps <= 60000 &&
      1000 <= p->lock_min_speed_mmps <= 60000 &&
      512 <= p->spinup_ratio_q10 <= 1024 && p->spinup_timeout_ms <= 10000 &&
      102 <= p->lock_enter_ratio_q10 <= 922 &&
      p->lock_enter_ratio_q10 <= p->lock_exit_ratio_q10 <= 1024 &&
      2000 <= p->decel_enter_mmps2 <= 200000 && p->decel_exit_mmps2 < p->decel_enter_mmps2 &&
      10 <= p->slip_enter_q10 <= 512 && p->slip_exit_q10 < p->slip_enter_q10 &&
      p->drop_ratio_q10 <= 1023 && p->reapply_ratio_q10 <= 1024 && p->hold_ms <= 1000 &&
      1000 <= p->drop_rate_kpa_per_s <= 10000000 &&
      100 <= p->release_rate_kpa_per_s <= 1000000 &&
      100 <= p->reapply_rate_kpa_per_s <= 1000000 &&
      p->reapply_rate_kpa_per_s <= p->apply_rate_kpa_per_s <= 10000000;

    predicate abs_params_ok(abs_params_t *p) = abs_io_ok(&p->io) && abs_thresholds_ok(p);

    predicate abs_ring_ok(abs_state_t *s) =
      \forall integer i; 0 <= i < ABS_RING_SIZE ==>
        s->wheel_ring[i] <= s->wheel_max_pulses && s->nose_ring[i] <= s->nose_max_pulses;

    predicate abs_speeds_ok(abs_state_t *s) =
      0 <= s->wheel_mmps <= ABS_SPEED_MAX && 0 <= s->nose_mmps <= ABS_SPEED_MAX &&
      0 <= s->ref_mmps <= ABS_SPEED_MAX;

    // sensor scaling derived at init: the 32-bit step arithmetic stays in range
    predicate abs_scaling_ok(abs_state_t *s) =
      4 <= s->window <= ABS_WINDOW_MAX &&
      1 <= s->wheel_max_pulses <= 4096 && 1 <= s->nose_max_pulses <= 4096 &&
      s->wheel_sum_max == s->window * s->wheel_max_pulses &&
      s->nose_sum_max == s->window * s->nose_max_pulses &&
      s->wheel_sum_max <= ABS_WINDOW_MAX * 4096 && s->nose_sum_max <= ABS_WINDOW_MAX * 4096 &&
      s->wheel_scale_q8 <= 0xFFFFFF && s->nose_scale_q8 <= 0xFFFFFF &&
      s->wheel_decel_k <= 2147483647 &&
      s->wheel_sum_max * s->wheel_scale_q8 < 256 * (ABS_SPEED_MAX + 1) &&
      s->nose_sum_max * s->nose_scale_q8 < 256 * (ABS_SPEED_MAX + 1) &&
      s->wheel_sum_max * s->wheel_decel_k <= 2147483647;

    // rates, pressure scale and ramp derived at init
    predicate abs_rates_ok(abs_state_t *s) =
      1 <= s->ref_ramp_mmps <= 1000 &&
      s->press_scale_q12 <= 65600 &&
      1 <= s->drop_q8 <= ABS_CMD_Q8_MAX && 1 <= s->release_q8 <= ABS_CMD_Q8_MAX &&
      1 <= s->reapply_q8 <= ABS_CMD_Q8_MAX && 1 <= s->apply_q8 <= ABS_CMD_Q8_MAX;

    // the state invariant abs_step preserves
    predicate abs_state_ok(abs_state_t *s) =
      s->initialized == 1 &&
      abs_scaling_ok(s) && abs_rates_ok(s) &&
      s->head < ABS_RING_SIZE &&
      s->last_wheel_pulses <= s->wheel_max_pulses &&
      abs_ring_ok(s) && abs_speeds_ok(s) &&
      s->cmd_q8 <= ABS_CMD_Q8_MAX && s->onset_dac <= ABS_DAC_MAX &&
      s->reapply_target_dac <= ABS_DAC_MAX &&
      s->hold_left <= s->hold_periods &&
      s->wow <= 1 && s->spun_up <= 1 && s->decel_flag <= 1 && s->slip_flag <= 1 &&
      s->lock_flag <= 1 && s->recovering <= 1 && s->modulating <= 1 &&
      1 <= s->situation <= 10;

    // pilot demand of a frame in DAC counts; an out-of-range pedal count is no demand (SR-10)
    logic integer abs_demand(abs_frame_t *in) =
      in->pedal_adc <= ABS_ADC_MAX ? abs_pedal_dac(in->pedal_adc) : 0;

    // SR-10: the fault discretes of a frame (ABS_FAULT_* bits)
    logic integer abs_fault_bits(abs_frame_t *in, integer wheel_max, integer nose_max) =
      (in->wheel_pulses > wheel_max ? 1 : 0) + (in->nose_pulses > nose_max ? 2 : 0) +
      (in->brake_pressure_adc >= ABS_ADC_MAX ? 4 : 0) +
      (in->pedal_adc > ABS_ADC_MAX || in->weight_on_wheels > 1 || in->abs_switch > 1 ? 8 : 0);

    logic integer abs_slip(integer ref, integer wheel) =
      ref > wheel ? ((ref - wheel) * 1024) / ref : 0;
*/

#endif /* SKIDPROOF_ABS_STATE_LOGIC_H */
