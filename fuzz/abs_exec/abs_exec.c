/*
 * abs_exec.c -- libFuzzer harness of the unit's executive (SR-23..SR-25).
 *
 * Targets: abs_exec_init, abs_exec_step and, through it, abs_step
 * (src/controller/abs_exec.c, abs_step.c).
 *
 * Input: a sequence of 12-byte period records on the default unit: a
 * control byte (WOW, switch, which of the executive's inputs to perturb,
 * a parameter corruption), pedal, wheel, nose and pressure counts, the
 * sample timer, and the two read-backs, run for at most MAX_STEPS periods.
 * The read-backs are those of a healthy wrap-around (what the unit drove
 * last) unless the record perturbs them; the timer is one period unless
 * perturbed; a corruption flips one bit of one parameter field in the set
 * in use (the second copy stays). After every period the oracle below
 * checks the executive's contract from the inputs and its own model of the
 * latches, not from the executive's fields; a violation aborts.
 *
 * SR IDs checked at run time:
 *  SR-23  the leaky count of late frames and the timing latch equal their
 *         rule (recomputed here); a late frame with the core running
 *         leaves the core's state and the situation as they were and
 *         holds min(last valve, demand)
 *  SR-24  the parameter latch is set exactly from the first period whose
 *         set in use differs from its second copy or leaves the ranges
 *  SR-25  the read-back disagreement count and the path latch equal their
 *         rule; a declared failure drives inop and the UNIT bit
 *  SR-23/SR-24  a core failure passes the demand through as 10E with inop
 *  SR-01, SR-02, SR-09  valve <= demand, 0 at no demand, situation 1..10;
 *         UNIT set exactly when a failure is declared
 */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "abs_exec.h"
#include "abs_unit.h"
#include "param_fault.h"
#include "../common/fuzz_attr.h"
#include "../common/fuzz_bytes.h"
#include "../common/fuzz_io.h"

/* Periods per input (as the abs_step harness: enough for the leaky count
 * to reach its level several times over). */
#ifndef MAX_STEPS
#define MAX_STEPS 256u
#endif
#define PARAM_ROWS 38 /* rows of ABS_PARAM_TABLE */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void fail(const char *what, unsigned step)
{
    fprintf(stderr, "abs_exec oracle violated at step %u: %s\n", step, what);
    abort();
}

static void check(int ok, const char *what, unsigned step)
{
    if (!ok) {
        fail(what, step);
    }
}

/* The oracle's own model of the executive's latches. */
typedef struct model {
    unsigned level, bad;
    int timing_dead, params_dead, wrap_dead, known;
    abs_output_t last;
} model_t;

static unsigned demand_of(const abs_state_t *s, const abs_frame_t *f)
{
    const int a_ok = s->pedal_a_dead == 0u && f->pedal_adc >= ABS_PEDAL_OPEN_ADC &&
                     f->pedal_adc <= ABS_ADC_MAX;
    const int b_ok = s->pedal_b_dead == 0u && f->pedal_b_adc >= ABS_PEDAL_OPEN_ADC &&
                     f->pedal_b_adc <= ABS_ADC_MAX;
    unsigned c = 0u;
    if (a_ok && b_ok) {
        c = f->pedal_adc < f->pedal_b_adc ? f->pedal_adc : f->pedal_b_adc;
    } else if (a_ok) {
        c = f->pedal_adc;
    } else if (b_ok) {
        c = f->pedal_b_adc;
    }
    return c <= ABS_PEDAL_ZERO_ADC ? 0u : (c - ABS_PEDAL_ZERO_ADC) * ABS_PEDAL_DAC_PER_COUNT;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_bytes_t b;
    fb_init(&b, data, size);
    static abs_params_t p, shadow;
    static abs_state_t s;
    static abs_exec_t e;
    abs_io_config_t io;
    fuzz_default_io(&io);
    abs_params_default(&p, &io);
    shadow = p;
    if (abs_init(&s, &p) != ABS_PARAM_OK) {
        fail("abs_init refused the defaults", 0u);
    }
    abs_exec_init(&e);
    model_t m;
    memset(&m, 0, sizeof m);
    m.last.situation = ABS_SIT_AIRBORNE;
    int ever_bad_params = 0;
    for (unsigned step = 1u; fb_left(&b) > 0u && step <= MAX_STEPS; step++) {
        const uint8_t ctl = fb_u8(&b);
        abs_frame_t f;
        const uint16_t pedal = fb_u16(&b);
        f.pedal_adc = (uint16_t)(ABS_PEDAL_OPEN_ADC + pedal % (ABS_ADC_MAX + 1u - ABS_PEDAL_OPEN_ADC));
        f.pedal_b_adc = f.pedal_adc;
        f.wheel_pulses = (uint16_t)(fb_u16(&b) % (s.wheel_max_pulses + 1u));
        f.nose_pulses = (uint16_t)(fb_u16(&b) % (s.nose_max_pulses + 1u));
        f.brake_pressure_adc = (uint16_t)(fb_u8(&b) * 4u % ABS_ADC_MAX);
        f.weight_on_wheels = (uint8_t)(ctl & 1u);
        f.abs_switch = (uint8_t)((ctl >> 1) & 1u);
        abs_exec_in_t x;
        const uint16_t timer = fb_u16(&b);
        const uint8_t rb = fb_u8(&b);
        x.elapsed_us = ((ctl >> 2) & 1u) != 0u ? timer : io.period_us;
        x.inop_readback = m.last.antiskid_inop;
        x.faults_readback = m.last.faults;
        if (((ctl >> 3) & 1u) != 0u) {
            x.inop_readback = (uint8_t)(rb & 1u);
        }
        if (((ctl >> 4) & 1u) != 0u) {
            x.faults_readback = rb;
        }
        if ((ctl >> 5) == 7u && (pedal & 0x0Fu) == 0u) {
            /* one bit of one field of the set in use (FM-37) */
            param_fault_apply(&p, (int)((pedal >> 4) % PARAM_ROWS), 1u << ((pedal >> 10) % 16u));
        }

        /* the model's expectations, from the inputs at entry */
        const unsigned demand = demand_of(&s, &f);
        const int late = 2u * x.elapsed_us > 3u * p.io.period_us || 2u * x.elapsed_us < p.io.period_us;
        const int bad_params = abs_params_check(&p) != ABS_PARAM_OK || memcmp(&p, &shadow, sizeof p) != 0;
        ever_bad_params |= bad_params;
        const int mismatch = m.known && (x.inop_readback != m.last.antiskid_inop ||
                                         x.faults_readback != m.last.faults);
        m.level = late ? (m.level + ABS_LATE_CHARGE < ABS_LATE_FAULT_LEVEL ? m.level + ABS_LATE_CHARGE
                                                                           : ABS_LATE_FAULT_LEVEL)
                       : (m.level > 0u ? m.level - 1u : 0u);
        m.bad = mismatch ? (m.bad < ABS_WRAP_FAULT_PERIODS ? m.bad + 1u : m.bad) : 0u;
        m.timing_dead |= m.level == ABS_LATE_FAULT_LEVEL;
        m.params_dead |= bad_params;
        m.wrap_dead |= m.bad == ABS_WRAP_FAULT_PERIODS;
        const int core_failed = m.timing_dead || m.params_dead;
        const int failed = core_failed || m.wrap_dead;
        const uint16_t head = s.head;
        const uint32_t cmd = s.cmd_q8;

        const abs_output_t o = abs_exec_step(&e, &s, &p, &shadow, &f, &x);

        check(e.late_level == m.level, "SR-23 late count", step);
        check((int)e.timing_dead == m.timing_dead, "SR-23 timing latch", step);
        check((int)e.params_dead == m.params_dead, "SR-24 parameter latch", step);
        check(m.params_dead == ever_bad_params, "SR-24 latched from the first bad period", step);
        check(e.wrap_bad == m.bad, "SR-25 read-back count", step);
        check((int)e.wrap_dead == m.wrap_dead, "SR-25 path latch", step);
        check(o.valve_dac <= demand, "SR-02 valve above demand", step);
        check(demand != 0u || o.valve_dac == 0u, "SR-01 braking without demand", step);
        check(o.situation >= 1u && o.situation <= 10u, "SR-09 situation", step);
        check(((o.faults & ABS_FAULT_UNIT) != 0u) == (failed != 0), "UNIT bit", step);
        check(!failed || o.antiskid_inop == 1u, "SR-25 inop on a declared failure", step);
        if (core_failed) {
            check(o.valve_dac == demand && o.situation == ABS_SIT_INCREASE,
                  "SR-23/SR-24 pass-through", step);
        } else if (late) {
            check(s.head == head && s.cmd_q8 == cmd, "SR-23 core state held", step);
            check(o.situation == m.last.situation, "SR-23 situation held", step);
            check(o.valve_dac == (m.last.valve_dac <= demand ? m.last.valve_dac : demand),
                  "SR-23 held valve", step);
        }
        m.last = o;
        m.known = 1;
    }
    return 0;
}
