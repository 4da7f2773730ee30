/*
 * abs_exec_logic.h -- ACSL logic of the unit's executive (SR-23..SR-25):
 * the frame-timing test, the parameter-memory comparison and the output
 * wrap-around. Included by src/controller/abs_exec.h after its types.
 */
#ifndef SKIDPROOF_ABS_EXEC_LOGIC_H
#define SKIDPROOF_ABS_EXEC_LOGIC_H

/* SR-24: one conjunct per row of abs_param_table.h (and of the io table),
 * so that no field can be left out of the comparison by hand */
#define ABS_ACSL_SAME_IO(g, f, ...) p->io.f == q->io.f &&
#define ABS_ACSL_SAME_PARAM(g, f, ...) p->f == q->f &&

/*@ // SR-24: two parameter sets hold the same value in every field
    predicate abs_params_same(abs_params_t *p, abs_params_t *q) =
      ABS_IO_TABLE(ABS_ACSL_SAME_IO) ABS_PARAM_TABLE(ABS_ACSL_SAME_PARAM) \true;

    // SR-23: a frame whose sample timer shows more than 3/2 or less than
    // 1/2 of the control period since the last sample (a missed period,
    // a double trigger)
    logic integer abs_frame_late(integer elapsed_us, integer period_us) =
      2 * elapsed_us > 3 * period_us || 2 * elapsed_us < period_us ? 1 : 0;

    // SR-25: what the aircraft side reads back of the discretes differs
    // from what the unit drove in the last period (known == 1: the unit has
    // driven them since init)
    logic integer abs_wrap_mismatch(integer known, integer inop_read, integer faults_read,
                                    integer inop_driven, integer faults_driven) =
      known == 1 && (inop_read != inop_driven || faults_read != faults_driven) ? 1 : 0;

    // SR-23..SR-25: the fault word with the core's bits below ABS_FAULT_UNIT
    // and the UNIT bit when the executive declared a failure
    logic integer abs_exec_faults(integer core, integer unit_failed) =
      core % ABS_FAULT_UNIT + (unit_failed == 1 ? ABS_FAULT_UNIT : 0);
*/

/*@ // SR-09 as the executive sees the core's state: one predicate, so that
    // the executive's goals carry it folded (the invariant expands to a
    // hundred conjuncts that the executive never reads)
    predicate abs_core_state_ok(abs_state_t *s) = abs_state_ok(s);

    // SR-21: the pedal latches the pass-through demand reads
    predicate abs_core_pedals_ok(abs_state_t *s) = abs_pedal_state_ok(s);
*/

#define abs_exec_ok(e)                                                                     \
    ((e)->initialized == 1 &&                                                               \
     (e)->late_level <= ABS_LATE_FAULT_LEVEL && (e)->wrap_bad <= ABS_WRAP_FAULT_PERIODS && \
     (e)->timing_dead <= 1 && (e)->params_dead <= 1 && (e)->wrap_dead <= 1 &&              \
     (e)->known <= 1 && (e)->last_valve <= ABS_DAC_MAX &&                                  \
     1 <= (e)->last_situation <= 10 && (e)->last_faults <= 255 && (e)->last_inop <= 255)

/* SR-23, SR-24: the core is not run and the pedal passes through */
#define abs_exec_core_failed(e) ((e)->timing_dead == 1 || (e)->params_dead == 1)

/* SR-23..SR-25: any failure the executive declared */
#define abs_exec_failed(e) (abs_exec_core_failed(e) || (e)->wrap_dead == 1)

#endif /* SKIDPROOF_ABS_EXEC_LOGIC_H */
