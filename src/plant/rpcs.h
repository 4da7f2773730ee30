/*
 * rpcs.h -- remote pressure control system (paper eqs. 16-20): pressure-
 * control servo valve, one lumped pipeline section, brake cylinder and
 * piston with viscous and dry friction against the return spring and the
 * disk stack. State vector y = [spool, line p, brake p, piston x, piston v].
 */
#ifndef SKIDPROOF_RPCS_H
#define SKIDPROOF_RPCS_H

#include "linsolve.h"
#include "plant_acsl.h"
#include "plant_params.h"

#define RPCS_N 5

typedef struct rpcs_state {
    double spool_m;
    double line_pressure_pa;
    double brake_pressure_pa;
    double piston_pos_m;
    double piston_vel_mps;
} rpcs_state_t;

/*@ // The RPCS part of plant.h's declared state ranges (what plant_step keeps).
    predicate rpcs_state_ok(rpcs_state_t *y, plant_hydraulic_params_t *h) =
      \valid_read(y) &&
      \is_finite(y->spool_m) &&
      -h->valve_max_displacement_m <= y->spool_m <= h->valve_max_displacement_m &&
      \is_finite(y->line_pressure_pa) &&
      h->vapour_pressure_pa <= y->line_pressure_pa <= h->supply_pressure_pa &&
      \is_finite(y->brake_pressure_pa) &&
      h->vapour_pressure_pa <= y->brake_pressure_pa <= h->supply_pressure_pa &&
      \is_finite(y->piston_pos_m) && 0.0 <= y->piston_pos_m <= h->piston_travel_max_m &&
      \is_finite(y->piston_vel_mps) && -100.0 <= y->piston_vel_mps <= 100.0;

    // What one rpcs_step guarantees by its clamps (the piston velocity is
    // bounded by plant_step's range check, not here).
    predicate rpcs_step_ok(rpcs_state_t *y, plant_hydraulic_params_t *h) =
      -h->valve_max_displacement_m <= y->spool_m <= h->valve_max_displacement_m &&
      h->vapour_pressure_pa <= y->line_pressure_pa <= h->supply_pressure_pa &&
      h->vapour_pressure_pa <= y->brake_pressure_pa <= h->supply_pressure_pa &&
      0.0 <= y->piston_pos_m <= h->piston_travel_max_m;
*/

/* Spool position the valve drives to: gain * (command - line pressure), limited.
 * Ensures: |result| <= valve_max_displacement_m. */
/*@ requires hydraulic_params_ok(h);
    requires \is_finite(command_pa) && -1.0e+9 <= command_pa <= 1.0e+9;
    requires \is_finite(line_pa) && -1.0e+9 <= line_pa <= 1.0e+9;
    assigns \nothing;
    ensures PR_07_spool_limited: -h->valve_max_displacement_m <= \result <= h->valve_max_displacement_m;
*/
double valve_spool_target(const plant_hydraulic_params_t *h, double command_pa, double line_pa);

/* Orifice flow into the line (m^3/s, negative = to return) at spool xv and
 * line pressure p: supply side for xv > 0, return side for xv < 0, with the
 * regularised square-root law (flow reverses if the pressure difference does).
 * Ensures: result == 0 for xv == 0; result >= 0 for xv > 0 and p <= supply;
 * result <= 0 for xv < 0 and p >= return. */
/*@ requires hydraulic_params_ok(h);
    requires \is_finite(spool_m) && -1.0e-2 <= spool_m <= 1.0e-2;
    requires \is_finite(line_pa) && -1.0e+9 <= line_pa <= 1.0e+9;
    assigns \nothing;
    ensures PR_09_flow_zero_when_closed: spool_m == 0.0 ==> \result == 0.0;
    ensures PR_09_flow_from_supply: spool_m > 0.0 && line_pa <= h->supply_pressure_pa ==> \result >= 0.0;
    ensures PR_09_flow_to_return: spool_m < 0.0 && line_pa >= h->return_pressure_pa ==> \result <= 0.0;
*/
double valve_flow(const plant_hydraulic_params_t *h, double spool_m, double line_pa);

/* Retarding force on the piston: return spring + disk stack, N. */
/*@ requires hydraulic_params_ok(h);
    requires \is_finite(piston_pos_m) && 0.0 <= piston_pos_m <= 1.0;
    assigns \nothing;
    ensures PR_07_piston_spring_nonneg: \is_finite(\result) && \result >= h->return_spring_preload_n;
*/
double piston_spring_force(const plant_hydraulic_params_t *h, double piston_pos_m);

/* One linearly-implicit Euler step of length dt_s under the valve command.
 * Pressures end in [vapour, supply], the piston within its stops. Returns 0,
 * or 1 when the implicit system is singular / non-finite (state unchanged). */
/*@ requires hydraulic_params_ok(h);
    requires \valid(y) && rpcs_state_ok(y, h);
    requires \separated(y, h);
    requires \is_finite(command_pa) && -1.0e+9 <= command_pa <= 1.0e+9;
    requires \is_finite(dt_s) && 1.0e-6 <= dt_s <= 1.0e-2;
    assigns *y;
    ensures PR_09_rpcs_status: \result == 0 || \result == 1;
    ensures PR_09_rpcs_pressures_in_range: \result == 0 ==> rpcs_step_ok(y, h);
    ensures PR_09_rpcs_error_unchanged: \result != 0 ==>
        y->spool_m == \old(y->spool_m) && y->line_pressure_pa == \old(y->line_pressure_pa) &&
        y->brake_pressure_pa == \old(y->brake_pressure_pa) &&
        y->piston_pos_m == \old(y->piston_pos_m) && y->piston_vel_mps == \old(y->piston_vel_mps);
*/
int rpcs_step(rpcs_state_t *y, const plant_hydraulic_params_t *h, double command_pa,
              double dt_s);

#endif /* SKIDPROOF_RPCS_H */
