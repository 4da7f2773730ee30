/* test_abs_exec.c -- the unit's executive (SR-23..SR-25): frame timing,
 * parameter memory and output wrap-around around abs_step. Each rule is
 * tested on both sides of its threshold, and against the bare core where
 * the failure it stops is visible there, so that an executive that passed
 * a late frame through, missed a field, or declared one period early or
 * late fails here. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "abs_exec.h"
#include "abs_rig.h"
#include "param_fault.h"

/* A rig and its executive; readback_ok: the aircraft reads back what the
 * unit drove (a healthy wrap-around). */
typedef struct exec_rig {
    rig_t r;
    abs_params_t shadow; /* the second copy of r.p (SR-24) */
    abs_exec_t e;
    abs_exec_in_t x;
} exec_rig_t;

static void exec_rig_init(exec_rig_t *k)
{
    rig_init(&k->r);
    k->shadow = k->r.p;
    abs_exec_init(&k->e);
    k->x.elapsed_us = 2000u;
    k->x.inop_readback = 0u;
    k->x.faults_readback = 0u;
}

/* The frame of one period at the given speeds, as rig_step_pedals builds it. */
static abs_frame_t frame_at(rig_t *r, double wheel_mps, double nose_mps, uint16_t pedal)
{
    abs_frame_t f;
    f.wheel_pulses = rig_pulses(wheel_mps, 0.56, 4096u, &r->wheel_frac);
    f.nose_pulses = rig_pulses(nose_mps, 0.34, 4096u, &r->nose_frac);
    f.pedal_adc = pedal;
    f.pedal_b_adc = pedal;
    f.brake_pressure_adc = ideal_press_adc(r->out.valve_dac);
    f.weight_on_wheels = 1u;
    f.abs_switch = 1u;
    return f;
}

/* One period through the executive, the wrap-around reading back the last
 * output unless the test set x itself (healthy = 1). */
static const abs_output_t *exec_frame(exec_rig_t *k, abs_frame_t f, int healthy)
{
    if (healthy) {
        k->x.inop_readback = k->r.out.antiskid_inop;
        k->x.faults_readback = k->r.out.faults;
    }
    k->r.out = abs_exec_step(&k->e, &k->r.s, &k->r.p, &k->shadow, &f, &k->x);
    return &k->r.out;
}

/* Rolled out through the executive: on the ground at 60 m/s, full command. */
static void exec_rollout(exec_rig_t *k)
{
    exec_rig_init(k);
    rig_rollout(&k->r, 60.0);
    /* the executive starts here with the rolled-out core */
    abs_exec_init(&k->e);
    for (int i = 0; i < 20; i++) {
        exec_frame(k, frame_at(&k->r, 58.2, 60.0, 1023u), 1);
    }
    assert_int_equal(k->r.out.situation, ABS_SIT_INCREASE);
    assert_int_equal(k->r.out.valve_dac, 4095u);
    assert_int_equal(k->r.out.faults, 0u);
}

/* SR-23: "a frame that does not cover one control period is not given to
 * the control law". A missed period puts two periods' pulses in one frame:
 * the bare core reads it as a speed jump and, when it leaves the window, a
 * deceleration far above decel_enter, a spurious skid release. The
 * executive holds the last output instead and leaves the core's state as
 * it was. */
static void test_SR_23_late_frame_held(void **state)
{
    (void)state;
    exec_rig_t k;
    exec_rollout(&k);
    rig_t bare = k.r;

    abs_frame_t f = frame_at(&k.r, 58.2, 60.0, 1023u);
    abs_frame_t twice = f;
    twice.wheel_pulses = (uint16_t)(2u * f.wheel_pulses);
    twice.nose_pulses = (uint16_t)(2u * f.nose_pulses);
    const uint16_t head = k.r.s.head;
    const uint32_t cmd = k.r.s.cmd_q8;
    k.x.elapsed_us = 4000u;
    const abs_output_t *o = exec_frame(&k, twice, 1);
    assert_int_equal(o->valve_dac, 4095u);
    assert_int_equal(o->situation, ABS_SIT_INCREASE);
    assert_int_equal(o->faults, 0u);
    assert_int_equal(k.r.s.head, head);
    assert_int_equal(k.r.s.cmd_q8, cmd);
    assert_int_equal(k.e.late_level, ABS_LATE_CHARGE);
    k.x.elapsed_us = 2000u;
    int released = 0;
    for (int i = 0; i < 40; i++) {
        o = exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
        released |= o->valve_dac < 4095u;
    }
    assert_false(released);
    assert_int_equal(k.e.late_level, 0u);
    assert_int_equal(k.e.timing_dead, 0u);

    /* the same frame given to the core: the skid release the rule stops */
    bare.wheel_frac = 0.0;
    bare.nose_frac = 0.0;
    abs_step(&bare.s, &bare.p, &twice, &bare.out);
    int bare_released = 0;
    for (int i = 0; i < 40; i++) {
        rig_step(&bare, 58.2, 60.0, 1023u, 1u, 1u);
        bare_released |= bare.out.valve_dac < 4095u;
    }
    assert_true(bare_released);
}

/* SR-23: the timing test's bounds: 3/2 and 1/2 of the period are on time,
 * one us beyond either is not. */
static void test_SR_23_timing_bounds(void **state)
{
    (void)state;
    const uint16_t on_time[] = {1000u, 2000u, 3000u};
    const uint16_t off_time[] = {999u, 3001u, 0u, 65535u};
    for (size_t i = 0; i < sizeof on_time / sizeof on_time[0]; i++) {
        exec_rig_t k;
        exec_rollout(&k);
        k.x.elapsed_us = on_time[i];
        const uint16_t head = k.r.s.head;
        exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
        assert_int_equal(k.e.late_level, 0u);
        assert_int_not_equal(k.r.s.head, head);
    }
    for (size_t i = 0; i < sizeof off_time / sizeof off_time[0]; i++) {
        exec_rig_t k;
        exec_rollout(&k);
        k.x.elapsed_us = off_time[i];
        const uint16_t head = k.r.s.head;
        exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
        assert_int_equal(k.e.late_level, ABS_LATE_CHARGE);
        assert_int_equal(k.r.s.head, head);
    }
}

/* SR-23, SR-02: a held output never exceeds the demand of the frame: the
 * pilot who releases the pedal during a late frame is obeyed at once. */
static void test_SR_23_held_output_follows_release(void **state)
{
    (void)state;
    exec_rig_t k;
    exec_rollout(&k);
    k.x.elapsed_us = 4000u;
    const abs_output_t *o = exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 614u), 1);
    assert_int_equal(o->valve_dac, (614u - ABS_PEDAL_ZERO_ADC) * ABS_PEDAL_DAC_PER_COUNT);
    o = exec_frame(&k, frame_at(&k.r, 58.2, 60.0, ABS_PEDAL_ZERO_ADC), 1);
    assert_int_equal(o->valve_dac, 0u);
}

/* SR-23: "a unit that keeps missing its period is declared failed and
 * hands the brakes to the crew". Every other frame late: declared at the
 * level of ABS_LATE_FAULT_LEVEL, not one frame before; then the pedal
 * passes through with INOP and UNIT, and on-time frames do not bring the
 * core back (latched). */
static void test_SR_23_repeated_late_frames_declared(void **state)
{
    (void)state;
    exec_rig_t k;
    exec_rollout(&k);
    int frames = 0;
    uint32_t level = 0u;
    while (k.e.timing_dead == 0u && frames < 200) {
        const int late = (frames % 2) == 0;
        k.x.elapsed_us = late ? 4000u : 2000u;
        exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
        level = late ? ((level + ABS_LATE_CHARGE < ABS_LATE_FAULT_LEVEL) ? level + ABS_LATE_CHARGE
                                                                        : ABS_LATE_FAULT_LEVEL)
                     : (level > 0u ? level - 1u : 0u);
        assert_int_equal(k.e.late_level, level);
        assert_int_equal(k.e.timing_dead, level == ABS_LATE_FAULT_LEVEL ? 1u : 0u);
        frames++;
    }
    assert_int_equal(k.e.timing_dead, 1u);
    /* +8 -1 per two frames from 0: the 17th frame reaches 64 */
    assert_int_equal(frames, 17);
    assert_int_equal(k.r.out.antiskid_inop, 1u);
    assert_true(k.r.out.faults & ABS_FAULT_UNIT);
    k.x.elapsed_us = 2000u;
    const abs_output_t *o = exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 614u), 1);
    assert_int_equal(o->situation, ABS_SIT_INCREASE);
    assert_int_equal(o->valve_dac, (614u - ABS_PEDAL_ZERO_ADC) * ABS_PEDAL_DAC_PER_COUNT);
    assert_int_equal(o->antiskid_inop, 1u);
    assert_int_equal(k.e.timing_dead, 1u);
}

/* SR-23: one late frame in nine is ridden through for ever (the level
 * returns to 0 before the next), one in eight is not. */
static void test_SR_23_sparse_late_frames_ridden_through(void **state)
{
    (void)state;
    exec_rig_t k;
    exec_rollout(&k);
    for (int i = 0; i < 900; i++) {
        k.x.elapsed_us = (i % 9 == 0) ? 4000u : 2000u;
        exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
    }
    assert_int_equal(k.e.timing_dead, 0u);
    assert_int_equal(k.r.out.faults, 0u);
    exec_rollout(&k);
    int i = 0;
    for (; i < 10000 && k.e.timing_dead == 0u; i++) {
        k.x.elapsed_us = (i % 8 == 0) ? 4000u : 2000u;
        exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
    }
    assert_int_equal(k.e.timing_dead, 1u);
}

/* SR-24: "a parameter that changes after abs_init accepted the set is a
 * unit failure, declared in the period it is first seen". Every row of the
 * table and every io field, each on its own (the grid's default corruption
 * keeps decel_enter inside its range: no range check would see it). */
static void test_SR_24_every_parameter_compared(void **state)
{
    (void)state;
    for (int row = 0; row <= 37; row++) {
        exec_rig_t k;
        exec_rollout(&k);
        param_fault_apply(&k.r.p, row, 1u);
        const abs_output_t *o = exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 614u), 1);
        assert_int_equal(k.e.params_dead, 1u);
        assert_int_equal(o->situation, ABS_SIT_INCREASE);
        assert_int_equal(o->valve_dac, (614u - ABS_PEDAL_ZERO_ADC) * ABS_PEDAL_DAC_PER_COUNT);
        assert_int_equal(o->antiskid_inop, 1u);
        assert_int_equal(o->faults, ABS_FAULT_UNIT);
    }
    for (int field = 0; field < 7; field++) {
        exec_rig_t k;
        exec_rollout(&k);
        abs_io_config_t *io = &k.r.p.io;
        uint16_t *const fields[7] = {&io->period_us,     &io->wheel_pulses_per_rev,
                                     &io->wheel_radius_mm, &io->nose_pulses_per_rev,
                                     &io->nose_radius_mm, &io->pressure_full_scale_kpa,
                                     &io->supply_kpa};
        *fields[field] = (uint16_t)(*fields[field] ^ 1u);
        exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
        assert_int_equal(k.e.params_dead, 1u);
    }
}

/* SR-24: latched: putting the value back does not bring the core back;
 * the unchanged set never declares; a corrupted second copy declares as a
 * corrupted set in use does (which of the two changed is not known). */
static void test_SR_24_latched_and_no_false_declaration(void **state)
{
    (void)state;
    exec_rig_t k;
    exec_rollout(&k);
    for (int i = 0; i < 500; i++) {
        exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
    }
    assert_int_equal(k.e.params_dead, 0u);
    param_fault_apply(&k.r.p, 14, 16384u);
    exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
    assert_int_equal(k.e.params_dead, 1u);
    param_fault_apply(&k.r.p, 14, 16384u);
    const abs_output_t *o = exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
    assert_int_equal(k.e.params_dead, 1u);
    assert_int_equal(o->antiskid_inop, 1u);
    /* the second copy corrupted instead: the same declaration */
    exec_rollout(&k);
    param_fault_apply(&k.shadow, 20, 1u);
    exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
    assert_int_equal(k.e.params_dead, 1u);
}

/* SR-24: both copies alike but outside SR-11's ranges (a loader that
 * wrote a bad set twice): the range check declares it, the comparison
 * alone would not. */
static void test_SR_24_both_copies_out_of_range(void **state)
{
    (void)state;
    exec_rig_t k;
    exec_rollout(&k);
    k.r.p.decel_exit_mmps2 = k.r.p.decel_enter_mmps2; /* exit must stay below enter */
    k.shadow = k.r.p;
    assert_int_not_equal(abs_params_check(&k.r.p), ABS_PARAM_OK);
    const abs_output_t *o = exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 1);
    assert_int_equal(k.e.params_dead, 1u);
    assert_int_equal(o->antiskid_inop, 1u);
    assert_int_equal(o->situation, ABS_SIT_INCREASE);
}

/* SR-23, SR-24, SR-21: the pass-through demand is the core's: the lower
 * usable channel, a latched, open or over-range channel left out. */
static void test_SR_24_passthrough_demand_channels(void **state)
{
    (void)state;
    const struct {
        uint16_t a, b;
        uint8_t a_dead, b_dead;
        uint16_t want;
    } cases[] = {
        {614u, 1023u, 0u, 0u, 2050u},  /* the lower */
        {1023u, 614u, 0u, 0u, 2050u},
        {614u, 1023u, 1u, 0u, 4095u},  /* A latched out */
        {1023u, 614u, 0u, 1u, 4095u},  /* B latched out */
        {50u, 614u, 0u, 0u, 2050u},    /* A open */
        {614u, 50u, 0u, 0u, 2050u},    /* B open */
        {1024u, 614u, 0u, 0u, 2050u},  /* A over range */
        {614u, 1024u, 0u, 0u, 2050u},  /* B over range */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        exec_rig_t k;
        exec_rollout(&k);
        k.r.s.pedal_a_dead = cases[i].a_dead;
        k.r.s.pedal_b_dead = cases[i].b_dead;
        param_fault_apply(&k.r.p, 0, 1u);
        abs_frame_t f = frame_at(&k.r, 58.2, 60.0, 0u);
        f.pedal_adc = cases[i].a;
        f.pedal_b_adc = cases[i].b;
        const abs_output_t *o = exec_frame(&k, f, 1);
        assert_int_equal(o->valve_dac, cases[i].want);
    }
}

/* SR-25: "a fault the aircraft does not receive is annunciated on the
 * other path". A pressure loop declared failed (BRAKE_PRESSURE, no INOP:
 * antiskid still protects) with the fault word read back as 0: the third
 * disagreeing period declares the path failed and drives INOP; the antiskid
 * keeps modulating. */
static void test_SR_25_lost_fault_word_raises_inop(void **state)
{
    (void)state;
    exec_rig_t k;
    exec_rollout(&k);
    k.r.press_adc = 0;
    for (int i = 0; i < 200 && k.r.s.press_dead == 0u; i++) {
        abs_frame_t f = frame_at(&k.r, 58.2, 60.0, 1023u);
        f.brake_pressure_adc = 0u;
        exec_frame(&k, f, 1);
    }
    assert_int_equal(k.r.s.press_dead, 1u);
    assert_int_equal(k.r.out.antiskid_inop, 0u);
    assert_int_equal(k.r.out.faults, ABS_FAULT_BRAKE_PRESSURE);
    k.x.inop_readback = 0u;
    k.x.faults_readback = 0u; /* the fault word lost at the aircraft */
    for (uint32_t i = 1; i <= ABS_WRAP_FAULT_PERIODS + 2u; i++) {
        abs_frame_t f = frame_at(&k.r, 58.2, 60.0, 1023u);
        f.brake_pressure_adc = 0u;
        const abs_output_t *o = exec_frame(&k, f, 0);
        const int declared = i >= ABS_WRAP_FAULT_PERIODS;
        assert_int_equal(k.e.wrap_dead, declared ? 1u : 0u);
        assert_int_equal(o->antiskid_inop, declared ? 1u : 0u);
        assert_int_equal(o->faults, ABS_FAULT_BRAKE_PRESSURE | (declared ? ABS_FAULT_UNIT : 0u));
    }
    assert_int_equal(k.e.wrap_bad, ABS_WRAP_FAULT_PERIODS);
    assert_int_equal(k.e.timing_dead + k.e.params_dead, 0u);
    assert_int_equal(k.r.s.modulating, 1u);
    /* a late frame after the declaration keeps both annunciations */
    k.x.elapsed_us = 4000u;
    abs_frame_t f = frame_at(&k.r, 58.2, 60.0, 1023u);
    f.brake_pressure_adc = 0u;
    const abs_output_t *o = exec_frame(&k, f, 0);
    assert_int_equal(o->antiskid_inop, 1u);
    assert_int_equal(o->faults, ABS_FAULT_BRAKE_PRESSURE | ABS_FAULT_UNIT);
    assert_int_equal(k.e.timing_dead, 0u);
}

/* SR-25: the inop line stuck off while the unit drives it (disarmed:
 * pass-through with INOP) puts UNIT on the fault word; stuck on while the
 * unit drives it off does the same. Two disagreeing periods and a good
 * one do not declare (consecutive count). */
static void test_SR_25_inop_line_disagreement(void **state)
{
    (void)state;
    exec_rig_t k;
    exec_rollout(&k);
    for (int i = 0; i < 3; i++) {
        abs_frame_t f = frame_at(&k.r, 58.2, 60.0, 1023u);
        f.abs_switch = 0u;
        exec_frame(&k, f, 1);
    }
    assert_int_equal(k.r.out.antiskid_inop, 1u);
    for (int round = 0; round < 3; round++) {
        for (uint32_t i = 0; i + 1u < ABS_WRAP_FAULT_PERIODS; i++) {
            k.x.inop_readback = 0u;
            k.x.faults_readback = k.r.out.faults;
            abs_frame_t f = frame_at(&k.r, 58.2, 60.0, 1023u);
            f.abs_switch = 0u;
            exec_frame(&k, f, 0);
        }
        abs_frame_t f = frame_at(&k.r, 58.2, 60.0, 1023u);
        f.abs_switch = 0u;
        exec_frame(&k, f, 1);
        assert_int_equal(k.e.wrap_dead, 0u);
        assert_int_equal(k.e.wrap_bad, 0u);
    }
    for (uint32_t i = 0; i < ABS_WRAP_FAULT_PERIODS; i++) {
        k.x.inop_readback = 0u;
        k.x.faults_readback = k.r.out.faults;
        abs_frame_t f = frame_at(&k.r, 58.2, 60.0, 1023u);
        f.abs_switch = 0u;
        exec_frame(&k, f, 0);
    }
    assert_int_equal(k.e.wrap_dead, 1u);
    assert_true(k.r.out.faults & ABS_FAULT_UNIT);

    exec_rollout(&k);
    for (uint32_t i = 0; i < ABS_WRAP_FAULT_PERIODS; i++) {
        k.x.inop_readback = 1u; /* stuck on: a false annunciation */
        k.x.faults_readback = k.r.out.faults;
        exec_frame(&k, frame_at(&k.r, 58.2, 60.0, 1023u), 0);
    }
    assert_int_equal(k.e.wrap_dead, 1u);
    assert_true(k.r.out.faults & ABS_FAULT_UNIT);
    assert_int_equal(k.r.s.modulating, 1u);
}

/* SR-25: the first period after abs_exec_init has nothing driven to
 * compare: any read-back is accepted; afterwards a healthy wrap-around
 * never declares over a whole rollout. */
static void test_SR_25_no_false_declaration(void **state)
{
    (void)state;
    exec_rig_t k;
    exec_rig_init(&k);
    k.x.inop_readback = 1u;
    k.x.faults_readback = 0xFFu;
    abs_frame_t f = frame_at(&k.r, 0.0, 0.0, 1023u);
    f.weight_on_wheels = 0u;
    exec_frame(&k, f, 0);
    assert_int_equal(k.e.wrap_bad, 0u);
    for (int i = 0; i < 2000; i++) {
        const double v = 70.0 - 0.03 * i;
        exec_frame(&k, frame_at(&k.r, v * 0.97, v, 1023u), 1);
    }
    assert_int_equal(k.e.wrap_dead + k.e.timing_dead + k.e.params_dead, 0u);
    assert_false(k.r.out.faults & ABS_FAULT_UNIT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_SR_23_late_frame_held),
        cmocka_unit_test(test_SR_23_timing_bounds),
        cmocka_unit_test(test_SR_23_held_output_follows_release),
        cmocka_unit_test(test_SR_23_repeated_late_frames_declared),
        cmocka_unit_test(test_SR_23_sparse_late_frames_ridden_through),
        cmocka_unit_test(test_SR_24_every_parameter_compared),
        cmocka_unit_test(test_SR_24_latched_and_no_false_declaration),
        cmocka_unit_test(test_SR_24_both_copies_out_of_range),
        cmocka_unit_test(test_SR_24_passthrough_demand_channels),
        cmocka_unit_test(test_SR_25_lost_fault_word_raises_inop),
        cmocka_unit_test(test_SR_25_inop_line_disagreement),
        cmocka_unit_test(test_SR_25_no_false_declaration),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
