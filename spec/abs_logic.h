/*
 * abs_logic.h -- shared ACSL logic of the anti-skid unit (ACSL-by-Example
 * style): definitions used by the contracts of the controller headers.
 * Plain C compilers see only the constants.
 */
#ifndef SKIDPROOF_ABS_LOGIC_H
#define SKIDPROOF_ABS_LOGIC_H

#include "abs_frame.h"

#define ABS_CMD_Q8_MAX (4095u * 256u) /* largest command, DAC counts Q8 */

/*@ // SR-02: the demand of one pedal count in DAC counts (live zero: none at or
    // below ABS_PEDAL_ZERO_ADC, ABS_PEDAL_DAC_PER_COUNT per count above it)
    logic integer abs_pedal_dac(integer c) =
      c <= ABS_PEDAL_ZERO_ADC ? 0 : (c - ABS_PEDAL_ZERO_ADC) * ABS_PEDAL_DAC_PER_COUNT;

    // SR-21: a pedal channel is usable when it reads inside its live-zero
    // range now and has never read outside it since abs_init (dead == 0)
    logic integer abs_pedal_usable(integer c, integer dead) =
      dead == 0 && ABS_PEDAL_OPEN_ADC <= c <= ABS_ADC_MAX ? 1 : 0;

    // SR-21: the demand count: the lower of two usable channels (never more
    // braking than either transducer reads), else the one usable channel,
    // else none
    logic integer abs_pedal_select(integer a, integer a_ok, integer b, integer b_ok) =
      a_ok == 1 && b_ok == 1 ? (a <= b ? a : b) : (a_ok == 1 ? a : (b_ok == 1 ? b : 0));

    // SR-01, SR-02, SR-21: the pilot demand of channel counts a, b and their
    // latches a_dead, b_dead, in DAC counts
    logic integer abs_demand(integer a, integer b, integer a_dead, integer b_dead) =
      abs_pedal_dac(abs_pedal_select(a, abs_pedal_usable(a, a_dead), b, abs_pedal_usable(b, b_dead)));

    // SR-21: both channels usable and more than tol counts apart
    logic integer abs_pedal_disagree(integer a, integer a_ok, integer b, integer b_ok, integer tol) =
      a_ok == 1 && b_ok == 1 && (a > b + tol || b > a + tol) ? 1 : 0;
*/

/* The unit's functions, stated once: every stage's contract says that its
 * result IS one of these (both directions), so that a changed comparison,
 * constant or argument in the code leaves a goal unproved. They read like
 * the paper's situation table (docs/controller.md). */
/*@ // SR-07: a hysteresis flag is set at value >= enter, cleared at value < exit, else kept
    logic integer abs_hyst(integer flag, integer value, integer enter, integer exit) =
      value >= enter ? 1 : (value < exit ? 0 : flag);

    // SR-05: the locked-wheel flag, with its own band on wheel / reference
    logic integer abs_lock(integer flag, integer ref, integer wheel, integer min,
                           integer enter_q10, integer exit_q10) =
      ref < min ? 0 :
      (wheel * 1024 < enter_q10 * ref ? 1 : (wheel * 1024 >= exit_q10 * ref ? 0 : flag));

    // SR-04: the spin-up latch (cleared airborne, set once up to speed or timed out);
    // SR-15: set on the ground by a declared wheel-sensor failure (the sensor that
    // would show the spin-up is the failed one)
    logic integer abs_spinup(integer wow, integer spun_up, integer since, integer timeout,
                             integer wheel, integer ref, integer speed, integer ratio_q10,
                             integer decel, integer accel, integer nose_rolling,
                             integer wheel_failed, integer td_armed) =
      wow == 0 ? 0 :
      (spun_up != 0 || (since >= timeout && td_armed == 0) || wheel_failed == 1 ||
       ((wheel >= speed || nose_rolling == 1) && wheel * 1024 >= ratio_q10 * ref && decel >= -accel)
         ? 1 : 0);

    // SR-26: touchdown protection armed by an air reading, disarmed on the
    // ground by a rolling wheel (the main wheel at spinup_speed, or the nose
    // wheel turning): the wheels' own ground indication
    logic integer abs_td_armed(integer wow, integer last, integer wheel, integer speed,
                               integer nose_rolling) =
      wow == 0 ? 1 : (last == 1 && wheel < speed && nose_rolling == 0 ? 1 : 0);

    // SR-26: a ground reading that no wheel has confirmed within the spin-up time
    logic integer abs_wow_unconfirmed(integer td_armed, integer since, integer timeout) =
      td_armed == 1 && since >= timeout ? 1 : 0;

    // SR-04: a usable nose-wheel speed at low_speed or faster (the nose wheel turns)
    logic integer abs_nose_rolling(integer nose_valid, integer nose_dead, integer nose, integer low) =
      nose_valid == 1 && nose_dead == 0 && nose >= low ? 1 : 0;

    // reference speed: max(wheel, last - ramp, nose if usable)
    logic integer abs_ref(integer last, integer ramp, integer wheel, integer nose,
                          integer nose_ok) =
      \let base = (last - ramp > wheel ? last - ramp : wheel);
      (nose_ok != 0 && nose > base ? nose : base);

    // SR-06: release towards floor at rate, at least one whole count lower (0 stays 0)
    logic integer abs_release(integer cmd_q8, integer rate_q8, integer floor_dac) =
      cmd_q8 / 256 == 0 ? 0 :
      \let next = (cmd_q8 > rate_q8 ? cmd_q8 - rate_q8 : 0);
      \let fl = (next < floor_dac * 256 ? floor_dac * 256 : next);
      (fl > (cmd_q8 / 256 - 1) * 256 ? (cmd_q8 / 256 - 1) * 256 : fl);

    // SR-08: apply towards target at rate; at or above the target the command is kept
    logic integer abs_apply(integer cmd_q8, integer rate_q8, integer target_dac) =
      cmd_q8 >= target_dac * 256 ? cmd_q8 :
      (rate_q8 >= target_dac * 256 - cmd_q8 ? target_dac * 256 : cmd_q8 + rate_q8);

    // ratio_q10 x dac / 1024 rounded down (6E and 9E targets)
    logic integer abs_scale(integer dac, integer ratio_q10) = (ratio_q10 * dac) / 1024;

    // the measured onset pressure in DAC counts, never above the command
    logic integer abs_onset(integer cmd_dac, integer press_valid, integer adc, integer scale_q12) =
      press_valid == 0 ? cmd_dac :
      ((adc * scale_q12) / 4096 < cmd_dac ? (adc * scale_q12) / 4096 : cmd_dac);

    // SR-10, SR-14: the nose speed is usable (count in range, sensor not declared failed)
    logic integer abs_nose_usable(integer nose_valid, integer nose_dead) =
      nose_valid == 1 && nose_dead == 0 ? 1 : 0;

    // SR-14: the nose wheel has rolled on the ground since the gear last left
    // it (an in-range reading at low_speed or faster); cleared in the air, so
    // that the next touchdown waits for de-rotation again
    logic integer abs_nose_rolled(integer wow, integer last_rolled, integer nose_valid,
                                  integer nose, integer low) =
      wow == 1 && (last_rolled == 1 || (nose_valid == 1 && nose >= low)) ? 1 : 0;

    // SR-14: a period of nose silence that counts: no pulse from an in-range
    // sensor on the ground, with the braked wheel valid at spin-up speed or,
    // once the nose wheel has rolled, with the last reference at low_speed
    // or faster
    logic integer abs_nose_silent(integer wow, integer wheel_valid, integer nose_valid,
                                  integer pulses, integer wheel, integer spinup,
                                  integer rolled, integer last_ref, integer low) =
      wow == 1 && nose_valid == 1 && pulses == 0 &&
      ((wheel_valid == 1 && wheel >= spinup) || (rolled == 1 && last_ref >= low)) ? 1 : 0;

    // SR-15: a wheel reading no wheel can produce with the unit in charge:
    // locked (below enter x reference) or faster than over x the turning nose wheel
    // counted only where it cannot be a wheel stopped on a low-friction section:
    // the wheel has not read spin-up speed since touchdown (seen 0), or the
    // reading fell faster than a brake can stop a wheel (drop), or the
    // reference is below the speed at which a drop-out would show (drop_speed)
    logic integer abs_wheel_implausible(integer wow, integer armed, integer wheel_valid,
                                        integer nose_ok, integer ref, integer wheel, integer nose,
                                        integer low, integer enter_q10, integer over_q10,
                                        integer drop, integer seen, integer drop_speed) =
      wow == 1 && armed == 1 && wheel_valid == 1 && ref >= low &&
      ((wheel * 1024 < enter_q10 * ref && (drop == 1 || seen == 0 || ref < drop_speed)) ||
       (nose_ok == 1 && nose >= low && wheel * 1024 > over_q10 * nose)) ? 1 : 0;

    // SR-15: a locked reading with the unit in charge (the drop latch's condition)
    logic integer abs_wheel_reads_locked(integer wow, integer armed, integer wheel_valid,
                                         integer ref, integer wheel, integer low,
                                         integer enter_q10) =
      wow == 1 && armed == 1 && wheel_valid == 1 && ref >= low && wheel * 1024 < enter_q10 * ref
        ? 1 : 0;

    // SR-15: the locked reading began with a fall faster than dropout (latched while it lasts)
    logic integer abs_wheel_drop(integer locked, integer last_drop, integer decel, integer dropout) =
      locked == 1 && (last_drop == 1 || decel >= dropout) ? 1 : 0;

    // SR-15: the wheel has read spin-up speed since touchdown (a valid reading)
    logic integer abs_wheel_seen(integer wow, integer last_seen, integer wheel_valid, integer wheel,
                                 integer speed) =
      wow == 1 && (last_seen == 1 || (wheel_valid == 1 && wheel >= speed)) ? 1 : 0;

    // a monitor's saturating period count: one more while its condition holds, else 0
    logic integer abs_count(integer cond, integer count, integer limit) =
      cond == 1 ? (count < limit ? count + 1 : count) : 0;

    // SR-17: a valid brake-pressure reading (DAC counts) further than tol from the last command
    logic integer abs_press_disagree(integer press_valid, integer cmd_dac, integer adc,
                                     integer scale_q12, integer tol) =
      press_valid == 1 &&
      ((adc * scale_q12) / 4096 > cmd_dac + tol || (adc * scale_q12) / 4096 + tol < cmd_dac) ? 1 : 0;

    // SR-17: a valid pressure count the same as the last period's, once the command has
    // moved more than tol from where it stood when the count last changed (still > 0:
    // it moved earlier in this run of equal counts); a live loop changes the count
    // within milliseconds of such a move, a frozen transducer or ADC never does
    logic integer abs_press_frozen(integer press_valid, integer adc, integer last_adc,
                                   integer cmd_dac, integer freeze_dac, integer tol, integer still) =
      press_valid == 1 && adc == last_adc &&
      (still > 0 || cmd_dac > freeze_dac + tol || cmd_dac + tol < freeze_dac) ? 1 : 0;

    // SR-17: the command the frozen-reading test measures moves from: the last one
    // at which the count changed
    logic integer abs_press_freeze(integer adc, integer last_adc, integer cmd_dac,
                                   integer freeze_dac) =
      adc == last_adc ? freeze_dac : cmd_dac;

    // SR-18: a speed sensor repeats its last non-zero count on the ground
    logic integer abs_count_repeats(integer wow, integer valid, integer count, integer prev) =
      wow == 1 && valid == 1 && count != 0 && count == prev ? 1 : 0;

    // SR-20: a valid count whose second difference c - 2 c1 + c2 (c1, c2 the two counts
    // before it) is larger in magnitude than bound: a jump no wheel can make
    logic integer abs_count_jump(integer valid, integer c, integer c1, integer c2, integer bound) =
      valid == 1 && (c - 2 * c1 + c2 > bound || c - 2 * c1 + c2 < -bound) ? 1 : 0;

    // SR-20: a leaky count: charge more per event (saturating at limit), one less otherwise
    logic integer abs_leak(integer event, integer level, integer charge, integer limit) =
      event == 1 ? (level + charge < limit ? level + charge : limit)
                 : (level > 0 ? level - 1 : 0);

    // SR-19: the WOW discrete reads air while the pilot brakes and the main wheel rolls
    // with the (usable) nose wheel: both at low speed or faster, the main wheel at
    // ratio_q10 of the nose wheel or faster (a wheel braked in the air stops at once)
    logic integer abs_wow_implausible(integer wow, integer wheel_valid, integer nose_ok,
                                      integer demand, integer wheel, integer nose, integer low,
                                      integer ratio_q10) =
      wow == 0 && wheel_valid == 1 && nose_ok == 1 && demand > 0 && wheel >= low && nose >= low &&
      wheel * 1024 >= ratio_q10 * nose ? 1 : 0;

    // SR-09: the situation (1E..10E) of the decided flags, in priority order
    logic integer abs_situation(integer wow, integer spun_up, integer passthrough, integer lock,
                                integer skid, integer skid_prev, integer decel_flag,
                                integer above_init, integer holding, integer reapplying) =
      wow == 0 ? 1 : spun_up == 0 ? 2 : passthrough != 0 ? 10 : lock != 0 ? 3 :
      skid != 0 ? (skid_prev == 0 ? (decel_flag != 0 ? 4 : 5) : (above_init != 0 ? 6 : 7)) :
      holding != 0 ? 8 : reapplying != 0 ? 9 : 10;

    // the command law of each situation before the demand clamp
    logic integer abs_law(integer sit, integer cmd_q8, integer passthrough, integer demand,
                          integer init_dac, integer reapply_dac, integer drop_q8,
                          integer release_q8, integer reapply_q8, integer apply_q8) =
      sit <= 3 ? 0 :
      sit <= 6 ? abs_release(cmd_q8, drop_q8, init_dac) :
      sit == 7 ? abs_release(cmd_q8, release_q8, 0) :
      sit == 8 ? cmd_q8 :
      sit == 9 ? abs_apply(cmd_q8, reapply_q8, reapply_dac) :
      passthrough != 0 ? demand * 256 : abs_apply(cmd_q8, apply_q8, demand);
*/

/* Monotonicity of * and / over the naturals: the provers need them as
 * lemmas to carry the scaling bounds of abs_state_ok through the
 * windowed sums and the derived constants (each lemma is a proof goal). */
/*@ lemma abs_mul_mono: \forall integer a, b, c; 0 <= a <= b && 0 <= c ==> a * c <= b * c;
    lemma abs_div_mono: \forall integer a, b, c; 0 <= a <= b && 0 < c ==> a / c <= b / c;
*/

#endif /* SKIDPROOF_ABS_LOGIC_H */
