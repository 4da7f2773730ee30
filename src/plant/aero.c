/* aero.c -- aerodynamics and thrust; see aero.h and docs/model.md. */
#include "aero.h"

#include <math.h>

aero_forces_t aero_forces(const plant_params_t *p, double airspeed_x_mps, double zdot_mps,
                          double theta_rad, double thetadot_radps, double spoiler_fraction)
{
    const plant_aero_params_t *a = &p->aero;
    aero_forces_t f = {0.0, 0.0, 0.0, 0.0, 0.0};
    double v2 = airspeed_x_mps * airspeed_x_mps + zdot_mps * zdot_mps;
    if (!(v2 > 1e-6)) {
        return f;
    }
    double v = sqrt(v2);
    double cg = airspeed_x_mps / v; /* cos and sin of the air-path slope gamma */
    double sg = zdot_mps / v;
    double gamma = atan2(zdot_mps, airspeed_x_mps);
    double alpha = theta_rad - gamma;
    double sf = spoiler_fraction;
    double cl = (a->cl0 + a->cl_alpha_per_rad * alpha) * (1.0 - sf * (1.0 - a->spoiler_cl_factor));
    double cd = a->cd0 + a->cd_k * cl * cl + sf * a->spoiler_cd_increment;
    double chord = p->airframe.chord_m;
    double cm = a->cm0 + a->cm_alpha_per_rad * alpha +
                a->cm_q_per_rad * thetadot_radps * chord / (2.0 * v);
    double qs = 0.5 * p->env.air_density_kgpm3 * v2 * p->airframe.wing_area_m2;
    f.lift_n = qs * cl;
    f.drag_n = qs * cd;
    f.fx_n = -f.drag_n * cg - f.lift_n * sg;
    f.fz_n = f.lift_n * cg - f.drag_n * sg;
    f.moment_nm = qs * chord * cm;
    return f;
}

thrust_forces_t thrust_forces(const plant_engine_params_t *e, double cos_theta, double sin_theta,
                              double reverse_fraction)
{
    double r = reverse_fraction;
    double per_engine = (1.0 - r) * e->idle_thrust_n - r * e->reverse_thrust_n;
    /* PR-12: the bound per engine first (the provers miss it inside the
     * product with the engine count) */
    /*@ assert thrust_idle_part: 0.0 <= (1.0 - r) * e->idle_thrust_n <= e->idle_thrust_n; */
    /*@ assert thrust_reverse_part: 0.0 <= r * e->reverse_thrust_n <= e->reverse_thrust_n; */
    /*@ assert thrust_per_engine: -e->reverse_thrust_n <= per_engine <= e->idle_thrust_n; */
    double total = (double)e->engine_count * per_engine;
    double ca = 1.0;
    double sa = 0.0;
    if (e->thrust_angle_rad != 0.0) {
        ca = cos(e->thrust_angle_rad);
        sa = sin(e->thrust_angle_rad);
    }
    thrust_forces_t t;
    t.thrust_n = total;
    t.fx_n = total * (cos_theta * ca - sin_theta * sa); /* cos(theta + alpha) */
    t.fz_n = total * (sin_theta * ca + cos_theta * sa);
    t.moment_nm = total * e->thrust_arm_m;
    return t;
}
