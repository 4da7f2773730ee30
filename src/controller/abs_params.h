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
 * Each field's type, range, default, INI key and reason are its row of
 * abs_param_table.h, from which the struct, the defaults, abs_init's checks,
 * the ACSL predicate abs_params_ok (spec/abs_state_logic.h) and the [abs]
 * keys are expanded.
 * Host code converts SI scenario values into these fields (src/io/abs_config.c).
 */
#ifndef SKIDPROOF_ABS_PARAMS_H
#define SKIDPROOF_ABS_PARAMS_H

#include <stdint.h>

#include "abs_frame.h"
#include "abs_param_table.h"

/* Longest speed-estimation window, periods (ring of 2x this many counts). */
#define ABS_WINDOW_MAX 32u
#define ABS_RING_SIZE 64u

/* The fields are the rows of abs_param_table.h (type, name, range, default). */
#define ABS_PARAM_FIELD(g, f, t, ...) t f;
typedef struct abs_params {
    abs_io_config_t io; /* filled by the simulator from the scenario */
    ABS_PARAM_TABLE(ABS_PARAM_FIELD)
} abs_params_t;

#include "../../spec/abs_params_logic.h"

/* The defaults of the table, which are in range (SR-11): abs_init accepts
 * them with an in-range io. */
/*@ requires \valid(p) && \valid_read(io) && \separated(p, io);
    assigns *p;
    ensures p->io == *io;
    ensures SR_11_defaults_in_range: abs_thresholds_ok(p);
*/
void abs_params_default(abs_params_t *p, const abs_io_config_t *io);

#endif /* SKIDPROOF_ABS_PARAMS_H */
