/* metrics.c -- see metrics.h. */
#include "metrics.h"

#include <math.h>
#include <string.h>

#include "brake_limit.h"

#define SPINUP_SLIP 0.2
#define SPINUP_WINDOW_S 3.0 /* a wheel not spun up by then counts as spun up (and locked) */
/* Slip rate (per second) below which the spin-up has died down. The
 * spin-up itself lowers the slip far faster (about 0.8 per second on the
 * 0.2 runway, 10 on the dry one); near its settled value the slip's excess
 * decays exponentially (time constant about 7 ms dry, 35 ms on snow with
 * the default wheel), so this leaves it within a few thousandths of it. */
#define SPINUP_SETTLED_RATE_PER_S 0.1

void metrics_init(metrics_t *m, const plant_params_t *p)
{
    memset(m, 0, sizeof *m);
    m->plant = p;
    m->td_time_s = -1.0;
    m->spinup_slip_peak = NAN;
    m->spinup_slip_peak_time_s = -1.0;
    m->spinup_end_time_s = -1.0;
}

/* One step of the spin-up transient (metrics.h): the wheel has caught up
 * with the runway once its slip, below SPINUP_SLIP on a loaded wheel, has
 * stopped falling (to within SPINUP_SETTLED_RATE_PER_S). A slip threshold
 * alone ends it while the wheel is still accelerating through the
 * threshold, and the transient's tail then reads as braking slip. The step
 * that ends it is the first one after it. */
static void spinup_step(metrics_t *m, const plant_state_t *before, double slip, int loaded,
                        double dt_s)
{
    if (!m->touched_down || m->spinup_over) {
        return;
    }
    int caught_up = m->spinup_steps > 0 && loaded && slip < SPINUP_SLIP &&
                    m->spinup_prev_slip - slip < SPINUP_SETTLED_RATE_PER_S * dt_s;
    double t_after = before->time_s + dt_s;
    if (caught_up || t_after - m->td_time_s > SPINUP_WINDOW_S) {
        m->spinup_over = 1;
        m->spinup_end_time_s = before->time_s;
        return;
    }
    if (m->spinup_steps == 0 || slip > m->spinup_slip_peak) {
        m->spinup_slip_peak = slip;
        m->spinup_slip_peak_time_s = before->time_s; /* aux holds the step's start */
    }
    m->spinup_prev_slip = slip;
    m->spinup_steps++;
}

void metrics_step(metrics_t *m, const sim_config_t *cfg, const plant_state_t *before,
                  const plant_state_t *after, const plant_aux_t *aux, double pedal,
                  double dt_s)
{
    if (!m->touched_down && after->main_touchdown_time_s >= 0.0) {
        m->touched_down = 1;
        m->td_time_s = after->main_touchdown_time_s;
        m->td_x_m = before->x_m;
        m->td_speed_mps = before->xdot_mps;
        m->td_sink_mps = -before->zdot_mps;
        m->td_pitch_rad = before->theta_rad;
        m->td_state = *before;
    }
    if (after->brake_pressure_pa > m->peak_pressure_pa) {
        m->peak_pressure_pa = after->brake_pressure_pa;
    }
    int loaded = aux->main_normal_n > 0.0;
    int fast = before->xdot_mps > cfg->locked_min_speed_mps;
    if (m->touched_down && !m->spun_up &&
        ((loaded && aux->main_slip < SPINUP_SLIP) ||
         after->time_s - m->td_time_s > SPINUP_WINDOW_S)) {
        m->spun_up = 1;
    }
    spinup_step(m, before, aux->main_slip, loaded, dt_s);
    if (m->spinup_over && fast && aux->main_slip > m->max_slip_after_spinup) {
        m->max_slip_after_spinup = aux->main_slip;
    }
    if (m->spun_up && loaded && fast && aux->main_slip > cfg->locked_slip) {
        m->locked_time_s += dt_s;
    }
    if (loaded && fast && pedal > 0.0) {
        m->friction_impulse_ns += aux->main_friction_n * dt_s;
        const double peak_n = aux->mu_peak_available * aux->main_normal_n;
        m->peak_impulse_ns += peak_n * dt_s;
        m->braking_time_s += dt_s;
        const double demand_pa = pedal * m->plant->hydraulics.supply_pressure_pa;
        const double brake_n =
            brake_static_torque_nm(m->plant, demand_pa) / m->plant->main_wheel.radius_m;
        if (brake_n > peak_n) {
            m->tyre_friction_ns += aux->main_friction_n * dt_s;
            m->tyre_peak_ns += peak_n * dt_s;
            m->tyre_limited_time_s += dt_s;
        }
    }
}

double metrics_efficiency(const metrics_t *m)
{
    return m->tyre_peak_ns > 0.0 ? m->tyre_friction_ns / m->tyre_peak_ns : 0.0;
}

double metrics_friction_utilisation(const metrics_t *m)
{
    return m->peak_impulse_ns > 0.0 ? m->friction_impulse_ns / m->peak_impulse_ns : 0.0;
}
