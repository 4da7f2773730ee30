/*
 * plant.c -- one fixed plant step (docs/model.md, "Integration"):
 * forces from the state at the start of the step; wheels and RPCS by
 * linearly-implicit Euler; airframe by semi-implicit (symplectic) Euler;
 * energy accumulators with step-average velocities so that the kinetic
 * energy balance closes to rounding for the dissipative terms.
 */
#include "plant.h"

#include <math.h>
#include <stddef.h>

#include "aero.h"
#include "brake.h"
#include "friction.h"
#include "range_check.h"
#include "rpcs.h"
#include "state_check.h"
#include "strut.h"
#include "wheel.h"

/* Strut reaction on the airframe (paper eqs. 10-15) in earth axes. */
typedef struct gear_load {
    strut_geometry_t geo;
    double force_n;   /* axial strut force */
    double normal_n;  /* vertical runway load F cos(theta) */
    double fx_n;      /* horizontal force without tyre friction: -F sin(theta) or 0 */
} gear_load_t;

static gear_load_t gear_load(const plant_strut_params_t *sp, const plant_state_t *s, double c,
                             double sn)
{
    gear_load_t g;
    g.geo = strut_geometry(sp, s->z_m, s->zdot_mps, c, sn, s->thetadot_radps);
    g.force_n = strut_force(sp, g.geo.stroke_m, g.geo.stroke_rate_mps);
    g.normal_n = g.force_n * c;
    g.fx_n = sp->axial_projection ? -g.force_n * sn : 0.0;
    return g;
}

static double ramp(double v, double rate, double dt, int up)
{
    double n = up ? v + rate * dt : v - rate * dt;
    return n < 0.0 ? 0.0 : (n > 1.0 ? 1.0 : n);
}

/* Spoilers after nose-gear touchdown; reversers after the deploy delay, stowed at low speed. */
static void surfaces_step(plant_state_t *n, const plant_params_t *p, double dt)
{
    if (p->aero.spoilers_enabled && n->nose_touchdown_time_s >= 0.0) {
        n->spoiler_fraction = ramp(n->spoiler_fraction, 1.0 / p->aero.spoiler_deploy_time_s, dt, 1);
    }
    const plant_engine_params_t *e = &p->engine;
    int deploy = e->reverse_enabled && n->main_touchdown_time_s >= 0.0 &&
                 n->time_s - n->main_touchdown_time_s >= e->reverse_deploy_delay_s &&
                 n->xdot_mps > e->reverse_stow_speed_mps;
    n->reverse_fraction = ramp(n->reverse_fraction, 1.0 / e->reverse_spool_time_s, dt, deploy);
}

static int inputs_ok(const plant_inputs_t *u, double dt_s)
{
    const range_check_t r[] = {
        {dt_s, 1e-6, 0.01}, {u->valve_command_pa, -1e9, 1e9}, {u->brake_torque_cmd_nm, -1e9, 1e9},
    };
    return ranges_ok(r, sizeof r / sizeof r[0]) && is_flag(u->torque_mode);
}

/* Brake torque for this step and the RPCS update (skipped in torque mode). */
static int brake_step(plant_state_t *n, const plant_params_t *p, const plant_inputs_t *u,
                      double dt, double *torque_nm)
{
    const plant_hydraulic_params_t *h = &p->hydraulics;
    if (u->torque_mode) {
        double t = u->brake_torque_cmd_nm;
        double cap = p->brake.torque_capacity_nm;
        *torque_nm = t < 0.0 ? 0.0 : (t > cap ? cap : t);
        return PLANT_OK;
    }
    *torque_nm = brake_torque(&p->brake, n->brake_play_pa);
    double cmd = u->valve_command_pa;
    cmd = cmd < 0.0 ? 0.0 : (cmd > h->supply_pressure_pa ? h->supply_pressure_pa : cmd);
    rpcs_state_t y = {n->valve_spool_m, n->line_pressure_pa, n->brake_pressure_pa,
                      n->piston_pos_m, n->piston_vel_mps};
    if (rpcs_step(&y, h, cmd, dt) != 0) {
        return PLANT_ERR_NONFINITE;
    }
    n->valve_spool_m = y.spool_m;
    n->line_pressure_pa = y.line_pressure_pa;
    n->brake_pressure_pa = y.brake_pressure_pa;
    n->piston_pos_m = y.piston_pos_m;
    n->piston_vel_mps = y.piston_vel_mps;
    double clamp_pa = brake_stack_force(h, y.piston_pos_m) / h->piston_area_m2;
    n->brake_play_pa = brake_play(n->brake_play_pa, clamp_pa, p->brake.hysteresis_pa);
    return PLANT_OK;
}

int plant_step(plant_state_t *s, const plant_params_t *p, const plant_inputs_t *u,
               double dt_s, plant_aux_t *aux)
{
    if (!inputs_ok(u, dt_s)) {
        return PLANT_ERR_INPUT;
    }
    const double dt = dt_s;
    const double mass = p->airframe.mass_kg;
    const double c = cos(s->theta_rad);
    const double sn = sin(s->theta_rad);
    const double v = s->xdot_mps;
    plant_state_t n = *s;

    /* big-contour reactions at the start of the step */
    gear_load_t gn = gear_load(&p->nose_strut, s, c, sn);
    gear_load_t gm = gear_load(&p->main_strut, s, c, sn);

    /* little contour: brake and wheels */
    double torque = 0.0;
    int rc = brake_step(&n, p, u, dt, &torque);
    if (rc != PLANT_OK) {
        return rc;
    }
    const plant_friction_params_t *f = &p->friction;
    double mu_peak_main = mu_max_at(f, s->x_m + gm.geo.arm_x_m, v);
    double mu_peak_nose = mu_max_at(f, s->x_m + gn.geo.arm_x_m, v);
    wheel_step_result_t wm = wheel_step(&p->main_wheel, f, v, s->main_omega_radps, gm.normal_n,
                                        mu_peak_main, torque, dt);
    wheel_step_result_t wn = wheel_step(&p->nose_wheel, f, v, s->nose_omega_radps, gn.normal_n,
                                        mu_peak_nose, 0.0, dt);
    n.main_omega_radps = wm.omega_radps;
    n.nose_omega_radps = wn.omega_radps;

    /* aerodynamics and thrust */
    aero_forces_t a = aero_forces(p, v + p->env.headwind_mps, s->zdot_mps, s->theta_rad,
                                  s->thetadot_radps, s->spoiler_fraction);
    thrust_forces_t t = thrust_forces(&p->engine, c, sn, s->reverse_fraction);

    /* gear forces and moments on the airframe: M = r_x F_z - r_z F_x */
    double gx_n = gn.fx_n - wn.friction_n;
    double gx_m = gm.fx_n - wm.friction_n;
    double gear_fx = gx_n + gx_m;
    double gear_fz = gn.normal_n + gm.normal_n;
    double gear_m = gn.geo.arm_x_m * gn.normal_n - gn.geo.arm_z_m * gx_n +
                    gm.geo.arm_x_m * gm.normal_n - gm.geo.arm_z_m * gx_m;
    double weight = mass * p->env.gravity_mps2;
    double fx = a.fx_n + t.fx_n + gear_fx;
    double fz = a.fz_n + t.fz_n + gear_fz - weight;
    double my = a.moment_nm + t.moment_nm + gear_m;

    /* semi-implicit Euler: rates first, positions with the new rates */
    n.xdot_mps = s->xdot_mps + dt * fx / mass;
    n.zdot_mps = s->zdot_mps + dt * fz / mass;
    n.thetadot_radps = s->thetadot_radps + dt * my / p->airframe.pitch_inertia_kgm2;
    n.x_m = s->x_m + dt * n.xdot_mps;
    n.z_m = s->z_m + dt * n.zdot_mps;
    n.theta_rad = s->theta_rad + dt * n.thetadot_radps;
    n.main_angle_rad = s->main_angle_rad + dt * n.main_omega_radps;
    n.nose_angle_rad = s->nose_angle_rad + dt * n.nose_omega_radps;
    n.time_s = s->time_s + dt;
    if (n.main_touchdown_time_s < 0.0 && gm.geo.stroke_m > 0.0) {
        n.main_touchdown_time_s = s->time_s;
    }
    if (n.nose_touchdown_time_s < 0.0 && gn.geo.stroke_m > 0.0) {
        n.nose_touchdown_time_s = s->time_s;
    }
    surfaces_step(&n, p, dt);

    /* energy ledger with step-average velocities */
    double vx = 0.5 * (s->xdot_mps + n.xdot_mps);
    double vz = 0.5 * (s->zdot_mps + n.zdot_mps);
    double wq = 0.5 * (s->thetadot_radps + n.thetadot_radps);
    double om = 0.5 * (s->main_omega_radps + n.main_omega_radps);
    double on = 0.5 * (s->nose_omega_radps + n.nose_omega_radps);
    double fric = wm.friction_n + wn.friction_n;
    n.aero_work_j += dt * (a.fx_n * vx + a.fz_n * vz + a.moment_nm * wq);
    n.thrust_work_j += dt * (t.fx_n * vx + t.fz_n * vz + t.moment_nm * wq);
    n.gravity_work_j -= dt * weight * vz;
    n.strut_work_j += dt * ((gear_fx + fric) * vx + gear_fz * vz + gear_m * wq);
    n.tyre_energy_j += dt * (wm.friction_n * (vx - om * p->main_wheel.radius_m) +
                             wn.friction_n * (vx - on * p->nose_wheel.radius_m));
    n.brake_energy_j += dt * wm.brake_torque_nm * om;
    n.rolling_energy_j += dt * (wm.rolling_torque_nm * om + wn.rolling_torque_nm * on);

    const char *field = NULL;
    /* PR-13: the only store into *s, and only for an accepted state */
    rc = plant_state_commit(s, &n, p, gn.geo.stroke_m + dt * gn.geo.stroke_rate_mps,
                            gm.geo.stroke_m + dt * gm.geo.stroke_rate_mps, &field);
    if (aux) {
        aux->range_field = field;
    }
    if (rc != PLANT_OK) {
        return rc;
    }
    if (aux) {
        aux->airspeed_mps = v + p->env.headwind_mps;
        aux->main_slip = wm.slip;
        aux->nose_slip = wn.slip;
        aux->main_mu = wm.mu;
        aux->nose_mu = wn.mu;
        aux->mu_peak_available = mu_peak_main;
        aux->main_normal_n = gm.normal_n;
        aux->nose_normal_n = gn.normal_n;
        aux->main_strut_force_n = gm.force_n;
        aux->nose_strut_force_n = gn.force_n;
        aux->main_stroke_m = gm.geo.stroke_m;
        aux->nose_stroke_m = gn.geo.stroke_m;
        aux->main_friction_n = wm.friction_n;
        aux->nose_friction_n = wn.friction_n;
        aux->brake_torque_nm = torque;
        aux->brake_torque_applied_nm = wm.brake_torque_nm;
        aux->lift_n = a.lift_n;
        aux->drag_n = a.drag_n;
        aux->thrust_n = t.thrust_n;
        aux->xddot_mps2 = fx / mass;
    }
    return PLANT_OK;
}
