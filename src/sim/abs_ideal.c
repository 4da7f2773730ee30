/* abs_ideal.c -- slip-at-peak oracle; see abs_ideal.h and docs/model.md. */
#include "abs_ideal.h"

#include "brake_limit.h"
#include "friction.h"

double abs_ideal_torque(const plant_state_t *s, const plant_params_t *p, double normal_n,
                        double pedal_fraction, double dt_s)
{
    const plant_friction_params_t *f = &p->friction;
    const plant_wheel_params_t *w = &p->main_wheel;
    double v = s->xdot_mps;
    double sp = mu_peak_slip(f);
    double mu_peak = mu_max_at(f, s->x_m + p->main_strut.attach_x_m, v);
    double target = v * (1.0 - sp) / w->radius_m; /* wheel speed at the peak slip */
    double roll = w->rolling_resistance * normal_n * w->radius_m;
    /* steady torque at the peak plus a deadbeat-like correction over two steps */
    double t = mu_peak * mu_ratio_of_slip(f, sp) * normal_n * w->radius_m - roll +
               w->inertia_kgm2 * (s->main_omega_radps - target) / (2.0 * dt_s);
    double pedal = pedal_fraction < 0.0 ? 0.0 : (pedal_fraction > 1.0 ? 1.0 : pedal_fraction);
    /* no better than the plant's brake at the demanded pressure (the
     * hydraulics are bypassed in torque mode, their ceiling is not) */
    double cap = brake_static_torque_nm(p, pedal * p->hydraulics.supply_pressure_pa);
    return t < 0.0 ? 0.0 : (t > cap ? cap : t);
}
