/*
 * metrics.h -- run metrics accumulated per plant sub-step (sim_summary_t).
 * Definitions (docs/model.md, "Metrics"):
 *  - braking: pedal demand > 0, main wheel loaded, ground speed above
 *    locked_min_speed_mps;
 *  - tyre-limited braking: braking while the brake at the demanded pressure
 *    (brake_static_torque_nm at pedal x supply, over the rolling radius) can
 *    exceed the peak friction mu_peak_available * main normal load, so that
 *    the wheel would lock without antiskid; torque-limited otherwise (the
 *    brake, not the tyre, is the limit: no unit can do better there);
 *  - antiskid efficiency: integral of the braking friction force over the
 *    integral of mu_peak * load, over tyre-limited braking (the standard
 *    friction utilisation, where the antiskid is what limits);
 *  - friction utilisation: the same over all braking;
 *  - locked: after spin-up, main slip > locked_slip while ground speed >
 *    locked_min_speed_mps and the main wheel is loaded;
 *  - spun up (for the lock count): the first time after main-gear touchdown
 *    that the loaded main wheel's slip < 0.2, or 3 s after touchdown at the
 *    latest (a wheel braked before it spun up, e.g. pedal pressed before
 *    touchdown without antiskid, is then locked);
 *  - spin-up transient: from main-gear touchdown until the wheel has caught
 *    up with the runway: the first step, loaded and below 0.2 slip, at which
 *    the main slip has stopped falling (by less than 0.1 per second: the
 *    spin-up friction has done its work; what the slip does from there is
 *    braking), or 3 s after touchdown at the latest. Its peak slip is reported on its own (1 for a wheel at
 *    rest at touchdown); max_slip_after_spinup starts after it.
 */
#ifndef SKIDPROOF_METRICS_H
#define SKIDPROOF_METRICS_H

#include "plant.h"
#include "scenario.h"

typedef struct metrics {
    double friction_impulse_ns;  /* integral of main friction force while braking */
    double peak_impulse_ns;      /* integral of mu_peak * N while braking */
    double tyre_friction_ns;     /* integral of main friction force, tyre-limited braking */
    double tyre_peak_ns;         /* integral of mu_peak * N, tyre-limited braking */
    double braking_time_s;
    double tyre_limited_time_s;
    const plant_params_t *plant; /* brake ceiling (brake_static_torque_nm) */
    double locked_time_s;
    double max_slip_after_spinup; /* above locked_min_speed_mps, after the spin-up transient */
    int spun_up;
    int spinup_over;             /* the spin-up transient has ended */
    long spinup_steps;           /* plant steps of the transient so far */
    double spinup_prev_slip;     /* main slip of the transient's previous step */
    double spinup_slip_peak;     /* largest main slip of the transient (NaN before touchdown) */
    double spinup_slip_peak_time_s; /* run time it held (-1 before touchdown) */
    double spinup_end_time_s;    /* run time the transient ended (-1 until then) */
    double peak_pressure_pa;
    int touched_down;
    double td_time_s;
    double td_x_m;
    double td_speed_mps;
    double td_sink_mps;
    double td_pitch_rad;
    plant_state_t td_state;      /* the state just before main-gear touchdown (energy ledger) */
} metrics_t;

/* Zeroed metrics for a run of plant p (kept by pointer for the brake ceiling). */
void metrics_init(metrics_t *m, const plant_params_t *p);

/* Account one plant step of length dt_s that went from *before to *after
 * with diagnostics *aux, under pedal demand pedal (0..1). */
void metrics_step(metrics_t *m, const sim_config_t *cfg, const plant_state_t *before,
                  const plant_state_t *after, const plant_aux_t *aux, double pedal,
                  double dt_s);

/* Antiskid efficiency (tyre-limited friction utilisation), 0 when there was
 * no tyre-limited braking. */
double metrics_efficiency(const metrics_t *m);

/* Braking friction over mu_peak * load alone (0 before any braking). */
double metrics_friction_utilisation(const metrics_t *m);

#endif /* SKIDPROOF_METRICS_H */
