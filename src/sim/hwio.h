/*
 * hwio.h -- I/O emulation between plant truth and the unit (abs_frame.h):
 * 10-bit pressure and pedal ADCs with saturation, wheel-speed pulses per
 * control period with the fractional remainder carried (no pulse is lost),
 * the WOW discrete from main-strut compression, the ABS switch, and the
 * injected sensor, discrete and valve faults (scenario.h sim_faults_t; the
 * pulse-sensor dropouts and noise are in pulse_fault.h, the hydraulic faults
 * in hyd_fault.h). Also the DAC -> valve pressure command.
 */
#ifndef SKIDPROOF_HWIO_H
#define SKIDPROOF_HWIO_H

#include "abs_exec.h"
#include "abs_frame.h"
#include "plant.h"
#include "scenario.h"

typedef struct hwio_state {
    double main_angle_rad;  /* wheel angle at the last sample */
    double nose_angle_rad;
    double main_frac;       /* fractional pulse carried to the next period, [0, 1) */
    double nose_frac;
    abs_frame_t last;       /* the frame of the last period (what "stuck" faults hold) */
    uint64_t noise_rng;     /* pedal-noise generator (FM-16), seeded from fault_seed at first use */
} hwio_state_t;

/* Whether a fault with onset fail_time_s (< 0 = never) is active at t_s. */
int hwio_fault_active(double fail_time_s, double t_s);

void hwio_init(hwio_state_t *h, const plant_state_t *s);

/* Round v/full_scale*1023 into 0..1023 (negative -> 0, beyond -> 1023). */
uint16_t hwio_adc10(double v, double full_scale);

/* Pulses for the angle advance d_angle plus the carried fraction *frac;
 * updates *frac. Counts beyond 65535 saturate. */
uint16_t hwio_pulses(double d_angle_rad, int pulses_per_rev, double *frac);

/* Frame for the period that just ended at run time t_s. */
void hwio_sample(hwio_state_t *h, const scenario_t *sc, const plant_state_t *s,
                 double main_stroke_m, double pedal_fraction, double t_s, abs_frame_t *out);

/* Valve pressure command of a DAC count: d / 4095 * supply, Pa. */
double hwio_valve_command_pa(const scenario_t *sc, uint16_t dac);

/* The count the valve drive's DAC outputs at run time t_s: the unit's
 * count, or from the onset of a stuck DAC (FM-38) last_dac (the output of
 * the previous period) or the fixed valve_dac_stuck_count. This is the
 * electrical level, before hwio_valve_command_pa and the valve's own faults. */
uint16_t hwio_valve_dac_out(const scenario_t *sc, uint16_t unit_dac, uint16_t last_dac,
                            double t_s);

/* The unit's annunciation discretes as the aircraft reads them at run time
 * t_s: the antiskid-inop line stuck off (FM-39) reads 0, lost fault
 * discretes (FM-41) read 0. Everything downstream of the unit (the crew's
 * annunciation, the trace, the run's record) sees these values. */
void hwio_discretes_at_aircraft(const scenario_t *sc, double t_s, abs_output_t *out);

/* The unit executive's inputs (abs_exec.h, SR-23, SR-25): the sample timer
 * of a frame sampled elapsed_s after the last one (us, rounded, saturating
 * at 65535), and the read-back of the discretes the aircraft received in
 * the last period (*at_aircraft, after hwio_discretes_at_aircraft). */
abs_exec_in_t hwio_exec_inputs(double elapsed_s, const abs_output_t *at_aircraft);

/* The pressure the servo valve drives towards at run time t_s: the unit's
 * command, or what an injected valve fault (FM-24..26) makes of it;
 * last_pa is the valve's command of the previous period. */
double hwio_valve_effective_pa(const scenario_t *sc, double command_pa, double last_pa,
                               double t_s);

/* The pedal transducers' count of a pedal travel fraction 0..1: live zero
 * ABS_PEDAL_ZERO_ADC at release, 1023 at full travel, rounded. */
uint16_t hwio_pedal_adc(double fraction);

/* abs=off: pedal transducer A's count mapped to the 12-bit DAC. */
uint16_t hwio_pedal_to_dac(uint16_t pedal_adc);

#endif /* SKIDPROOF_HWIO_H */
