/* abs_rig.c -- the unit's test rig; see abs_rig.h. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "abs_rig.h"

#define TWO_PI 6.283185307179586

const abs_io_config_t RIG_IO = {2000u, 4096u, 560u, 4096u, 340u, 25000u, 20684u};

void rig_init(rig_t *r)
{
    memset(r, 0, sizeof *r);
    abs_params_default(&r->p, &RIG_IO);
    assert_int_equal(abs_init(&r->s, &r->p), ABS_PARAM_OK);
    r->press_adc = -1;
}

uint16_t ideal_press_adc(uint16_t dac)
{
    return (uint16_t)((double)dac / 4095.0 * 20684.0 / 25000.0 * 1023.0 + 0.5);
}

uint16_t rig_pulses(double v_mps, double r_m, uint16_t ppr, double *frac)
{
    double x = v_mps * 0.002 / (TWO_PI * r_m) * ppr + *frac;
    double n = (double)(long)x;
    *frac = x - n;
    return (uint16_t)n;
}

const abs_output_t *rig_frame(rig_t *r, abs_frame_t f)
{
    if (r->press_adc < 0) {
        f.brake_pressure_adc = ideal_press_adc(r->out.valve_dac);
    } else {
        f.brake_pressure_adc = (uint16_t)r->press_adc;
    }
    r->last_dac = r->out.valve_dac;
    abs_step(&r->s, &r->p, &f, &r->out);
    return &r->out;
}

const abs_output_t *rig_step(rig_t *r, double wheel_mps, double nose_mps, uint16_t pedal,
                             uint8_t wow, uint8_t armed)
{
    /* both transducers of a healthy pedal read the same */
    return rig_step_pedals(r, wheel_mps, nose_mps, pedal, pedal, wow, armed);
}

const abs_output_t *rig_step_pedals(rig_t *r, double wheel_mps, double nose_mps, uint16_t pedal_a,
                                    uint16_t pedal_b, uint8_t wow, uint8_t armed)
{
    abs_frame_t f;
    f.wheel_pulses = rig_pulses(wheel_mps, 0.56, 4096u, &r->wheel_frac);
    f.nose_pulses = rig_pulses(nose_mps, 0.34, 4096u, &r->nose_frac);
    f.pedal_adc = pedal_a;
    f.pedal_b_adc = pedal_b;
    f.brake_pressure_adc = 0u;
    f.weight_on_wheels = wow;
    f.abs_switch = armed;
    return rig_frame(r, f);
}

static void rollout(rig_t *r, double v, double nose_mps)
{
    for (int i = 0; i < 5000; i++) {
        rig_step(r, v * 0.97, nose_mps, 1023u, 1u, 1u);
        if (i > 50 && r->out.situation == ABS_SIT_INCREASE && r->out.valve_dac == 4095u) {
            break;
        }
    }
    assert_int_equal(r->out.situation, ABS_SIT_INCREASE);
    assert_int_equal(r->out.valve_dac, 4095u);
}

void rig_rollout(rig_t *r, double v)
{
    rollout(r, v, v);
}

void rig_rollout_nose_up(rig_t *r, double v)
{
    rollout(r, v, 0.0);
}
