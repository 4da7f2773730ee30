/* hil_msg_equal.h -- field-by-field equality of two decoded protocol
 * messages (docs/protocol.md), shared by the codec's round-trip checks: its
 * cmocka tests and its fuzz harness (fuzz/hil_codec). Header-only, so that
 * the harness, which does not link tests/support, can use it. */
#ifndef SKIDPROOF_TEST_HIL_MSG_EQUAL_H
#define SKIDPROOF_TEST_HIL_MSG_EQUAL_H

#include "hil_codec.h"

/* 1 if every field of *a equals that of *b, else 0. Field by field: struct
 * copies need not carry padding bytes, so a byte comparison of two equal
 * messages can differ. */
static inline int hil_msg_equal(const hil_msg_t *a, const hil_msg_t *b)
{
    return a->type == b->type && a->seq == b->seq && a->period == b->period &&
           a->io.period_us == b->io.period_us &&
           a->io.wheel_pulses_per_rev == b->io.wheel_pulses_per_rev &&
           a->io.wheel_radius_mm == b->io.wheel_radius_mm &&
           a->io.nose_pulses_per_rev == b->io.nose_pulses_per_rev &&
           a->io.nose_radius_mm == b->io.nose_radius_mm &&
           a->io.pressure_full_scale_kpa == b->io.pressure_full_scale_kpa &&
           a->io.supply_kpa == b->io.supply_kpa && a->config.init_rc == b->config.init_rc &&
           a->config.param_count == b->config.param_count &&
           a->config.params_id == b->config.params_id &&
           a->frame.brake_pressure_adc == b->frame.brake_pressure_adc &&
           a->frame.pedal_adc == b->frame.pedal_adc &&
           a->frame.wheel_pulses == b->frame.wheel_pulses &&
           a->frame.nose_pulses == b->frame.nose_pulses &&
           a->frame.weight_on_wheels == b->frame.weight_on_wheels &&
           a->frame.abs_switch == b->frame.abs_switch &&
           a->frame.pedal_b_adc == b->frame.pedal_b_adc &&
           a->exec.elapsed_us == b->exec.elapsed_us &&
           a->exec.inop_readback == b->exec.inop_readback &&
           a->exec.faults_readback == b->exec.faults_readback && a->out.valve_dac == b->out.valve_dac &&
           a->out.situation == b->out.situation && a->out.faults == b->out.faults &&
           a->out.antiskid_inop == b->out.antiskid_inop &&
           a->view.decel_mmps2 == b->view.decel_mmps2 && a->view.ref_mmps == b->view.ref_mmps &&
           a->view.wheel_mmps == b->view.wheel_mmps && a->view.decel_flag == b->view.decel_flag &&
           a->view.slip_flag == b->view.slip_flag && a->view.modulating == b->view.modulating &&
           a->error_code == b->error_code;
}

#endif /* SKIDPROOF_TEST_HIL_MSG_EQUAL_H */
