/*
 * sim.h -- one closed-loop landing run: plant + I/O emulation + ABS unit.
 *
 * sim_run integrates the plant with sc->sim.plant_substeps steps per control
 * period, calls the unit once per period through the abs_frame_t boundary,
 * emits a trace row every sc->sim.trace_decimation periods (and the last
 * one), and fills a summary. Unless the unit already is SIM_ABS_IDEAL, it
 * then repeats the scenario with the ideal oracle (no trace) to obtain
 * ideal_stop_distance_m.
 */
#ifndef SKIDPROOF_SIM_H
#define SKIDPROOF_SIM_H

#include <stddef.h>
#include <stdint.h>

#include "abs_exec_in.h"
#include "abs_frame.h"
#include "energy.h"
#include "scenario.h"

/* Error codes of sim_run (0 = ok). */
#define SIM_OK 0
#define SIM_ERR_CONFIG 1    /* sim/pedal/io/fault configuration invalid */
#define SIM_ERR_PLANT 2     /* plant parameters or initial conditions refused, or a plant step failed */
#define SIM_ERR_ABS_PARAM 3 /* abs_init refused the controller parameters */
#define SIM_ERR_TRACE 4     /* the trace callback returned nonzero */
#define SIM_ERR_UNIT 5      /* an external unit failed (protocol, transport, timeout) */

/* One trace row (state at the end of a control period). */
typedef struct sim_trace_row {
    double time_s;
    double x_m;
    double z_m;
    double theta_rad;
    double ground_speed_mps;
    double nose_wheel_speed_mps;   /* nose wheel surface speed omega R */
    double main_wheel_speed_mps;   /* main wheel surface speed omega R */
    double main_slip;
    double main_mu;
    double mu_peak_available;
    double brake_pressure_pa;
    double valve_command_pa;       /* pressure commanded through the DAC */
    double brake_torque_nm;        /* torque the brake develops (Fig. 12 hysteresis output) */
    double brake_torque_applied_nm;/* torque that acted on the wheel (less on a stopped wheel) */
    double nose_strut_force_n;
    double main_strut_force_n;
    double main_normal_n;
    double nose_normal_n;
    double pedal_demand;           /* pedal fraction 0..1 */
    double spoiler_fraction;
    double net_thrust_n;           /* total engine thrust along the thrust line: idle forward thrust > 0, reverse < 0 */
    double lift_n;                 /* aerodynamic lift */
    double drag_n;                 /* aerodynamic drag */
    double decel_g;                /* -xddot / g */
    uint32_t situation;            /* 1..10 = 1E..10E, 0 for off/ideal */
    uint32_t faults;               /* ABS_FAULT_* bits reported by the unit */
    uint32_t weight_on_wheels;     /* WOW discrete as sent to the unit */
    uint32_t antiskid_inop;        /* annunciation discrete from the unit (1 = not protecting) */
    /* the unit's own view (abs_unit = on; 0 otherwise), for SR-07 in closed loop */
    double unit_decel_mps2;        /* wheel-surface deceleration the unit measured */
    double unit_slip;              /* slip of the unit's wheel speed against its reference */
    uint32_t decel_flag;           /* 4E flag after the period */
    uint32_t slip_flag;            /* 5E flag after the period */
    uint32_t modulating;           /* the skid logic ran this period */
    /* gear and tyre loads from the plant's last step of the period (plant_aux_t);
     * appended after the unit's view so that the earlier columns keep their places */
    double main_strut_stroke_m;    /* main strut compression from full extension, >= 0 (0 airborne) */
    double nose_strut_stroke_m;    /* nose strut compression, the same convention */
    double main_tyre_friction_n;   /* main-gear tyre longitudinal force, all main wheels (>0 retards) */
    double nose_tyre_friction_n;   /* nose-gear tyre longitudinal force, unbraked (>0 retards) */
} sim_trace_row_t;

typedef enum sim_col_type { SIM_COL_DOUBLE = 0, SIM_COL_U32 = 1 } sim_col_type_t;

/* Column descriptor: the CSV writer iterates sim_trace_columns[0..count-1]. */
typedef struct sim_trace_column {
    const char *name;     /* CSV header, snake_case */
    const char *unit;     /* SI unit, "1" for dimensionless */
    sim_col_type_t type;  /* type of the field at offset */
    size_t offset;        /* offsetof(sim_trace_row_t, field) */
} sim_trace_column_t;

extern const sim_trace_column_t sim_trace_columns[];
extern const size_t sim_trace_column_count;

/* Value of column c of *row as a double (exact for the integer columns). */
double sim_trace_value(const sim_trace_row_t *row, const sim_trace_column_t *c);

/* Row callback: return 0 to continue, nonzero to abort the run (SIM_ERR_TRACE). */
typedef int (*sim_trace_fn)(const sim_trace_row_t *row, void *ctx);

typedef struct sim_summary {
    sim_abs_kind_t abs_unit;
    int stopped;                   /* 1 = ground speed fell below stop_speed_mps before max_time_s */
    double stop_distance_m;        /* main-gear touchdown to stop (or to the end of the run) */
    double stop_time_s;            /* main-gear touchdown to stop (or to the end of the run) */
    double ideal_stop_distance_m;  /* same scenario with SIM_ABS_IDEAL */
    double antiskid_efficiency;    /* friction used / mu_peak * load, while tyre-limited braking (metrics.h) */
    double friction_utilisation;   /* friction used / mu_peak * load, over all braking */
    double braking_time_s;         /* pedal demand, wheel loaded, above locked_min_speed_mps */
    double tyre_limited_time_s;    /* braking with the brake able to exceed the peak friction */
    double torque_limited_time_s;  /* braking with the brake below the peak friction */
    double max_slip_after_spinup;  /* largest main slip above locked_min_speed_mps after the
                                      spin-up transient (metrics.h) */
    double spinup_slip_peak;       /* largest main slip of the spin-up transient (NaN if no touchdown) */
    double spinup_slip_peak_time_s;/* run time of that peak (-1 if no touchdown) */
    double spinup_end_time_s;      /* run time the spin-up transient ended (-1 if it did not) */
    double locked_wheel_time_s;    /* time with slip > locked_slip above locked_min_speed_mps */
    int wheels_locked;             /* 1 = locked_wheel_time_s > locked_min_time_s */
    double peak_pressure_pa;       /* highest brake-cylinder pressure */
    double brake_energy_j;         /* energy dissipated by the brake */
    sim_energy_t energy;           /* touchdown-to-end ledger (all NaN without a touchdown) */
    double runway_mu_max;          /* friction preset peak mu */
    double touchdown_time_s;       /* run time of main-gear touchdown (-1 if never) */
    double touchdown_speed_mps;    /* ground speed at main-gear touchdown */
    double touchdown_sink_rate_mps;/* sink rate at main-gear touchdown */
    double touchdown_pitch_rad;    /* pitch at main-gear touchdown */
    double nose_touchdown_time_s;  /* run time of nose-gear touchdown (-1 if never) */
    long situation_periods[11];    /* control periods spent in each situation code 0..10 */
    uint32_t faults_seen;          /* every ABS_FAULT_* bit the unit reported during the run */
    uint32_t violations;           /* requirements violated in closed loop, bit k = sys_monitor_id(k) */
    double first_fault_time_s;     /* run time of the first nonzero fault word (-1 if never) */
    double first_inop_time_s;      /* run time antiskid_inop was first raised (-1 if never) */
    double fault_onset_time_s;     /* earliest injected fault ([faults] keys, -1 if none) */
    double annunciation_latency_s; /* first fault bit or inop at or after the onset, minus the
                                      onset (-1 if no fault injected or never annunciated) */
    double end_time_s;             /* run time at the end */
    long plant_steps;              /* plant steps integrated (this run only) */
    long unit_missed_periods;      /* external unit, real time: periods its reply was late */
    double unit_lost_time_s;       /* run time the external unit was declared lost (-1 if not) */
} sim_summary_t;

/* The unit's own view after a period (the trace columns unit_decel_mps2,
 * unit_slip, decel_flag, slip_flag, modulating), as an external unit
 * reports it. */
typedef struct sim_unit_view {
    int32_t decel_mmps2;
    int32_t ref_mmps;
    int32_t wheel_mmps;
    uint8_t decel_flag;
    uint8_t slip_flag;
    uint8_t modulating;
} sim_unit_view_t;

/* A unit outside the simulator (abs_unit = external), called in place of
 * abs_init/abs_step: the simulator knows it only by these functions, so it
 * needs nothing of the transport or the wall clock (src/io implements
 * them). Each returns 0, or a negative value with a message in err: the
 * run then ends with SIM_ERR_UNIT. step may also return (real-time mode)
 * SIM_UNIT_MISSED: no reply by the period's deadline, the valve drive
 * keeps the unit's last output, as a servo amplifier holds its last
 * command; or SIM_UNIT_LOST: the unit is declared lost (lost_after misses
 * in a row), and from this period on the brake is in the lost unit's safe
 * state: the pedal straight to the valve, antiskid inop annunciated (the
 * manual braking of abs_unit = off), the unit no longer called. */
#define SIM_UNIT_MISSED 1
#define SIM_UNIT_LOST 2
typedef struct sim_unit_ops {
    void *ctx;
    /* abs_init with *p (its io filled from the scenario) */
    int (*init)(void *ctx, const abs_params_t *p, char *err, size_t err_len);
    /* abs_exec_step for control period `period` (0-based; a period the unit
     * misses, FM-35, is skipped) */
    int (*step)(void *ctx, uint32_t period, const abs_frame_t *in, const abs_exec_in_t *x,
                abs_output_t *out, sim_unit_view_t *view, char *err, size_t err_len);
    /* abs_init again with the same parameters (FM-36) */
    int (*reset)(void *ctx, uint32_t period, char *err, size_t err_len);
} sim_unit_ops_t;

/* Run *sc. on_row may be NULL. On error returns a SIM_ERR_* code and writes a
 * message into err (if err_len > 0); *out is filled as far as the run got. */
int sim_run(const scenario_t *sc, sim_trace_fn on_row, void *ctx, sim_summary_t *out,
            char *err, size_t err_len);

/* Same run without the second, ideal reference run (ideal_stop_distance_m is
 * set to NAN unless the unit is ideal). For benchmarks and the campaign. */
int sim_run_single(const scenario_t *sc, sim_trace_fn on_row, void *ctx, sim_summary_t *out,
                   char *err, size_t err_len);

/* sim_run / sim_run_single with the unit behind *unit instead of the
 * linked controller (sc->abs_unit must be SIM_ABS_ON; unit == NULL is
 * sim_run). The ideal reference run does not use the unit. */
int sim_run_with_unit(const scenario_t *sc, const sim_unit_ops_t *unit, sim_trace_fn on_row,
                      void *ctx, sim_summary_t *out, char *err, size_t err_len);
int sim_run_single_with_unit(const scenario_t *sc, const sim_unit_ops_t *unit,
                             sim_trace_fn on_row, void *ctx, sim_summary_t *out, char *err,
                             size_t err_len);

#endif /* SKIDPROOF_SIM_H */
