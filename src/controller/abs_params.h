/*
 * abs_params.h -- every threshold and rate of the anti-skid control unit.
 *
 * The unit runs on a 16-bit fixed-point DSP (TMS320C240 class, 32-bit
 * accumulator): all fields are integers. Notation used below:
 *   mmps   speed in mm/s (Q0, 1 LSB = 0.001 m/s)
 *   mmps2  acceleration in mm/s^2 (Q0, 1 LSB = 0.001 m/s^2)
 *   q10    dimensionless ratio in Q10 (1 LSB = 1/1024, 1024 = 1.0)
 *   kpa_per_s  pressure rate in kPa/s (Q0)
 *   ms     time in milliseconds, rounded down to whole control periods
 * Each field gives its default and the range abs_init accepts (the ACSL
 * predicate abs_params_ok in spec/abs_state_logic.h states the same ranges).
 * Host code converts SI scenario values into these fields (src/sim/abs_config.c).
 */
#ifndef SKIDPROOF_ABS_PARAMS_H
#define SKIDPROOF_ABS_PARAMS_H

#include <stdint.h>

#include "abs_frame.h"

/* Longest speed-estimation window, periods (ring of 2x this many counts). */
#define ABS_WINDOW_MAX 32u
#define ABS_RING_SIZE 64u

typedef struct abs_params {
    abs_io_config_t io; /* filled by the simulator from the scenario */

    /* --- speed estimation --- */
    uint16_t window_periods;        /* N: speed = pulses over the last N periods; 4..32, default 8 (16 ms) */
    uint32_t sensor_max_mmps;       /* pulse counts above this speed's count are out of range (fault);
                                       50000..250000, default 150000 */
    uint32_t ref_decel_limit_mmps2; /* the reference may fall at most this fast when the nose
                                       wheel is slower than the ramp (de-rotation, sensor fault);
                                       1000..30000, default 8000 */
    uint16_t nose_dead_ms;          /* SR-14: the nose sensor is declared failed (latched NOSE fault)
                                       after counting no pulse for this long on the ground while the
                                       wheel turns at spinup_speed or faster (longer than the
                                       de-rotation, about 1.4 s for the reference aircraft);
                                       1000..10000, default 5000 */
    uint32_t ref_fault_decel_mmps2; /* reference fall limit while the nose sensor is failed (no
                                       nose speed to follow: closer to the real deceleration than
                                       ref_decel_limit, so that a slowly deepening skid still
                                       shows as slip); 1000..ref_decel_limit, default 4000 */
    uint16_t wheel_dead_ms;         /* SR-15: the wheel sensor is declared failed (latched WHEEL
                                       fault, manual braking) after reading implausibly for this
                                       long on the ground: locked (below lock_enter_ratio x the
                                       reference at lock_min_speed or faster) or faster than the
                                       nose wheel by wheel_over_ratio. Longer than any physical
                                       skid a released wheel recovers from (longest measured:
                                       0.7 s on the hydroplaning patch); 500..10000, default 2000 */
    uint16_t wheel_over_ratio_q10;  /* SR-15: a wheel reading faster than ratio x the nose speed
                                       is implausible (a free wheel cannot outrun the aircraft);
                                       1100..2048, default 1280 (1.25) */

    /* --- prohibition situations 1E-3E and low speed --- */
    uint32_t low_speed_mmps;       /* below: pedal passes through unmodulated; lock_min_speed..30000,
                                      default 5000 (no speed band where the unit modulates without
                                      lock detection) */
    uint32_t spinup_speed_mmps;    /* wheel speed that counts as spun up; 1000..60000, default 15000 */
    uint16_t spinup_ratio_q10;     /* ... or wheel >= ratio * reference; 512..1024, default 819 (0.8) */
    uint16_t spinup_timeout_ms;    /* spin-up assumed this long after weight on wheels;
                                      0..10000, default 3000 */
    uint16_t lock_enter_ratio_q10; /* 3E entry: wheel < ratio * ref; 102..922, default 307 (0.3) */
    uint16_t lock_exit_ratio_q10;  /* 3E exit: wheel >= ratio * ref; enter..1024, default 717 (0.7) */
    uint32_t lock_min_speed_mmps;  /* 3E only while ref >= this; 1000..low_speed, default 5000 (start: 15000) */

    /* --- skid detection 4E (deceleration) and 5E (slip), hysteresis bands --- */
    uint32_t decel_enter_mmps2; /* 4E flag set at wheel-surface decel >= this; 2000..200000, default 40000 (start: 20000) */
    uint32_t decel_exit_mmps2;  /* 4E flag cleared at decel < this; 0..enter-1, default 15000 (start: 10000) */
    uint16_t slip_enter_q10;    /* 5E flag set at slip >= this; 10..512, default 154 (0.15) */
    uint16_t slip_exit_q10;     /* 5E flag cleared at slip < this; 0..enter-1, default 102 (0.10; start: 0.08) */

    /* --- pressure laws 6E-10E --- */
    uint16_t drop_ratio_q10;       /* 6E target: ratio * pressure at skid onset; 0..1023, default 870 (0.85; start: 0.6) */
    uint32_t drop_rate_kpa_per_s;  /* 4E/5E/6E fast release rate; 1000..10000000, default 1000000 */
    uint32_t release_rate_kpa_per_s; /* 7E slow release; 100..1000000, default 10000 (start: 5000) */
    uint16_t hold_ms;              /* 8E hold after the skid clears; 0..1000, default 10 (start: 20) */
    uint16_t reapply_ratio_q10;    /* 9E target: ratio * pressure at skid onset; 0..1024, default 973 (0.95; start: 0.9) */
    uint32_t reapply_rate_kpa_per_s; /* 9E slow apply; 100..1000000, default 15000 (start: 3000) */
    uint32_t apply_rate_kpa_per_s;   /* 10E apply; reapply..10000000, default 30000 (start: 20000) */
} abs_params_t;

/*@ requires \valid(p) && \valid_read(io) && \separated(p, io);
    assigns *p;
    ensures p->io == *io;
*/
void abs_params_default(abs_params_t *p, const abs_io_config_t *io);

#endif /* SKIDPROOF_ABS_PARAMS_H */
