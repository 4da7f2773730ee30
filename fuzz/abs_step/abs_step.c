/*
 * abs_step.c -- libFuzzer harness of the anti-skid unit.
 *
 * Targets: abs_init, abs_step, abs_param_error_text, abs_params_default
 * (src/controller/abs_unit.c, abs_law.c, abs_params.c).
 *
 * Input: one parameter-selection byte (defaults; defaults on another I/O;
 * every field in its documented range; all in range but one arbitrary
 * field; anything), the parameters it asks for (decoded through one field
 * table, param_fields), then a sequence of 9-byte I/O frame records
 * (control byte with discretes, an injection selector and a repeat count;
 * pedal, wheel, nose and pressure counts), run for at most MAX_STEPS
 * periods. After every abs_step the oracle below checks, from the frame and
 * the previous output only (not from the unit's internal flags), the safety
 * requirements the controller headers state; a violation aborts.
 *
 * SR IDs checked at run time (IDs as in src/controller/abs_law.h, abs_unit.c):
 *  SR-01  pedal 0 (or an invalid pedal) => valve 0
 *  SR-02  valve <= pilot demand round(pedal*4095/1023) <= 4095
 *  SR-03  no weight on wheels (last valid discrete) => situation 1E, valve 0
 *  SR-04/05  situations 2E, 3E => valve 0
 *  SR-06  situations 4E-7E => valve strictly lower than before (or 0 at 0)
 *  SR-08  9E: min(prev, demand) <= valve <= demand, rise <= one re-apply step;
 *         8E: valve = min(prev, demand) (hold)
 *  SR-09  situation in 1..10
 *  SR-10  fault bits set exactly for out-of-range inputs (discrete > 1,
 *         pulse counts above the derived maxima, pressure ADC >= 1023) and
 *         the latched failures; antiskid_inop exactly when disarmed or wheel
 *         count bad
 *  SR-11  abs_init accepts only parameters inside the ranges of the rows of
 *         abs_param_table.h (and refuses with a code 1..10 and a text otherwise),
 *         and refuses (ABS_PARAM_QUANT) exactly the quantizations too coarse
 *         for the detectors, recomputed here in doubles
 *  SR-13  disarmed or wheel sensor bad => 1E, 2E or 10E, and 10E passes the
 *         demand through unmodulated
 *  SR-14, SR-15, SR-17..SR-20  declared failures latched, and declared only
 *         with their count; SR-20's jump monitors equal to their rule,
 *         recomputed from the frames' counts
 *  SR-21  the pedal channels' latches, disagreement count and declaration
 *         equal to their rule; the command never above a usable channel's
 *         demand; PEDAL exactly when a channel is latched or declared
 * plus the state ranges of abs_unit.h (speeds 0..ABS_SPEED_MAX, command
 * <= 4095*256, ring head < ABS_RING_SIZE, flags 0/1).
 */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "abs_unit.h"
#include "../common/fuzz_attr.h"
#include "../common/fuzz_bytes.h"
#include "../common/fuzz_io.h"

/* Periods per input; frames beyond them are ignored. The cost of an input
 * is its number of periods (each runs abs_step and the oracle), and at 512
 * the harness managed about 50k exec/s without sanitizers against 100k
 * wanted. 128 periods are 64 ms to 1.28 s of braking: enough to fill the
 * largest speed window twice (2 x 32), to run out an 8E hold of up to 128
 * periods, and for several skid cycles; only longer timers (spin-up
 * timeouts, holds above 128 periods) need more and are reached by inputs
 * that choose a longer period_us. -DMAX_STEPS=N overrides it for
 * experiments. */
#ifndef MAX_STEPS
#define MAX_STEPS 128u
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void fail(const char *what, unsigned step)
{
    fprintf(stderr, "abs_step oracle violated at step %u: %s\n", step, what);
    abort();
}

/* The parameter rows of src/controller/abs_param_table.h, interpreted at
 * run time (kind, static range, related field): the draws below, and the
 * oracle of SR-11, which evaluates the rows independently of abs_init's
 * compile-time expansion of them. */
enum row_kind { K_RANGE, K_MAX, K_MIN, K_LE, K_GE, K_LT, K_LE4 };

typedef struct param_field {
    const char *name;
    size_t off;
    size_t size;     /* 2 or 4 bytes */
    uint32_t lo, hi; /* static range */
    enum row_kind kind;
    const char *other; /* the related field's name ("NONE" without one) */
} param_field_t;

#define FIELD(f, t, k, lo, hi, o) \
    {#f, offsetof(abs_params_t, f), sizeof(t), (uint32_t)(lo), (uint32_t)(hi), K_##k, #o},
#define IO_ROW(g, f, t, k, lo, hi, o) FIELD(io.f, t, k, lo, hi, io.o)
#define PARAM_ROW(g, f, t, k, lo, hi, o, ...) FIELD(f, t, k, lo, hi, o)
/* Decoding order (the corpus depends on it): the table's, I/O first. */
static const param_field_t param_fields[] = {ABS_IO_TABLE(IO_ROW) ABS_PARAM_TABLE(PARAM_ROW)};
#undef FIELD
#undef IO_ROW
#undef PARAM_ROW
#define PARAM_FIELDS (sizeof param_fields / sizeof param_fields[0])
#define IO_COUNT(...) +1u
#define IO_FIELDS ((size_t)(0u ABS_IO_TABLE(IO_COUNT)))

static uint32_t field_get(const abs_params_t *p, size_t k)
{
    const unsigned char *raw = (const unsigned char *)p + param_fields[k].off;
    if (param_fields[k].size == sizeof(uint16_t)) {
        uint16_t v;
        memcpy(&v, raw, sizeof v);
        return v;
    }
    uint32_t v;
    memcpy(&v, raw, sizeof v);
    return v;
}

static void field_set(abs_params_t *p, size_t k, uint32_t v)
{
    unsigned char *raw = (unsigned char *)p + param_fields[k].off;
    if (param_fields[k].size == sizeof(uint16_t)) {
        const uint16_t v16 = (uint16_t)v;
        memcpy(raw, &v16, sizeof v16);
    } else {
        memcpy(raw, &v, sizeof v);
    }
}

/* Index of the row's related field, or PARAM_FIELDS. */
static size_t other_of(size_t k)
{
    for (size_t i = 0; i < PARAM_FIELDS; i++) {
        if (strcmp(param_fields[i].name, param_fields[k].other) == 0) {
            return i;
        }
    }
    return PARAM_FIELDS;
}

/* The row's accepted interval given the current value of its related field
 * (empty when lo > hi). */
static void row_bounds(const abs_params_t *p, size_t k, uint64_t *lo, uint64_t *hi)
{
    const param_field_t *d = &param_fields[k];
    const size_t o = other_of(k);
    const uint64_t ov = o < PARAM_FIELDS ? field_get(p, o) : 0u;
    *lo = d->lo;
    *hi = d->hi;
    switch (d->kind) {
    case K_MAX: *lo = 0u; break;
    case K_MIN: *hi = d->size == sizeof(uint16_t) ? 0xFFFFu : 0xFFFFFFFFu; break;
    case K_LE: *hi = ov; break;
    case K_GE: *lo = ov; break;
    case K_LT: /* no value below 0: empty */
        *lo = ov == 0u ? 1u : 0u;
        *hi = ov == 0u ? 0u : ov - 1u;
        break;
    case K_LE4: *hi = 4u * ov; break;
    default: break;
    }
}

/* Fields first..last-1 from the input: inside their static range, then (a
 * second pass, in table order, for the relations, which may name a later
 * field) clamped into what their relation admits; or raw: any value. */
static void draw_fields(fuzz_bytes_t *b, abs_params_t *p, size_t first, size_t last, int raw)
{
    for (size_t k = first; k < last; k++) {
        const param_field_t *d = &param_fields[k];
        field_set(p, k, raw ? (d->size == sizeof(uint16_t) ? fb_u16(b) : fb_u32(b))
                            : fb_range_u32(b, d->lo, d->hi));
    }
    for (size_t k = first; k < last && !raw; k++) {
        uint64_t lo, hi;
        row_bounds(p, k, &lo, &hi);
        const uint64_t v = field_get(p, k);
        if (lo <= hi && (v < lo || v > hi)) {
            field_set(p, k, (uint32_t)(v < lo ? lo : hi));
        }
    }
}

/* One field (chosen by the input) gets an arbitrary value, the rest stay. */
static void break_one_field(fuzz_bytes_t *b, abs_params_t *p)
{
    const size_t k = fb_u8(b) % PARAM_FIELDS;
    field_set(p, k, param_fields[k].size == sizeof(uint16_t) ? fb_u16(b) : fb_u32(b));
}

/* SR-11: every row of the table holds. */
FUZZ_ORACLE static int documented_ranges_hold(const abs_params_t *p)
{
    for (size_t k = 0; k < PARAM_FIELDS; k++) {
        uint64_t lo, hi;
        row_bounds(p, k, &lo, &hi);
        const uint64_t v = field_get(p, k);
        if (v < lo || v > hi) {
            return 0;
        }
    }
    return 1;
}

/* SR-11 quantization, recomputed in doubles from the I/O geometry (not from
 * abs_init's integer constants): the margin (smallest relative slack, < 0
 * when a relation is broken) of decel_enter >= 4 steps, the 4E band > 2
 * steps, the lock and spin-up speeds >= 4 speed counts, the window <= 40 ms. */
FUZZ_ORACLE static double quant_margin(const abs_params_t *p)
{
    const double two_pi = 6.283185307179586;
    const double t_s = p->io.period_us * 1e-6;
    const double n = p->window_periods;
    const double wlsb = two_pi * p->io.wheel_radius_mm / (p->io.wheel_pulses_per_rev * n * t_s);
    const double nlsb = two_pi * p->io.nose_radius_mm / (p->io.nose_pulses_per_rev * n * t_s);
    const double step = wlsb / (n * t_s); /* mm/s^2 per pulse difference */
    const double lock_mmps = p->lock_enter_ratio_q10 / 1024.0 * p->lock_min_speed_mmps;
    const double m[] = {
        (p->decel_enter_mmps2 - 4.0 * step) / p->decel_enter_mmps2,
        ((double)p->decel_enter_mmps2 - p->decel_exit_mmps2 - 2.0 * step) /
            ((double)p->decel_enter_mmps2 - p->decel_exit_mmps2),
        (lock_mmps - 4.0 * wlsb) / lock_mmps, (lock_mmps - 4.0 * nlsb) / lock_mmps,
        (p->spinup_speed_mmps - 4.0 * wlsb) / p->spinup_speed_mmps,
        (40000.0 - n * p->io.period_us) / 40000.0,
    };
    double least = m[0];
    for (size_t i = 1; i < sizeof m / sizeof m[0]; i++) {
        least = m[i] < least ? m[i] : least;
    }
    return least;
}

FUZZ_ORACLE static void check_state(const abs_state_t *s, unsigned step)
{
    if (s->wheel_mmps < 0 || s->wheel_mmps > ABS_SPEED_MAX || s->nose_mmps < 0 ||
        s->nose_mmps > ABS_SPEED_MAX || s->ref_mmps < 0 || s->ref_mmps > ABS_SPEED_MAX) {
        fail("speed estimate outside 0..ABS_SPEED_MAX", step);
    }
    if (s->cmd_q8 > ABS_CMD_Q8_MAX) {
        fail("command above 4095*256", step);
    }
    if (s->head >= ABS_RING_SIZE) {
        fail("ring head out of range", step);
    }
    if (s->wow > 1u || s->spun_up > 1u || s->decel_flag > 1u || s->slip_flag > 1u ||
        s->lock_flag > 1u || s->recovering > 1u || s->wheel_seen > 1u || s->wheel_drop > 1u ||
        s->td_armed > 1u) {
        fail("flag not 0/1", step);
    }
    if (s->wheel_seen == 1u && s->wow == 0u) {
        fail("SR-15 wheel seen spun up while airborne", step);
    }
}

FUZZ_ORACLE static void check_init(int rc, const abs_params_t *p, const abs_state_t *s)
{
    const int doc_ok = documented_ranges_hold(p);
    if (rc < ABS_PARAM_OK || rc >= ABS_PARAM_COUNT) {
        fail("SR-11 abs_init returned an unknown code", 0u);
    }
    if (abs_param_error_text(rc) == NULL) {
        fail("SR-11 abs_init code without a text", 0u);
    }
    if (rc == ABS_PARAM_OK && (!doc_ok || s->initialized != 1u)) {
        fail("SR-11 abs_init accepted parameters outside the documented ranges", 0u);
    }
    /* the integer constants round: within 1 % of a bound either verdict is right */
    if (rc != ABS_PARAM_OK && doc_ok && rc != ABS_PARAM_SCALING &&
        !(rc == ABS_PARAM_QUANT && quant_margin(p) < 0.01)) {
        fail("SR-11 abs_init refused documented-valid parameters (not a scaling limit)", 0u);
    }
    if (rc == ABS_PARAM_OK && quant_margin(p) < -0.01) {
        fail("SR-11 abs_init accepted a quantization too coarse for the detectors", 0u);
    }
    if (rc == ABS_PARAM_OK) {
        check_state(s, 0u);
    }
}

typedef struct oracle_ctx {
    uint8_t last_wow;   /* last valid weight-on-wheels discrete */
    uint16_t prev_dac;  /* valve command of the previous period */
    uint8_t nose_dead;  /* the unit had declared the nose sensor failed (SR-14, SR-18) */
    uint8_t wheel_dead; /* ... the wheel sensor (SR-15, SR-18) */
    uint8_t wow_dead;   /* ... the WOW discrete (SR-19) */
    uint8_t press_dead; /* ... the pressure loop (SR-17) */
    /* SR-20: the counts the ring holds for the last two periods, the last
     * valid wheel count, and the monitor levels by their rule */
    uint16_t wheel_c1, wheel_c2, nose_c1, nose_c2, last_wheel;
    uint16_t wheel_lvl, nose_lvl;
    /* SR-21: the pedal channels' latches and the disagreement count by their rule */
    uint8_t ped_a_dead, ped_b_dead, ped_dead;
    uint16_t ped_bad;
    /* SR-26: the touchdown latches of the last period (0 after abs_init) */
    uint8_t td_armed, spun_up;
    uint16_t since_wow;
} oracle_ctx_t;

/* SR-21: a pedal channel inside its live-zero range */
static int pedal_in_range(uint16_t c)
{
    return c >= ABS_PEDAL_OPEN_ADC && c <= ABS_ADC_MAX;
}

/* SR-02: the demand of one pedal count, DAC counts (live zero) */
static uint32_t pedal_demand(uint16_t c)
{
    return c <= ABS_PEDAL_ZERO_ADC ? 0u : ((uint32_t)c - ABS_PEDAL_ZERO_ADC) * ABS_PEDAL_DAC_PER_COUNT;
}

/* SR-20: a valid count's second difference beyond the bound */
static int count_jumps(int valid, int c, int c1, int c2, int bound)
{
    const int j = c - 2 * c1 + c2;
    return valid && (j > bound || j < -bound);
}

/* SR-20: the leaky level: charge per jump (saturating), drain one */
static uint16_t leak_level(int jump, uint16_t level, uint16_t charge, uint16_t limit)
{
    if (jump) {
        return (uint16_t)((uint32_t)level + charge < limit ? level + charge : limit);
    }
    return (uint16_t)(level > 0u ? level - 1u : 0u);
}

FUZZ_ORACLE static void check_step(oracle_ctx_t *o, const abs_state_t *s, const abs_frame_t *f,
                       const abs_output_t *out, unsigned step)
{
    /* SR-21: channels latched out of use, the lower usable one demands */
    const int a_ok = !o->ped_a_dead && pedal_in_range(f->pedal_adc);
    const int b_ok = !o->ped_b_dead && pedal_in_range(f->pedal_b_adc);
    const uint16_t lower = f->pedal_adc < f->pedal_b_adc ? f->pedal_adc : f->pedal_b_adc;
    const uint16_t count = (a_ok && b_ok) ? lower : (a_ok ? f->pedal_adc : (b_ok ? f->pedal_b_adc : 0u));
    const uint32_t demand = pedal_demand(count);
    const int apart = a_ok && b_ok &&
                      ((uint32_t)f->pedal_adc > (uint32_t)f->pedal_b_adc + s->pedal_tol_adc ||
                       (uint32_t)f->pedal_b_adc > (uint32_t)f->pedal_adc + s->pedal_tol_adc);
    o->ped_bad = apart ? (uint16_t)(o->ped_bad < s->pedal_fault_periods ? o->ped_bad + 1u : o->ped_bad) : 0u;
    o->ped_dead = (uint8_t)(o->ped_dead || o->ped_bad == s->pedal_fault_periods);
    o->ped_a_dead = (uint8_t)!a_ok;
    o->ped_b_dead = (uint8_t)!b_ok;
    if (s->pedal_a_dead != o->ped_a_dead || s->pedal_b_dead != o->ped_b_dead ||
        s->pedal_bad != o->ped_bad || s->pedal_dead != o->ped_dead) {
        fail("SR-21 pedal monitor state differs from its rule", step);
    }
    const int wow_ok = f->weight_on_wheels <= 1u;
    const int sw_ok = f->abs_switch <= 1u;
    /* SR-19: a declared WOW failure takes the gear as on the ground */
    const uint8_t wow = s->wow_dead != 0u ? 1u : (wow_ok ? f->weight_on_wheels : o->last_wow);
    const int armed = sw_ok && f->abs_switch == 1u;
    const int wheel_ok = f->wheel_pulses <= s->wheel_max_pulses;
    const int nose_ok = f->nose_pulses <= s->nose_max_pulses;
    const int press_ok = f->brake_pressure_adc < ABS_ADC_MAX;
    const uint8_t sit = out->situation;
    const uint16_t v = out->valve_dac;

    if (sit < 1u || sit > 10u) {
        fail("SR-09 situation outside 1..10", step);
    }
    if (demand > ABS_DAC_MAX || v > demand) {
        fail("SR-02 valve command above pilot demand", step);
    }
    if (demand == 0u && v != 0u) {
        fail("SR-01 valve command without pedal", step);
    }
    if ((a_ok && v > pedal_demand(f->pedal_adc)) || (b_ok && v > pedal_demand(f->pedal_b_adc))) {
        fail("SR-21 valve command above a usable pedal channel", step);
    }
    if (wow == 0u && (sit != 1u || v != 0u)) {
        fail("SR-03 airborne but not 1E with full release", step);
    }
    if (wow != 0u && sit == 1u) {
        fail("SR-03 1E while the main gear is on the ground", step);
    }
    if ((sit == 2u || sit == 3u) && v != 0u) {
        fail("SR-04/SR-05 2E/3E without full release", step);
    }
    if (sit >= 4u && sit <= 7u && !((o->prev_dac == 0u && v == 0u) || v < o->prev_dac)) {
        fail("SR-06 release situation did not lower the command", step);
    }
    const uint16_t held = (uint16_t)(o->prev_dac < demand ? o->prev_dac : demand);
    if (sit == 8u && v != held) {
        fail("SR-08 8E hold changed the command", step);
    }
    if (sit == 9u && (v < held || ((uint32_t)(v - o->prev_dac) * 256u > s->reapply_q8 + 255u &&
                                   v > o->prev_dac))) {
        fail("SR-08 9E re-apply outside [hold, hold + one re-apply step]", step);
    }
    if ((!armed || !wheel_ok) && !(sit == 1u || sit == 2u || sit == 10u)) {
        fail("SR-13 disarmed or wheel sensor bad but modulating", step);
    }
    if ((!armed || !wheel_ok) && sit == 10u && v != demand) {
        fail("SR-13 pass-through not equal to the demand", step);
    }
    const uint8_t want = (uint8_t)(((wow_ok && sw_ok) ? 0u : ABS_FAULT_INPUT_RANGE) |
                                   ((o->ped_a_dead || o->ped_b_dead || o->ped_dead) ? ABS_FAULT_PEDAL : 0u) |
                                   ((wheel_ok && s->wheel_dead == 0u) ? 0u : ABS_FAULT_WHEEL_SENSOR) |
                                   ((nose_ok && s->nose_dead == 0u) ? 0u : ABS_FAULT_NOSE_SENSOR) |
                                   (press_ok ? 0u : ABS_FAULT_PRESSURE_SENSOR) |
                                   (s->wow_dead == 0u ? 0u : ABS_FAULT_WOW) |
                                   (s->press_dead == 0u ? 0u : ABS_FAULT_BRAKE_PRESSURE));
    if (out->faults != want) {
        fail("SR-10 fault bits differ from the out-of-range inputs and declared failures", step);
    }
    if (out->antiskid_inop != ((!armed || !wheel_ok || s->wheel_dead != 0u) ? 1u : 0u)) {
        fail("SR-10 antiskid_inop differs from disarmed/wheel fault", step);
    }
    if (o->nose_dead == 1u && s->nose_dead != 1u) {
        fail("SR-14 nose-sensor failure not latched", step);
    }
    o->wheel_lvl = leak_level(count_jumps(wheel_ok, f->wheel_pulses, o->wheel_c1, o->wheel_c2,
                                          s->wheel_jerk_pulses),
                              o->wheel_lvl, s->jerk_charge, s->jerk_fault_periods);
    o->nose_lvl = leak_level(count_jumps(nose_ok, f->nose_pulses, o->nose_c1, o->nose_c2,
                                         s->nose_jerk_pulses),
                             o->nose_lvl, s->jerk_charge, s->jerk_fault_periods);
    if (s->wheel_jerk != o->wheel_lvl || s->nose_jerk != o->nose_lvl) {
        fail("SR-20 jump monitor level differs from its rule", step);
    }
    if (o->nose_dead == 0u && s->nose_dead == 1u && nose_ok &&
        !(f->nose_pulses == 0u && s->nose_quiet == s->nose_dead_periods) &&
        !(f->nose_pulses == 0u && s->nose_rolled == 1u && s->nose_quiet >= s->nose_drop_periods) &&
        !(f->nose_pulses != 0u && s->nose_same == s->stuck_periods) &&
        s->nose_jerk != s->jerk_fault_periods) {
        fail("SR-14/SR-18/SR-20 nose sensor declared failed without silence, a stuck count or jumps", step);
    }
    /* the converse: each cause declares (SR-10's over-range latched as SR-14's) */
    if (s->nose_dead != 1u &&
        (!nose_ok || s->nose_quiet == s->nose_dead_periods ||
         (s->nose_rolled == 1u && s->nose_quiet >= s->nose_drop_periods))) {
        fail("SR-10/SR-14 over-range count or silence without the nose declaration", step);
    }
    if (f->weight_on_wheels == 0u && s->wow_dead == 0u && s->nose_rolled != 0u) {
        fail("SR-14 nose_rolled kept in the air", step);
    }
    if ((s->nose_jerk == s->jerk_fault_periods && s->nose_dead != 1u) ||
        (s->wheel_jerk == s->jerk_fault_periods && s->wheel_dead != 1u)) {
        fail("SR-20 full jump monitor without the declaration", step);
    }
    if ((o->wheel_dead == 1u && s->wheel_dead != 1u) || (o->wow_dead == 1u && s->wow_dead != 1u) ||
        (o->press_dead == 1u && s->press_dead != 1u)) {
        fail("SR-15/SR-17/SR-19 declared failure not latched", step);
    }
    if (o->wheel_dead == 0u && s->wheel_dead == 1u && wheel_ok && s->wheel_bad != s->wheel_dead_periods &&
        s->wheel_same != s->stuck_periods && s->wheel_jerk != s->jerk_fault_periods) {
        fail("SR-15/SR-18/SR-20 wheel sensor declared failed without its count", step);
    }
    if (!wheel_ok && s->wheel_dead != 1u) {
        fail("SR-10 out-of-range wheel count not latched", step);
    }
    /* SR-26: a ground reading no wheel confirmed within the spin-up time */
    const int unconfirmed = o->td_armed == 1u && o->since_wow >= s->spinup_periods;
    if ((o->wow_dead == 0u && s->wow_dead == 1u && s->wow_bad != s->wow_dead_periods && !unconfirmed) ||
        (o->press_dead == 0u && s->press_dead == 1u && s->press_bad != s->press_fault_periods &&
         s->press_still != s->press_fault_periods)) {
        fail("SR-17/SR-19/SR-26 declared without its cause", step);
    }
    if (unconfirmed && s->wow_dead != 1u) {
        fail("SR-26 unconfirmed ground reading not declared", step);
    }
    if (s->wow == 0u && s->td_armed != 1u) {
        fail("SR-26 touchdown protection not armed in the air", step);
    }
    if (s->wow == 1u && o->td_armed == 0u && s->td_armed != 0u) {
        fail("SR-26 armed on the ground", step);
    }
    if (s->wow == 1u && o->spun_up == 0u && s->spun_up == 1u && s->wheel_dead == 0u && s->td_armed != 0u) {
        fail("SR-26 spin-up while armed (the timeout, or a wheel that did not roll)", step);
    }
    if (f->nose_pulses != 0u && s->nose_quiet != 0u) {
        fail("SR-14 a nose pulse did not restart the silence count", step);
    }
    check_state(s, step);
    o->nose_dead = s->nose_dead;
    o->wheel_dead = s->wheel_dead;
    o->wow_dead = s->wow_dead;
    o->press_dead = s->press_dead;
    /* the ring holds the validated counts: the last good wheel count, 0 for a bad nose count */
    o->last_wheel = wheel_ok ? f->wheel_pulses : o->last_wheel;
    o->wheel_c2 = o->wheel_c1;
    o->wheel_c1 = o->last_wheel;
    o->nose_c2 = o->nose_c1;
    o->nose_c1 = nose_ok ? f->nose_pulses : 0u;
    o->last_wow = wow;
    o->prev_dac = v;
    o->td_armed = s->td_armed;
    o->spun_up = s->spun_up;
    o->since_wow = s->since_wow;
}

/* Decode one 9-byte frame record; returns its repeat count. */
static unsigned next_frame(fuzz_bytes_t *b, const abs_state_t *s, abs_frame_t *f)
{
    static const unsigned repeats[8] = {1u, 1u, 2u, 3u, 5u, 8u, 16u, 64u};
    const uint8_t ctl = fb_u8(b);
    const unsigned inject = (ctl >> 2) & 7u;
    const uint16_t pedal = fb_u16(b);
    const uint16_t wheel = fb_u16(b);
    const uint16_t nose = fb_u16(b);
    const uint16_t press = fb_u16(b);
    f->weight_on_wheels = (uint8_t)(ctl & 1u);
    f->abs_switch = (uint8_t)((ctl >> 1) & 1u);
    /* both transducers agree inside their live-zero range unless injected */
    f->pedal_adc = (uint16_t)(ABS_PEDAL_OPEN_ADC + pedal % (ABS_ADC_MAX + 1u - ABS_PEDAL_OPEN_ADC));
    f->pedal_b_adc = f->pedal_adc;
    f->wheel_pulses = (uint16_t)(wheel % (s->wheel_max_pulses + 1u));
    f->nose_pulses = (uint16_t)(nose % (s->nose_max_pulses + 1u));
    f->brake_pressure_adc = (uint16_t)(press % (ABS_ADC_MAX + 1u));
    switch (inject) {
    case 1u: f->pedal_adc = pedal; break; /* anything, open (< 102) or past full scale */
    case 2u: f->weight_on_wheels = (uint8_t)(2u + (pedal >> 8) % 254u); break;
    case 3u: f->abs_switch = (uint8_t)(2u + (pedal >> 8) % 254u); break;
    case 4u: f->wheel_pulses = wheel; break;
    case 5u: f->nose_pulses = nose; break;
    case 6u:
        f->pedal_adc = pedal;
        f->wheel_pulses = wheel;
        f->nose_pulses = nose;
        f->brake_pressure_adc = press;
        break;
    case 7u: f->pedal_b_adc = (uint16_t)(press % (ABS_ADC_MAX + 1u)); break; /* B on its own */
    default: break;
    }
    return repeats[ctl >> 5];
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_bytes_t b;
    fb_init(&b, data, size);
    static abs_params_t p;
    static abs_state_t s;
    abs_io_config_t io;
    const uint8_t mode = fb_u8(&b);
    fuzz_default_io(&io);
    abs_params_default(&p, &io);
    switch (mode & 3u) {
    case 0u: break;                                       /* the default unit */
    case 1u: draw_fields(&b, &p, 0u, IO_FIELDS, 0); break; /* defaults on another I/O */
    case 2u: draw_fields(&b, &p, 0u, PARAM_FIELDS, 0); break; /* all inside their ranges */
    default:
        if ((mode & 8u) != 0u) {
            draw_fields(&b, &p, 0u, PARAM_FIELDS, 0);
            break_one_field(&b, &p);                      /* in range but one field */
        } else {                                          /* anything: mostly refused */
            draw_fields(&b, &p, 0u, IO_FIELDS, (mode & 4u) != 0u);
            draw_fields(&b, &p, IO_FIELDS, PARAM_FIELDS, 1);
        }
        break;
    }
    const int rc = abs_init(&s, &p);
    check_init(rc, &p, &s);
    if (rc != ABS_PARAM_OK) {
        return 0;
    }
    oracle_ctx_t o;
    memset(&o, 0, sizeof o);
    unsigned step = 0u;
    while (fb_left(&b) > 0u && step < MAX_STEPS) {
        abs_frame_t f;
        unsigned n = next_frame(&b, &s, &f);
        for (unsigned k = 0u; k < n && step < MAX_STEPS; k++, step++) {
            abs_output_t out;
            abs_step(&s, &p, &f, &out);
            check_step(&o, &s, &f, &out, step + 1u);
        }
    }
    return 0;
}
