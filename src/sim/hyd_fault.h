/*
 * hyd_fault.h -- hydraulic faults between the servo valve and the brake
 * (spec/fmea.md FM-28, FM-29, FM-30, FM-31), applied to the pressure the valve
 * drives the brake towards, so that the plant (whose supply parameter is
 * part of its verified domain, 5..40 MPa) is not changed:
 *  - supply loss: from the onset the supply pressure decays exponentially
 *    to the return pressure with supply_loss_tau_s (the accumulator bleeds
 *    down once the pump has stopped);
 *  - reduced supply: from the onset the supply is supply_reduced_pa;
 *  - brake-line leak: an orifice to the return downstream of the valve,
 *    flow = brake_leak_flow_m3ps x sqrt((p - return) / (supply - return)).
 *    The valve has to feed the leak through its spool and the line, so the
 *    brake settles below the command: the pressure where the valve's
 *    orifice flow (spool opened by the valve gain times the command error,
 *    the plant's orifice law and line resistance) equals the leak flow. The
 *    fluid lost is integrated; once it reaches brake_leak_fluid_m3 the pump
 *    runs dry and the supply is lost as above;
 *  - return blockage: from the onset the brake releases only down to
 *    return_blocked_pa, the pressure the restricted return line holds
 *    behind the valve (the plant's own return_pressure_pa models a
 *    blockage present from the start).
 * In every case the brake cannot exceed the supply available. The result is
 * quasi-static: the plant's valve and line dynamics carry the brake to it.
 */
#ifndef SKIDPROOF_HYD_FAULT_H
#define SKIDPROOF_HYD_FAULT_H

#include "scenario.h"

typedef struct hyd_fault {
    double supply_pa;    /* supply pressure available at the valve now */
    double loss_start_s; /* start of the supply decay, < 0 while the supply holds */
    double loss_from_pa; /* supply when the decay started */
    double leaked_m3;    /* fluid lost through the leak so far */
    double dry_time_s;   /* when the leak emptied the reservoir, < 0 before */
} hyd_fault_t;

void hyd_fault_init(hyd_fault_t *h, const scenario_t *sc);

/* Account the period of length dt_s that ends at run time t_s, with the
 * brake at brake_pa: fluid lost through the leak, then the supply at t_s. */
void hyd_fault_period(hyd_fault_t *h, const scenario_t *sc, double t_s, double dt_s,
                      double brake_pa);

/* Leak flow at brake pressure brake_pa, m^3/s (0 without the leak). */
double hyd_leak_flow_m3ps(const scenario_t *sc, double brake_pa);

/* The pressure the brake settles at for the valve command command_pa at
 * run time t_s: min(command, supply), lowered by an active leak, and not
 * below a blocked return line's pressure. */
double hyd_fault_pressure_pa(const hyd_fault_t *h, const scenario_t *sc, double command_pa,
                             double t_s);

#endif /* SKIDPROOF_HYD_FAULT_H */
