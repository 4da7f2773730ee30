/*
 * sys_monitor.h -- the system safety requirements of spec/hazards.md that a
 * closed-loop run can violate, evaluated on every control period of every
 * abs=on and abs=off run (not the ideal oracle, which is no system). The
 * thresholds are the requirements' own (spec/hazards.md section 3):
 *  - SYS-02: braking withheld (pedal > 0.5, wheel loaded, ground speed > 6
 *    m/s, valve command < 1 MPa, mu_peak >= 0.1) for longer than 1.0 s is
 *    annunciated (antiskid_inop or a fault bit) within 2.5 s of its start and
 *    ends within 3.0 s;
 *  - SYS-05: after spin-up (the wheel loaded at slip < 0.2, or 3 s after
 *    the first load: the touchdown spin-up is no lock) and while the unit
 *    claims protection (antiskid_inop = 0, no fault bit) no wheel lock
 *    (wheel < 0.3 x ground speed, ground speed > 6 m/s, loaded,
 *    mu_peak >= 0.1) lasts longer than 0.1 s;
 *  - SYS-06: with no pedal demand, or airborne, for 0.2 s, the brake
 *    pressure stays at or below 0.5 MPa;
 *  - SYS-10: a disagreement of more than 1 MPa between the brake pressure
 *    and the unit's command (before any valve fault) raises a fault bit
 *    within 0.3 s of its start (or ends before);
 *  - SYS-13: with the gear loaded for 3.5 s and the pedal above 0.5,
 *    touchdown protection (1E) does not withhold the brakes (abs=on);
 *  - SYS-09: a run without an injected fault, armed, raises no fault bit and
 *    no antiskid_inop (abs=on);
 *  - SYS-01 (needs the ideal run, sys_monitor_finish): a run without an
 *    injected fault, armed, stops within 1.10 x the ideal stop distance;
 *  - SR-05 in closed loop: no wheel lock (the summary's wheels_locked) in an
 *    abs=on run without an injected fault.
 */
#ifndef SKIDPROOF_SYS_MONITOR_H
#define SKIDPROOF_SYS_MONITOR_H

#include <stddef.h>
#include <stdint.h>

/* Requirement IDs the monitor reports, one bit each. */
#define SYS_MON_IDS(X) X(SR_05, "SR-05") X(SYS_01, "SYS-01") X(SYS_02, "SYS-02") \
    X(SYS_05, "SYS-05") X(SYS_06, "SYS-06") X(SYS_09, "SYS-09") X(SYS_10, "SYS-10") \
    X(SYS_13, "SYS-13")

#define SYS_MON_ENUM(id, text) SYS_MON_BIT_##id,
enum { SYS_MON_IDS(SYS_MON_ENUM) SYS_MON_COUNT };
#undef SYS_MON_ENUM

/* One control period as the monitor sees it (plant truth and unit outputs). */
typedef struct sys_sample {
    double t_s;
    double ground_speed_mps;
    double wheel_speed_mps;   /* main wheel surface speed */
    double main_normal_n;
    double mu_peak;           /* mu_peak_available */
    double pedal;             /* demand 0..1 */
    double valve_command_pa;  /* what the valve applies (after its injected faults) */
    double unit_command_pa;   /* what the unit commanded (its DAC count in Pa) */
    double brake_pressure_pa;
    uint32_t situation;       /* 1..10, 0 for units without situations */
    uint32_t faults;
    uint32_t antiskid_inop;
} sys_sample_t;

typedef struct sys_monitor {
    int enabled;               /* 0 for the ideal oracle */
    uint32_t violated;         /* bit SYS_MON_BIT_x */
    double withheld_start_s;   /* < 0: not withholding */
    int withheld_annunciated;  /* an annunciation since the interval started */
    double lock_start_s;       /* < 0: not locked while protected */
    double loaded_since_s;     /* first loaded period, < 0 before touchdown */
    int spun_up;
    double quiet_start_s;      /* < 0: demand present and loaded */
    double track_start_s;      /* < 0: brake pressure follows the unit's command */
    int track_annunciated;     /* a fault bit, or inop raised, since the disagreement started */
    int track_inop_before;     /* inop was on when the disagreement started (it then says nothing of it) */
    double loaded_run_s;       /* start of the current loaded interval, < 0 when unloaded */
} sys_monitor_t;

void sys_monitor_init(sys_monitor_t *m, int enabled);

/* Account one control period. */
void sys_monitor_period(sys_monitor_t *m, const sys_sample_t *s);

/* End of run: the run-level checks. nominal: abs=on, armed, no [faults] key. */
void sys_monitor_finish(sys_monitor_t *m, int nominal, uint32_t faults_seen, int inop_seen,
                        int wheels_locked);

/* SYS-01 once the ideal stop distance is known (sim_run). */
void sys_monitor_stop_bound(uint32_t *violated, int nominal, int stopped, double stop_m,
                            double ideal_m);

/* Text of bit k ("SYS-05"), NULL past the last. */
const char *sys_monitor_id(int k);

#endif /* SKIDPROOF_SYS_MONITOR_H */
