/* abs_step.c -- one control period of the anti-skid unit.
 *
 * The period is a chain of small stages, each with its own contract, so
 * that WP proves every stage on its own and abs_step only composes their
 * contracts (a single function with all the branches gives a VC that WP
 * cannot even finish generating). Contract of abs_step: abs_unit.h. */
#include "abs_unit.h"

/* Validated inputs of one period and the fallback chosen for each bad one. */
typedef struct abs_inputs {
    uint16_t demand_dac;   /* pilot demand, DAC counts (SR-21: the lower usable pedal channel) */
    uint16_t wheel_pulses; /* in-range wheel count (the last good one for a bad count) */
    uint16_t nose_pulses;  /* in-range nose count (0 for a bad count) */
    uint8_t wow;           /* weight on wheels (the last valid value for a bad discrete) */
    uint8_t armed;         /* antiskid switch (0, manual braking, for a bad discrete) */
    uint8_t wheel_valid;
    uint8_t nose_valid;
    uint8_t press_valid;
    uint8_t faults; /* ABS_FAULT_* */
    uint16_t pedal_bad;   /* SR-21: consecutive disagreeing periods, saturating */
    uint8_t pedal_dead;   /* SR-21: the pedal channels declared disagreeing (latched) */
    uint8_t pedal_a_dead; /* SR-21: channel A out of its range now or before (latched) */
    uint8_t pedal_b_dead; /* SR-21: the same for channel B */
} abs_inputs_t;

/* SR-10: "invalid sensor data leads to a stated fallback and a fault discrete". */
/*@ requires \valid_read(in) && \valid(v) && \separated(in, v);
    requires last_wow <= 1 && last_wheel <= wheel_max;
    assigns v->wow, v->armed, v->wheel_valid, v->wheel_pulses, v->nose_valid, v->nose_pulses,
            v->press_valid, v->faults;
    ensures v->wow == (in->weight_on_wheels <= 1 ? in->weight_on_wheels : last_wow);
    ensures v->armed == (in->abs_switch == 1 ? 1 : 0);
    ensures v->wheel_valid == (in->wheel_pulses <= wheel_max ? 1 : 0);
    ensures v->wheel_pulses == (in->wheel_pulses <= wheel_max ? in->wheel_pulses : last_wheel);
    ensures v->nose_valid == (in->nose_pulses <= nose_max ? 1 : 0);
    ensures v->nose_pulses == (in->nose_pulses <= nose_max ? in->nose_pulses : 0);
    ensures v->press_valid == (in->brake_pressure_adc < ABS_ADC_MAX ? 1 : 0);
    ensures SR_10_fault_bits: v->faults == abs_fault_bits(in, wheel_max, nose_max) && v->faults <= 15;
    ensures SR_10_wheel_bit: abs_fault_set(v->faults, ABS_FAULT_WHEEL_SENSOR) <==> in->wheel_pulses > wheel_max;
    ensures SR_10_nose_bit: abs_fault_set(v->faults, ABS_FAULT_NOSE_SENSOR) <==> in->nose_pulses > nose_max;
    ensures SR_10_pressure_bit: abs_fault_set(v->faults, ABS_FAULT_PRESSURE_SENSOR) <==>
              in->brake_pressure_adc >= ABS_ADC_MAX;
    ensures SR_10_input_bit: abs_fault_set(v->faults, ABS_FAULT_INPUT_RANGE) <==>
              (in->weight_on_wheels > 1 || in->abs_switch > 1);
*/
static void validate_inputs(const abs_frame_t *in, uint16_t wheel_max, uint16_t nose_max,
                            uint8_t last_wow, uint16_t last_wheel, abs_inputs_t *v)
{
    uint8_t faults = 0u;
    v->wow = last_wow; /* invalid discrete: keep the last valid value */
    if (in->weight_on_wheels <= 1u) {
        v->wow = in->weight_on_wheels;
    }
    v->armed = (in->abs_switch == 1u) ? 1u : 0u; /* invalid switch: disarmed */
    if (in->weight_on_wheels > 1u || in->abs_switch > 1u) {
        faults = (uint8_t)(faults + ABS_FAULT_INPUT_RANGE);
    }
    v->wheel_valid = 1u;
    v->wheel_pulses = in->wheel_pulses;
    if (in->wheel_pulses > wheel_max) {
        v->wheel_valid = 0u; /* keep the last good count: speeds stay continuous */
        v->wheel_pulses = last_wheel;
        faults = (uint8_t)(faults + ABS_FAULT_WHEEL_SENSOR);
    }
    v->nose_valid = 1u;
    v->nose_pulses = in->nose_pulses;
    if (in->nose_pulses > nose_max) {
        v->nose_valid = 0u; /* reference from wheel speed and ramp only */
        v->nose_pulses = 0u;
        faults = (uint8_t)(faults + ABS_FAULT_NOSE_SENSOR);
    }
    v->press_valid = 1u;
    if (in->brake_pressure_adc >= ABS_ADC_MAX) {
        v->press_valid = 0u; /* onset pressure from the command instead */
        faults = (uint8_t)(faults + ABS_FAULT_PRESSURE_SENSOR);
    }
    /* the bits are distinct and each added at most once: + is | here */
    v->faults = faults;
}

/* SR-21: "a failed or disagreeing pedal transducer is annunciated and never
 * demands more braking than the other reads". A channel outside its
 * live-zero range is open (or shorted past full scale): it is latched out
 * of use. Two usable channels further apart than pedal_tol_adc for
 * pedal_fault_periods periods in a row declare the pair disagreeing. The
 * demand is the lower usable channel in both cases. */
/*@ requires \valid_read(s) && \valid_read(in) && \valid(v) && \separated(s, in, v);
    requires abs_pedal_state_ok(s);
    assigns v->demand_dac, v->pedal_bad, v->pedal_dead, v->pedal_a_dead, v->pedal_b_dead;
    ensures SR_21_demand: v->demand_dac == abs_demand_of(in, s) && v->demand_dac <= ABS_DAC_MAX;
    ensures SR_21_channel_a: v->pedal_a_dead == 1 <==>
              (s->pedal_a_dead == 1 || in->pedal_adc < ABS_PEDAL_OPEN_ADC || in->pedal_adc > ABS_ADC_MAX);
    ensures SR_21_channel_b: v->pedal_b_dead == 1 <==>
              (s->pedal_b_dead == 1 || in->pedal_b_adc < ABS_PEDAL_OPEN_ADC || in->pedal_b_adc > ABS_ADC_MAX);
    ensures v->pedal_a_dead <= 1 && v->pedal_b_dead <= 1 && v->pedal_dead <= 1;
    ensures SR_21_count: v->pedal_bad ==
              abs_count(abs_pedal_disagree(in->pedal_adc, abs_pedal_usable(in->pedal_adc, s->pedal_a_dead),
                                           in->pedal_b_adc, abs_pedal_usable(in->pedal_b_adc, s->pedal_b_dead),
                                           s->pedal_tol_adc),
                        s->pedal_bad, s->pedal_fault_periods);
    ensures SR_21_declared: v->pedal_dead == (s->pedal_dead == 1 || v->pedal_bad == s->pedal_fault_periods ? 1 : 0);
    ensures v->pedal_bad <= s->pedal_fault_periods;
*/
static void pedal_monitor(const abs_state_t *s, const abs_frame_t *in, abs_inputs_t *v)
{
    const uint16_t a = in->pedal_adc;
    const uint16_t b = in->pedal_b_adc;
    const uint8_t a_ok = abs_pedal_channel_ok(a, s->pedal_a_dead);
    const uint8_t b_ok = abs_pedal_channel_ok(b, s->pedal_b_dead);
    v->pedal_a_dead = (uint8_t)(1u - a_ok);
    v->pedal_b_dead = (uint8_t)(1u - b_ok);
    v->demand_dac = abs_pedal_to_dac(abs_pedal_count(a, a_ok, b, b_ok));
    const uint32_t tol = s->pedal_tol_adc;
    uint8_t apart = 0u;
    if (a_ok == 1u && b_ok == 1u && ((uint32_t)a > (uint32_t)b + tol || (uint32_t)b > (uint32_t)a + tol)) {
        apart = 1u;
    }
    uint16_t bad = 0u;
    if (apart == 1u) {
        bad = (s->pedal_bad < s->pedal_fault_periods) ? (uint16_t)(s->pedal_bad + 1u) : s->pedal_bad;
    }
    v->pedal_bad = bad;
    v->pedal_dead = (s->pedal_dead == 1u || bad == s->pedal_fault_periods) ? 1u : 0u;
}

/* Windowed speed of a pulse sum: sum * scale / 256. The monotonicity step
 * (sum <= sum_max) sits on its own so that the provers see only it. */
/*@ requires sum <= sum_max && sum_max * scale_q8 < 256 * (ABS_SPEED_MAX + 1);
    assigns \nothing;
    ensures \result == (sum * scale_q8) / 256 && 0 <= \result <= ABS_SPEED_MAX;
*/
static int32_t windowed_speed(uint32_t sum, uint32_t sum_max, uint32_t scale_q8)
{
    (void)sum_max; /* only states the bound the contract needs */
    //@ assert sum * scale_q8 <= sum_max * scale_q8;
    return (int32_t)((sum * scale_q8) / 256u);
}

/* Deceleration of a pulse difference |diff| <= sum_max: diff * k. */
/*@ requires -sum_max <= diff <= sum_max && sum_max * k <= 2147483647 && k <= 2147483647;
    assigns \nothing;
    ensures \result == diff * k && -(sum_max * k) <= \result <= sum_max * k;
*/
static int32_t window_decel(int32_t diff, uint32_t sum_max, uint32_t k)
{
    (void)sum_max; /* only states the bound the contract needs */
    //@ assert -(sum_max * k) <= diff * k <= sum_max * k;
    return diff * (int32_t)k;
}

/* The new values of one period (the abs_state_t fields of the same names;
 * head is the ring slot the new counts go into) and the pass-through
 * decision. The measure and decide stages read the state and write only this
 * local record, so none of their VCs holds a store into the state;
 * store_state then writes it back in one place. */
typedef struct abs_decision {
    uint16_t head;
    uint16_t wheel_pulses; /* the counts of this period (validated) */
    uint16_t nose_pulses;
    int32_t wheel_mmps;
    int32_t nose_mmps;
    int32_t decel_mmps2;
    int32_t ref_mmps;
    uint32_t cmd_q8;
    uint16_t onset_dac;
    uint16_t reapply_target_dac;
    uint16_t hold_left;
    uint16_t since_wow;
    uint8_t wow;
    uint8_t spun_up;
    uint8_t passthrough; /* manual braking: disarmed, wheel sensor failed or low speed */
    uint8_t modulating;
    uint8_t lock_flag;
    uint8_t decel_flag;
    uint8_t slip_flag;
    uint8_t recovering;
    uint8_t situation;
    uint16_t nose_quiet;   /* SR-14 monitor: silent nose-sensor periods, saturating */
    uint8_t nose_dead;     /* nose sensor declared failed (latched) */
    uint16_t wheel_bad;    /* SR-15 monitor: implausible wheel-sensor periods, saturating */
    uint8_t wheel_dead;    /* wheel sensor declared failed (latched) */
    uint8_t faults;        /* the frame's fault bits plus the latched sensor failures */
    uint16_t nose_same;    /* SR-18 monitor: periods repeating a non-zero nose count, saturating */
    uint16_t wow_bad;      /* SR-19 monitor: WOW-air periods with both wheels turning, saturating */
    uint8_t wow_dead;      /* WOW discrete declared failed (latched) */
    uint16_t press_bad;    /* SR-17 monitor: pressure-command disagreements, saturating */
    uint8_t press_dead;    /* pressure loop declared failed (latched) */
    uint16_t wheel_same;   /* SR-18 monitor: periods repeating a non-zero wheel count, saturating */
    uint8_t wheel_seen;    /* SR-15: the wheel has read spin-up speed since touchdown */
    uint8_t wheel_drop;    /* SR-15: the locked reading began with a drop-out */
    uint16_t wheel_jerk;   /* SR-20 monitor: leaky count of implausible wheel-count jumps */
    uint16_t nose_jerk;    /* SR-20 monitor: the same for the nose count */
    uint8_t nose_rolled;   /* SR-14: the nose wheel has rolled on the ground (0 in the air) */
    uint16_t press_last_adc;   /* SR-17: this period's pressure count, as read */
    uint16_t press_freeze_dac; /* SR-17: the command when the count last changed */
    uint16_t press_still;      /* SR-17: unchanged counts since the command moved away, saturating */
    uint8_t td_armed;          /* SR-26: WOW has read air and no wheel has rolled since */
} abs_decision_t;

/* Ranges of the decision record after each stage (macros, not predicates,
 * for the reason given in spec/abs_state_logic.h). */
#define abs_measure_ok(d, wheel_max, nose_max)                                            \
    ((d)->head < ABS_RING_SIZE && (d)->wheel_pulses <= (wheel_max) &&                     \
     (d)->nose_pulses <= (nose_max) && 0 <= (d)->wheel_mmps <= ABS_SPEED_MAX &&           \
     0 <= (d)->nose_mmps <= ABS_SPEED_MAX)

#define abs_nose_mon_ok(d, dead_periods)                                                  \
    ((d)->nose_quiet <= (dead_periods) && (d)->nose_dead <= 1 && (d)->nose_rolled <= 1)

#define abs_wheel_mon_ok(d, dead_periods)                                                 \
    ((d)->wheel_bad <= (dead_periods) && (d)->wheel_dead <= 1 && (d)->wheel_seen <= 1 &&     \
     (d)->wheel_drop <= 1)

#define abs_fmea_mon_ok(d, s)                                                             \
    ((d)->nose_same <= (s)->stuck_periods && (d)->wow_bad <= (s)->wow_dead_periods &&  \
     (d)->wow_dead <= 1 && (d)->press_bad <= (s)->press_fault_periods && (d)->press_dead <= 1 && \
     (d)->wheel_same <= (s)->stuck_periods && (d)->press_still <= (s)->press_fault_periods &&  \
     (d)->press_freeze_dac <= ABS_DAC_MAX)

#define abs_jerk_mon_ok(d, s)                                                             \
    ((d)->wheel_jerk <= (s)->jerk_fault_periods && (d)->nose_jerk <= (s)->jerk_fault_periods)

#define abs_mode_ok(d)                                                                    \
    (0 <= (d)->ref_mmps <= ABS_SPEED_MAX && (d)->wow <= 1 && (d)->spun_up <= 1 &&         \
     (d)->td_armed <= 1 &&                                                                \
     (d)->passthrough <= 1 &&                                                             \
     (d)->modulating == ((d)->spun_up == 1 && (d)->passthrough == 0 ? 1 : 0) &&           \
     (d)->lock_flag <= 1 && (d)->decel_flag <= 1 && (d)->slip_flag <= 1 &&                \
     ((d)->modulating == 0 ==>                                                            \
        (d)->lock_flag == 0 && (d)->decel_flag == 0 && (d)->slip_flag == 0) &&            \
     ((d)->wow == 0 ==> (d)->spun_up == 0))

/* skid now (4E/5E flag set) and in the last period, as 0/1 terms */
#define abs_skid_of(decel, slip) ((decel) != 0 || (slip) != 0 ? 1 : 0)

#define abs_recovery_ok(d, hold_periods)                                                  \
    ((d)->onset_dac <= ABS_DAC_MAX && (d)->recovering <= 1 && (d)->hold_left <= (hold_periods))

#define abs_decision_ok(d, wheel_max, nose_max, hold_periods, dead_periods, wdead_periods) \
    (abs_measure_ok(d, wheel_max, nose_max) && abs_nose_mon_ok(d, dead_periods) &&        \
     abs_wheel_mon_ok(d, wdead_periods) &&                                                \
     abs_mode_ok(d) &&                                                                    \
     abs_recovery_ok(d, hold_periods) && (d)->cmd_q8 <= ABS_CMD_Q8_MAX &&                 \
     (d)->reapply_target_dac <= ABS_DAC_MAX && 1 <= (d)->situation <= 10)

/* "check ensures" below: a functional rule that is proved for the stage but
 * not handed to its caller. abs_step's goals carry every callee
 * postcondition as a hypothesis; with the ring sums' recursive definition
 * and the situation and law rules among them, z3, cvc4 and cvc5 timed out on
 * step goals they prove in a second without them. The rules abs_step states
 * itself (lock, skid flags, SR-15, reference) stay plain ensures. */

/* Sum of the ring counts of ages from .. to - 1 (age 1 is the newest stored
 * count, in slot head). On its own so that the loop and the recursive sum
 * it computes (abs_ring_sum) stay out of measure_speeds' other goals. [SR-16] */
/*@ requires \valid_read(ring + (0 .. ABS_RING_SIZE - 1)) && head < ABS_RING_SIZE;
    requires 1 <= from <= to <= ABS_RING_SIZE && max <= 4096;
    requires \forall integer j; 0 <= j < ABS_RING_SIZE ==> 0 <= ring[j] <= max;
    assigns \nothing;
    ensures SR_16_ring_sum: \result == abs_ring_sum(ring, head, from, to);
    ensures \result <= (to - from) * max;
*/
static uint32_t ring_sum(const int16_t *ring, uint32_t head, uint32_t from, uint32_t to,
                         uint32_t max)
{
    (void)max; /* only states the bound the contract needs */
    uint32_t sum = 0u;
    /*@ loop invariant from <= a <= to;
        loop invariant sum == abs_ring_sum(ring, head, from, a);
        loop invariant sum <= (a - from) * max;
        loop assigns a, sum;
        loop variant to - a;
    */
    for (uint32_t a = from; a < to; a++) {
        sum += (uint32_t)ring[(head + ABS_RING_SIZE + 1u - a) % ABS_RING_SIZE];
    }
    return sum;
}

/* Windowed speeds of this period: pulse sums over the last N periods (the
 * new counts and the N-1 newest in the ring) and the deceleration (their
 * difference to the N periods before). The ring is read, not written: the
 * new counts go into slot d->head in store_state. With N <= 32 and 64 slots
 * the 2N-1 counts read are never the slot being replaced. */
/*@ requires \valid_read(s) && \valid(d) && \separated(s, d) && abs_state_ok(s);
    requires wheel_pulses <= s->wheel_max_pulses && nose_pulses <= s->nose_max_pulses;
    assigns d->head, d->wheel_pulses, d->nose_pulses, d->wheel_mmps, d->nose_mmps, d->decel_mmps2;
    ensures abs_measure_ok(d, s->wheel_max_pulses, s->nose_max_pulses);
    ensures d->head == (s->head + 1) % ABS_RING_SIZE;
    ensures d->wheel_pulses == wheel_pulses && d->nose_pulses == nose_pulses;
    // the whole right-hand side at entry (\old): the stores into *d change
    // the memory the logic function is applied to, and the provers cannot
    // see that it never reads *d
    check ensures SR_16_wheel_speed: d->wheel_mmps ==
              \old(((wheel_pulses + abs_ring_sum(&s->wheel_ring[0], s->head, 1, s->window))
                    * s->wheel_scale_q8) / 256);
    check ensures SR_16_nose_speed: d->nose_mmps ==
              \old(((nose_pulses + abs_ring_sum(&s->nose_ring[0], s->head, 1, s->window))
                    * s->nose_scale_q8) / 256);
    check ensures SR_16_decel: d->decel_mmps2 ==
              \old((abs_ring_sum(&s->wheel_ring[0], s->head, s->window, 2 * s->window) -
                    (wheel_pulses + abs_ring_sum(&s->wheel_ring[0], s->head, 1, s->window)))
                   * s->wheel_decel_k);
*/
static void measure_speeds(const abs_state_t *s, uint16_t wheel_pulses, uint16_t nose_pulses,
                           abs_decision_t *d)
{
    const uint32_t last = s->head; /* slot of the newest count in the ring */
    const uint32_t n = s->window;
    const uint32_t wmax = s->wheel_max_pulses;
    const uint32_t nmax = s->nose_max_pulses;
    /* ages 1 .. N-1 with this period's count; ages N .. 2N-1 <= 63 before */
    const uint32_t wheel_new = wheel_pulses + ring_sum(s->wheel_ring, last, 1u, n, wmax);
    const uint32_t nose_new = nose_pulses + ring_sum(s->nose_ring, last, 1u, n, nmax);
    const uint32_t wheel_old = ring_sum(s->wheel_ring, last, n, 2u * n, wmax);
    //@ assert s->wheel_sum_max == n * wmax && s->nose_sum_max == n * nmax;
    //@ assert wheel_new <= s->wheel_sum_max && wheel_old <= s->wheel_sum_max;
    //@ assert nose_new <= s->nose_sum_max;
    d->head = (uint16_t)((last + 1u) % ABS_RING_SIZE);
    d->wheel_pulses = wheel_pulses;
    d->nose_pulses = nose_pulses;
    d->wheel_mmps = windowed_speed(wheel_new, s->wheel_sum_max, s->wheel_scale_q8);
    d->nose_mmps = windowed_speed(nose_new, s->nose_sum_max, s->nose_scale_q8);
    d->decel_mmps2 = window_decel((int32_t)wheel_old - (int32_t)wheel_new, s->wheel_sum_max,
                                  s->wheel_decel_k);
}

/* SR-17: "a brake pressure that does not follow the command raises a
 * fault". The servo valve is a pressure control: the measured pressure
 * follows the last command within about 0.08 s (the slowest valve of the
 * campaigns). A reading further than press_tol_dac from it for
 * press_fault_periods is a valve stuck open, closed or at a pressure, a lost
 * or blocked hydraulic line, or a transducer reading zero, stuck or drifted:
 * the unit cannot tell which, so it raises BRAKE_PRESSURE (latched) and stops
 * trusting the reading (the skid-onset pressure comes from the command, as
 * for a saturated transducer, SR-10). A saturated reading is SR-10's.
 * A transducer or ADC frozen near the modulated pressure stays within the
 * tolerance of a command that swings around it (FM-13: up to 40 s on snow),
 * so the same fault is raised when the count has not changed for
 * press_fault_periods since the command moved more than press_tol_dac from
 * where it stood at the count's last change: a live loop moves the count by
 * one LSB (20 kPa) within milliseconds of a 1 MPa move. */
/*@ requires \valid_read(s) && \valid(v) && \valid(d) && \separated(d, s) && \separated(d, v) &&
             \separated(v, s);
    requires s->cmd_q8 <= ABS_CMD_Q8_MAX && s->press_scale_q12 <= 65600;
    requires 1 <= s->press_fault_periods <= 20000 && s->press_bad <= s->press_fault_periods;
    requires s->press_dead <= 1 && v->press_valid <= 1;
    requires v->press_valid == 1 ==> adc < ABS_ADC_MAX;
    requires s->press_still <= s->press_fault_periods && s->press_freeze_dac <= ABS_DAC_MAX;
    assigns v->press_valid, d->press_bad, d->press_dead, d->press_last_adc, d->press_freeze_dac,
            d->press_still;
    ensures d->press_bad <= s->press_fault_periods && d->press_dead <= 1 && v->press_valid <= 1;
    ensures d->press_still <= s->press_fault_periods && d->press_freeze_dac <= ABS_DAC_MAX;
    ensures v->press_valid == 1 ==> adc < ABS_ADC_MAX;
    ensures SR_17_count: d->press_bad ==
              abs_count(abs_press_disagree(\old(v->press_valid), s->cmd_q8 / 256, adc, s->press_scale_q12,
                                           s->press_tol_dac), s->press_bad, s->press_fault_periods);
    ensures SR_17_frozen_count: d->press_still ==
              abs_count(abs_press_frozen(\old(v->press_valid), adc, s->press_last_adc, s->cmd_q8 / 256,
                                         s->press_freeze_dac, s->press_tol_dac, s->press_still),
                        s->press_still, s->press_fault_periods);
    ensures SR_17_freeze_reference: d->press_freeze_dac ==
              abs_press_freeze(adc, s->press_last_adc, s->cmd_q8 / 256, s->press_freeze_dac);
    ensures SR_17_last_count: d->press_last_adc == adc;
    ensures SR_17_latched: s->press_dead == 1 ==> d->press_dead == 1;
    ensures SR_17_declared: d->press_dead == 1 <==>
              (s->press_dead == 1 || d->press_bad == s->press_fault_periods ||
               d->press_still == s->press_fault_periods);
    ensures SR_17_reading_dropped: v->press_valid == (d->press_dead == 1 ? 0 : \old(v->press_valid));
*/
static void pressure_monitor(const abs_state_t *s, uint16_t adc, abs_inputs_t *v,
                             abs_decision_t *d)
{
    /* a saturated or out-of-range count is SR-10's (press_valid 0): only the
     * 10-bit range enters the product */
    const uint32_t count = (adc < ABS_ADC_MAX) ? adc : ABS_ADC_MAX;
    const uint32_t meas_dac = (count * s->press_scale_q12) / 4096u;
    const uint32_t cmd_dac = s->cmd_q8 / 256u;
    const uint32_t tol = s->press_tol_dac;
    uint16_t bad = 0u;
    if (v->press_valid == 1u && (meas_dac > cmd_dac + tol || meas_dac + tol < cmd_dac)) {
        bad = (s->press_bad < s->press_fault_periods) ? (uint16_t)(s->press_bad + 1u) : s->press_bad;
    }
    const uint32_t freeze = s->press_freeze_dac;
    const uint8_t same = (adc == s->press_last_adc) ? 1u : 0u;
    uint16_t still = 0u;
    if (v->press_valid == 1u && same == 1u &&
        (s->press_still > 0u || cmd_dac > freeze + tol || cmd_dac + tol < freeze)) {
        still = (s->press_still < s->press_fault_periods) ? (uint16_t)(s->press_still + 1u)
                                                          : s->press_still;
    }
    const uint8_t dead = (s->press_dead == 1u || bad == s->press_fault_periods ||
                          still == s->press_fault_periods) ? 1u : 0u;
    if (dead == 1u) {
        v->press_valid = 0u;
    }
    d->press_bad = bad;
    d->press_dead = dead;
    d->press_last_adc = adc;
    d->press_freeze_dac = (same == 1u) ? s->press_freeze_dac : (uint16_t)cmd_dac;
    d->press_still = still;
}

/* SR-19: "a WOW discrete that reads air with the gear rolling is declared
 * failed". WOW air while the pilot brakes, with the main wheel rolling at
 * the speed of a usable nose wheel (both at low_speed or faster, the main
 * wheel at spinup_ratio of the nose wheel or faster) for wow_dead_periods,
 * is the discrete, not the aircraft: in the air the nose wheel only spins
 * down, and a main wheel braked in the air stops within a few periods (no
 * ground torque turns it), while on the ground touchdown protection (1E)
 * holds the brakes released and the main wheel rolls with the nose wheel.
 * Without demand there is nothing to withhold, so a lift-off with the
 * wheels still turning is not counted. WOW fault, and the unit takes the
 * gear as on the ground (latched until abs_init).
 * SR-26: the opposite failure, a ground reading in the air, shows as a
 * ground reading that no wheel confirms: after an air reading, spin-up
 * time on the ground with neither wheel rolling (td_armed still set). A
 * real touchdown spins the main wheel up within a few tenths of a second
 * and the nose wheel within seconds, so this is the discrete (or both
 * speed sensors): the same WOW fault, and touchdown protection keeps the
 * brakes released until a wheel rolls (decide_mode). */
/*@ requires \valid_read(s) && \valid_read(p) && \valid(v) && \valid(d);
    requires \separated(d, s) && \separated(d, p) && \separated(d, v) && \separated(v, s) &&
             \separated(v, p);
    requires 1 <= s->wow_dead_periods <= 20000 && s->wow_bad <= s->wow_dead_periods;
    requires s->wow_dead <= 1 && s->nose_dead <= 1 && s->td_armed <= 1;
    requires v->wow <= 1 && v->wheel_valid <= 1 && v->nose_valid <= 1 && v->demand_dac <= ABS_DAC_MAX;
    requires 0 <= d->wheel_mmps <= ABS_SPEED_MAX && 0 <= d->nose_mmps <= ABS_SPEED_MAX;
    requires p->low_speed_mmps <= 30000 && p->spinup_ratio_q10 <= 1024;
    assigns v->wow, d->wow_bad, d->wow_dead;
    ensures d->wow_bad <= s->wow_dead_periods && d->wow_dead <= 1 && v->wow <= 1;
    ensures SR_19_count: d->wow_bad ==
              abs_count(abs_wow_implausible(\old(v->wow), v->wheel_valid,
                                            abs_nose_usable(v->nose_valid, s->nose_dead), v->demand_dac,
                                            d->wheel_mmps, d->nose_mmps, p->low_speed_mmps,
                                            p->spinup_ratio_q10),
                        s->wow_bad, s->wow_dead_periods);
    ensures SR_19_latched: s->wow_dead == 1 ==> d->wow_dead == 1;
    ensures SR_19_SR_26_declared: d->wow_dead == 1 <==>
              (s->wow_dead == 1 || d->wow_bad == s->wow_dead_periods ||
               abs_wow_unconfirmed(s->td_armed, s->since_wow, s->spinup_periods) == 1);
    ensures SR_19_ground: v->wow == (d->wow_dead == 1 ? 1 : \old(v->wow));
*/
static void wow_monitor(const abs_state_t *s, const abs_params_t *p, abs_inputs_t *v,
                        abs_decision_t *d)
{
    const int32_t low = (int32_t)p->low_speed_mmps;
    const uint8_t nose_ok = (v->nose_valid != 0u && s->nose_dead == 0u) ? 1u : 0u;
    /* unsigned: 1024 x (2^21 - 1) needs all 32 bits */
    const uint8_t rolls_with_nose =
        ((uint32_t)d->wheel_mmps * 1024u >= (uint32_t)p->spinup_ratio_q10 * (uint32_t)d->nose_mmps) ? 1u : 0u;
    uint16_t bad = 0u;
    if (v->wow == 0u && v->wheel_valid == 1u && nose_ok == 1u && v->demand_dac > 0u &&
        d->wheel_mmps >= low && d->nose_mmps >= low && rolls_with_nose == 1u) {
        bad = (s->wow_bad < s->wow_dead_periods) ? (uint16_t)(s->wow_bad + 1u) : s->wow_bad;
    }
    const uint8_t unconfirmed = (s->td_armed == 1u && s->since_wow >= s->spinup_periods) ? 1u : 0u;
    const uint8_t dead =
        (s->wow_dead == 1u || bad == s->wow_dead_periods || unconfirmed == 1u) ? 1u : 0u;
    if (dead == 1u) {
        v->wow = 1u;
    }
    d->wow_bad = bad;
    d->wow_dead = dead;
}

/* SR-20: one monitor's next level. A count c with c1, c2 the two counts
 * before it jumps implausibly when its second difference is larger in
 * magnitude than bound: a wheel's count changes its rate of change only as
 * fast as the wheel's acceleration changes (jerk x T^3 in pulses) plus the
 * counter's quantization. A jump charges the monitor by charge periods
 * (saturating at limit) and each other period drains one, so that a few
 * jumps (a touchdown) leave it low and a rate above one in charge periods,
 * sustained, fills it. */
/*@ requires valid <= 1 && 0 <= c <= 4096 && 0 <= c1 <= 4096 && 0 <= c2 <= 4096;
    requires 4 <= bound <= 8192 && 1 <= charge <= 64 && 1 <= limit <= 20000 && level <= limit;
    assigns \nothing;
    ensures \result <= limit;
    ensures SR_20_leak_rule: \result == abs_leak(abs_count_jump(valid, c, c1, c2, bound), level, charge, limit);
*/
static uint16_t jerk_next(uint8_t valid, int32_t c, int32_t c1, int32_t c2, int32_t bound,
                          uint16_t level, uint16_t charge, uint16_t limit)
{
    const int32_t jump = c - 2 * c1 + c2;
    uint16_t next = (level > 0u) ? (uint16_t)(level - 1u) : 0u;
    if (valid == 1u && (jump > bound || jump < -bound)) {
        const uint32_t up = (uint32_t)level + (uint32_t)charge;
        next = (up < (uint32_t)limit) ? (uint16_t)up : limit;
    }
    return next;
}

/* SR-20: "a speed sensor whose count jumps as no wheel can is declared
 * failed". A drop-out of a few teeth, or noise pulses, step the count from
 * one period to the next by more than a wheel's acceleration can change in
 * a period; each such step also steps the windowed deceleration (3.36 m/s^2
 * per pulse at the defaults), so that the skid logic releases a wheel that
 * is not skidding. The counts of the last two periods are ring slots head
 * and head - 1 (the window reads at most 2N - 1 <= 63 of the 64). */
/*@ requires \valid_read(s) && \valid_read(v) && \valid(d);
    requires \separated(d, s) && \separated(d, v);
    requires s->head < ABS_RING_SIZE && abs_ring_ok(s) && abs_jerk_ok(s);
    requires s->wheel_max_pulses <= 4096 && s->nose_max_pulses <= 4096;
    requires abs_measure_ok(d, s->wheel_max_pulses, s->nose_max_pulses);
    requires v->wheel_valid <= 1 && v->nose_valid <= 1;
    assigns d->wheel_jerk, d->nose_jerk;
    ensures abs_jerk_mon_ok(d, s);
    ensures SR_20_wheel_count: d->wheel_jerk ==
              abs_leak(abs_count_jump(v->wheel_valid, d->wheel_pulses, s->wheel_ring[s->head],
                                      s->wheel_ring[(s->head + ABS_RING_SIZE - 1) % ABS_RING_SIZE],
                                      s->wheel_jerk_pulses),
                       s->wheel_jerk, s->jerk_charge, s->jerk_fault_periods);
    ensures SR_20_nose_count: d->nose_jerk ==
              abs_leak(abs_count_jump(v->nose_valid, d->nose_pulses, s->nose_ring[s->head],
                                      s->nose_ring[(s->head + ABS_RING_SIZE - 1) % ABS_RING_SIZE],
                                      s->nose_jerk_pulses),
                       s->nose_jerk, s->jerk_charge, s->jerk_fault_periods);
*/
static void jerk_monitor(const abs_state_t *s, const abs_inputs_t *v, abs_decision_t *d)
{
    const uint32_t before = (s->head + ABS_RING_SIZE - 1u) % ABS_RING_SIZE;
    d->wheel_jerk = jerk_next(v->wheel_valid, d->wheel_pulses, s->wheel_ring[s->head],
                              s->wheel_ring[before], s->wheel_jerk_pulses, s->wheel_jerk,
                              s->jerk_charge, s->jerk_fault_periods);
    d->nose_jerk = jerk_next(v->nose_valid, d->nose_pulses, s->nose_ring[s->head],
                             s->nose_ring[before], s->nose_jerk_pulses, s->nose_jerk,
                             s->jerk_charge, s->jerk_fault_periods);
}

/* SR-14: "a nose sensor that stays silent while the aircraft rolls is
 * declared failed". An in-range count of 0 is also what a good sensor reads
 * before de-rotation, so until the nose wheel has rolled on the ground only
 * silence for nose_dead_periods, with a valid wheel at spin-up speed or
 * faster, declares it. Once it has rolled (read low_speed or faster since
 * the gear came down), silence for nose_drop_periods with the last
 * reference at low_speed or faster declares it: an unbraked wheel that
 * rolls cannot stop that fast, and the reference, falling at the ramp
 * while the nose reads nothing, would otherwise fall into the low-speed
 * pass-through with the aircraft still at speed. A count out of range
 * (SR-10) declares it too. The failure then stays latched (a sensor that
 * comes back is not trusted again in the same landing) and shows as the
 * NOSE fault discrete. SR-18: a count stuck
 * at a non-zero value is the other way a reference sensor fails; a rolling
 * toothed wheel's count varies (the pulse fraction carries over), so the
 * last period's non-zero count repeated for stuck_periods on the
 * ground declares the same failure, and SR-20's monitor full (jumps). */
/*@ requires \valid_read(s) && \valid_read(v) && \valid(d);
    requires \separated(d, s) && \separated(d, v);
    requires abs_nose_ok(s);
    requires 1 <= s->jerk_fault_periods <= 20000 && d->nose_jerk <= s->jerk_fault_periods;
    requires s->head < ABS_RING_SIZE && 1 <= s->stuck_periods <= 20000 &&
             s->nose_same <= s->stuck_periods;
    requires abs_measure_ok(d, s->wheel_max_pulses, s->nose_max_pulses);
    requires v->wow <= 1 && v->wheel_valid <= 1 && v->nose_valid <= 1 && v->faults <= 15;
    requires v->nose_valid == 1 <==> !abs_fault_set(v->faults, ABS_FAULT_NOSE_SENSOR);
    requires spinup_mmps <= 60000 && low_mmps <= 30000;
    requires 0 <= s->ref_mmps <= ABS_SPEED_MAX;
    assigns d->nose_quiet, d->nose_same, d->nose_dead, d->faults, d->nose_rolled;
    ensures abs_nose_mon_ok(d, s->nose_dead_periods);
    ensures d->nose_same <= s->stuck_periods;
    ensures SR_18_nose_count: d->nose_same ==
              abs_count(abs_count_repeats(v->wow, v->nose_valid, d->nose_pulses, s->nose_ring[s->head]),
                        s->nose_same, s->stuck_periods);
    ensures SR_14_rolled: d->nose_rolled ==
              abs_nose_rolled(v->wow, s->nose_rolled, v->nose_valid, d->nose_mmps, low_mmps);
    ensures SR_14_quiet_count: d->nose_quiet ==
              abs_count(abs_nose_silent(v->wow, v->wheel_valid, v->nose_valid, d->nose_pulses,
                                        d->wheel_mmps, spinup_mmps, d->nose_rolled, s->ref_mmps,
                                        low_mmps),
                        s->nose_quiet, s->nose_dead_periods);
    ensures SR_14_latched: s->nose_dead == 1 ==> d->nose_dead == 1;
    ensures SR_10_SR_14_SR_18_SR_20_declared: d->nose_dead == 1 <==>
              (s->nose_dead == 1 || v->nose_valid == 0 || d->nose_quiet == s->nose_dead_periods ||
               (d->nose_rolled == 1 && d->nose_quiet >= s->nose_drop_periods) ||
               d->nose_same == s->stuck_periods || d->nose_jerk == s->jerk_fault_periods);
    ensures SR_14_fault_bit: d->faults ==
              v->faults + (d->nose_dead == 1 && v->nose_valid == 1 ? ABS_FAULT_NOSE_SENSOR : 0);
    ensures SR_14_fault_bit_set: d->nose_dead == 1 ==> abs_fault_set(d->faults, ABS_FAULT_NOSE_SENSOR);
    ensures d->faults <= 15;
    ensures SR_10_other_bits_kept:
              (abs_fault_set(d->faults, ABS_FAULT_WHEEL_SENSOR) <==> abs_fault_set(v->faults, ABS_FAULT_WHEEL_SENSOR)) &&
              (abs_fault_set(d->faults, ABS_FAULT_PRESSURE_SENSOR) <==> abs_fault_set(v->faults, ABS_FAULT_PRESSURE_SENSOR)) &&
              (abs_fault_set(d->faults, ABS_FAULT_INPUT_RANGE) <==> abs_fault_set(v->faults, ABS_FAULT_INPUT_RANGE));
*/
static void nose_monitor(const abs_state_t *s, const abs_inputs_t *v, uint32_t spinup_mmps,
                         uint32_t low_mmps, abs_decision_t *d)
{
    uint8_t rolled = 0u;
    if (v->wow == 1u &&
        (s->nose_rolled == 1u || (v->nose_valid == 1u && d->nose_mmps >= (int32_t)low_mmps))) {
        rolled = 1u;
    }
    const uint8_t at_speed =
        ((v->wheel_valid == 1u && d->wheel_mmps >= (int32_t)spinup_mmps) ||
         (rolled == 1u && s->ref_mmps >= (int32_t)low_mmps)) ? 1u : 0u;
    uint16_t quiet = 0u;
    if (v->wow == 1u && v->nose_valid == 1u && d->nose_pulses == 0u && at_speed == 1u) {
        quiet = (s->nose_quiet < s->nose_dead_periods) ? (uint16_t)(s->nose_quiet + 1u)
                                                       : s->nose_quiet;
    }
    uint16_t same = 0u;
    if (v->wow == 1u && v->nose_valid == 1u && d->nose_pulses != 0u &&
        (int32_t)d->nose_pulses == (int32_t)s->nose_ring[s->head]) {
        same = (s->nose_same < s->stuck_periods) ? (uint16_t)(s->nose_same + 1u)
                                                      : s->nose_same;
    }
    const uint8_t dead = (s->nose_dead == 1u || v->nose_valid == 0u || quiet == s->nose_dead_periods ||
                          (rolled == 1u && quiet >= s->nose_drop_periods) ||
                          same == s->stuck_periods || d->nose_jerk == s->jerk_fault_periods) ? 1u : 0u;
    /* an out-of-range count has set the bit already (validate_inputs) */
    uint8_t faults = v->faults;
    if (dead == 1u && v->nose_valid == 1u) {
        faults = (uint8_t)(faults + ABS_FAULT_NOSE_SENSOR);
    }
    d->nose_quiet = quiet;
    d->nose_same = same;
    d->nose_dead = dead;
    d->nose_rolled = rolled;
    d->faults = faults;
}

/* Reference speed: the nose-wheel speed when valid, never below the
 * filtered wheel speed nor below a deceleration-limited ramp from the last
 * reference (before de-rotation the nose wheel does not turn; a failed
 * sensor reads nothing). */
/*@ requires 0 <= last_ref <= ABS_SPEED_MAX && 1 <= ramp_mmps <= 1000;
    requires 0 <= wheel <= ABS_SPEED_MAX && 0 <= nose <= ABS_SPEED_MAX && nose_valid <= 1;
    assigns \nothing;
    ensures 0 <= \result <= ABS_SPEED_MAX;
    ensures \result >= wheel && \result >= last_ref - ramp_mmps;
    ensures nose_valid == 1 ==> \result >= nose;
    ensures SR_16_reference_rule: \result == abs_ref(last_ref, ramp_mmps, wheel, nose, nose_valid);
*/
static int32_t reference_speed(int32_t last_ref, uint32_t ramp_mmps, int32_t wheel, int32_t nose,
                               uint8_t nose_valid)
{
    const int32_t ramp = last_ref - (int32_t)ramp_mmps;
    int32_t ref = wheel;
    if (ramp > ref) {
        ref = ramp;
    }
    if (nose_valid != 0u && nose > ref) {
        ref = nose;
    }
    return ref;
}

/* Periods since weight on wheels, saturating (0 while airborne). */
/*@ requires wow <= 1;
    assigns \nothing;
    ensures wow == 0 ==> \result == 0;
    ensures wow == 1 ==> \result == (since < 65535 ? since + 1 : 65535);
*/
static uint16_t next_since_wow(uint8_t wow, uint16_t since)
{
    if (wow == 0u) {
        return 0u;
    }
    return (since < UINT16_MAX) ? (uint16_t)(since + 1u) : since;
}

/* Touchdown protection (1E, 2E): the spin-up latch is cleared while airborne
 * and set once the wheel is up to speed or the spin-up time has run out.
 * Up to speed: synchronous with the reference and no longer accelerating,
 * at spinup_speed or faster, or at any speed once the nose wheel turns
 * (nose_rolling): the reference is then the nose wheel's, not the wheel's
 * own, so a wheel at its ratio has spun up. At touchdown the main wheel has
 * spun up before the nose wheel comes down; after a unit reset on the
 * ground below spinup_speed it would otherwise wait for the timeout with the
 * brakes released (FM-36: 3 s withheld at 6-15 m/s). A declared wheel-sensor
 * failure (SR-15) ends the wait: the failed sensor cannot show a spin-up,
 * and waiting would only withhold the crew's manual braking (FM-01: 3 s
 * after touchdown; after a warm restart that kept the failure, the
 * whole timeout again). SR-26: the timeout ends the wait only when no air
 * reading is pending confirmation (td_armed == 0: a unit powered on the
 * ground, parked or at the start of a take-off roll). After an air reading
 * only a rolling wheel does: a WOW that fails to ground in the air would
 * otherwise pass the pedal through 3 s later and the aircraft would touch
 * down on braked wheels (FM-19, FC-07). */
/*@ requires wow <= 1 && spun_up <= 1 && nose_rolling <= 1 && wheel_failed <= 1 && td_armed <= 1;
    requires 0 <= wheel <= ABS_SPEED_MAX && 0 <= ref <= ABS_SPEED_MAX;
    requires ratio_q10 <= 1024 && speed_mmps <= 60000 && accel_mmps2 <= 200000;
    assigns \nothing;
    ensures \result <= 1;
    ensures wow == 0 ==> \result == 0;
    ensures wow == 1 && spun_up == 1 ==> \result == 1;
    ensures wow == 1 && wheel_failed == 1 ==> \result == 1;
    ensures SR_04_spinup_rule: \result == abs_spinup(wow, spun_up, since, timeout_periods, wheel, ref,
                                                     speed_mmps, ratio_q10, decel, accel_mmps2,
                                                     nose_rolling, wheel_failed, td_armed);
    ensures SR_26_no_timeout_armed: wow == 1 && spun_up == 0 && td_armed == 1 && wheel_failed == 0 &&
              wheel < speed_mmps && nose_rolling == 0 ==> \result == 0;
*/
static uint8_t spinup_latch(uint8_t wow, uint8_t spun_up, uint16_t since, uint16_t timeout_periods,
                            int32_t wheel, int32_t ref, uint32_t speed_mmps, uint16_t ratio_q10,
                            int32_t decel, uint32_t accel_mmps2, uint8_t nose_rolling,
                            uint8_t wheel_failed, uint8_t td_armed)
{
    if (wow == 0u) {
        return 0u;
    }
    /* a wheel still accelerating faster than accel_mmps2 has not reached the
     * ground speed: before the nose wheel turns, the reference is the wheel
     * itself, and braking a half spun-up wheel leaves a reference that a deep
     * skid on a low-friction runway drags down with it */
    if (spun_up != 0u || (since >= timeout_periods && td_armed == 0u) || wheel_failed != 0u ||
        ((wheel >= (int32_t)speed_mmps || nose_rolling != 0u) &&
         wheel * 1024 >= (int32_t)ratio_q10 * ref && decel >= -(int32_t)accel_mmps2)) {
        return 1u;
    }
    return 0u;
}

/* Pressure the wheel could not take at a skid onset: the measured brake
 * pressure, but not above the command (a saturated or lagging transducer
 * must not raise the recovery targets). */
/*@ requires cmd_dac <= ABS_DAC_MAX && press_valid <= 1 && scale_q12 <= 65600;
    requires press_valid == 1 ==> adc < ABS_ADC_MAX;
    assigns \nothing;
    ensures \result <= cmd_dac;
    ensures \result == abs_onset(cmd_dac, press_valid, adc, scale_q12);
*/
static uint16_t onset_pressure(uint16_t cmd_dac, uint8_t press_valid, uint16_t adc,
                               uint32_t scale_q12)
{
    if (press_valid == 0u) {
        return cmd_dac;
    }
    const uint32_t meas_dac = ((uint32_t)adc * scale_q12) / 4096u;
    return (meas_dac < cmd_dac) ? (uint16_t)meas_dac : cmd_dac;
}

/* Command law of one situation (before the demand clamp). */
/*@ requires 1 <= sit <= 10 && cmd_q8 <= ABS_CMD_Q8_MAX && passthrough <= 1;
    requires 1 <= drop_q8 <= ABS_CMD_Q8_MAX && 1 <= release_q8 <= ABS_CMD_Q8_MAX;
    requires 1 <= reapply_q8 <= ABS_CMD_Q8_MAX && 1 <= apply_q8 <= ABS_CMD_Q8_MAX;
    requires init_dac <= ABS_DAC_MAX && reapply_dac <= demand <= ABS_DAC_MAX;
    assigns \nothing;
    ensures \result <= ABS_CMD_Q8_MAX;
    ensures SR_09_law: \result == abs_law(sit, cmd_q8, passthrough, demand, init_dac, reapply_dac,
                                          drop_q8, release_q8, reapply_q8, apply_q8);
    behavior release_full:
      assumes sit == ABS_SIT_AIRBORNE || sit == ABS_SIT_NO_SPINUP || sit == ABS_SIT_LOCKED;
      ensures SR_03_SR_04_SR_05_full_release: \result == 0;
    behavior drop:
      assumes sit == ABS_SIT_DECEL || sit == ABS_SIT_SLIP || sit == ABS_SIT_DROP;
      ensures SR_06_drop_lowers: cmd_q8 / 256 > 0 ==> \result / 256 < cmd_q8 / 256;
      ensures cmd_q8 / 256 == 0 ==> \result == 0;
    behavior slow_down:
      assumes sit == ABS_SIT_SLOW_DOWN;
      ensures SR_06_slow_down_lowers: cmd_q8 / 256 > 0 ==> \result / 256 < cmd_q8 / 256;
      ensures cmd_q8 / 256 == 0 ==> \result == 0;
    behavior hold:
      assumes sit == ABS_SIT_FINISH;
      ensures \result == cmd_q8;
    behavior slow_up:
      assumes sit == ABS_SIT_SLOW_UP;
      ensures cmd_q8 < reapply_dac * 256 ==> \result <= reapply_dac * 256 &&
              (\result == reapply_dac * 256 || \result == cmd_q8 + reapply_q8);
      ensures cmd_q8 >= reapply_dac * 256 ==> \result == cmd_q8;
    behavior pass_through:
      assumes sit == ABS_SIT_INCREASE && passthrough == 1;
      ensures SR_13_unmodulated: \result == demand * 256;
    behavior increase:
      assumes sit == ABS_SIT_INCREASE && passthrough == 0;
      ensures cmd_q8 < demand * 256 ==> \result <= demand * 256 &&
              (\result == demand * 256 || \result == cmd_q8 + apply_q8);
      ensures cmd_q8 >= demand * 256 ==> \result == cmd_q8;
    complete behaviors;
    disjoint behaviors;
*/
static uint32_t command_law(uint8_t sit, uint32_t cmd_q8, uint8_t passthrough, uint16_t demand,
                            uint16_t init_dac, uint16_t reapply_dac, uint32_t drop_q8,
                            uint32_t release_q8, uint32_t reapply_q8, uint32_t apply_q8)
{
    if (sit <= ABS_SIT_LOCKED) {
        return 0u; /* SR-03, SR-04, SR-05: full release */
    }
    if (sit <= ABS_SIT_DROP) {
        return abs_release_q8(cmd_q8, drop_q8, init_dac); /* SR-06: fast drop */
    }
    if (sit == ABS_SIT_SLOW_DOWN) {
        return abs_release_q8(cmd_q8, release_q8, 0u); /* SR-06: skid persists */
    }
    if (sit == ABS_SIT_FINISH) {
        return cmd_q8;
    }
    if (sit == ABS_SIT_SLOW_UP) {
        return abs_apply_q8(cmd_q8, reapply_q8, reapply_dac); /* SR-08 */
    }
    if (passthrough != 0u) {
        return (uint32_t)demand * 256u; /* SR-13: unmodulated */
    }
    return abs_apply_q8(cmd_q8, apply_q8, demand);
}

/* SR-01, SR-02: never above pilot demand (nor, therefore, full scale). */
/*@ requires demand <= ABS_DAC_MAX;
    assigns \nothing;
    ensures \result == (cmd_q8 > demand * 256 ? demand * 256 : cmd_q8);
    ensures \result <= cmd_q8 && \result <= demand * 256;
*/
static uint32_t clamp_to_demand(uint32_t cmd_q8, uint16_t demand)
{
    const uint32_t demand_q8 = (uint32_t)demand * 256u;
    return (cmd_q8 > demand_q8) ? demand_q8 : cmd_q8;
}

/* Reference (aircraft) speed of the period: the nose-wheel speed when the
 * nose sensor is usable, never below the windowed wheel speed nor below a
 * ramp from the last reference; without a usable nose speed (count out of
 * range, SR-10, or declared failed, SR-14) the slower fault ramp. [SR-16] */
/*@ requires \valid_read(s) && \valid_read(v) && \valid(d);
    requires \separated(d, s) && \separated(d, v);
    requires 0 <= s->ref_mmps <= ABS_SPEED_MAX && 1 <= s->ref_ramp_mmps <= 1000;
    requires 1 <= s->ref_fault_ramp_mmps <= s->ref_ramp_mmps;
    requires 0 <= d->wheel_mmps <= ABS_SPEED_MAX && 0 <= d->nose_mmps <= ABS_SPEED_MAX;
    requires v->nose_valid <= 1 && d->nose_dead <= 1;
    assigns d->ref_mmps;
    ensures 0 <= d->ref_mmps <= ABS_SPEED_MAX;
    ensures SR_16_reference: d->ref_mmps ==
              abs_ref(s->ref_mmps, abs_nose_usable(v->nose_valid, d->nose_dead) == 1 ? s->ref_ramp_mmps
                                                                                   : s->ref_fault_ramp_mmps,
                      d->wheel_mmps, d->nose_mmps, abs_nose_usable(v->nose_valid, d->nose_dead));
    ensures SR_14_fault_ramp: d->nose_dead == 1 ==> d->ref_mmps >= s->ref_mmps - s->ref_fault_ramp_mmps;
*/
static void estimate_reference(const abs_state_t *s, const abs_inputs_t *v, abs_decision_t *d)
{
    /* SR-10, SR-14: without a usable nose speed, the slower fault ramp */
    const uint8_t nose_ok = (v->nose_valid != 0u && d->nose_dead == 0u) ? 1u : 0u;
    const uint32_t ramp = (nose_ok != 0u) ? s->ref_ramp_mmps : s->ref_fault_ramp_mmps;
    d->ref_mmps = reference_speed(s->ref_mmps, ramp, d->wheel_mmps, d->nose_mmps, nose_ok);
}

/* SR-15: the wheel has read spin-up speed since weight on wheels (a valid
 * reading); a sensor dead from touchdown never has. */
/*@ requires \valid_read(s) && \valid_read(p) && \valid_read(v);
    requires s->wheel_seen <= 1 && v->wow <= 1 && v->wheel_valid <= 1;
    requires 0 <= wheel <= ABS_SPEED_MAX && p->spinup_speed_mmps <= 60000;
    assigns \nothing;
    ensures \result <= 1;
    ensures SR_15_seen_rule: \result ==
              abs_wheel_seen(v->wow, s->wheel_seen, v->wheel_valid, wheel, p->spinup_speed_mmps);
*/
static uint8_t wheel_seen_next(const abs_state_t *s, const abs_params_t *p, const abs_inputs_t *v,
                               int32_t wheel)
{
    return (v->wow == 1u && (s->wheel_seen == 1u ||
            (v->wheel_valid == 1u && wheel >= (int32_t)p->spinup_speed_mmps))) ? 1u : 0u;
}

/* SR-15: the locked reading began with a fall faster than a brake can stop
 * a wheel (a drop-out); the mark stays while the reading stays locked. */
/*@ requires \valid_read(s) && \valid_read(p) && \valid_read(v) && \valid_read(d);
    requires s->wheel_drop <= 1 && v->wow <= 1 && v->armed <= 1 && v->wheel_valid <= 1;
    requires p->lock_enter_ratio_q10 <= 1024 && p->low_speed_mmps <= 30000 &&
             p->wheel_dropout_mmps2 <= 5000000;
    requires 0 <= d->wheel_mmps <= ABS_SPEED_MAX && 0 <= d->ref_mmps <= ABS_SPEED_MAX;
    assigns \nothing;
    ensures \result <= 1;
    ensures SR_15_drop_rule: \result ==
              abs_wheel_drop(abs_wheel_reads_locked(v->wow, v->armed, v->wheel_valid, d->ref_mmps,
                                                    d->wheel_mmps, p->low_speed_mmps,
                                                    p->lock_enter_ratio_q10),
                             s->wheel_drop, d->decel_mmps2, p->wheel_dropout_mmps2);
*/
static uint8_t wheel_drop_next(const abs_state_t *s, const abs_params_t *p, const abs_inputs_t *v,
                               const abs_decision_t *d)
{
    /* unsigned: 1024 x (2^21 - 1) and 922 x (2^21 - 1) fit 32 bits */
    const uint32_t wheel_q10 = (uint32_t)d->wheel_mmps * 1024u;
    const uint32_t ref = (uint32_t)d->ref_mmps;
    const uint8_t reads_locked =
        (v->wow == 1u && v->armed == 1u && v->wheel_valid == 1u && ref >= p->low_speed_mmps &&
         wheel_q10 < (uint32_t)p->lock_enter_ratio_q10 * ref) ? 1u : 0u;
    return (reads_locked != 0u && (s->wheel_drop == 1u ||
            d->decel_mmps2 >= (int32_t)p->wheel_dropout_mmps2)) ? 1u : 0u;
}

/* SR-15: the period count of implausible readings (saturating), with the
 * period's drop-out mark and spin-up latch. */
/*@ requires \valid_read(s) && \valid_read(p) && \valid_read(v) && \valid_read(d);
    requires 1 <= s->wheel_dead_periods <= 20000 && s->wheel_bad <= s->wheel_dead_periods;
    requires s->wheel_drop_mmps <= ABS_SPEED_MAX && drop <= 1 && seen <= 1;
    requires p->lock_enter_ratio_q10 <= 1024 && p->wheel_over_ratio_q10 <= 2048;
    requires p->low_speed_mmps <= 30000;
    requires 0 <= d->wheel_mmps <= ABS_SPEED_MAX && 0 <= d->nose_mmps <= ABS_SPEED_MAX;
    requires 0 <= d->ref_mmps <= ABS_SPEED_MAX && d->nose_dead <= 1;
    requires v->wow <= 1 && v->armed <= 1 && v->wheel_valid <= 1 && v->nose_valid <= 1;
    assigns \nothing;
    ensures \result <= s->wheel_dead_periods;
    ensures SR_15_count_rule: \result ==
              (abs_wheel_implausible(v->wow, v->armed, v->wheel_valid,
                                     abs_nose_usable(v->nose_valid, d->nose_dead), d->ref_mmps,
                                     d->wheel_mmps, d->nose_mmps, p->low_speed_mmps,
                                     p->lock_enter_ratio_q10, p->wheel_over_ratio_q10,
                                     drop, seen, s->wheel_drop_mmps) == 1
                 ? (s->wheel_bad < s->wheel_dead_periods ? s->wheel_bad + 1 : s->wheel_bad) : 0);
*/
static uint16_t wheel_bad_next(const abs_state_t *s, const abs_params_t *p, const abs_inputs_t *v,
                               const abs_decision_t *d, uint8_t drop, uint8_t seen)
{
    /* unsigned: 2048 x (2^21 - 1) needs all 32 bits */
    const uint32_t wheel_q10 = (uint32_t)d->wheel_mmps * 1024u;
    const uint32_t ref = (uint32_t)d->ref_mmps;
    const uint32_t nose = (uint32_t)d->nose_mmps;
    const uint8_t nose_ok = (v->nose_valid != 0u && d->nose_dead == 0u) ? 1u : 0u;
    const uint8_t in_charge = (v->wow == 1u && v->armed == 1u && v->wheel_valid == 1u &&
                               ref >= p->low_speed_mmps) ? 1u : 0u;
    const uint8_t reads_locked =
        (in_charge != 0u && wheel_q10 < (uint32_t)p->lock_enter_ratio_q10 * ref) ? 1u : 0u;
    const uint8_t reads_fast =
        (nose_ok != 0u && nose >= p->low_speed_mmps &&
         wheel_q10 > (uint32_t)p->wheel_over_ratio_q10 * nose) ? 1u : 0u;
    /* a locked reading that a wheel stopped on a low-friction section could give is not counted */
    const uint8_t sensor_like =
        (drop != 0u || seen == 0u || ref < s->wheel_drop_mmps) ? 1u : 0u;
    uint16_t bad = 0u;
    if (in_charge != 0u && ((reads_locked != 0u && sensor_like != 0u) || reads_fast != 0u)) {
        bad = (s->wheel_bad < s->wheel_dead_periods) ? (uint16_t)(s->wheel_bad + 1u) : s->wheel_bad;
    }
    return bad;
}

/* SR-15: "a wheel sensor that reads what no wheel can do is declared
 * failed". A dead transducer reads 0, which is also what a locked wheel
 * reads. The unit releases a locked wheel (3E), and a released wheel spins
 * up again within a fraction of a second where there is friction; on a
 * section of mu_max <= 0.03 it stays stopped for as long as the crossing
 * lasts, so time alone cannot tell the two apart. A locked reading
 * therefore counts towards wheel_dead_periods only where it cannot be a
 * stopped wheel: the wheel has not read spin-up speed since touchdown (a
 * sensor dead from the start), or the reading fell faster than any brake
 * can stop a wheel (a drop-out: a dead sensor at speed v falls by v within
 * one window), or the reference is below the speed at which a drop-out
 * would show as one (wheel_drop_mmps). A count stuck high shows as a wheel
 * faster than the nose wheel by wheel_over_ratio, which a free-rolling or
 * braked wheel cannot be. SR-18: a count stuck at a non-zero value (the
 * last period's count repeated for stuck_periods on the ground) is a
 * failure too: a braked wheel's count varies even more than a free one's.
 * The failure is latched (an intermittent sensor is
 * not trusted again in the same landing): WHEEL fault, antiskid inop, the
 * pedal passes through (manual braking). SR-10: so is an out-of-range
 * count, and SR-20: a full jump monitor. */
/*@ requires \valid_read(s) && \valid_read(p) && \valid_read(v) && \valid(d);
    requires \separated(d, s) && \separated(d, p) && \separated(d, v);
    requires 1 <= s->wheel_dead_periods <= 20000 && s->wheel_bad <= s->wheel_dead_periods;
    requires s->wheel_dead <= 1;
    requires 1 <= s->jerk_fault_periods <= 20000 && d->wheel_jerk <= s->jerk_fault_periods;
    requires s->head < ABS_RING_SIZE && 1 <= s->stuck_periods <= 20000 &&
             s->wheel_same <= s->stuck_periods;
    requires 0 <= d->wheel_pulses <= 4096;
    requires p->lock_enter_ratio_q10 <= 1024 && p->wheel_over_ratio_q10 <= 2048;
    requires p->low_speed_mmps <= 30000;
    requires 0 <= d->wheel_mmps <= ABS_SPEED_MAX && 0 <= d->nose_mmps <= ABS_SPEED_MAX;
    requires 0 <= d->ref_mmps <= ABS_SPEED_MAX && d->nose_dead <= 1;
    requires v->wow <= 1 && v->armed <= 1 && v->wheel_valid <= 1 && v->nose_valid <= 1;
    requires d->faults <= 15;
    requires v->wheel_valid == 1 <==> !abs_fault_set(d->faults, ABS_FAULT_WHEEL_SENSOR);
    requires s->wheel_seen <= 1 && s->wheel_drop <= 1 && s->wheel_drop_mmps <= ABS_SPEED_MAX;
    requires p->spinup_speed_mmps <= 60000 && p->wheel_dropout_mmps2 <= 5000000;
    assigns d->wheel_bad, d->wheel_same, d->wheel_dead, d->faults, d->wheel_seen, d->wheel_drop;
    ensures abs_wheel_mon_ok(d, s->wheel_dead_periods);
    ensures SR_15_seen: d->wheel_seen ==
              abs_wheel_seen(v->wow, s->wheel_seen, v->wheel_valid, d->wheel_mmps, p->spinup_speed_mmps);
    ensures SR_15_drop: d->wheel_drop ==
              abs_wheel_drop(abs_wheel_reads_locked(v->wow, v->armed, v->wheel_valid, d->ref_mmps,
                                                    d->wheel_mmps, p->low_speed_mmps,
                                                    p->lock_enter_ratio_q10),
                             s->wheel_drop, d->decel_mmps2, p->wheel_dropout_mmps2);
    ensures d->wheel_same <= s->stuck_periods;
    ensures SR_18_wheel_count: d->wheel_same ==
              abs_count(abs_count_repeats(v->wow, v->wheel_valid, d->wheel_pulses, s->wheel_ring[s->head]),
                        s->wheel_same, s->stuck_periods);
    ensures SR_15_count: d->wheel_bad ==
              (abs_wheel_implausible(v->wow, v->armed, v->wheel_valid,
                                     abs_nose_usable(v->nose_valid, d->nose_dead), d->ref_mmps,
                                     d->wheel_mmps, d->nose_mmps, p->low_speed_mmps,
                                     p->lock_enter_ratio_q10, p->wheel_over_ratio_q10,
                                     d->wheel_drop, d->wheel_seen, s->wheel_drop_mmps) == 1
                 ? (s->wheel_bad < s->wheel_dead_periods ? s->wheel_bad + 1 : s->wheel_bad) : 0);
    ensures SR_15_latched: s->wheel_dead == 1 ==> d->wheel_dead == 1;
    ensures SR_10_SR_15_SR_18_SR_20_declared: d->wheel_dead == 1 <==>
              (s->wheel_dead == 1 || d->wheel_bad == s->wheel_dead_periods ||
               d->wheel_same == s->stuck_periods || d->wheel_jerk == s->jerk_fault_periods ||
               v->wheel_valid == 0);
    ensures SR_15_fault_bit: d->faults ==
              \old(d->faults) + (d->wheel_dead == 1 && v->wheel_valid == 1 ? ABS_FAULT_WHEEL_SENSOR : 0);
    ensures SR_15_fault_bit_set: d->wheel_dead == 1 ==> abs_fault_set(d->faults, ABS_FAULT_WHEEL_SENSOR);
    ensures d->faults <= 15;
    ensures SR_10_other_bits_kept:
              (abs_fault_set(d->faults, ABS_FAULT_NOSE_SENSOR) <==> abs_fault_set(\old(d->faults), ABS_FAULT_NOSE_SENSOR)) &&
              (abs_fault_set(d->faults, ABS_FAULT_PRESSURE_SENSOR) <==> abs_fault_set(\old(d->faults), ABS_FAULT_PRESSURE_SENSOR)) &&
              (abs_fault_set(d->faults, ABS_FAULT_INPUT_RANGE) <==> abs_fault_set(\old(d->faults), ABS_FAULT_INPUT_RANGE));
*/
static void wheel_monitor(const abs_state_t *s, const abs_params_t *p, const abs_inputs_t *v,
                          abs_decision_t *d)
{
    const uint8_t seen = wheel_seen_next(s, p, v, d->wheel_mmps);
    const uint8_t drop = wheel_drop_next(s, p, v, d);
    const uint16_t bad = wheel_bad_next(s, p, v, d, drop, seen);
    uint16_t same = 0u;
    if (v->wow == 1u && v->wheel_valid == 1u && d->wheel_pulses != 0u &&
        (int32_t)d->wheel_pulses == (int32_t)s->wheel_ring[s->head]) {
        same = (s->wheel_same < s->stuck_periods) ? (uint16_t)(s->wheel_same + 1u)
                                                  : s->wheel_same;
    }
    /* SR-10: an out-of-range count is latched as a failure too: a sensor
     * that is over range only at the higher speeds would otherwise toggle
     * modulation and the annunciation with every skid (SYS-04: 46-50
     * antiskid_inop changes per rollout, wheel locks between them) */
    const uint8_t dead = (s->wheel_dead == 1u || bad == s->wheel_dead_periods ||
                          same == s->stuck_periods || d->wheel_jerk == s->jerk_fault_periods ||
                          v->wheel_valid == 0u) ? 1u : 0u;
    /* an out-of-range count has set the bit already (validate_inputs) */
    uint8_t faults = d->faults;
    if (dead == 1u && v->wheel_valid == 1u) {
        faults = (uint8_t)(faults + ABS_FAULT_WHEEL_SENSOR);
    }
    d->wheel_bad = bad;
    d->wheel_same = same;
    d->wheel_dead = dead;
    d->faults = faults;
    d->wheel_seen = seen;
    d->wheel_drop = drop;
}

/* Mode of the period: touchdown latches (1E, 2E), manual braking, and the
 * skid-detection flags with their hysteresis (3E-5E), which are reset
 * outside modulation. Each result is stated as its rule (both directions):
 * a changed comparison or argument leaves a goal unproved. [SR-05, SR-07] */
/*@ requires \valid_read(s) && \valid_read(p) && \valid_read(v) && \valid(d);
    requires \separated(d, s) && \separated(d, p) && \separated(d, v);
    requires abs_params_ok(p) && abs_state_ok(s);
    requires abs_measure_ok(d, s->wheel_max_pulses, s->nose_max_pulses);
    requires abs_nose_mon_ok(d, s->nose_dead_periods);
    requires abs_wheel_mon_ok(d, s->wheel_dead_periods);
    requires 0 <= d->ref_mmps <= ABS_SPEED_MAX;
    requires v->wow <= 1 && v->armed <= 1 && v->wheel_valid <= 1 && v->nose_valid <= 1;
    assigns d->since_wow, d->wow, d->spun_up, d->passthrough, d->modulating,
            d->lock_flag, d->decel_flag, d->slip_flag, d->td_armed;
    ensures abs_mode_ok(d) && d->wow == v->wow;
    ensures SR_26_armed: d->td_armed ==
              abs_td_armed(v->wow, s->td_armed, d->wheel_mmps, p->spinup_speed_mmps,
                           abs_nose_rolling(v->nose_valid, d->nose_dead, d->nose_mmps, p->low_speed_mmps));
    check ensures d->since_wow == (v->wow == 0 ? 0 : (s->since_wow < 65535 ? s->since_wow + 1 : 65535));
    check ensures SR_04_spinup: d->spun_up == abs_spinup(v->wow, s->spun_up, d->since_wow, s->spinup_periods,
                                                   d->wheel_mmps, d->ref_mmps, p->spinup_speed_mmps,
                                                   p->spinup_ratio_q10, d->decel_mmps2,
                                                   p->spinup_accel_mmps2,
                                                   abs_nose_rolling(v->nose_valid, d->nose_dead,
                                                                    d->nose_mmps, p->low_speed_mmps),
                                                   d->wheel_dead, d->td_armed);
    ensures SR_15_failed_wheel_spun_up: v->wow == 1 && d->wheel_dead == 1 ==> d->spun_up == 1;
    ensures SR_26_held: v->wow == 1 && s->spun_up == 0 && d->td_armed == 1 && d->wheel_dead == 0 ==>
              d->spun_up == 0;
    ensures SR_13_SR_15_passthrough: d->passthrough ==
              (v->armed == 0 || v->wheel_valid == 0 || d->wheel_dead == 1 ||
               d->ref_mmps < p->low_speed_mmps ? 1 : 0);
    ensures SR_05_lock_rule: d->lock_flag ==
              (d->modulating == 1 ? abs_lock(s->lock_flag, d->ref_mmps, d->wheel_mmps, p->lock_min_speed_mmps,
                                             p->lock_enter_ratio_q10, p->lock_exit_ratio_q10) : 0);
    ensures SR_07_decel_rule: d->decel_flag ==
              (d->modulating == 1 ? abs_hyst(s->decel_flag, d->decel_mmps2, p->decel_enter_mmps2,
                                             p->decel_exit_mmps2) : 0);
    ensures SR_07_slip_rule: d->slip_flag ==
              (d->modulating == 1 ? abs_hyst(s->slip_flag, abs_slip(d->ref_mmps, d->wheel_mmps),
                                             p->slip_enter_q10, p->slip_exit_q10) : 0);
    ensures SR_07_decel_set: s->decel_flag == 0 && d->decel_flag == 1 ==>
              d->decel_mmps2 >= p->decel_enter_mmps2;
    ensures SR_07_decel_clear: s->decel_flag == 1 && d->decel_flag == 0 ==>
              d->decel_mmps2 < p->decel_exit_mmps2 || d->modulating == 0;
    ensures SR_07_slip_set: s->slip_flag == 0 && d->slip_flag == 1 ==>
              abs_slip(d->ref_mmps, d->wheel_mmps) >= p->slip_enter_q10;
    ensures SR_07_slip_clear: s->slip_flag == 1 && d->slip_flag == 0 ==>
              abs_slip(d->ref_mmps, d->wheel_mmps) < p->slip_exit_q10 || d->modulating == 0;
*/
static void decide_mode(const abs_state_t *s, const abs_params_t *p, const abs_inputs_t *v,
                        abs_decision_t *d)
{
    const int32_t wheel = d->wheel_mmps;
    const int32_t ref = d->ref_mmps;
    const uint16_t since_wow = next_since_wow(v->wow, s->since_wow);
    const uint8_t nose_rolling = (v->nose_valid != 0u && d->nose_dead == 0u &&
                                  d->nose_mmps >= (int32_t)p->low_speed_mmps) ? 1u : 0u;
    /* SR-26: an air reading arms touchdown protection, a rolling wheel on
     * the ground disarms it */
    const uint8_t rolls = (wheel >= (int32_t)p->spinup_speed_mmps || nose_rolling != 0u) ? 1u : 0u;
    const uint8_t td_armed = (v->wow == 0u || (s->td_armed != 0u && rolls == 0u)) ? 1u : 0u;
    const uint8_t spun_up = spinup_latch(v->wow, s->spun_up, since_wow, s->spinup_periods, wheel,
                                         ref, p->spinup_speed_mmps, p->spinup_ratio_q10,
                                         d->decel_mmps2, p->spinup_accel_mmps2, nose_rolling,
                                         d->wheel_dead, td_armed);
    /* SR-13, SR-15: manual braking when the unit cannot or must not modulate */
    const uint8_t passthrough = (v->armed == 0u || v->wheel_valid == 0u || d->wheel_dead != 0u ||
                                 ref < (int32_t)p->low_speed_mmps) ? 1u : 0u;
    /* spun_up implies weight on wheels (spinup_latch clears it airborne) */
    const uint8_t modulating = (spun_up != 0u && passthrough == 0u) ? 1u : 0u;
    uint8_t lock_flag = 0u;
    uint8_t decel_flag = 0u;
    uint8_t slip_flag = 0u;
    if (modulating != 0u) {
        lock_flag = abs_lock_flag(s->lock_flag, ref, wheel, (int32_t)p->lock_min_speed_mmps,
                                  (int32_t)p->lock_enter_ratio_q10, (int32_t)p->lock_exit_ratio_q10);
        decel_flag = abs_hysteresis(s->decel_flag, d->decel_mmps2, (int32_t)p->decel_enter_mmps2,
                                    (int32_t)p->decel_exit_mmps2);
        slip_flag = abs_hysteresis(s->slip_flag, abs_slip_q10(ref, wheel),
                                   (int32_t)p->slip_enter_q10, (int32_t)p->slip_exit_q10);
    }
    d->since_wow = since_wow;
    d->wow = v->wow;
    d->spun_up = spun_up;
    d->passthrough = passthrough;
    d->modulating = modulating;
    d->lock_flag = lock_flag;
    d->decel_flag = decel_flag;
    d->slip_flag = slip_flag;
    d->td_armed = td_armed;
}

/* Skid onset remembers the pressure the wheel could not take and cancels a
 * recovery; a cleared skid starts the hold (8E) and the re-apply (9E). */
/*@ requires \valid_read(s) && \valid_read(v) && \valid(d);
    requires \separated(d, s) && \separated(d, v);
    requires s->cmd_q8 <= ABS_CMD_Q8_MAX && s->onset_dac <= ABS_DAC_MAX && s->recovering <= 1 &&
             s->hold_left <= s->hold_periods && abs_rates_ok(s);
    requires abs_mode_ok(d);
    requires v->press_valid <= 1 && (v->press_valid == 1 ==> press_adc < ABS_ADC_MAX);
    assigns d->onset_dac, d->recovering, d->hold_left;
    ensures abs_recovery_ok(d, s->hold_periods);
    ensures SR_10_SR_17_onset_from_command: v->press_valid == 0 && d->onset_dac != s->onset_dac ==>
              d->onset_dac == s->cmd_q8 / 256;
    check ensures SR_06_onset_rule: d->onset_dac ==
              (d->modulating == 1 && abs_skid_of(d->decel_flag, d->slip_flag) == 1 &&
               abs_skid_of(s->decel_flag, s->slip_flag) == 0
                 ? abs_onset(s->cmd_q8 / 256, v->press_valid, press_adc, s->press_scale_q12)
                 : s->onset_dac);
    check ensures SR_08_recovery_rule: d->recovering ==
              (d->modulating == 0 ? 0 :
               abs_skid_of(d->decel_flag, d->slip_flag) == 1 && abs_skid_of(s->decel_flag, s->slip_flag) == 0 ? 0 :
               abs_skid_of(d->decel_flag, d->slip_flag) == 0 && abs_skid_of(s->decel_flag, s->slip_flag) == 1 ? 1 :
               s->recovering);
    check ensures SR_08_hold_rule: d->hold_left ==
              (d->modulating == 0 ? 0 :
               abs_skid_of(d->decel_flag, d->slip_flag) == 1 && abs_skid_of(s->decel_flag, s->slip_flag) == 0 ? 0 :
               abs_skid_of(d->decel_flag, d->slip_flag) == 0 && abs_skid_of(s->decel_flag, s->slip_flag) == 1 ?
                 s->hold_periods : s->hold_left);
*/
static void decide_recovery(const abs_state_t *s, const abs_inputs_t *v, uint16_t press_adc,
                            abs_decision_t *d)
{
    const uint8_t skid_prev = (s->decel_flag != 0u || s->slip_flag != 0u) ? 1u : 0u;
    const uint8_t skid = (d->decel_flag != 0u || d->slip_flag != 0u) ? 1u : 0u;
    uint16_t onset_dac = s->onset_dac;
    uint8_t recovering = 0u;
    uint16_t hold_left = 0u;
    if (d->modulating != 0u) {
        recovering = s->recovering;
        hold_left = s->hold_left;
        if (skid != 0u && skid_prev == 0u) {
            onset_dac = onset_pressure((uint16_t)(s->cmd_q8 / 256u), v->press_valid, press_adc,
                                       s->press_scale_q12);
            recovering = 0u;
            hold_left = 0u;
        } else if (skid == 0u && skid_prev != 0u) {
            recovering = 1u;
            hold_left = s->hold_periods;
        }
    }
    d->onset_dac = onset_dac;
    d->recovering = recovering;
    d->hold_left = hold_left;
}

/* Situation (1E-10E) and command of the period: the law of the situation,
 * clamped to the pilot demand; 8E counts its hold down, 10E ends a recovery.
 * Its preconditions name only the state and parameter facts it uses (not the
 * whole invariant): every goal carries them, and WP's simplification time
 * grows with them. */
/*@ requires \valid_read(s) && \valid_read(p) && \valid_read(v) && \valid(d);
    requires \separated(d, s) && \separated(d, p) && \separated(d, v);
    requires s->cmd_q8 <= ABS_CMD_Q8_MAX && abs_rates_ok(s);
    requires p->drop_ratio_q10 <= 1023 && p->reapply_ratio_q10 <= 1024;
    requires abs_measure_ok(d, s->wheel_max_pulses, s->nose_max_pulses);
    requires abs_mode_ok(d) && abs_recovery_ok(d, s->hold_periods) && d->wow == v->wow;
    requires abs_nose_mon_ok(d, s->nose_dead_periods);
    requires abs_wheel_mon_ok(d, s->wheel_dead_periods);
    requires v->demand_dac <= ABS_DAC_MAX;
    assigns d->reapply_target_dac, d->situation, d->cmd_q8, d->hold_left, d->recovering;
    ensures abs_decision_ok(d, s->wheel_max_pulses, s->nose_max_pulses, s->hold_periods,
                            s->nose_dead_periods, s->wheel_dead_periods);
    check ensures SR_08_reapply_target: d->reapply_target_dac ==
              (abs_scale(d->onset_dac, p->reapply_ratio_q10) > v->demand_dac ? v->demand_dac
                 : abs_scale(d->onset_dac, p->reapply_ratio_q10));
    check ensures SR_09_situation_rule: d->situation ==
              abs_situation(d->wow, d->spun_up, d->passthrough, d->lock_flag,
                            abs_skid_of(d->decel_flag, d->slip_flag),
                            abs_skid_of(s->decel_flag, s->slip_flag), d->decel_flag,
                            s->cmd_q8 / 256 > abs_scale(d->onset_dac, p->drop_ratio_q10) ? 1 : 0,
                            \old(d->hold_left) > 0 ? 1 : 0,
                            \old(d->recovering) != 0 && s->cmd_q8 < d->reapply_target_dac * 256 ? 1 : 0);
    check ensures SR_09_command_rule: d->cmd_q8 ==
              \let law = abs_law(d->situation, s->cmd_q8, d->passthrough, v->demand_dac,
                                 abs_scale(d->onset_dac, p->drop_ratio_q10), d->reapply_target_dac,
                                 s->drop_q8, s->release_q8, s->reapply_q8, s->apply_q8);
              (law > v->demand_dac * 256 ? v->demand_dac * 256 : law);
    check ensures SR_08_hold_count: d->hold_left ==
              (d->situation == ABS_SIT_FINISH ? \old(d->hold_left) - 1 : \old(d->hold_left));
    check ensures d->recovering == (d->situation == ABS_SIT_INCREASE ? 0 : \old(d->recovering));
    ensures SR_02_not_above_demand: d->cmd_q8 <= v->demand_dac * 256;
    ensures SR_02_output_not_above_demand: d->cmd_q8 / 256 <= v->demand_dac;
    ensures SR_03_airborne_release: v->wow == 0 ==> d->situation == ABS_SIT_AIRBORNE && d->cmd_q8 == 0;
    ensures SR_03_SR_19_ground_not_airborne: v->wow == 1 ==> d->situation != ABS_SIT_AIRBORNE;
    ensures SR_04_no_spinup_release: d->situation == ABS_SIT_NO_SPINUP ==> d->cmd_q8 == 0;
    ensures SR_04_SR_26_not_spun_up_release: d->wow == 1 && d->spun_up == 0 ==>
              d->situation == ABS_SIT_NO_SPINUP && d->cmd_q8 == 0;
    ensures SR_05_locked_release: d->lock_flag == 1 ==>
              d->situation == ABS_SIT_LOCKED && d->cmd_q8 == 0;
    ensures SR_06_skid_lowers: (d->decel_flag == 1 || d->slip_flag == 1) && s->cmd_q8 / 256 > 0 ==>
              d->cmd_q8 / 256 < s->cmd_q8 / 256;
    ensures SR_08_hold_no_change: d->situation == ABS_SIT_FINISH ==> d->cmd_q8 <= s->cmd_q8 &&
              (d->cmd_q8 == s->cmd_q8 || d->cmd_q8 == v->demand_dac * 256);
    ensures SR_08_reapply_progress: d->situation == ABS_SIT_SLOW_UP ==>
              d->cmd_q8 >= s->cmd_q8 + s->reapply_q8 || d->cmd_q8 == d->reapply_target_dac * 256;
    ensures SR_08_apply_progress: d->situation == ABS_SIT_INCREASE && d->modulating == 1 ==>
              d->cmd_q8 >= s->cmd_q8 + s->apply_q8 || d->cmd_q8 == v->demand_dac * 256;
    ensures SR_13_passthrough: d->passthrough == 1 && d->situation == ABS_SIT_INCREASE ==>
              d->cmd_q8 == v->demand_dac * 256;
    ensures SR_13_SR_15_manual: d->wow == 1 && d->spun_up == 1 && d->passthrough == 1 ==>
              d->situation == ABS_SIT_INCREASE;
*/
static void decide_command(const abs_state_t *s, const abs_params_t *p, const abs_inputs_t *v,
                           abs_decision_t *d)
{
    const uint8_t skid_prev = (s->decel_flag != 0u || s->slip_flag != 0u) ? 1u : 0u;
    const uint8_t skid = (d->decel_flag != 0u || d->slip_flag != 0u) ? 1u : 0u;
    const uint16_t cmd_dac = (uint16_t)(s->cmd_q8 / 256u);
    const uint16_t init_dac = abs_scale_q10(d->onset_dac, p->drop_ratio_q10);
    const uint16_t reapply_full = abs_scale_q10(d->onset_dac, p->reapply_ratio_q10);
    const uint16_t reapply_dac = (reapply_full > v->demand_dac) ? v->demand_dac : reapply_full;
    const uint8_t above_init = (cmd_dac > init_dac) ? 1u : 0u;
    const uint8_t holding = (d->hold_left > 0u) ? 1u : 0u;
    const uint8_t reapplying =
        (d->recovering != 0u && s->cmd_q8 < (uint32_t)reapply_dac * 256u) ? 1u : 0u;
    const uint8_t sit = abs_classify(d->wow, d->spun_up, d->passthrough, d->lock_flag, skid,
                                     skid_prev, d->decel_flag, above_init, holding, reapplying);
    const uint32_t law = command_law(sit, s->cmd_q8, d->passthrough, v->demand_dac, init_dac,
                                     reapply_dac, s->drop_q8, s->release_q8, s->reapply_q8,
                                     s->apply_q8);
    //@ assert reapply_entry: sit == ABS_SIT_SLOW_UP ==> reapplying == 1;
    //@ assert reapply_below: reapplying == 1 ==> s->cmd_q8 < reapply_dac * 256;
    /*@ assert reapply_law: sit == ABS_SIT_SLOW_UP ==> law <= reapply_dac * 256 &&
               (law == reapply_dac * 256 || law == s->cmd_q8 + s->reapply_q8); */
    if (sit == ABS_SIT_FINISH) {
        d->hold_left = (uint16_t)(d->hold_left - 1u); /* 8E counts its hold down */
    } else if (sit == ABS_SIT_INCREASE) {
        d->recovering = 0u; /* the 9E target is reached (or was never needed) */
    }
    d->reapply_target_dac = reapply_dac;
    d->situation = sit;
    d->cmd_q8 = clamp_to_demand(law, v->demand_dac);
}

/* The fault word of the period: the frame's bits and the sensor failures
 * (d->faults, below 16) plus the bits of the latched WOW, pressure-loop and
 * pedal failures (SR-17, SR-19, SR-21). On its own, with each bit stated,
 * because abs_step's goals are too large for the provers to take a sum of
 * bits apart. */
/*@ requires \valid(d) && \valid_read(v) && \separated(d, v);
    requires d->faults <= 15 && d->wow_dead <= 1 && d->press_dead <= 1;
    requires v->pedal_a_dead <= 1 && v->pedal_b_dead <= 1 && v->pedal_dead <= 1;
    assigns d->faults;
    ensures d->faults == \old(d->faults) + (d->wow_dead == 1 ? ABS_FAULT_WOW : 0) +
              (d->press_dead == 1 ? ABS_FAULT_BRAKE_PRESSURE : 0) +
              (v->pedal_a_dead == 1 || v->pedal_b_dead == 1 || v->pedal_dead == 1 ? ABS_FAULT_PEDAL : 0);
    ensures SR_10_low_bits_kept:
              (abs_fault_set(d->faults, ABS_FAULT_WHEEL_SENSOR) <==>
                 abs_fault_set(\old(d->faults), ABS_FAULT_WHEEL_SENSOR)) &&
              (abs_fault_set(d->faults, ABS_FAULT_NOSE_SENSOR) <==>
                 abs_fault_set(\old(d->faults), ABS_FAULT_NOSE_SENSOR)) &&
              (abs_fault_set(d->faults, ABS_FAULT_PRESSURE_SENSOR) <==>
                 abs_fault_set(\old(d->faults), ABS_FAULT_PRESSURE_SENSOR)) &&
              (abs_fault_set(d->faults, ABS_FAULT_INPUT_RANGE) <==>
                 abs_fault_set(\old(d->faults), ABS_FAULT_INPUT_RANGE));
    ensures SR_17_SR_19_high_bits:
              (abs_fault_set(d->faults, ABS_FAULT_WOW) <==> d->wow_dead == 1) &&
              (abs_fault_set(d->faults, ABS_FAULT_BRAKE_PRESSURE) <==> d->press_dead == 1);
    ensures SR_21_pedal_bit: abs_fault_set(d->faults, ABS_FAULT_PEDAL) <==>
              (v->pedal_a_dead == 1 || v->pedal_b_dead == 1 || v->pedal_dead == 1);
*/
static void add_monitor_faults(abs_decision_t *d, const abs_inputs_t *v)
{
    uint8_t faults = d->faults;
    /* the bits are above the four below 16: + is | */
    if (d->wow_dead == 1u) {
        faults = (uint8_t)(faults + ABS_FAULT_WOW);
    }
    if (d->press_dead == 1u) {
        faults = (uint8_t)(faults + ABS_FAULT_BRAKE_PRESSURE);
    }
    if (v->pedal_a_dead == 1u || v->pedal_b_dead == 1u || v->pedal_dead == 1u) {
        faults = (uint8_t)(faults + ABS_FAULT_PEDAL);
    }
    d->faults = faults;
}

/* The new counts into ring slot `head`, on their own so that the provers
 * see the one store at a variable index without the scalar stores of
 * store_state (with them, no prover showed the ring invariant in 10 s). */
/*@ requires \valid(s) && head < ABS_RING_SIZE;
    requires abs_ring_ok(s) && s->wheel_max_pulses <= 4096 && s->nose_max_pulses <= 4096;
    requires wheel <= s->wheel_max_pulses && nose <= s->nose_max_pulses;
    assigns s->wheel_ring[head], s->nose_ring[head];
    ensures abs_ring_ok(s);
*/
static void store_counts(abs_state_t *s, uint16_t head, uint16_t wheel, uint16_t nose)
{
    s->wheel_ring[head] = (int16_t)wheel;
    s->nose_ring[head] = (int16_t)nose;
}

/* Writes the period's values back into the state and the output frame: the
 * one place where the step stores (the new counts into ring slot d->head,
 * then the scalars). Its postconditions restate what it wrote, at entry
 * values of the records (\old), which is what abs_step's proof composes:
 * one function, so that abs_step needs no frame argument between the state
 * and the output frame, whose fields share WP memory chunks; the equalities
 * are split into small groups, one goal each (a goal with all of them took
 * cvc4 10-14 s, at the timeout under load). */
/*@ requires \valid(s) && \valid(out) && \valid_read(d) && \valid_read(v);
    requires \separated(s, out, d, v);
    requires abs_state_ok(s);
    requires abs_decision_ok(d, s->wheel_max_pulses, s->nose_max_pulses, s->hold_periods,
                             s->nose_dead_periods, s->wheel_dead_periods);
    requires abs_fmea_mon_ok(d, s) && abs_jerk_mon_ok(d, s);
    requires v->pedal_bad <= s->pedal_fault_periods && v->pedal_dead <= 1 &&
             v->pedal_a_dead <= 1 && v->pedal_b_dead <= 1;
    assigns s->wheel_ring[d->head], s->nose_ring[d->head], s->head, s->last_wheel_pulses,
            s->wheel_mmps, s->nose_mmps, s->decel_mmps2,
            s->ref_mmps, s->since_wow, s->wow, s->spun_up, s->modulating, s->lock_flag,
            s->decel_flag, s->slip_flag, s->onset_dac, s->recovering, s->hold_left,
            s->reapply_target_dac, s->cmd_q8, s->situation, s->nose_quiet, s->nose_dead,
            s->wheel_bad, s->wheel_dead, s->nose_same, s->wow_bad, s->wow_dead, s->press_bad,
            s->press_dead, s->wheel_same, s->wheel_seen, s->wheel_drop, s->wheel_jerk, s->nose_jerk,
            s->pedal_bad, s->pedal_dead, s->pedal_a_dead, s->pedal_b_dead, s->nose_rolled,
            s->press_last_adc, s->press_freeze_dac, s->press_still, s->td_armed, *out;
    // abs_state_ok(s), part by part (one goal for all of it timed out; with
    // the FMEA monitors' stores, initialized on its own too)
    ensures s->initialized == 1;
    ensures abs_scaling_ok(s) && abs_rates_ok(s);
    ensures abs_ring_ok(s);
    ensures abs_speeds_ok(s) && abs_nose_ok(s);
    ensures abs_wheel_ok(s);
    ensures abs_fmea_ok(s);
    ensures abs_jerk_ok(s);
    ensures abs_pedal_state_ok(s);
    ensures s->head < ABS_RING_SIZE && s->last_wheel_pulses <= s->wheel_max_pulses &&
            s->cmd_q8 <= ABS_CMD_Q8_MAX && s->onset_dac <= ABS_DAC_MAX &&
            s->reapply_target_dac <= ABS_DAC_MAX && s->hold_left <= s->hold_periods;
    ensures s->wow <= 1 && s->spun_up <= 1 && s->td_armed <= 1 && s->decel_flag <= 1 &&
            s->slip_flag <= 1 && s->lock_flag <= 1 && s->recovering <= 1 && s->modulating <= 1 &&
            1 <= s->situation <= 10;
    ensures s->wheel_max_pulses == \old(s->wheel_max_pulses) &&
            s->nose_max_pulses == \old(s->nose_max_pulses) &&
            s->hold_periods == \old(s->hold_periods) &&
            s->reapply_q8 == \old(s->reapply_q8) && s->apply_q8 == \old(s->apply_q8) &&
            s->nose_dead_periods == \old(s->nose_dead_periods) &&
            s->wheel_dead_periods == \old(s->wheel_dead_periods) &&
            s->ref_fault_ramp_mmps == \old(s->ref_fault_ramp_mmps);
    ensures s->stuck_periods == \old(s->stuck_periods) &&
            s->wow_dead_periods == \old(s->wow_dead_periods) &&
            s->press_fault_periods == \old(s->press_fault_periods) &&
            s->press_tol_dac == \old(s->press_tol_dac) && s->press_scale_q12 == \old(s->press_scale_q12);
    ensures s->nose_same == \old(d->nose_same) && s->wheel_same == \old(d->wheel_same);
    ensures s->wow_bad == \old(d->wow_bad) && s->wow_dead == \old(d->wow_dead);
    ensures s->press_bad == \old(d->press_bad) && s->press_dead == \old(d->press_dead);
    ensures s->press_last_adc == \old(d->press_last_adc) &&
            s->press_freeze_dac == \old(d->press_freeze_dac) && s->press_still == \old(d->press_still);
    ensures s->nose_quiet == \old(d->nose_quiet) && s->nose_dead == \old(d->nose_dead) &&
            s->nose_rolled == \old(d->nose_rolled) && s->nose_drop_periods == \old(s->nose_drop_periods);
    ensures s->wheel_bad == \old(d->wheel_bad) && s->wheel_dead == \old(d->wheel_dead);
    ensures s->wheel_seen == \old(d->wheel_seen) && s->wheel_drop == \old(d->wheel_drop) &&
            s->wheel_drop_mmps == \old(s->wheel_drop_mmps);
    ensures s->wheel_jerk == \old(d->wheel_jerk) && s->nose_jerk == \old(d->nose_jerk) &&
            s->jerk_fault_periods == \old(s->jerk_fault_periods) &&
            s->wheel_jerk_pulses == \old(s->wheel_jerk_pulses) &&
            s->nose_jerk_pulses == \old(s->nose_jerk_pulses) && s->jerk_charge == \old(s->jerk_charge);
    ensures s->pedal_bad == \old(v->pedal_bad) && s->pedal_dead == \old(v->pedal_dead) &&
            s->pedal_a_dead == \old(v->pedal_a_dead) && s->pedal_b_dead == \old(v->pedal_b_dead) &&
            s->pedal_tol_adc == \old(s->pedal_tol_adc) &&
            s->pedal_fault_periods == \old(s->pedal_fault_periods);
    ensures s->nose_mmps == \old(d->nose_mmps) && s->wow == \old(d->wow) &&
            s->spun_up == \old(d->spun_up) && s->td_armed == \old(d->td_armed);
    ensures s->since_wow == \old(d->since_wow) && s->onset_dac == \old(d->onset_dac) &&
            s->recovering == \old(d->recovering);
    ensures s->wheel_mmps == \old(d->wheel_mmps) && s->decel_mmps2 == \old(d->decel_mmps2) &&
            s->ref_mmps == \old(d->ref_mmps);
    ensures s->modulating == \old(d->modulating) && s->lock_flag == \old(d->lock_flag) &&
            s->decel_flag == \old(d->decel_flag) && s->slip_flag == \old(d->slip_flag);
    ensures s->hold_left == \old(d->hold_left) &&
            s->reapply_target_dac == \old(d->reapply_target_dac);
    ensures s->cmd_q8 == \old(d->cmd_q8) && s->situation == \old(d->situation);
    ensures out->valve_dac == \old(d->cmd_q8) / 256;
    ensures out->situation == \old(d->situation);
    ensures out->faults == \old(d->faults);
    ensures out->antiskid_inop ==
              (\old(v->armed) == 0 || \old(v->wheel_valid) == 0 || \old(d->wheel_dead) == 1 ? 1 : 0);
*/
static void store_state(abs_state_t *s, abs_output_t *out, const abs_decision_t *d,
                        const abs_inputs_t *v)
{
    /* read both records whole before the first store: no aliasing argument */
    const abs_decision_t n = *d;
    const abs_inputs_t in = *v;
    /* the output frame first, then the state, then the invariant: the
     * state's goals then hold no store after the ones they read (with the
     * output stores last and the FMEA monitors' six fields, cvc4 and cvc5
     * timed out on them), and each output field is one goal of its own */
    out->valve_dac = (uint16_t)(n.cmd_q8 / 256u);
    out->situation = n.situation;
    out->faults = n.faults;
    out->antiskid_inop = (in.armed == 0u || in.wheel_valid == 0u || n.wheel_dead != 0u) ? 1u : 0u;
    store_counts(s, n.head, n.wheel_pulses, n.nose_pulses);
    s->head = n.head;
    /* a bad count arrives here as the last good one (validate_inputs) */
    s->last_wheel_pulses = n.wheel_pulses;
    s->wheel_mmps = n.wheel_mmps;
    s->nose_mmps = n.nose_mmps;
    s->decel_mmps2 = n.decel_mmps2;
    s->ref_mmps = n.ref_mmps;
    s->since_wow = n.since_wow;
    s->wow = n.wow;
    s->spun_up = n.spun_up;
    s->modulating = n.modulating;
    s->lock_flag = n.lock_flag;
    s->decel_flag = n.decel_flag;
    s->slip_flag = n.slip_flag;
    s->onset_dac = n.onset_dac;
    s->recovering = n.recovering;
    s->hold_left = n.hold_left;
    s->reapply_target_dac = n.reapply_target_dac;
    s->cmd_q8 = n.cmd_q8;
    s->situation = n.situation;
    s->nose_quiet = n.nose_quiet;
    s->nose_dead = n.nose_dead;
    s->wheel_bad = n.wheel_bad;
    s->wheel_dead = n.wheel_dead;
    s->nose_same = n.nose_same;
    s->wheel_same = n.wheel_same;
    s->wow_bad = n.wow_bad;
    s->wow_dead = n.wow_dead;
    s->press_bad = n.press_bad;
    s->press_dead = n.press_dead;
    s->wheel_seen = n.wheel_seen;
    s->wheel_drop = n.wheel_drop;
    s->wheel_jerk = n.wheel_jerk;
    s->nose_jerk = n.nose_jerk;
    s->pedal_bad = in.pedal_bad;
    s->pedal_dead = in.pedal_dead;
    s->pedal_a_dead = in.pedal_a_dead;
    s->pedal_b_dead = in.pedal_b_dead;
    s->nose_rolled = n.nose_rolled;
    s->press_last_adc = n.press_last_adc;
    s->press_freeze_dac = n.press_freeze_dac;
    s->press_still = n.press_still;
    s->td_armed = n.td_armed;
}

/* Every stage before store_state reads the state as it was at entry. */
void abs_step(abs_state_t *s, const abs_params_t *p, const abs_frame_t *in, abs_output_t *out)
{
    abs_inputs_t v;
    validate_inputs(in, s->wheel_max_pulses, s->nose_max_pulses, s->wow, s->last_wheel_pulses, &v);
    pedal_monitor(s, in, &v);
    /* the pedal facts at entry values, while only two calls stand between
     * them and Pre: the step's goals then need no frame argument for them */
    /*@ assert SR_21_entry_demand: v.demand_dac == \at(abs_demand_of(in, s), Pre); */
    /*@ assert SR_21_entry_channels:
          (v.pedal_a_dead == 1 <==> (\at(s->pedal_a_dead, Pre) == 1 ||
                                     \at(in->pedal_adc, Pre) < ABS_PEDAL_OPEN_ADC ||
                                     \at(in->pedal_adc, Pre) > ABS_ADC_MAX)) &&
          (v.pedal_b_dead == 1 <==> (\at(s->pedal_b_dead, Pre) == 1 ||
                                     \at(in->pedal_b_adc, Pre) < ABS_PEDAL_OPEN_ADC ||
                                     \at(in->pedal_b_adc, Pre) > ABS_ADC_MAX)); */
    abs_decision_t d;
    measure_speeds(s, v.wheel_pulses, v.nose_pulses, &d);
    pressure_monitor(s, in->brake_pressure_adc, &v, &d);
    wow_monitor(s, p, &v, &d);
    jerk_monitor(s, &v, &d);
    nose_monitor(s, &v, p->spinup_speed_mmps, p->low_speed_mmps, &d);
    estimate_reference(s, &v, &d);
    wheel_monitor(s, p, &v, &d);
    decide_mode(s, p, &v, &d);
    decide_recovery(s, &v, in->brake_pressure_adc, &d);
    decide_command(s, p, &v, &d);
    add_monitor_faults(&d, &v);
    store_state(s, out, &d, &v);
    /* SR-02 in the step's own terms first: the demand's definition
     * (abs_demand, nested cases) then meets the clamp in one equality */
    /*@ assert SR_02_step_demand: out->valve_dac <= v.demand_dac; */
}
