/*
 * scenario.h -- everything one closed-loop landing run needs.
 *
 * The io engineer maps INI keys onto these fields by offsetof: names are
 * stable; each comment gives meaning, unit and a sensible range
 * ("range a..b"). Times marked "(< 0 = never)" disable the event.
 */
#ifndef SKIDPROOF_SCENARIO_H
#define SKIDPROOF_SCENARIO_H

#include "abs_params.h"
#include "plant.h"
#include "plant_params.h"

/* Which unit sits behind the controller boundary. */
typedef enum sim_abs_kind {
    SIM_ABS_OFF = 0,   /* no antiskid: pedal ADC mapped straight to the valve DAC */
    SIM_ABS_IDEAL = 1, /* oracle: brake torque holding slip at the true mu peak (physical limit) */
    SIM_ABS_ON = 2     /* the controller's fixed-point unit (abs_init/abs_step) */
} sim_abs_kind_t;

/* Run control. */
typedef struct sim_config {
    double control_period_s;      /* ABS control period; default 0.002; range 0.0005..0.02 (whole us) */
    int plant_substeps;           /* plant steps per control period; default 2 (1 ms); range 1..100 */
    double max_time_s;            /* end of run if not stopped; default 120; range 1..1000 */
    double stop_speed_mps;        /* "stopped" below this ground speed; default 0.5; range 0.1..10 */
    int trace_decimation;         /* control periods per trace row; default 10; range 1..100000 */
    double locked_slip;           /* a wheel is locked above this slip ...; default 0.9; range 0.5..1 */
    double locked_min_speed_mps;  /* ... while ground speed is above this; default 5; range 0..50 */
    double locked_min_time_s;     /* wheels_locked flag when locked longer than this; default 0.1; range 0..10 */
} sim_config_t;

/* Pilot brake pedal. */
typedef struct sim_pedal {
    double fraction;              /* pedal travel 0..1 (1 = full demand = supply pressure); default 1 */
    double apply_time_s;          /* start of application after main-gear touchdown; default 1.0; range 0..60 */
    int before_touchdown;         /* 1 = pedal already pressed from the start of the run (apply_time ignored); 0/1 */
    double ramp_time_s;           /* travel from 0 to fraction; default 0.5; range 0..10 */
} sim_pedal_t;

/* I/O emulation between plant truth and the unit (src/sim/hwio.c). */
typedef struct sim_io {
    int wheel_pulses_per_rev;     /* main-wheel sensor teeth; default 4096; range 1..65535 */
    int nose_pulses_per_rev;      /* nose-wheel sensor teeth; default 4096; range 1..65535 */
    double pressure_full_scale_pa;/* transducer span (ADC 1023); default 25e6; range 1e6..6.5e7 */
    double wow_stroke_m;          /* WOW discrete when the main strut is compressed beyond; default 0.02; range 0..0.3 */
    int abs_switch;               /* crew antiskid switch at start: 1 armed, 0 off; default 1 */
} sim_io_t;

/* Fault injection (src/sim/hwio.c, src/sim/sim.c; the failure modes of
 * spec/fmea.md). Each fault starts at its run time and lasts to the end of
 * the run (< 0 = never). "Stuck" holds the value of the last period before
 * the onset. */
typedef struct sim_faults {
    double nose_sensor_fail_time_s;   /* nose-wheel sensor dead from this time (FM-07; < 0 = never); default -1 */
    double main_sensor_fail_time_s;   /* main-wheel sensor dead from this time (FM-01; < 0 = never); default -1 */
    double pressure_saturate_time_s;  /* pressure ADC stuck at 1023 from this time (FM-11; < 0 = never); default -1 */
    double abs_switch_off_time_s;     /* crew switches antiskid off at this time (FM-21; < 0 = never); default -1 */
    double main_sensor_stuck_time_s;  /* main-wheel pulse count frozen at its last value from this time (FM-02; < 0 = never); default -1 */
    double nose_sensor_stuck_time_s;  /* nose-wheel pulse count frozen at its last value from this time (FM-08; < 0 = never); default -1 */
    double pressure_zero_time_s;      /* pressure ADC reads 0 from this time (FM-10; < 0 = never); default -1 */
    double pressure_stuck_time_s;     /* pressure ADC frozen at its last value from this time (FM-13; < 0 = never); default -1 */
    double pedal_stuck_time_s;        /* pedal transducer A's ADC frozen at its last value from this time (FM-14; < 0 = never); default -1 */
    double wow_stuck_air_time_s;      /* WOW discrete reads air (0) from this time (FM-18; < 0 = never); default -1 */
    double wow_stuck_ground_time_s;   /* WOW discrete reads ground (1) from this time (FM-19; < 0 = never); default -1 */
    double valve_stuck_time_s;        /* servo valve holds the pressure command of the last period from this time (FM-24; < 0 = never); default -1 */
    double valve_open_time_s;         /* servo valve stuck open to supply from this time (FM-25; < 0 = never); default -1 */
    double valve_closed_time_s;       /* servo valve stuck closed to return from this time (FM-26; < 0 = never); default -1 */
    double missed_period_time_s;      /* the unit misses the first control period at or after this time: the valve keeps its command, the next frame counts two periods of pulses (FM-35; < 0 = never); default -1 */
    double unit_reset_time_s;         /* the unit is reset at the first control period at or after this time: a warm restart (abs_restart) or, with unit_reset_warm = 0, a power-up (abs_init) (FM-36; < 0 = never); default -1 */
    double inop_stuck_off_time_s;     /* the antiskid-inop annunciation reads off from this time, whatever the unit drives (FM-39; < 0 = never); default -1 */
    double main_sensor_dropout_time_s;/* main-wheel sensor signal drops out intermittently from this time: the pulses during each dropout are lost (FM-03; < 0 = never); default -1 */
    double main_sensor_noise_time_s;  /* spurious main-wheel pulses (interference) are counted from this time (FM-04; < 0 = never); default -1 */
    double nose_sensor_noise_time_s;  /* spurious nose-wheel pulses (interference) are counted from this time (FM-09; < 0 = never); default -1 */
    double pedal_open_time_s;         /* pedal transducer A open circuit from this time: the ADC input is pulled down and reads 0, below the live zero (FM-15; < 0 = never); default -1 */
    double wow_invalid_time_s;        /* WOW discrete reads wow_invalid_value, neither air nor ground, from this time (FM-20; < 0 = never); default -1 */
    double supply_loss_time_s;        /* hydraulic supply lost from this time: the supply pressure decays to the return pressure (FM-28; < 0 = never); default -1 */
    double supply_reduced_time_s;     /* hydraulic supply pressure falls to supply_reduced_pa from this time (FM-29; < 0 = never); default -1 */
    double brake_leak_time_s;         /* the brake line leaks to the return from this time; the fluid lost empties the reservoir, then the supply is lost (FM-31; < 0 = never); default -1 */
    double pedal_b_stuck_time_s;      /* pedal transducer B's ADC frozen at its last value from this time (FM-14; < 0 = never); default -1 */
    double pedal_b_open_time_s;       /* pedal transducer B open circuit from this time: reads 0 (FM-15; < 0 = never); default -1 */
    double pressure_offset_time_s;    /* pressure transducer reads pressure_offset_pa + pressure_drift_paps x (t - onset) off the true pressure from this time, before the ADC (FM-12; < 0 = never); default -1 */
    double abs_switch_stuck_armed_time_s; /* antiskid switch discrete reads armed (1) from this time, whatever the crew selects (FM-22; < 0 = never); default -1 */
    double valve_dac_stuck_time_s;    /* valve drive DAC output holds the count of the last period (or valve_dac_stuck_count) from this time, whatever the unit writes (FM-38; < 0 = never); default -1 */
    double fault_discretes_lost_time_s; /* the fault discretes read 0 at the aircraft from this time, whatever the unit drives (FM-41; < 0 = never); default -1 */
    double inop_stuck_on_time_s;      /* the antiskid-inop annunciation reads on from this time, whatever the unit drives (FM-40: a false annunciation; < 0 = never); default -1 */
    double param_corrupt_time_s;      /* one field of the unit's parameter memory (RAM) is corrupted at the first control period at or after this time: param_corrupt_row's field XOR param_corrupt_xor (FM-37; < 0 = never); default -1 */
    double fault_discretes_stuck_time_s; /* the fault discretes read fault_discretes_stuck_value at the aircraft from this time, whatever the unit drives (FM-41 stuck; < 0 = never); default -1 */
    double pedal_noise_time_s;        /* pedal transducer A reads uniform noise of +-pedal_noise_counts about its count from this time (FM-16; < 0 = never); default -1 */
    double pedal_overrange_time_s;    /* pedal transducer A's ADC word reads pedal_overrange_count, above the 10-bit range, from this time (FM-17; < 0 = never); default -1 */
    double abs_switch_invalid_time_s; /* the antiskid switch byte reads abs_switch_invalid_value, neither off nor armed, from this time (FM-23; < 0 = never); default -1 */
    double return_blocked_time_s;     /* the return line is partly blocked from this time: the brake releases only down to return_blocked_pa (FM-30; < 0 = never); default -1 */
} sim_faults_t;

/* Magnitudes, durations and the seed of the fault models of sim_faults_t
 * (same [faults] section). They matter only while their fault is active.
 * The random models draw from a PRNG seeded with fault_seed, one stream per
 * model, so that a run is reproducible and one model's draws do not shift
 * another's. */
typedef struct sim_fault_params {
    int fault_seed;                   /* seed of the random fault models (dropout gaps, spurious pulses); default 1; range 0..999999999 */
    double main_sensor_dropout_s;     /* length of one dropout of the main-wheel sensor signal; default 0.0005; range 1e-5..1 */
    double main_sensor_dropout_gap_s; /* mean time with the signal present between two dropouts (exponentially distributed); default 0.05; range 1e-4..100 */
    double main_sensor_noise_rate_hz; /* mean rate of spurious main-wheel pulses (Poisson); default 2000; range 1..1e6 */
    double nose_sensor_noise_rate_hz; /* mean rate of spurious nose-wheel pulses (Poisson); default 2000; range 1..1e6 */
    int wow_invalid_value;            /* the byte the WOW discrete reads while invalid; default 2; range 2..255 */
    double supply_loss_tau_s;         /* time constant of the supply decay after a loss (accumulator bleed-down; 0 = at once); default 0.5; range 0..60 */
    double supply_reduced_pa;         /* supply pressure after the reduction (below [hydraulics] supply_pressure_pa); default 1e7; range 0..4e7 */
    double brake_leak_flow_m3ps;      /* leak flow with the nominal supply pressure across the leak (orifice: flow ~ sqrt of the pressure); default 2e-4; range 1e-7..1e-2 */
    double brake_leak_fluid_m3;       /* fluid the system can lose through the leak before the pump runs dry; default 0.002; range 1e-5..1 */
    int unit_reset_warm;              /* 1: the injected reset keeps the unit's retained failure record (a watchdog or brown-out reset, SR-22); 0: the record is lost too (a power interruption: the unit starts as at power-up); the linked unit only (an external unit restarts as it is built; the bench's emulated unit keeps it); default 1; range 0..1 */
    double pressure_offset_pa;        /* pressure transducer zero shift, signed (reading minus truth): -1.5 MPa, 6 % of the 25 MPa span, is a zero shifted by an over-pressure or a drifted bridge reference, reading low (the direction that lowers the skid-onset pressure) by more than the unit's 1 MPa disagreement tolerance; default -1.5e6; range -6.5e7..6.5e7 */
    double pressure_drift_paps;       /* pressure transducer drift, signed, Pa per s since the onset, added to the offset (0: the default fault is a steady shift; -1e5 adds 1.5 MPa in 15 s); default 0; range -1e7..1e7 */
    int valve_dac_stuck_count;        /* the count the stuck valve DAC holds: -1 = the count of the last period before the onset (a frozen output latch), 0..4095 a count of its own (a shorted bit pattern); default -1; range -1..4095 */
    double missed_period_repeat_s;    /* after the first missed period, the unit misses another one every this long (an overrunning task; 0 = the first only); default 0; range 0..100 */
    int param_corrupt_row;            /* the corrupted parameter: its row in abs_param_table.h, 0-based (14 = decel_enter_mmps2; `skidproof keys` lists the [abs] keys in that order); default 14; range 0..37 */
    int param_corrupt_xor;            /* the bits flipped in that field (32768 makes the default decel_enter of 40 m/s^2 7.2 m/s^2, inside the range abs_init accepts: every braking deceleration then reads as a skid); default 32768; range 1..65535 */
    int fault_discretes_stuck_value;  /* the word the stuck fault discretes read (each bit one line); default 255; range 0..255 */
    int pedal_noise_counts;           /* amplitude of the pedal noise, ADC counts (100 is 12 % of the 819-count span, above SR-21's 81-count disagreement tolerance); default 100; range 1..1023 */
    int pedal_overrange_count;        /* the word the over-range pedal ADC reads (a stuck bit above the ten the converter drives); default 2047; range 1024..65535 */
    int abs_switch_invalid_value;     /* the byte the antiskid switch reads while invalid; default 2; range 2..255 */
    double return_blocked_pa;         /* pressure behind a partly blocked return line, the lowest the brake releases to (below [hydraulics] supply_pressure_pa; 2 MPa is ten times the nominal return); default 2e6; range 0..4e7 */
} sim_fault_params_t;

/* Every field of sim_faults_t (fault_onset, the FMEA grid); the static
 * assert in sim.c keeps the list complete. */
#define SIM_FAULT_FIELDS(X)                                                                \
    X(nose_sensor_fail_time_s) X(main_sensor_fail_time_s) X(pressure_saturate_time_s)      \
    X(abs_switch_off_time_s) X(main_sensor_stuck_time_s) X(nose_sensor_stuck_time_s)       \
    X(pressure_zero_time_s) X(pressure_stuck_time_s) X(pedal_stuck_time_s)                 \
    X(wow_stuck_air_time_s) X(wow_stuck_ground_time_s) X(valve_stuck_time_s)               \
    X(valve_open_time_s) X(valve_closed_time_s) X(missed_period_time_s)                    \
    X(unit_reset_time_s) X(inop_stuck_off_time_s) X(main_sensor_dropout_time_s)           \
    X(main_sensor_noise_time_s) X(nose_sensor_noise_time_s) X(pedal_open_time_s)           \
    X(wow_invalid_time_s) X(supply_loss_time_s) X(supply_reduced_time_s)                   \
    X(brake_leak_time_s) X(pedal_b_stuck_time_s) X(pedal_b_open_time_s)                   \
    X(pressure_offset_time_s) X(abs_switch_stuck_armed_time_s) X(valve_dac_stuck_time_s)  \
    X(fault_discretes_lost_time_s) X(inop_stuck_on_time_s) X(param_corrupt_time_s)         \
    X(fault_discretes_stuck_time_s) X(pedal_noise_time_s) X(pedal_overrange_time_s)        \
    X(abs_switch_invalid_time_s) X(return_blocked_time_s)

/* One run. Fault and pedal times are run times (s since start) unless noted. */
typedef struct scenario {
    plant_params_t plant;         /* aircraft, runway, hydraulics, brake, environment */
    plant_initial_t initial;      /* touchdown conditions */
    sim_config_t sim;
    sim_pedal_t pedal;
    sim_abs_kind_t abs_unit;      /* default SIM_ABS_ON */
    sim_io_t io;
    sim_faults_t faults;
    sim_fault_params_t fault_params;
    abs_params_t abs;             /* controller parameters; abs.io is filled by sim_run */
} scenario_t;

/* Default scenario: reference aircraft, dry runway, ABS on, full pedal 1 s
 * after touchdown, no faults, reversers off. */
void scenario_default(scenario_t *sc);

/* Derive the controller I/O configuration from the scenario (radius in mm,
 * ppr, period in us, kPa spans). Returns 0, or nonzero when a value does not
 * fit the boundary's integer fields. */
int scenario_io_config(const scenario_t *sc, abs_io_config_t *io);

#endif /* SKIDPROOF_SCENARIO_H */
