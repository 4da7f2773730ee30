/* abs_rig.h -- a scripted test rig around the anti-skid unit: surface
 * speeds in, pulse counts (with the fraction of a pulse carried over, as a
 * real counter), an ideal brake's pressure reading, one abs_step per call.
 * Shared by the unit's cmocka tests (tests/unit/test_abs_*.c). */
#ifndef SKIDPROOF_TEST_ABS_RIG_H
#define SKIDPROOF_TEST_ABS_RIG_H

#include <stdint.h>

#include "abs_unit.h"

typedef struct rig {
    abs_params_t p;
    abs_state_t s;
    abs_output_t out;
    double wheel_frac; /* pulse carry, as a real sensor counter */
    double nose_frac;
    uint16_t last_dac;
    int press_adc; /* brake-pressure reading; < 0: an ideal brake (the last command) */
} rig_t;

/* The rig's I/O: 2 ms, 4096 teeth on a 0.56 m main and a 0.34 m nose wheel,
 * a 25 MPa transducer span, 20.684 MPa supply. */
extern const abs_io_config_t RIG_IO;

/* Default parameters on RIG_IO, abs_init asserted OK, ideal brake. */
void rig_init(rig_t *r);

/* The transducer's count of the pressure an ideal brake holds at DAC count dac. */
uint16_t ideal_press_adc(uint16_t dac);

/* Pulses of one 2 ms period at v_mps on a wheel of radius r_m. */
uint16_t rig_pulses(double v_mps, double r_m, uint16_t ppr, double *frac);

/* One period with wheel / nose surface speeds, pedal count and discretes. */
const abs_output_t *rig_step(rig_t *r, double wheel_mps, double nose_mps, uint16_t pedal,
                             uint8_t wow, uint8_t armed);

/* The same with each pedal transducer's count (SR-21). */
const abs_output_t *rig_step_pedals(rig_t *r, double wheel_mps, double nose_mps, uint16_t pedal_a,
                                    uint16_t pedal_b, uint8_t wow, uint8_t armed);

/* One period with the given frame (its pressure reading replaced by the
 * ideal brake's when r->press_adc < 0). */
const abs_output_t *rig_frame(rig_t *r, abs_frame_t f);

/* On ground, spun up, braking at small slip until the command reaches demand. */
void rig_rollout(rig_t *r, double v);

/* The same before de-rotation: the nose wheel not yet down (reads 0). */
void rig_rollout_nose_up(rig_t *r, double v);

#endif /* SKIDPROOF_TEST_ABS_RIG_H */
