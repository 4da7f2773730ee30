/*
 * abs_law.h -- the small pure functions the step is made of, each with its
 * own contract so that WP proves them one at a time: pedal scaling, slip,
 * hysteresis flags, situation classification, release / apply laws.
 * Integer only; formats as in abs_unit.h (Q8 command, Q10 ratios, mm/s).
 */
#ifndef SKIDPROOF_ABS_LAW_H
#define SKIDPROOF_ABS_LAW_H

#include <stdint.h>

#include "abs_frame.h"
#include "../../spec/abs_logic.h"

/* Situation codes 1..10 (1E..10E) in abs_output_t.situation. */
#define ABS_SIT_AIRBORNE 1u   /* 1E touchdown protection: no weight on wheels */
#define ABS_SIT_NO_SPINUP 2u  /* 2E wheels not spun up yet */
#define ABS_SIT_LOCKED 3u     /* 3E locked wheel */
#define ABS_SIT_DECEL 4u      /* 4E skid onset detected by deceleration */
#define ABS_SIT_SLIP 5u       /* 5E skid onset detected by slip */
#define ABS_SIT_DROP 6u       /* 6E fast drop to the initial pressure */
#define ABS_SIT_SLOW_DOWN 7u  /* 7E skid persists: slow release */
#define ABS_SIT_FINISH 8u     /* 8E skid cleared: finish the drop, hold */
#define ABS_SIT_SLOW_UP 9u    /* 9E slow re-apply towards the skid pressure */
#define ABS_SIT_INCREASE 10u  /* 10E increase towards pilot demand (or pass through) */


/* Largest speed the laws accept, mm/s (2^21 - 1: x1024 fits 31 bits). */
#define ABS_SPEED_MAX 2097151

/* Pilot demand in DAC counts of one pedal count: none up to the live zero,
 * then ABS_PEDAL_DAC_PER_COUNT per count (1023 -> 4095). [SR-01, SR-02] */
/*@ requires pedal_adc <= ABS_ADC_MAX;
    assigns \nothing;
    ensures SR_02_pedal_scaling: \result == abs_pedal_dac(pedal_adc);
    ensures \result <= ABS_DAC_MAX;
    ensures SR_01_zero_pedal: pedal_adc <= ABS_PEDAL_ZERO_ADC ==> \result == 0;
*/
uint16_t abs_pedal_to_dac(uint16_t pedal_adc);

/* A pedal channel in use: not latched out, and its count inside the live
 * zero's range (below it the input is open, above it shorted). One
 * definition for the core's pedal monitor and the executive's pass-through
 * demand, so that both read the pedal alike. [SR-21] */
/*@ assigns \nothing;
    ensures SR_21_usable: \result == abs_pedal_usable(count, dead);
    ensures \result == 1 ==> count <= ABS_ADC_MAX;
*/
uint8_t abs_pedal_channel_ok(uint16_t count, uint8_t dead);

/* The demand count of the two pedal transducers: the lower of two usable
 * channels, the usable one, or the live zero's 0 when neither is. The lower,
 * not the higher: a channel frozen high would brake against the pilot, and
 * inadvertent braking on the take-off roll (FC-08b, Catastrophic) is worse
 * than the annunciated loss a channel frozen low gives (FC-02). [SR-21] */
/*@ requires a_ok <= 1 && b_ok <= 1;
    requires a_ok == 1 ==> a <= ABS_ADC_MAX;
    requires b_ok == 1 ==> b <= ABS_ADC_MAX;
    assigns \nothing;
    ensures SR_21_lower_channel: \result == abs_pedal_select(a, a_ok, b, b_ok);
    ensures SR_21_not_above_a_channel: (a_ok == 1 ==> \result <= a) && (b_ok == 1 ==> \result <= b);
    ensures \result <= ABS_ADC_MAX;
*/
uint16_t abs_pedal_count(uint16_t a, uint8_t a_ok, uint16_t b, uint8_t b_ok);

/* Slip ratio (ref - wheel) / ref in Q10, 0 when ref is 0 or wheel >= ref. */
/*@ requires 0 <= ref_mmps <= ABS_SPEED_MAX && 0 <= wheel_mmps <= ABS_SPEED_MAX;
    assigns \nothing;
    ensures 0 <= \result <= 1024;
    ensures ref_mmps > wheel_mmps ==> \result == ((ref_mmps - wheel_mmps) * 1024) / ref_mmps;
    ensures ref_mmps <= wheel_mmps ==> \result == 0;
*/
int32_t abs_slip_q10(int32_t ref_mmps, int32_t wheel_mmps);

/* Hysteresis flag: set at value >= enter, cleared at value < exit, else kept.
 * With exit <= enter a flag changes only when the band's outer threshold is
 * crossed. [SR-07] */
/*@ requires flag <= 1 && exit <= enter;
    assigns \nothing;
    ensures \result <= 1;
    ensures SR_07_hysteresis: \result == abs_hyst(flag, value, enter, exit);
    behavior set:
      assumes value >= enter;
      ensures SR_07_set_only_above_enter: \result == 1;
    behavior clear:
      assumes value < exit;
      ensures SR_07_clear_only_below_exit: \result == 0;
    behavior keep:
      assumes exit <= value < enter;
      ensures SR_07_no_chatter_in_band: \result == flag;
    complete behaviors;
    disjoint behaviors;
*/
uint8_t abs_hysteresis(uint8_t flag, int32_t value, int32_t enter, int32_t exit);

/* Locked-wheel flag (3E) with its own band on wheel/ref; only above min speed. */
/*@ requires flag <= 1 && 0 <= enter_q10 <= exit_q10 <= 1024;
    requires 0 <= ref_mmps <= ABS_SPEED_MAX && 0 <= wheel_mmps <= ABS_SPEED_MAX;
    assigns \nothing;
    ensures \result <= 1;
    ensures SR_05_lock_flag: \result == abs_lock(flag, ref_mmps, wheel_mmps, min_mmps, enter_q10, exit_q10);
    behavior slow:
      assumes ref_mmps < min_mmps;
      ensures \result == 0;
    behavior set:
      assumes ref_mmps >= min_mmps && wheel_mmps * 1024 < enter_q10 * ref_mmps;
      ensures SR_05_lock_detect: \result == 1;
    behavior clear:
      assumes ref_mmps >= min_mmps && wheel_mmps * 1024 >= exit_q10 * ref_mmps;
      ensures \result == 0;
    behavior keep:
      assumes ref_mmps >= min_mmps && wheel_mmps * 1024 >= enter_q10 * ref_mmps
              && wheel_mmps * 1024 < exit_q10 * ref_mmps;
      ensures \result == flag;
    complete behaviors;
    disjoint behaviors;
*/
uint8_t abs_lock_flag(uint8_t flag, int32_t ref_mmps, int32_t wheel_mmps,
                      int32_t min_mmps, int32_t enter_q10, int32_t exit_q10);

/* Classification: exactly one situation for every combination. [SR-09] */
/*@ requires wow <= 1 && spun_up <= 1 && passthrough <= 1 && lock <= 1;
    requires skid <= 1 && skid_prev <= 1 && decel_flag <= 1 && above_init <= 1;
    requires holding <= 1 && reapplying <= 1;
    assigns \nothing;
    ensures SR_09_one_situation: 1 <= \result <= 10;
    ensures SR_09_situation: \result == abs_situation(wow, spun_up, passthrough, lock, skid, skid_prev,
                                                       decel_flag, above_init, holding, reapplying);
    behavior s1E: assumes wow == 0;
      ensures SR_03_airborne: \result == ABS_SIT_AIRBORNE;
    behavior s2E: assumes wow == 1 && spun_up == 0;
      ensures SR_04_no_spinup: \result == ABS_SIT_NO_SPINUP;
    behavior pass: assumes wow == 1 && spun_up == 1 && passthrough == 1;
      ensures \result == ABS_SIT_INCREASE;
    behavior s3E: assumes wow == 1 && spun_up == 1 && passthrough == 0 && lock == 1;
      ensures SR_05_locked: \result == ABS_SIT_LOCKED;
    behavior s4E: assumes wow == 1 && spun_up == 1 && passthrough == 0 && lock == 0
                   && skid == 1 && skid_prev == 0 && decel_flag == 1;
      ensures \result == ABS_SIT_DECEL;
    behavior s5E: assumes wow == 1 && spun_up == 1 && passthrough == 0 && lock == 0
                   && skid == 1 && skid_prev == 0 && decel_flag == 0;
      ensures \result == ABS_SIT_SLIP;
    behavior s6E: assumes wow == 1 && spun_up == 1 && passthrough == 0 && lock == 0
                   && skid == 1 && skid_prev == 1 && above_init == 1;
      ensures \result == ABS_SIT_DROP;
    behavior s7E: assumes wow == 1 && spun_up == 1 && passthrough == 0 && lock == 0
                   && skid == 1 && skid_prev == 1 && above_init == 0;
      ensures \result == ABS_SIT_SLOW_DOWN;
    behavior s8E: assumes wow == 1 && spun_up == 1 && passthrough == 0 && lock == 0
                   && skid == 0 && holding == 1;
      ensures \result == ABS_SIT_FINISH;
    behavior s9E: assumes wow == 1 && spun_up == 1 && passthrough == 0 && lock == 0
                   && skid == 0 && holding == 0 && reapplying == 1;
      ensures \result == ABS_SIT_SLOW_UP;
    behavior s10E: assumes wow == 1 && spun_up == 1 && passthrough == 0 && lock == 0
                   && skid == 0 && holding == 0 && reapplying == 0;
      ensures \result == ABS_SIT_INCREASE;
    complete behaviors;
    disjoint behaviors;
*/
uint8_t abs_classify(uint8_t wow, uint8_t spun_up, uint8_t passthrough, uint8_t lock,
                     uint8_t skid, uint8_t skid_prev, uint8_t decel_flag,
                     uint8_t above_init, uint8_t holding, uint8_t reapplying);

/* Release law (4E-7E): towards floor_dac at rate_q8 per period, but always at
 * least one whole DAC count lower than before unless already 0. [SR-06] */
/*@ requires cmd_q8 <= ABS_CMD_Q8_MAX && rate_q8 <= ABS_CMD_Q8_MAX;
    assigns \nothing;
    ensures \result <= cmd_q8;
    ensures SR_06_release: \result == abs_release(cmd_q8, rate_q8, floor_dac);
    ensures SR_06_strictly_lower: (cmd_q8 / 256) > 0 ==> (\result / 256) < (cmd_q8 / 256);
    ensures (cmd_q8 / 256) == 0 ==> \result == 0;
*/
uint32_t abs_release_q8(uint32_t cmd_q8, uint32_t rate_q8, uint16_t floor_dac);

/* Apply law (9E, 10E): up by rate_q8 but not beyond target_dac; a command
 * already at or above the target is kept (the demand clamp lowers it). */
/*@ requires cmd_q8 <= ABS_CMD_Q8_MAX && 1 <= rate_q8 <= ABS_CMD_Q8_MAX;
    requires target_dac <= ABS_DAC_MAX;
    assigns \nothing;
    ensures \result <= ABS_CMD_Q8_MAX;
    ensures SR_08_apply: \result == abs_apply(cmd_q8, rate_q8, target_dac);
    behavior at_target:
      assumes cmd_q8 >= target_dac * 256;
      ensures \result == cmd_q8;
    behavior below:
      assumes cmd_q8 < target_dac * 256;
      ensures cmd_q8 < \result <= target_dac * 256;
      ensures SR_08_progress: \result == target_dac * 256 || \result == cmd_q8 + rate_q8;
    complete behaviors;
    disjoint behaviors;
*/
uint32_t abs_apply_q8(uint32_t cmd_q8, uint32_t rate_q8, uint16_t target_dac);

/* ratio_q10 * dac / 1024, rounded down. */
/*@ requires dac <= ABS_DAC_MAX && ratio_q10 <= 1024;
    assigns \nothing;
    ensures \result == (ratio_q10 * dac) / 1024;
    ensures \result <= dac;
    ensures ratio_q10 < 1024 && dac > 0 ==> \result < dac;
*/
uint16_t abs_scale_q10(uint16_t dac, uint16_t ratio_q10);

#endif /* SKIDPROOF_ABS_LAW_H */
