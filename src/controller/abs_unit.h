/*
 * abs_unit.h -- the anti-skid control unit (situations 1E-10E).
 *
 * abs_init validates the parameters and derives the per-period constants
 * (scales, pulse limits, rates per period) into the state; abs_step runs one
 * control period: quantized frame in, valve DAC command and discretes out.
 * Both are integer-only (no floating point, no heap, no libm, no recursion,
 * loops bounded by ABS_RING_SIZE). Contracts: spec/abs_logic.h and below.
 *
 * Fixed-point formats of the state (ranges hold under abs_state_ok):
 *   *_mmps     int32 speed, mm/s, 0..(sensor_max + one count's speed)
 *   decel_mmps2 int32 wheel-surface deceleration, mm/s^2 (positive = slowing)
 *   cmd_q8     uint32 valve command in DAC counts Q8 (1 LSB = 1/256 count),
 *              0..4095*256; the output is cmd_q8 >> 8
 *   *_q8 rates uint32 DAC counts per period, Q8, 1..4095*256
 */
#ifndef SKIDPROOF_ABS_UNIT_H
#define SKIDPROOF_ABS_UNIT_H

#include <stdint.h>

#include "abs_frame.h"
#include "abs_law.h"
#include "abs_params.h"

/* abs_init result codes. */
#define ABS_PARAM_OK 0
#define ABS_PARAM_IO 1        /* io: period, teeth, radius or kPa spans out of range */
#define ABS_PARAM_WINDOW 2    /* window_periods out of range */
#define ABS_PARAM_SPEED 3     /* sensor_max / reference ramp / speeds out of range */
#define ABS_PARAM_SCALING 4   /* derived scale overflows 32-bit arithmetic */
#define ABS_PARAM_SPINUP 5    /* spin-up ratio or timeout out of range */
#define ABS_PARAM_LOCK 6      /* lock ratios out of range or not ordered */
#define ABS_PARAM_DECEL 7     /* decel band out of range or not ordered */
#define ABS_PARAM_SLIP 8      /* slip band out of range or not ordered */
#define ABS_PARAM_PRESSURE 9  /* ratios, rates or hold time out of range */
#define ABS_PARAM_QUANT 10    /* one sensor count is too coarse for a detector threshold */
#define ABS_PARAM_COUNT 11

typedef struct abs_state {
    /* derived at init from abs_params_t (constant afterwards) */
    uint32_t wheel_scale_q8;   /* mm/s * 256 per pulse summed over the window */
    uint32_t nose_scale_q8;
    uint32_t wheel_decel_k;    /* mm/s^2 per pulse difference between windows */
    uint16_t wheel_max_pulses; /* larger counts are out of range */
    uint16_t nose_max_pulses;
    uint32_t wheel_sum_max;    /* window * wheel_max_pulses: largest windowed pulse sum */
    uint32_t nose_sum_max;     /* window * nose_max_pulses */
    uint32_t ref_ramp_mmps;    /* reference fall limit per period, mm/s */
    uint32_t ref_fault_ramp_mmps; /* the same while the nose sensor is failed (SR-14) */
    uint16_t nose_dead_periods; /* silent nose-sensor periods that declare it failed */
    uint16_t wheel_dead_periods; /* implausible wheel-sensor periods that declare it failed (SR-15) */
    uint32_t press_scale_q12;  /* pressure ADC count -> DAC count, Q12 */
    uint32_t drop_q8;          /* rates per period, DAC counts Q8 */
    uint32_t release_q8;
    uint32_t reapply_q8;
    uint32_t apply_q8;
    uint16_t spinup_periods;
    uint16_t hold_periods;
    uint16_t window;           /* = window_periods */

    /* speed estimation: ring of the last ABS_RING_SIZE pulse counts
     * (0..4096). int16_t, the one field type of its kind in the struct, so
     * that WP's typed memory model keeps the rings in a memory chunk of their
     * own: proofs about the scalar fields need no reasoning about ring
     * writes at a variable index. */
    int16_t wheel_ring[ABS_RING_SIZE];
    int16_t nose_ring[ABS_RING_SIZE];
    uint16_t head;             /* index of the newest count, 0..ABS_RING_SIZE-1 */
    uint16_t last_wheel_pulses; /* last in-range count (fallback for a bad count) */
    int32_t wheel_mmps;        /* windowed wheel speed */
    int32_t nose_mmps;         /* windowed nose-wheel speed */
    int32_t ref_mmps;          /* reference (aircraft) speed */
    int32_t decel_mmps2;       /* wheel-surface deceleration */

    /* situation logic */
    uint32_t cmd_q8;           /* command of the last period, DAC Q8 */
    uint16_t onset_dac;        /* pressure at the last skid onset, DAC counts */
    uint16_t reapply_target_dac; /* 9E target of the last period, DAC counts */
    uint16_t hold_left;        /* 8E periods left */
    uint16_t since_wow;        /* periods since weight on wheels (saturating) */
    uint8_t wow;               /* last valid weight-on-wheels discrete */
    uint8_t spun_up;           /* wheels spun up since touchdown */
    uint8_t decel_flag;        /* 4E hysteresis flag */
    uint8_t slip_flag;         /* 5E hysteresis flag */
    uint8_t lock_flag;         /* 3E hysteresis flag */
    uint8_t recovering;        /* 9E pending: re-apply towards the onset pressure */
    uint8_t modulating;        /* last period ran the skid logic (not 1E/2E/pass-through) */
    uint8_t situation;         /* situation of the last period, 1..10 */
    uint16_t nose_quiet;       /* consecutive silent nose-sensor periods (SR-14), saturating */
    uint8_t nose_dead;         /* nose sensor declared failed (latched until abs_init) */
    uint16_t wheel_bad;        /* consecutive implausible wheel-sensor periods (SR-15), saturating */
    uint8_t wheel_dead;        /* wheel sensor declared failed (latched until abs_init) */
    uint8_t initialized;       /* 1 after a successful abs_init */

    /* FMEA monitors (after the older fields: WP names the fields in this
     * order, and appending kept the earlier goals' cache keys) */
    uint16_t stuck_periods;      /* periods repeating a non-zero count that declare a sensor failed (SR-18) */
    uint16_t wow_dead_periods;   /* WOW-air periods with both wheels rolling that declare it failed (SR-19) */
    uint16_t press_fault_periods; /* disagreeing periods that raise BRAKE_PRESSURE (SR-17) */
    uint16_t press_tol_dac;      /* disagreement threshold, DAC counts (SR-17) */
    uint16_t nose_same;          /* consecutive periods with the last non-zero nose count (SR-18), saturating */
    uint16_t wow_bad;            /* consecutive WOW-air periods with both wheels rolling (SR-19), saturating */
    uint8_t wow_dead;            /* WOW discrete declared failed: gear taken as on the ground (latched) */
    uint16_t press_bad;          /* consecutive pressure-command disagreements (SR-17), saturating */
    uint8_t press_dead;          /* pressure loop declared failed (latched until abs_init) */
    uint16_t wheel_same;         /* consecutive periods with the last non-zero wheel count (SR-18), saturating */
    /* SR-15 discriminator: where a locked reading can be a stopped wheel */
    uint32_t wheel_drop_mmps;    /* reference speed below which a drop-out cannot show as one */
    uint8_t wheel_seen;          /* the wheel has read spin-up speed since touchdown */
    uint8_t wheel_drop;          /* the present locked reading began with a drop-out */
    /* SR-20 count plausibility: the second difference of the counts */
    uint16_t wheel_jerk_pulses;  /* largest |c - 2 c1 + c2| a wheel count can show, pulses */
    uint16_t nose_jerk_pulses;   /* the same for the nose-wheel count */
    uint16_t jerk_charge;        /* periods one implausible jump adds to a monitor */
    uint16_t jerk_fault_periods; /* monitor level that declares the sensor failed */
    uint16_t wheel_jerk;         /* wheel monitor level, 0..jerk_fault_periods (leaky count) */
    uint16_t nose_jerk;          /* nose monitor level, 0..jerk_fault_periods */
    /* SR-21 pedal transducers A and B */
    uint16_t pedal_tol_adc;      /* counts apart that are a disagreement */
    uint16_t pedal_fault_periods; /* consecutive disagreeing periods that declare PEDAL */
    uint16_t pedal_bad;          /* consecutive disagreeing periods, saturating */
    uint8_t pedal_dead;          /* the channels disagreed too long (latched until abs_init) */
    uint8_t pedal_a_dead;        /* channel A read out of its range: not used again (latched) */
    uint8_t pedal_b_dead;        /* the same for channel B */
    /* SR-14 after the nose wheel has rolled */
    uint16_t nose_drop_periods;  /* silent periods of a rolled nose wheel that declare its sensor failed */
    uint8_t nose_rolled;         /* the nose wheel has read low_speed or faster on the ground (0 in the air) */
    /* SR-17 frozen reading */
    uint16_t press_last_adc;     /* the pressure count of the last period, as read */
    uint16_t press_freeze_dac;   /* the command (DAC counts) when the count last changed */
    uint16_t press_still;        /* periods of an unchanged count since the command moved away, saturating */
    /* SR-26 touchdown protection against a false ground reading */
    uint8_t td_armed;            /* WOW has read air and no wheel has rolled since (0 after abs_init) */
} abs_state_t;

#include "../../spec/abs_state_logic.h"

/* Validates *p, derives the constants and resets the state.
 * 0 (ABS_PARAM_OK) or an ABS_PARAM_* code; *s is then not usable. [SR-11] */
/*@ requires \valid(s) && \valid_read(p) && \separated(s, p);
    assigns *s;
    ensures 0 <= \result < ABS_PARAM_COUNT;
    ensures SR_11_refuse_invalid: !\old(abs_params_ok(p)) ==> \result != ABS_PARAM_OK;
    ensures SR_11_valid_state: \result == ABS_PARAM_OK ==> abs_state_ok(s);
    ensures SR_11_refuse_coarse: \result == ABS_PARAM_OK ==>
              abs_quant_ok_old(s->wheel_decel_k, s->wheel_scale_q8, s->nose_scale_q8, p);
    ensures \result == ABS_PARAM_OK ==> s->cmd_q8 == 0 && s->situation == ABS_SIT_AIRBORNE;
    ensures \result != ABS_PARAM_OK ==> s->initialized == 0;
*/
int abs_init(abs_state_t *s, const abs_params_t *p);

/* The latched failures that survive a warm restart (SR-22). A watchdog or
 * brown-out reset during the rollout does not clear the memory that holds
 * them (a real unit's retained RAM and fault record), so the unit restarts
 * with the failures it had declared instead of needing each monitor's time
 * again with the failed sensor in use (a dead wheel sensor: 2 s of SR-15,
 * braking withheld meanwhile). A power-up or a maintenance clear starts from
 * abs_init with none. */
typedef struct abs_retained {
    uint8_t wheel_dead;   /* SR-15, SR-18, SR-20: wheel sensor failed */
    uint8_t nose_dead;    /* SR-14, SR-18, SR-20: nose sensor failed */
    uint8_t wow_dead;     /* SR-19: WOW discrete failed */
    uint8_t press_dead;   /* SR-17: pressure loop failed */
    uint8_t pedal_dead;   /* SR-21: the pedal channels disagreed */
    uint8_t pedal_a_dead; /* SR-21: channel A out of use */
    uint8_t pedal_b_dead; /* SR-21: channel B out of use */
} abs_retained_t;

/* Copies the latched failures into the retained record (the host or the
 * unit's executive calls it after each step). [SR-22] */
/*@ requires \valid_read(s) && \valid(r) && \separated(s, r);
    assigns *r;
    ensures SR_22_recorded: r->wheel_dead == s->wheel_dead && r->nose_dead == s->nose_dead &&
              r->wow_dead == s->wow_dead && r->press_dead == s->press_dead &&
              r->pedal_dead == s->pedal_dead && r->pedal_a_dead == s->pedal_a_dead &&
              r->pedal_b_dead == s->pedal_b_dead;
*/
void abs_retain(const abs_state_t *s, abs_retained_t *r);

/* Warm restart: abs_init, then every failure the retained record holds is
 * latched again. A non-zero byte counts as a failure: a corrupted record
 * errs towards manual braking, never towards trusting a failed sensor.
 * [SR-22] */
/*@ requires \valid(s) && \valid_read(p) && \valid_read(r) && \separated(s, p, r);
    assigns *s;
    ensures 0 <= \result < ABS_PARAM_COUNT;
    ensures SR_11_refuse_invalid: !\old(abs_params_ok(p)) ==> \result != ABS_PARAM_OK;
    ensures SR_22_valid_state: \result == ABS_PARAM_OK ==> abs_state_ok(s);
    ensures SR_22_restored: \result == ABS_PARAM_OK ==>
              s->wheel_dead == (\old(r->wheel_dead) != 0 ? 1 : 0) &&
              s->nose_dead == (\old(r->nose_dead) != 0 ? 1 : 0) &&
              s->wow_dead == (\old(r->wow_dead) != 0 ? 1 : 0) &&
              s->press_dead == (\old(r->press_dead) != 0 ? 1 : 0) &&
              s->pedal_dead == (\old(r->pedal_dead) != 0 ? 1 : 0) &&
              s->pedal_a_dead == (\old(r->pedal_a_dead) != 0 ? 1 : 0) &&
              s->pedal_b_dead == (\old(r->pedal_b_dead) != 0 ? 1 : 0);
    ensures SR_22_restart_released: \result == ABS_PARAM_OK ==>
              s->cmd_q8 == 0 && s->situation == ABS_SIT_AIRBORNE;
    ensures \result != ABS_PARAM_OK ==> s->initialized == 0;
*/
int abs_restart(abs_state_t *s, const abs_params_t *p, const abs_retained_t *r);

/* The ranges and relations abs_init checks (SR-11), on their own: 0
 * (ABS_PARAM_OK) or the ABS_PARAM_* code abs_init would give for them. The
 * executive checks the set in use with it every period. [SR-11, SR-24] */
/*@ requires \valid_read(p);
    assigns \nothing;
    ensures 0 <= \result < ABS_PARAM_COUNT;
    ensures SR_11_SR_24_checked: \result == ABS_PARAM_OK <==> abs_params_ok(p);
*/
int abs_params_check(const abs_params_t *p);

/* Text for an abs_init result code (never NULL). */
/*@ assigns \nothing;
    ensures \valid_read(\result);
*/
const char *abs_param_error_text(int code);

/* One control period. The properties that span periods follow from these
 * per-period ones by induction (docs/controller.md, spec/requirements.md).
 * The frame and the parameters are read-only: the postconditions read them
 * at entry (\old), which is the same value and spares the proof a frame
 * argument. */
/*@ requires \valid(s) && \valid_read(p) && \valid_read(in) && \valid(out);
    requires \separated(s, p, in, out);
    requires abs_params_ok(p);
    requires abs_state_ok(s);
    assigns *s, *out;
    ensures SR_09_state_invariant: abs_state_ok(s);
    ensures SR_09_one_situation: 1 <= out->situation <= 10 && s->situation == out->situation;
    ensures out->valve_dac == s->cmd_q8 / 256;
    ensures SR_02_not_above_demand: out->valve_dac <= \old(abs_demand_of(in, s)) && out->valve_dac <= ABS_DAC_MAX;
    ensures SR_01_no_demand_no_brake: \old(abs_demand_of(in, s)) == 0 ==> out->valve_dac == 0;
    ensures SR_03_airborne_release: (\old(in->weight_on_wheels) == 0 ||
              (\old(in->weight_on_wheels) > 1 && \old(s->wow) == 0)) && s->wow_dead == 0 ==>
              out->situation == ABS_SIT_AIRBORNE && out->valve_dac == 0;
    ensures SR_04_no_spinup_release: out->situation == ABS_SIT_NO_SPINUP ==> out->valve_dac == 0;
    ensures SR_05_locked_release: s->lock_flag == 1 ==>
              out->situation == ABS_SIT_LOCKED && out->valve_dac == 0;
    ensures SR_06_skid_lowers: (s->decel_flag == 1 || s->slip_flag == 1) &&
              \old(s->cmd_q8) / 256 > 0 ==> out->valve_dac < \old(s->cmd_q8) / 256;
    ensures SR_07_decel_set_above_enter: \old(s->decel_flag) == 0 && s->decel_flag == 1 ==>
              s->decel_mmps2 >= \old(p->decel_enter_mmps2);
    ensures SR_07_decel_clear_below_exit: \old(s->decel_flag) == 1 && s->decel_flag == 0 ==>
              s->decel_mmps2 < \old(p->decel_exit_mmps2) || s->modulating == 0;
    ensures SR_07_slip_set_above_enter: \old(s->slip_flag) == 0 && s->slip_flag == 1 ==>
              abs_slip(s->ref_mmps, s->wheel_mmps) >= \old(p->slip_enter_q10);
    ensures SR_07_slip_clear_below_exit: \old(s->slip_flag) == 1 && s->slip_flag == 0 ==>
              abs_slip(s->ref_mmps, s->wheel_mmps) < \old(p->slip_exit_q10) || s->modulating == 0;
    ensures SR_08_hold_no_change: out->situation == ABS_SIT_FINISH ==>
              s->cmd_q8 <= \old(s->cmd_q8) && (s->cmd_q8 == \old(s->cmd_q8) || s->cmd_q8 == \old(abs_demand_of(in, s)) * 256);
    ensures SR_08_reapply_progress: out->situation == ABS_SIT_SLOW_UP ==>
              s->cmd_q8 >= \old(s->cmd_q8) + s->reapply_q8 || s->cmd_q8 == s->reapply_target_dac * 256;
    ensures SR_08_apply_progress: out->situation == ABS_SIT_INCREASE && s->modulating == 1 ==>
              s->cmd_q8 >= \old(s->cmd_q8) + s->apply_q8 || s->cmd_q8 == \old(abs_demand_of(in, s)) * 256;
    ensures SR_08_hold_bounded: s->hold_left <= s->hold_periods;
    ensures SR_10_fault_discretes: out->faults ==
              \old(abs_fault_bits(in, s->wheel_max_pulses, s->nose_max_pulses)) +
              (s->nose_dead == 1 && \old(in->nose_pulses) <= s->nose_max_pulses ? ABS_FAULT_NOSE_SENSOR : 0) +
              (s->wheel_dead == 1 && \old(in->wheel_pulses) <= s->wheel_max_pulses ? ABS_FAULT_WHEEL_SENSOR : 0) +
              (s->wow_dead == 1 ? ABS_FAULT_WOW : 0) + (s->press_dead == 1 ? ABS_FAULT_BRAKE_PRESSURE : 0) +
              (s->pedal_a_dead == 1 || s->pedal_b_dead == 1 || s->pedal_dead == 1 ? ABS_FAULT_PEDAL : 0);
    ensures SR_10_wheel_fault: \old(in->wheel_pulses) > s->wheel_max_pulses ==>
              abs_fault_set(out->faults, ABS_FAULT_WHEEL_SENSOR) && out->antiskid_inop == 1 && s->modulating == 0;
    ensures SR_10_nose_fault: \old(in->nose_pulses) > s->nose_max_pulses ==>
              abs_fault_set(out->faults, ABS_FAULT_NOSE_SENSOR);
    ensures SR_10_pressure_fault: \old(in->brake_pressure_adc) >= ABS_ADC_MAX ==>
              abs_fault_set(out->faults, ABS_FAULT_PRESSURE_SENSOR);
    ensures SR_10_input_fault: (\old(in->weight_on_wheels) > 1 || \old(in->abs_switch) > 1) ==>
              abs_fault_set(out->faults, ABS_FAULT_INPUT_RANGE);
    ensures SR_10_no_false_fault: (\old(in->wheel_pulses) <= s->wheel_max_pulses &&
              \old(in->nose_pulses) <= s->nose_max_pulses && \old(in->brake_pressure_adc) < ABS_ADC_MAX &&
              \old(in->weight_on_wheels) <= 1 && \old(in->abs_switch) <= 1 &&
              s->nose_dead == 0 && s->wheel_dead == 0 && s->wow_dead == 0 && s->press_dead == 0 &&
              s->pedal_a_dead == 0 && s->pedal_b_dead == 0 && s->pedal_dead == 0) ==>
              out->faults == 0;
    ensures SR_14_latched: \old(s->nose_dead) == 1 ==> s->nose_dead == 1;
    ensures SR_14_rolled: s->nose_rolled ==
              abs_nose_rolled(s->wow, \old(s->nose_rolled), \old(in->nose_pulses) <= s->nose_max_pulses ? 1 : 0,
                              s->nose_mmps, \old(p->low_speed_mmps));
    ensures SR_14_quiet_count: s->nose_quiet ==
              abs_count(abs_nose_silent(s->wow, \old(in->wheel_pulses) <= s->wheel_max_pulses ? 1 : 0,
                                        \old(in->nose_pulses) <= s->nose_max_pulses ? 1 : 0,
                                        \old(in->nose_pulses), s->wheel_mmps, \old(p->spinup_speed_mmps),
                                        s->nose_rolled, \old(s->ref_mmps), \old(p->low_speed_mmps)),
                        \old(s->nose_quiet), s->nose_dead_periods);
    ensures SR_10_SR_14_SR_18_SR_20_nose_declared: s->nose_dead == 1 <==>
              (\old(s->nose_dead) == 1 || \old(in->nose_pulses) > s->nose_max_pulses ||
               s->nose_quiet == s->nose_dead_periods ||
               (s->nose_rolled == 1 && s->nose_quiet >= s->nose_drop_periods) ||
               s->nose_same == s->stuck_periods || s->nose_jerk == s->jerk_fault_periods);
    ensures SR_20_nose_declared: s->nose_jerk == s->jerk_fault_periods ==> s->nose_dead == 1;
    ensures SR_14_pulse_resets: \old(in->nose_pulses) != 0 ==> s->nose_quiet == 0;
    ensures SR_14_fault_discrete: s->nose_dead == 1 ==> abs_fault_set(out->faults, ABS_FAULT_NOSE_SENSOR);
    ensures SR_14_fault_ramp: s->nose_dead == 1 ==> s->ref_mmps >= \old(s->ref_mmps) - s->ref_fault_ramp_mmps;
    ensures SR_05_lock_rule: s->lock_flag ==
              (s->modulating == 1 ? abs_lock(\old(s->lock_flag), s->ref_mmps, s->wheel_mmps,
                                             \old(p->lock_min_speed_mmps), \old(p->lock_enter_ratio_q10),
                                             \old(p->lock_exit_ratio_q10)) : 0);
    ensures SR_07_decel_rule: s->decel_flag ==
              (s->modulating == 1 ? abs_hyst(\old(s->decel_flag), s->decel_mmps2, \old(p->decel_enter_mmps2),
                                             \old(p->decel_exit_mmps2)) : 0);
    ensures SR_07_slip_rule: s->slip_flag ==
              (s->modulating == 1 ? abs_hyst(\old(s->slip_flag), abs_slip(s->ref_mmps, s->wheel_mmps),
                                             \old(p->slip_enter_q10), \old(p->slip_exit_q10)) : 0);
    ensures SR_15_count: s->wheel_bad ==
              (abs_wheel_implausible(s->wow, \old(in->abs_switch) == 1 ? 1 : 0,
                                     \old(in->wheel_pulses) <= s->wheel_max_pulses ? 1 : 0,
                                     abs_nose_usable(\old(in->nose_pulses) <= s->nose_max_pulses ? 1 : 0,
                                                     s->nose_dead),
                                     s->ref_mmps, s->wheel_mmps, s->nose_mmps, \old(p->low_speed_mmps),
                                     \old(p->lock_enter_ratio_q10), \old(p->wheel_over_ratio_q10),
                                     s->wheel_drop, s->wheel_seen, s->wheel_drop_mmps) == 1
                 ? (\old(s->wheel_bad) < s->wheel_dead_periods ? \old(s->wheel_bad) + 1 : \old(s->wheel_bad))
                 : 0);
    ensures SR_15_seen: s->wheel_seen ==
              abs_wheel_seen(s->wow, \old(s->wheel_seen), \old(in->wheel_pulses) <= s->wheel_max_pulses ? 1 : 0,
                             s->wheel_mmps, \old(p->spinup_speed_mmps));
    ensures SR_15_drop: s->wheel_drop ==
              abs_wheel_drop(abs_wheel_reads_locked(s->wow, \old(in->abs_switch) == 1 ? 1 : 0,
                                                    \old(in->wheel_pulses) <= s->wheel_max_pulses ? 1 : 0,
                                                    s->ref_mmps, s->wheel_mmps, \old(p->low_speed_mmps),
                                                    \old(p->lock_enter_ratio_q10)),
                             \old(s->wheel_drop), s->decel_mmps2, \old(p->wheel_dropout_mmps2));
    ensures SR_15_latched: \old(s->wheel_dead) == 1 ==> s->wheel_dead == 1;
    ensures SR_10_SR_15_SR_18_SR_20_declared: s->wheel_dead == 1 <==>
              (\old(s->wheel_dead) == 1 || s->wheel_bad == s->wheel_dead_periods ||
               s->wheel_same == s->stuck_periods || s->wheel_jerk == s->jerk_fault_periods ||
               \old(in->wheel_pulses) > s->wheel_max_pulses);
    ensures SR_20_wheel_count: s->wheel_jerk ==
              abs_leak(abs_count_jump(\old(in->wheel_pulses) <= s->wheel_max_pulses ? 1 : 0,
                                      \old(in->wheel_pulses), \old(s->wheel_ring[s->head]),
                                      \old(s->wheel_ring[(s->head + ABS_RING_SIZE - 1) % ABS_RING_SIZE]),
                                      s->wheel_jerk_pulses),
                       \old(s->wheel_jerk), s->jerk_charge, s->jerk_fault_periods);
    ensures SR_20_nose_count: s->nose_jerk ==
              abs_leak(abs_count_jump(\old(in->nose_pulses) <= s->nose_max_pulses ? 1 : 0,
                                      \old(in->nose_pulses), \old(s->nose_ring[s->head]),
                                      \old(s->nose_ring[(s->head + ABS_RING_SIZE - 1) % ABS_RING_SIZE]),
                                      s->nose_jerk_pulses),
                       \old(s->nose_jerk), s->jerk_charge, s->jerk_fault_periods);
    ensures SR_18_wheel_count: s->wheel_same ==
              abs_count(abs_count_repeats(s->wow, \old(in->wheel_pulses) <= s->wheel_max_pulses ? 1 : 0,
                                         \old(in->wheel_pulses), \old(s->wheel_ring[s->head])),
                        \old(s->wheel_same), s->stuck_periods);
    ensures SR_15_manual_braking: s->wheel_dead == 1 ==>
              out->antiskid_inop == 1 && s->modulating == 0 &&
              abs_fault_set(out->faults, ABS_FAULT_WHEEL_SENSOR) &&
              (out->situation == ABS_SIT_INCREASE ==> out->valve_dac == \old(abs_demand_of(in, s)));
    ensures SR_15_declared_manual_braking: s->wheel_dead == 1 && s->wow == 1 ==>
              out->situation == ABS_SIT_INCREASE && out->valve_dac == \old(abs_demand_of(in, s));
    ensures SR_16_reference: s->ref_mmps ==
              \let nose_ok = abs_nose_usable(\old(in->nose_pulses) <= s->nose_max_pulses ? 1 : 0, s->nose_dead);
              abs_ref(\old(s->ref_mmps), nose_ok == 1 ? s->ref_ramp_mmps : s->ref_fault_ramp_mmps,
                      s->wheel_mmps, s->nose_mmps, nose_ok);
    ensures SR_17_count: s->press_bad ==
              abs_count(abs_press_disagree(\old(in->brake_pressure_adc) < ABS_ADC_MAX ? 1 : 0,
                                           \old(s->cmd_q8) / 256, \old(in->brake_pressure_adc),
                                           s->press_scale_q12, s->press_tol_dac),
                        \old(s->press_bad), s->press_fault_periods);
    ensures SR_17_frozen_count: s->press_still ==
              abs_count(abs_press_frozen(\old(in->brake_pressure_adc) < ABS_ADC_MAX ? 1 : 0,
                                         \old(in->brake_pressure_adc), \old(s->press_last_adc),
                                         \old(s->cmd_q8) / 256, \old(s->press_freeze_dac), s->press_tol_dac,
                                         \old(s->press_still)),
                        \old(s->press_still), s->press_fault_periods);
    ensures SR_17_freeze_reference: s->press_freeze_dac ==
              abs_press_freeze(\old(in->brake_pressure_adc), \old(s->press_last_adc), \old(s->cmd_q8) / 256,
                               \old(s->press_freeze_dac));
    ensures SR_17_last_count: s->press_last_adc == \old(in->brake_pressure_adc);
    ensures SR_17_latched: \old(s->press_dead) == 1 ==> s->press_dead == 1;
    ensures SR_17_declared: s->press_dead == 1 <==>
              (\old(s->press_dead) == 1 || s->press_bad == s->press_fault_periods ||
               s->press_still == s->press_fault_periods);
    ensures SR_17_fault_discrete: s->press_dead == 1 ==> abs_fault_set(out->faults, ABS_FAULT_BRAKE_PRESSURE);
    ensures SR_17_onset_from_command: s->press_dead == 1 && s->onset_dac != \old(s->onset_dac) ==>
              s->onset_dac == \old(s->cmd_q8) / 256;
    ensures SR_18_nose_count: s->nose_same ==
              abs_count(abs_count_repeats(s->wow, \old(in->nose_pulses) <= s->nose_max_pulses ? 1 : 0,
                                         \old(in->nose_pulses), \old(s->nose_ring[s->head])),
                        \old(s->nose_same), s->stuck_periods);
    ensures SR_19_count: s->wow_bad ==
              abs_count(abs_wow_implausible(\old(in->weight_on_wheels) <= 1 ? \old(in->weight_on_wheels) : \old(s->wow),
                                            \old(in->wheel_pulses) <= s->wheel_max_pulses ? 1 : 0,
                                            abs_nose_usable(\old(in->nose_pulses) <= s->nose_max_pulses ? 1 : 0,
                                                            \old(s->nose_dead)), \old(abs_demand_of(in, s)),
                                            s->wheel_mmps, s->nose_mmps, \old(p->low_speed_mmps),
                                            \old(p->spinup_ratio_q10)),
                        \old(s->wow_bad), s->wow_dead_periods);
    ensures SR_19_latched: \old(s->wow_dead) == 1 ==> s->wow_dead == 1;
    ensures SR_19_SR_26_declared: s->wow_dead == 1 <==>
              (\old(s->wow_dead) == 1 || s->wow_bad == s->wow_dead_periods ||
               abs_wow_unconfirmed(\old(s->td_armed), \old(s->since_wow), s->spinup_periods) == 1);
    ensures SR_26_armed: s->td_armed ==
              abs_td_armed(s->wow, \old(s->td_armed), s->wheel_mmps, \old(p->spinup_speed_mmps),
                           abs_nose_rolling(\old(in->nose_pulses) <= s->nose_max_pulses ? 1 : 0,
                                            s->nose_dead, s->nose_mmps, \old(p->low_speed_mmps)));
    ensures SR_26_released_until_rolled: s->wow == 1 && \old(s->spun_up) == 0 && s->td_armed == 1 &&
              s->wheel_dead == 0 ==> s->spun_up == 0 && out->valve_dac == 0;
    ensures SR_19_ground: s->wow_dead == 1 ==> s->wow == 1 && out->situation != ABS_SIT_AIRBORNE &&
              abs_fault_set(out->faults, ABS_FAULT_WOW);
    ensures SR_21_channel_a: s->pedal_a_dead == 1 <==>
              (\old(s->pedal_a_dead) == 1 || \old(in->pedal_adc) < ABS_PEDAL_OPEN_ADC ||
               \old(in->pedal_adc) > ABS_ADC_MAX);
    ensures SR_21_channel_b: s->pedal_b_dead == 1 <==>
              (\old(s->pedal_b_dead) == 1 || \old(in->pedal_b_adc) < ABS_PEDAL_OPEN_ADC ||
               \old(in->pedal_b_adc) > ABS_ADC_MAX);
    ensures SR_21_count: s->pedal_bad ==
              abs_count(abs_pedal_disagree(\old(in->pedal_adc),
                                           abs_pedal_usable(\old(in->pedal_adc), \old(s->pedal_a_dead)),
                                           \old(in->pedal_b_adc),
                                           abs_pedal_usable(\old(in->pedal_b_adc), \old(s->pedal_b_dead)),
                                           s->pedal_tol_adc),
                        \old(s->pedal_bad), s->pedal_fault_periods);
    ensures SR_21_declared: s->pedal_dead == 1 <==>
              (\old(s->pedal_dead) == 1 || s->pedal_bad == s->pedal_fault_periods);
    ensures SR_21_fault_discrete: abs_fault_set(out->faults, ABS_FAULT_PEDAL) <==>
              (s->pedal_a_dead == 1 || s->pedal_b_dead == 1 || s->pedal_dead == 1);
    ensures SR_13_disarmed_passthrough: \old(in->abs_switch) != 1 && out->situation == ABS_SIT_INCREASE ==>
              out->valve_dac == \old(abs_demand_of(in, s)) && out->antiskid_inop == 1;
*/
void abs_step(abs_state_t *s, const abs_params_t *p, const abs_frame_t *in,
              abs_output_t *out);

#endif /* SKIDPROOF_ABS_UNIT_H */
