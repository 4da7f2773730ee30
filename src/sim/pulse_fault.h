/*
 * pulse_fault.h -- fault models of the wheel-speed pulse sensors, applied
 * to the true count of a control period before the unit sees it:
 *  - intermittent signal (FM-03): from the onset the signal drops out for
 *    main_sensor_dropout_s at a time, with exponentially distributed gaps of
 *    mean main_sensor_dropout_gap_s between dropouts (the first dropout
 *    starts at the onset). The pulses whose edges fall into a dropout never
 *    reach the counter: a period loses the share of its pulses that the
 *    dropout covers, and they are not recovered later.
 *  - interference (FM-04, FM-09): spurious edges at a mean rate (Hz) form a
 *    Poisson process; a period counts its true pulses plus a Poisson draw
 *    of mean rate x period. A counter cannot count backwards, so noise only
 *    adds pulses; the apparent deceleration comes when a burst leaves the
 *    unit's window.
 * All draws come from a seeded PRNG (splitmix64), one stream per model, so
 * a run is reproducible for a given [faults] fault_seed.
 */
#ifndef SKIDPROOF_PULSE_FAULT_H
#define SKIDPROOF_PULSE_FAULT_H

#include <stdint.h>

#include "abs_frame.h"
#include "scenario.h"

/* One PRNG stream. */
typedef struct fault_rng {
    uint64_t s;
} fault_rng_t;

/* Seed a stream: the same (seed, stream) gives the same sequence. */
void fault_rng_seed(fault_rng_t *r, uint32_t seed, uint32_t stream);

/* Uniform in (0, 1): never 0, so that log() of it is finite. */
double fault_rng_uniform(fault_rng_t *r);

/* Poisson draw of the given mean (>= 0): exact (Knuth) below 30, the
 * normal approximation, rounded and floored at 0, above. */
uint32_t fault_rng_poisson(fault_rng_t *r, double mean);

/* Dropout schedule of an intermittent signal. */
typedef struct pulse_dropout {
    fault_rng_t rng;
    double start_s; /* current or next dropout [start_s, end_s) */
    double end_s;
    int started;    /* the schedule has been laid from the onset */
} pulse_dropout_t;

void pulse_dropout_init(pulse_dropout_t *d, uint32_t seed);

/* Time in [t0_s, t1_s) during which the signal is lost, for a fault with
 * onset onset_s (>= 0), dropouts of length dur_s and mean gap gap_s.
 * Calls must come in increasing, non-overlapping periods. */
double pulse_dropout_lost_s(pulse_dropout_t *d, double onset_s, double dur_s, double gap_s,
                            double t0_s, double t1_s);

/* The count of a period of length period_s that lost lost_s of its signal:
 * the pulses counted in the rest, rounded to whole pulses. */
uint16_t pulse_after_dropout(uint16_t count, double lost_s, double period_s);

/* The count plus a Poisson draw of mean rate_hz x period_s spurious pulses,
 * saturated at 65535 (the counter's width). */
uint16_t pulse_with_noise(fault_rng_t *r, uint16_t count, double rate_hz, double period_s);

/* The pulse-fault state of one run. */
typedef struct pulse_faults {
    fault_rng_t main_noise;     /* stream 1 */
    fault_rng_t nose_noise;     /* stream 2 */
    pulse_dropout_t main_dropout; /* stream 3 */
} pulse_faults_t;

void pulse_faults_init(pulse_faults_t *p, uint32_t seed);

/* Apply the pulse faults active at run time t_s to the counts of the frame
 * of the period of length period_s that ends at t_s. */
void pulse_faults_apply(pulse_faults_t *p, const scenario_t *sc, double t_s, double period_s,
                        abs_frame_t *fr);

#endif /* SKIDPROOF_PULSE_FAULT_H */
