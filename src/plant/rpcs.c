/* rpcs.c -- servo valve, pipeline and brake cylinder; see rpcs.h and docs/model.md. */
#include "rpcs.h"

#include "brake.h"

#include <float.h>
#include <math.h>

/*@ requires \is_finite(v) && \is_finite(lo) && \is_finite(hi) && lo <= hi;
    assigns \nothing;
    ensures \is_finite(\result) && lo <= \result <= hi;
    ensures lo <= v <= hi ==> \result == v;
*/
static double rpcs_clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

double valve_spool_target(const plant_hydraulic_params_t *h, double command_pa, double line_pa)
{
    double xm = h->valve_max_displacement_m;
    return rpcs_clamp(h->valve_gain_mppa * (command_pa - line_pa), -xm, xm);
}

/* Regularised orifice law sqrt(2/rho) dp / sqrt(|dp| + p_t) and its slope. */
/*@ requires hydraulic_params_ok(h);
    requires \is_finite(dp) && -2.0e+9 <= dp <= 2.0e+9;
    requires \valid(slope) && \separated(slope, h);
    assigns *slope;
    ensures orifice_sign: (dp >= 0.0 ==> \result >= 0.0) && (dp <= 0.0 ==> \result <= 0.0);
*/
static double orifice(const plant_hydraulic_params_t *h, double dp, double *slope)
{
    double k = sqrt(2.0 / h->fluid_density_kgpm3);
    double a = fabs(dp) + h->orifice_transition_pa;
    double r = sqrt(a);
    /*@ assert orifice_root_pos: r > 0.0; */
    /*@ assert orifice_k_nonneg: k >= 0.0; */
    /*@ assert orifice_num_sign: (dp >= 0.0 ==> k * dp >= 0.0) && (dp <= 0.0 ==> k * dp <= 0.0); */
    *slope = k * (0.5 * fabs(dp) + h->orifice_transition_pa) / (a * r);
    return k * dp / r;
}

/* Flow and its partial derivatives with respect to spool and line pressure. */
/*@ requires hydraulic_params_ok(h);
    requires \is_finite(xv) && -1.0e-2 <= xv <= 1.0e-2;
    requires \is_finite(p1) && -1.0e+9 <= p1 <= 1.0e+9;
    requires \valid(dq_dxv) && \valid(dq_dp1) && \separated(dq_dxv, dq_dp1, h);
    assigns *dq_dxv, *dq_dp1;
    ensures flow_zero: xv == 0.0 ==> \result == 0.0;
    ensures flow_supply: xv > 0.0 && p1 <= h->supply_pressure_pa ==> \result >= 0.0;
    ensures flow_return: xv < 0.0 && p1 >= h->return_pressure_pa ==> \result <= 0.0;
*/
static double valve_flow_d(const plant_hydraulic_params_t *h, double xv, double p1,
                           double *dq_dxv, double *dq_dp1)
{
    double slope;
    double dp = xv >= 0.0 ? h->supply_pressure_pa - p1 : p1 - h->return_pressure_pa;
    double g = orifice(h, dp, &slope);
    *dq_dxv = h->valve_flow_gain_m2pm * g;
    *dq_dp1 = h->valve_flow_gain_m2pm * xv * slope * (xv >= 0.0 ? -1.0 : 1.0);
    return h->valve_flow_gain_m2pm * xv * g;
}

double valve_flow(const plant_hydraulic_params_t *h, double spool_m, double line_pa)
{
    double a;
    double b;
    return valve_flow_d(h, spool_m, line_pa, &a, &b);
}

double piston_spring_force(const plant_hydraulic_params_t *h, double piston_pos_m)
{
    return h->return_spring_preload_n + h->return_spring_npm * piston_pos_m +
           brake_stack_force(h, piston_pos_m);
}

/* f(y) and the non-zero entries of its Jacobian J = df/dy (jac arrives
 * zeroed). The callees run and the parameters are read before the first
 * store into f or jac: the proof then needs no frame argument for *h. */
/*@ requires hydraulic_params_ok(h);
    requires rpcs_state_ok(y, h);
    requires \is_finite(cmd) && -1.0e+9 <= cmd <= 1.0e+9;
    requires \valid(f + (0 .. RPCS_N - 1)) && \valid(jac + (0 .. LINSOLVE_MAX - 1));
    requires \separated(f + (0 .. RPCS_N - 1), jac + (0 .. LINSOLVE_MAX - 1), y, h);
    assigns f[0 .. RPCS_N - 1], jac[0 .. LINSOLVE_MAX - 1][0 .. LINSOLVE_MAX - 1];
*/
static void rpcs_rhs(const rpcs_state_t *y, const plant_hydraulic_params_t *h, double cmd,
                     double f[RPCS_N], double jac[LINSOLVE_MAX][LINSOLVE_MAX])
{
    double p1 = y->line_pressure_pa;
    double p2 = y->brake_pressure_pa;
    double xp = y->piston_pos_m;
    double vp = y->piston_vel_mps;
    double xv = y->spool_m;
    double tau = h->valve_time_constant_s;
    double kv = h->valve_gain_mppa;
    double raw = kv * (cmd - p1);
    double xm = h->valve_max_displacement_m;
    double target = valve_spool_target(h, cmd, p1);
    double dq_dxv;
    double dq_dp1;
    double qv = valve_flow_d(h, xv, p1, &dq_dxv, &dq_dp1);
    double gl = 1.0 / h->line_resistance_pasm3;
    double ql = (p1 - p2) * gl;
    double c1 = h->bulk_modulus_pa / h->line_volume_m3;
    double s = h->piston_area_m2;
    double vol = h->cylinder_dead_volume_m3 + s * xp;
    double c2 = h->bulk_modulus_pa / vol;
    double net_q = ql - s * vp;
    double m = h->piston_mass_kg;
    double ve = h->piston_dry_velocity_mps;
    double av = fabs(vp) + ve;
    double rdry = h->piston_dry_friction_n;
    double hv = h->piston_viscous_nspm;
    double dry = rdry * vp / av;
    double drag_slope = hv + rdry * ve / (av * av);
    double push = s * p2 - piston_spring_force(h, xp);
    double k2 = h->return_spring_npm + (xp > h->running_clearance_m ? h->stack_stiffness_npm : 0.0);

    /* 0: spool lag towards its (limited) target */
    f[0] = (target - xv) / tau;
    jac[0][0] = -1.0 / tau;
    jac[0][1] = (raw > -xm && raw < xm) ? -kv / tau : 0.0;

    /* 1: pipeline node */
    f[1] = c1 * (qv - ql);
    jac[1][0] = c1 * dq_dxv;
    jac[1][1] = c1 * (dq_dp1 - gl);
    jac[1][2] = c1 * gl;

    /* 2: brake cylinder (volume grows with the piston travel) */
    f[2] = c2 * net_q;
    jac[2][1] = c2 * gl;
    jac[2][2] = -c2 * gl;
    jac[2][3] = -c2 * s / vol * net_q;
    jac[2][4] = -c2 * s;

    /* 3-4: piston, m x'' + h x' = S p - F2(x) - R phi(x'), phi = v/(|v| + v_eps) */
    if (xp <= 0.0 && vp <= 0.0 && push <= 0.0) {
        /* held against the retracted stop: the piston DOF is frozen this step */
        f[3] = 0.0;
        f[4] = 0.0;
        return;
    }
    f[3] = vp;
    jac[3][4] = 1.0;
    f[4] = (push - hv * vp - dry) / m;
    jac[4][2] = s / m;
    jac[4][3] = -k2 / m;
    jac[4][4] = -drag_slope / m;
}

/* isfinite for a double without the libm macro's float arm (dead code that
 * the smoke tests would flag); a sum is finite only if every term is. */
/*@ assigns \nothing;
    ensures \result == 0 || \result == 1;
*/
static int rpcs_finite(double v)
{
    return v >= -DBL_MAX && v <= DBL_MAX;
}

/* PR-09: pressures clamped to [vapour, supply], the piston to its stops;
 * a failed solve or a non-finite result leaves the state as it was. */
int rpcs_step(rpcs_state_t *y, const plant_hydraulic_params_t *h, double command_pa,
              double dt_s)
{
    double f[RPCS_N];
    double a[LINSOLVE_MAX][LINSOLVE_MAX];
    /*@ loop invariant 0 <= i <= LINSOLVE_MAX;
        loop assigns i, a[0 .. LINSOLVE_MAX - 1][0 .. LINSOLVE_MAX - 1];
        loop variant LINSOLVE_MAX - i;
    */
    for (int i = 0; i < LINSOLVE_MAX; ++i) {
        /*@ loop invariant 0 <= j <= LINSOLVE_MAX;
            loop assigns j, a[i][0 .. LINSOLVE_MAX - 1];
            loop variant LINSOLVE_MAX - j;
        */
        for (int j = 0; j < LINSOLVE_MAX; ++j) {
            a[i][j] = 0.0;
        }
    }
    rpcs_rhs(y, h, command_pa, f, a);
    /* (I - dt J) dy = dt f */
    /*@ loop invariant 0 <= i <= RPCS_N;
        loop assigns i, a[0 .. RPCS_N - 1][0 .. RPCS_N - 1], f[0 .. RPCS_N - 1];
        loop variant RPCS_N - i;
    */
    for (int i = 0; i < RPCS_N; ++i) {
        /*@ loop invariant 0 <= j <= RPCS_N;
            loop assigns j, a[i][0 .. RPCS_N - 1];
            loop variant RPCS_N - j;
        */
        for (int j = 0; j < RPCS_N; ++j) {
            a[i][j] = (i == j ? 1.0 : 0.0) - dt_s * a[i][j];
        }
        f[i] *= dt_s;
    }
    if (linsolve(RPCS_N, a, f) != 0) {
        return 1;
    }
    rpcs_state_t n;
    n.spool_m = rpcs_clamp(y->spool_m + f[0], -h->valve_max_displacement_m,
                       h->valve_max_displacement_m);
    n.line_pressure_pa = rpcs_clamp(y->line_pressure_pa + f[1], h->vapour_pressure_pa,
                                h->supply_pressure_pa);
    n.brake_pressure_pa = rpcs_clamp(y->brake_pressure_pa + f[2], h->vapour_pressure_pa,
                                 h->supply_pressure_pa);
    n.piston_pos_m = y->piston_pos_m + f[3];
    n.piston_vel_mps = y->piston_vel_mps + f[4];
    if (n.piston_pos_m <= 0.0) {
        n.piston_pos_m = 0.0;
        n.piston_vel_mps = n.piston_vel_mps > 0.0 ? n.piston_vel_mps : 0.0;
    } else if (n.piston_pos_m >= h->piston_travel_max_m) {
        n.piston_pos_m = h->piston_travel_max_m;
        n.piston_vel_mps = n.piston_vel_mps < 0.0 ? n.piston_vel_mps : 0.0;
    }
    if (!rpcs_finite(n.spool_m + n.line_pressure_pa + n.brake_pressure_pa + n.piston_pos_m +
                  n.piston_vel_mps)) {
        return 1;
    }
    *y = n;
    return 0;
}
