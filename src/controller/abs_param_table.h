/*
 * abs_param_table.h -- the one list of the anti-skid unit's parameters.
 *
 * Every fact about a parameter is a column of its row: the struct field
 * (abs_params.h), its default (abs_params.c), the range abs_init accepts
 * (the C checks in abs_init.c, the ACSL predicates in
 * spec/abs_state_logic.h), the [abs] INI key with its SI unit, scale and
 * one-line description (src/io/abs_config.c, hence `skidproof keys` and
 * docs/scenarios.md) and the fuzz harness's draws (fuzz/abs_step). They are
 * all expanded from here (X-macro); nothing else writes a range out.
 *
 * Row: X(group, field, type, kind, lo, hi, other, def, key, unit, to_field, text)
 *   group    the abs_init result code (ABS_PARAM_<group>) of a value outside
 *            the row's range
 *   field    member of abs_params_t, in fixed-point units (abs_params.h)
 *   type     uint16_t or uint32_t
 *   kind     what abs_init accepts (field units):
 *              RANGE  lo <= field <= hi
 *              MAX    field <= hi (lo is 0)
 *              LE     lo <= field <= other (other's own range bounds it by hi)
 *              GE     other <= field <= hi (likewise by lo)
 *              LT     field < other (lo is 0, hi the largest value of other - 1)
 *   lo, hi   the static range: the INI range (SI = field / to_field) and the
 *            fuzz harness's draw; for LE, GE and LT rows it contains every
 *            value the relation allows
 *   other    the field of the relation (NONE for RANGE and MAX); it comes
 *            earlier in the table, so that a draw in table order can honour it
 *   def      the default (abs_params_default), field units
 *   key, unit, to_field   the [abs] key, its SI unit, field = round(SI x to_field)
 *   text     the key's description for docs/scenarios.md
 *
 * Rows are in the struct's order (WP's Why3 tasks name the fields in that
 * order: reordering the struct changes every goal's cache key), and the
 * ACSL expansion keeps the predicates' conjuncts, so that the proofs'
 * goals did not change when the ranges moved here.
 */
#ifndef SKIDPROOF_ABS_PARAM_TABLE_H
#define SKIDPROOF_ABS_PARAM_TABLE_H

/* Why the values: the comments above the rows. Defaults were tuned in closed
 * loop on the four reference runways (docs/controller.md); system.md
 * section 4's starting values are given where they differ ("start:"). */
#define ABS_PARAM_TABLE(X)                                                                            \
    /* --- speed estimation --- */                                                                    \
    /* speed = pulses over the last N periods (16 ms at 2 ms) */                                      \
    X(WINDOW, window_periods, uint16_t, RANGE, 4, ABS_WINDOW_MAX, NONE, 8,                            \
      "window_periods", "periods", 1, "speed/deceleration estimation window, control periods")        \
    X(SPEED, sensor_max_mmps, uint32_t, RANGE, 50000, 250000, NONE, 150000,                           \
      "sensor_max_mps", "m/s", 1000, "pulse counts above this speed are out of range (sensor fault)") \
    /* the reference may fall at most this fast when the nose wheel reads slower than the ramp    */  \
    /* (de-rotation, sensor fault)                                                                 */ \
    X(SPEED, ref_decel_limit_mmps2, uint32_t, RANGE, 1000, 30000, NONE, 8000,                         \
      "ref_decel_limit_mps2", "m/s2", 1000,                                                           \
      "fastest fall of the reference speed when the nose wheel reads lower (de-rotation, fault)")     \
    /* SR-14: longer than the de-rotation (about 1.4 s for the reference aircraft)                 */ \
    X(SPEED, nose_dead_ms, uint16_t, RANGE, 1000, 10000, NONE, 5000,                                  \
      "nose_dead_s", "s", 1000,                                                                       \
      "nose sensor declared failed after no pulse for this long on the ground at spin-up speed "      \
      "(before the nose wheel has rolled: de-rotation)")                                              \
    /* with no nose speed to follow: closer to the real deceleration than ref_decel_limit, so that */ \
    /* a slowly deepening skid still shows as slip                                                 */ \
    X(SPEED, ref_fault_decel_mmps2, uint32_t, LE, 1000, 30000, ref_decel_limit_mmps2, 4000,           \
      "ref_fault_decel_mps2", "m/s2", 1000,                                                           \
      "fastest fall of the reference speed once the nose sensor has failed (<= ref_decel_limit_mps2)") \
    /* SR-15: longer than any physical skid a released wheel recovers from (longest measured:      */ \
    /* 0.7 s on the hydroplaning patch)                                                            */ \
    X(SPEED, wheel_dead_ms, uint16_t, RANGE, 500, 10000, NONE, 2000,                                  \
      "wheel_dead_s", "s", 1000,                                                                      \
      "wheel sensor declared failed after reading locked (or faster than the nose wheel) this long "  \
      "on the ground with the unit armed: WHEEL fault, manual braking")                               \
    /* SR-15: a free wheel cannot outrun the aircraft                                              */ \
    X(LOCK, wheel_over_ratio_q10, uint16_t, RANGE, 1100, 2048, NONE, 1280,                            \
      "wheel_over_ratio", "-", 1024,                                                                  \
      "a wheel reading faster than this multiple of the nose-wheel speed is implausible")             \
    /* --- prohibition situations 1E-3E and low speed --- */                                          \
    /* at least lock_min_speed (its row): no speed band where the unit modulates without lock      */ \
    /* detection                                                                                   */ \
    X(SPEED, low_speed_mmps, uint32_t, MAX, 0, 30000, NONE, 5000,                                     \
      "low_speed_mps", "m/s", 1000,                                                                   \
      "below this reference speed the pedal passes through unmodulated (>= lock_min_speed_mps)")      \
    X(SPEED, spinup_speed_mmps, uint32_t, RANGE, 1000, 60000, NONE, 15000,                            \
      "spinup_speed_mps", "m/s", 1000, "wheel speed that counts as spun up (2E ends)")                \
    X(SPINUP, spinup_ratio_q10, uint16_t, RANGE, 512, 1024, NONE, 819,                                \
      "spinup_ratio", "-", 1024, "spin-up also needs wheel speed >= this fraction of the reference")  \
    X(SPINUP, spinup_timeout_ms, uint16_t, MAX, 0, 10000, NONE, 3000,                                 \
      "spinup_timeout_s", "s", 1000, "spin-up assumed this long after weight on wheels")              \
    X(LOCK, lock_enter_ratio_q10, uint16_t, RANGE, 102, 922, NONE, 307,                               \
      "lock_enter_ratio", "-", 1024,                                                                  \
      "3E locked wheel: wheel speed below this fraction of the reference")                            \
    X(LOCK, lock_exit_ratio_q10, uint16_t, GE, 102, 1024, lock_enter_ratio_q10, 717,                  \
      "lock_exit_ratio", "-", 1024,                                                                   \
      "3E ends when wheel speed is back above this fraction (>= lock_enter_ratio)")                   \
    /* start: 15000 */                                                                                \
    X(SPEED, lock_min_speed_mmps, uint32_t, LE, 1000, 30000, low_speed_mmps, 5000,                    \
      "lock_min_speed_mps", "m/s", 1000,                                                              \
      "3E only while the reference speed is at least this (<= low_speed_mps: no band where the "      \
      "unit modulates without lock detection)")                                                       \
    /* --- skid detection 4E (deceleration) and 5E (slip), hysteresis bands --- */                    \
    /* start: 20000 and 10000 */                                                                      \
    X(DECEL, decel_enter_mmps2, uint32_t, RANGE, 2000, 200000, NONE, 40000,                           \
      "decel_enter_mps2", "m/s2", 1000, "4E skid flag set at wheel-surface deceleration >= this")     \
    X(DECEL, decel_exit_mmps2, uint32_t, LT, 0, 199999, decel_enter_mmps2, 15000,                     \
      "decel_exit_mps2", "m/s2", 1000, "4E skid flag cleared below this (< decel_enter_mps2)")        \
    /* start: 0.15 and 0.08 */                                                                        \
    X(SLIP, slip_enter_q10, uint16_t, RANGE, 10, 512, NONE, 154,                                      \
      "slip_enter", "-", 1024, "5E skid flag set at slip >= this")                                    \
    X(SLIP, slip_exit_q10, uint16_t, LT, 0, 511, slip_enter_q10, 102,                                 \
      "slip_exit", "-", 1024, "5E skid flag cleared below this (< slip_enter)")                       \
    /* --- pressure laws 6E-10E --- */                                                                \
    /* start: 0.6 */                                                                                  \
    X(PRESSURE, drop_ratio_q10, uint16_t, MAX, 0, 1023, NONE, 870,                                    \
      "drop_ratio", "-", 1024, "6E initial pressure: this fraction of the pressure at skid onset")    \
    X(PRESSURE, drop_rate_kpa_per_s, uint32_t, RANGE, 1000, 10000000, NONE, 1000000,                  \
      "drop_rate_pa_per_s", "Pa/s", 1e-3, "4E/5E/6E fast release rate towards the initial pressure")  \
    /* start: 5000 */                                                                                 \
    X(PRESSURE, release_rate_kpa_per_s, uint32_t, RANGE, 100, 1000000, NONE, 10000,                   \
      "release_rate_pa_per_s", "Pa/s", 1e-3, "7E slow release rate while the skid persists")          \
    /* start: 20 */                                                                                   \
    X(PRESSURE, hold_ms, uint16_t, MAX, 0, 1000, NONE, 10,                                            \
      "hold_s", "s", 1000, "8E hold time after the skid clears")                                      \
    /* start: 0.9 */                                                                                  \
    X(PRESSURE, reapply_ratio_q10, uint16_t, MAX, 0, 1024, NONE, 973,                                 \
      "reapply_ratio", "-", 1024, "9E target: this fraction of the pressure at skid onset")           \
    /* start: 3000 */                                                                                 \
    X(PRESSURE, reapply_rate_kpa_per_s, uint32_t, RANGE, 100, 1000000, NONE, 15000,                   \
      "reapply_rate_pa_per_s", "Pa/s", 1e-3, "9E slow re-apply rate")                                 \
    /* start: 20000 */                                                                                \
    X(PRESSURE, apply_rate_kpa_per_s, uint32_t, GE, 100, 10000000, reapply_rate_kpa_per_s, 30000,     \
      "apply_rate_pa_per_s", "Pa/s", 1e-3,                                                            \
      "10E apply rate towards pilot demand (>= reapply_rate_pa_per_s)")                             \
    /* --- monitors added with the FMEA (rows last: the struct keeps its earlier fields' order) --- */ \
    /* SR-18: a rolling toothed wheel's count varies from period to period (the fraction of a     */ \
    /* pulse carries over); the same count for 0.3 s needs a speed constant to 0.002 m/s          */ \
    /* (4096 teeth, 2 ms)                                                                         */ \
    X(SPEED, stuck_count_ms, uint16_t, RANGE, 100, 5000, NONE, 300,                                    \
      "stuck_count_s", "s", 1000,                                                                      \
      "a wheel-speed sensor (main or nose) declared failed after repeating the same non-zero count "  \
      "this long on the ground")                                                                      \
    /* SR-19: a wheel turns only on the ground; the nose wheel has no spin-up in the air          */ \
    X(SPEED, wow_dead_ms, uint16_t, RANGE, 50, 3000, NONE, 200,                                       \
      "wow_dead_s", "s", 1000,                                                                        \
      "WOW discrete declared failed after reading air this long with the main and nose wheels at "    \
      "low_speed_mps or faster: WOW fault, the unit takes the gear as on the ground")                 \
    /* SR-17: SYS-10's threshold (1 MPa, 0.2 s); the longest nominal disagreement above 1 MPa     */ \
    /* lasts 0.078 s (slow valve)                                                                 */ \
    X(PRESSURE, press_fault_kpa, uint16_t, RANGE, 200, 10000, NONE, 1000,                             \
      "press_fault_pa", "Pa", 1e-3,                                                                   \
      "brake pressure further than this from the last command counts as a disagreement")              \
    X(PRESSURE, press_fault_ms, uint16_t, RANGE, 50, 5000, NONE, 200,                                 \
      "press_fault_s", "s", 1000,                                                                     \
      "a pressure disagreement lasting this long raises the BRAKE_PRESSURE fault; the skid-onset "    \
      "pressure is then taken from the command")                                                     \
    /* SR-04: a wheel spinning up accelerates at 55-90 m/s^2 on snow (more on dry) until it      */ \
    /* reaches the ground speed, then slows with the aircraft; 10 m/s^2 is three pulse steps of  */ \
    /* the deceleration estimate at the defaults (3.36 m/s^2)                                     */ \
    X(SPINUP, spinup_accel_mmps2, uint32_t, RANGE, 1000, 200000, NONE, 10000,                         \
      "spinup_accel_mps2", "m/s2", 1000,                                                              \
      "spin-up (2E) ends only once the wheel accelerates slower than this (it has reached the "       \
      "ground speed)")                                                                                \
    /* SR-15: faster than the brake can stop the wheel (192 kN m / 110 kg m^2 x 0.56 m =          */ \
    /* 977 m/s^2); the fastest lock measured without fault is 658 m/s^2 (mu_max 0.01 patch)       */ \
    X(LOCK, wheel_dropout_mmps2, uint32_t, RANGE, 500000, 5000000, NONE, 1300000,                     \
      "wheel_dropout_mps2", "m/s2", 1000,                                                             \
      "a wheel reading that falls faster than this is a sensor drop-out: only then, or before the "  \
      "wheel first reads spin-up speed, or below the speed at which a drop-out would show, does a "   \
      "locked reading count towards the SR-15 declaration")                                     \
    /* SR-20: the second difference of a period's count, c - 2 c1 + c2, is the wheel's jerk x   */ \
    /* T^3 in pulses plus the counter's quantization (|q| < 4, exact: the count is a difference  */ \
    /* of floors). Measured without fault: |c - 2 c1 + c2| <= 3 on the braked wheel, 5 once (the */ \
    /* patch edge of hydroplane_on); 100000 m/s^3 (0.9 pulse at 2 ms) leaves the bound at 4. At  */ \
    /* 400000 (bound 7) 1000-1600 Hz of noise went undeclared at up to 2.08 x ideal on dry; at   */ \
    /* 100000 no undeclared rate of noise or drop-outs measured costs more than 1.17 x           */ \
    X(SPEED, wheel_jerk_mmps3, uint32_t, RANGE, 1000000, 1000000000, NONE, 100000000,                 \
      "wheel_jerk_mps3", "m/s3", 1000,                                                                \
      "largest rate of change of the braked wheel's acceleration its sensor count can show; a count " \
      "whose second difference exceeds it plus the counter's quantization (4 pulses) is a jump")      \
    /* SR-20: the free-rolling nose wheel's acceleration is the aircraft's (|c - 2 c1 + c2| <= 3  */ \
    /* measured) except at its touchdown (up to 17 for a few periods, which the charge absorbs)   */ \
    X(SPEED, nose_jerk_mmps3, uint32_t, RANGE, 1000000, 1000000000, NONE, 10000000,                   \
      "nose_jerk_mps3", "m/s3", 1000,                                                                 \
      "the same for the nose-wheel (reference) sensor: its wheel is not braked")                      \
    /* SR-20: a rate above one jump in 32 periods grows the monitor. At 8, drop-outs of 0.3-1 ms */ \
    /* every 100 ms (2-3 jumps each) drained it: undeclared at up to 1.60 x ideal on dry          */ \
    X(SPEED, jerk_charge, uint16_t, RANGE, 1, 64, NONE, 32,                                           \
      "jerk_charge", "-", 1,                                                                          \
      "periods one implausible count jump adds to the SR-20 monitor, which loses one per period")     \
    /* SR-20: in jumps, not time: a touchdown's jumps come in a burst of fixed duration, 5-7   */ \
    /* periods above the bound at 2 ms (5-7 of the 12), 3-5 at 10 ms (declared at 5, not at 6)   */ \
    X(SPEED, jerk_fault_jumps, uint16_t, RANGE, 2, 100, NONE, 12,                                     \
      "jerk_fault_jumps", "-", 1,                                                                     \
      "the SR-20 monitor declares the wheel or nose sensor failed when its level reaches this many "  \
      "jumps' charge (jerk_charge x jerk_fault_jumps periods: 0.2-0.4 s of a drop-out or 2000 Hz of " \
      "noise at the defaults)")                                                                       \
    /* SR-21: the two transducers of one pedal read the same travel; 0.1 of the travel (81 of     */ \
    /* the 819 counts) is several times a transducer pair's tolerance, and a channel frozen at  */ \
    /* release shows it within the first 0.05 s of a 0.5 s application                           */ \
    X(PRESSURE, pedal_disagree_q10, uint16_t, RANGE, 20, 512, NONE, 102,                              \
      "pedal_disagree", "-", 1024,                                                                    \
      "pedal transducers A and B further apart than this fraction of the travel disagree")            \
    /* SR-21: longer than a sampling skew between the channels can last (one period)             */ \
    X(PRESSURE, pedal_disagree_ms, uint16_t, RANGE, 20, 2000, NONE, 100,                              \
      "pedal_disagree_s", "s", 1000,                                                                  \
      "a pedal disagreement lasting this long raises the PEDAL fault (the demand stays the lower "    \
      "channel's)")                                                                                   \
    /* SR-14: an unbraked wheel that rolls cannot stop in 0.1 s: from 5 m/s that is 50 m/s^2 at    */ \
    /* the tread, while the only torque against it is the bearings' (the ground drives it). At     */ \
    /* least 40 ms, the longest window SR-11 allows, in which a wheel at lock_min_speed (<=        */ \
    /* low_speed) gives at least four pulses; without it a sensor dying at 10 m/s on snow let      */ \
    /* the reference fall at ref_decel_limit into the pass-through and locked the wheel 1.1 s      */ \
    X(SPEED, nose_drop_ms, uint16_t, RANGE, 40, 1000, NONE, 100,                                      \
      "nose_drop_s", "s", 1000,                                                                       \
      "once the nose wheel has read low_speed_mps or faster on the ground, its sensor is declared "   \
      "failed after no pulse for this long with the reference at low_speed_mps or faster")

/* The I/O configuration (abs_io_config_t, abs_frame.h): the same columns
 * without the INI ones (the simulator derives these from the aircraft and
 * the control period). MIN: lo <= field (the type bounds it by 65535);
 * LE4: lo <= field <= ABS_IO_SPAN_PER_SUPPLY x other (a transducer span the
 * ADC's 10 bits can resolve against the supply). */
#define ABS_IO_SPAN_PER_SUPPLY 4
#define ABS_IO_TABLE(X)                                                  \
    X(IO, period_us, uint16_t, RANGE, 500, 10000, NONE)                  \
    X(IO, wheel_pulses_per_rev, uint16_t, RANGE, 1, 4096, NONE)          \
    X(IO, wheel_radius_mm, uint16_t, RANGE, 100, 2000, NONE)             \
    X(IO, nose_pulses_per_rev, uint16_t, RANGE, 1, 4096, NONE)           \
    X(IO, nose_radius_mm, uint16_t, RANGE, 100, 2000, NONE)              \
    X(IO, pressure_full_scale_kpa, uint16_t, LE4, 1000, 65535, supply_kpa) \
    X(IO, supply_kpa, uint16_t, MIN, 1000, 65535, NONE)

/* Row selection by group: the speed group has its own predicate and check
 * (abs_speed_params_ok, speed_params_ok: one function with every range left
 * z3 6 s per memory-access goal), the other groups share one. */
#define ABS_IF_SPEED_WINDOW(x)
#define ABS_IF_SPEED_SPEED(x) x
#define ABS_IF_SPEED_SPINUP(x)
#define ABS_IF_SPEED_LOCK(x)
#define ABS_IF_SPEED_DECEL(x)
#define ABS_IF_SPEED_SLIP(x)
#define ABS_IF_SPEED_PRESSURE(x)
#define ABS_IF_NOT_SPEED_WINDOW(x) x
#define ABS_IF_NOT_SPEED_SPEED(x)
#define ABS_IF_NOT_SPEED_SPINUP(x) x
#define ABS_IF_NOT_SPEED_LOCK(x) x
#define ABS_IF_NOT_SPEED_DECEL(x) x
#define ABS_IF_NOT_SPEED_SLIP(x) x
#define ABS_IF_NOT_SPEED_PRESSURE(x) x

/* A row's acceptance condition over the struct pointer s, one expansion per
 * kind: ACSL (the predicates of spec/abs_state_logic.h) and C (the checks
 * of abs_init.c, through in_range_u32, whose contract is the same chained
 * comparison). Each ends in "&&": a list is closed by "\true" / "1". The
 * error texts are formatted from the rows by the host (abs_config.c), in SI
 * and naming the key. */
/* The arguments are member names and the results partial conditions (each
 * ends in &&): they cannot be parenthesized. */
/* NOLINTBEGIN(bugprone-macro-parentheses) */
#define ABS_ACSL_RANGE(s, f, lo, hi, o) lo <= s->f <= hi &&
#define ABS_ACSL_MAX(s, f, lo, hi, o) s->f <= hi &&
#define ABS_ACSL_MIN(s, f, lo, hi, o) lo <= s->f &&
#define ABS_ACSL_LE(s, f, lo, hi, o) lo <= s->f <= s->o &&
#define ABS_ACSL_GE(s, f, lo, hi, o) s->o <= s->f <= hi &&
#define ABS_ACSL_LT(s, f, lo, hi, o) s->f < s->o &&
#define ABS_ACSL_LE4(s, f, lo, hi, o) lo <= s->f && s->f <= ABS_IO_SPAN_PER_SUPPLY * s->o &&
#define ABS_C_RANGE(s, f, lo, hi, o) in_range_u32(s->f, (uint32_t)(lo), (uint32_t)(hi)) &&
#define ABS_C_MAX(s, f, lo, hi, o) s->f <= (uint32_t)(hi) &&
#define ABS_C_MIN(s, f, lo, hi, o) s->f >= (uint32_t)(lo) &&
#define ABS_C_LE(s, f, lo, hi, o) in_range_u32(s->f, (uint32_t)(lo), s->o) &&
#define ABS_C_GE(s, f, lo, hi, o) in_range_u32(s->f, s->o, (uint32_t)(hi)) &&
#define ABS_C_LT(s, f, lo, hi, o) s->f < s->o &&
#define ABS_C_LE4(s, f, lo, hi, o) \
    s->f >= (uint32_t)(lo) && (uint32_t)s->f <= (uint32_t)ABS_IO_SPAN_PER_SUPPLY * (uint32_t)s->o &&
/* NOLINTEND(bugprone-macro-parentheses) */

#endif /* SKIDPROOF_ABS_PARAM_TABLE_H */
