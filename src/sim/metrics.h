/*
 * metrics.h -- run metrics accumulated per plant sub-step (sim_summary_t).
 * Definitions (docs/model.md, "Metrics"):
 *  - braking: pedal demand > 0, main wheel loaded, ground speed above
 *    locked_min_speed_mps;
 *  - antiskid efficiency: integral of the braking friction force over the
 *    integral of the friction force obtainable, while braking: the lesser of
 *    mu_peak_available * main normal load and the brake's torque capacity
 *    over the rolling radius (no unit can use friction the brake cannot
 *    reach; on a dry runway the brake, not the antiskid, is the limit),
 *    but not less than the friction obtained (wheel spin-up inertia);
 *  - friction utilisation: the same over mu_peak_available * load alone;
 *  - locked: after spin-up, main slip > locked_slip while ground speed >
 *    locked_min_speed_mps and the main wheel is loaded;
 *  - spin-up: the first time after main-gear touchdown that main slip < 0.2,
 *    or 3 s after touchdown at the latest (a wheel braked before it spun up,
 *    e.g. pedal pressed before touchdown without antiskid, is then locked).
 */
#ifndef SKIDPROOF_METRICS_H
#define SKIDPROOF_METRICS_H

#include "plant.h"
#include "scenario.h"

typedef struct metrics {
    double friction_impulse_ns;  /* integral of main friction force while braking */
    double available_impulse_ns; /* integral of min(mu_peak * N, brake_force_cap_n) while braking */
    double peak_impulse_ns;      /* integral of mu_peak * N while braking */
    double brake_force_cap_n;    /* brake torque capacity / rolling radius, N */
    double locked_time_s;
    double max_slip_after_spinup;
    int spun_up;
    double peak_pressure_pa;
    int touched_down;
    double td_time_s;
    double td_x_m;
    double td_speed_mps;
    double td_sink_mps;
    double td_pitch_rad;
} metrics_t;

/* Zeroed metrics for a run whose brake reaches at most brake_force_cap_n. */
void metrics_init(metrics_t *m, double brake_force_cap_n);

/* Account one plant step of length dt_s that went from *before to *after
 * with diagnostics *aux, under pedal demand pedal (0..1). */
void metrics_step(metrics_t *m, const sim_config_t *cfg, const plant_state_t *before,
                  const plant_state_t *after, const plant_aux_t *aux, double pedal,
                  double dt_s);

/* Antiskid efficiency, 0 when there was no braking. */
double metrics_efficiency(const metrics_t *m);

/* Braking friction over mu_peak * load alone (0 before any braking). */
double metrics_friction_utilisation(const metrics_t *m);

#endif /* SKIDPROOF_METRICS_H */
