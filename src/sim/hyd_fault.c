/* hyd_fault.c -- hydraulic supply and leak faults; see hyd_fault.h. */
#include "hyd_fault.h"

#include <math.h>

#include "hwio.h"

void hyd_fault_init(hyd_fault_t *h, const scenario_t *sc)
{
    h->supply_pa = sc->plant.hydraulics.supply_pressure_pa;
    h->loss_start_s = -1.0;
    h->loss_from_pa = h->supply_pa;
    h->leaked_m3 = 0.0;
    h->dry_time_s = -1.0;
}

double hyd_leak_flow_m3ps(const scenario_t *sc, double brake_pa)
{
    const plant_hydraulic_params_t *hp = &sc->plant.hydraulics;
    const double dp = brake_pa - hp->return_pressure_pa;
    const double rated = hp->supply_pressure_pa - hp->return_pressure_pa; /* > 0 by the ranges */
    if (!(dp > 0.0)) {
        return 0.0;
    }
    return sc->fault_params.brake_leak_flow_m3ps * sqrt(dp / rated);
}

void hyd_fault_period(hyd_fault_t *h, const scenario_t *sc, double t_s, double dt_s,
                      double brake_pa)
{
    const sim_faults_t *f = &sc->faults;
    const sim_fault_params_t *fp = &sc->fault_params;
    const double pr = sc->plant.hydraulics.return_pressure_pa;
    if (hwio_fault_active(f->brake_leak_time_s, t_s - dt_s)) {
        h->leaked_m3 += hyd_leak_flow_m3ps(sc, brake_pa) * dt_s;
        if (h->dry_time_s < 0.0 && h->leaked_m3 >= fp->brake_leak_fluid_m3) {
            h->dry_time_s = t_s;
        }
    }
    double held = sc->plant.hydraulics.supply_pressure_pa;
    if (hwio_fault_active(f->supply_reduced_time_s, t_s) && fp->supply_reduced_pa < held) {
        held = fp->supply_reduced_pa > pr ? fp->supply_reduced_pa : pr;
    }
    if (h->loss_start_s < 0.0) {
        if (hwio_fault_active(f->supply_loss_time_s, t_s)) {
            h->loss_start_s = f->supply_loss_time_s;
        } else if (h->dry_time_s >= 0.0) {
            h->loss_start_s = h->dry_time_s;
        }
        h->loss_from_pa = held;
    }
    if (h->loss_start_s < 0.0) {
        h->supply_pa = held;
        return;
    }
    const double tau = fp->supply_loss_tau_s;
    const double age = t_s - h->loss_start_s;
    const double left = tau > 0.0 ? exp(-(age > 0.0 ? age : 0.0) / tau) : 0.0;
    h->supply_pa = pr + (h->loss_from_pa - pr) * left;
}

/* The plant's orifice law (rpcs.c), sqrt(2/rho) dp / sqrt(|dp| + p_t), per
 * m^2 of opening; written out here so that the proved plant function is not
 * called with a supply outside its verified domain. */
static double orifice_mps(const plant_hydraulic_params_t *hp, double dp_pa)
{
    return sqrt(2.0 / hp->fluid_density_kgpm3) * dp_pa /
           sqrt(fabs(dp_pa) + hp->orifice_transition_pa);
}

/* Valve inflow minus leak flow with the brake at p_pa: decreasing in p. */
static double flow_balance(const scenario_t *sc, double supply_pa, double command_pa,
                           double p_pa)
{
    const plant_hydraulic_params_t *hp = &sc->plant.hydraulics;
    const double leak = hyd_leak_flow_m3ps(sc, p_pa);
    const double line_pa = p_pa + leak * hp->line_resistance_pasm3;
    double xv = hp->valve_gain_mppa * (command_pa - line_pa);
    const double xm = hp->valve_max_displacement_m;
    xv = xv > xm ? xm : (xv < -xm ? -xm : xv);
    const double dp = xv >= 0.0 ? supply_pa - line_pa : line_pa - hp->return_pressure_pa;
    return hp->valve_flow_gain_m2pm * xv * orifice_mps(hp, dp) - leak;
}

/* A partly blocked return line: the brake releases only down to the
 * pressure behind the blockage (no lower than the nominal return, no
 * higher than the supply of the moment). */
static double return_floor(const hyd_fault_t *h, const scenario_t *sc, double p_pa, double t_s)
{
    if (!hwio_fault_active(sc->faults.return_blocked_time_s, t_s)) {
        return p_pa;
    }
    double floor_pa = sc->fault_params.return_blocked_pa;
    floor_pa = floor_pa < h->supply_pa ? floor_pa : h->supply_pa;
    return p_pa > floor_pa ? p_pa : floor_pa;
}

double hyd_fault_pressure_pa(const hyd_fault_t *h, const scenario_t *sc, double command_pa,
                             double t_s)
{
    const double pr = sc->plant.hydraulics.return_pressure_pa;
    double hi = command_pa < h->supply_pa ? command_pa : h->supply_pa;
    if (!hwio_fault_active(sc->faults.brake_leak_time_s, t_s) || !(hi > pr)) {
        return return_floor(h, sc, hi, t_s);
    }
    /* bisection on [return, hi]: the balance is >= 0 at the return (no
     * leak flow) and <= 0 at hi (the spool closed, or no supply margin) */
    double lo = pr;
    for (int i = 0; i < 48; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (flow_balance(sc, h->supply_pa, command_pa, mid) > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    return return_floor(h, sc, 0.5 * (lo + hi), t_s);
}
