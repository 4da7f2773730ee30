/*
 * abs_params_logic.h -- ACSL predicates over abs_params_t: the ranges abs_init
 * accepts (SR-11), expanded from the rows of
 * src/controller/abs_param_table.h. Included by abs_params.h after the
 * struct.
 */
#ifndef SKIDPROOF_ABS_PARAMS_LOGIC_H
#define SKIDPROOF_ABS_PARAMS_LOGIC_H

/* The rows' conditions of src/controller/abs_param_table.h, over s (a
 * pointer to the struct): the ranges are written there only. */
#define ABS_ACSL_ROW(s, g, f, t, k, lo, hi, o) ABS_ACSL_##k(s, f, lo, hi, o)
#define ABS_ACSL_IO_ROW(g, f, t, k, lo, hi, o) ABS_ACSL_ROW(io, g, f, t, k, lo, hi, o)
#define ABS_ACSL_SPEED_ROW(g, f, t, k, lo, hi, o, ...) ABS_IF_SPEED_##g(ABS_ACSL_ROW(p, g, f, t, k, lo, hi, o))
#define ABS_ACSL_OTHER_ROW(g, f, t, k, lo, hi, o, ...) ABS_IF_NOT_SPEED_##g(ABS_ACSL_ROW(p, g, f, t, k, lo, hi, o))

/*@ predicate abs_io_ok(abs_io_config_t *io) = ABS_IO_TABLE(ABS_ACSL_IO_ROW) \true;

    // SR-11: the speed group of the ranges (ABS_PARAM_SPEED), which
    // speed_params_ok checks on its own
    predicate abs_speed_params_ok(abs_params_t *p) = ABS_PARAM_TABLE(ABS_ACSL_SPEED_ROW) \true;

    // SR-11: the ranges of the parameter table
    predicate abs_thresholds_ok(abs_params_t *p) =
      abs_speed_params_ok(p) && ABS_PARAM_TABLE(ABS_ACSL_OTHER_ROW) \true;

    predicate abs_params_ok(abs_params_t *p) = abs_io_ok(&p->io) && abs_thresholds_ok(p);
*/

#endif /* SKIDPROOF_ABS_PARAMS_LOGIC_H */
