/*
 * plant_acsl.h -- ACSL predicates shared by the plant contracts (the
 * parameter ranges of plant_params_check, widened slightly outward so that
 * the doubles nearest the decimal limits are inside; see docs/proofs.md).
 * Only annotations: nothing here is compiled.
 */
#ifndef SKIDPROOF_PLANT_ACSL_H
#define SKIDPROOF_PLANT_ACSL_H

#include "plant_params.h"

/*@
  predicate finite_in(real v, real lo, real hi) = lo <= v <= hi;

  // A custom mu(slip) table as plant_params_check accepts it: first point
  // (0, 0), last slip 1, slips strictly increasing (at least 1.0e-6 apart so
  // that the interpolation slope stays finite), ratios in [0, 1].
  predicate mu_table_ok(plant_friction_params_t *f) =
    2 <= f->table_count <= PLANT_MU_TABLE_MAX &&
    f->table_slip[0] == 0.0 && f->table_slip[f->table_count - 1] == 1.0 &&
    f->table_mu_ratio[0] == 0.0 &&
    (\forall integer i; 0 <= i < f->table_count ==>
        \is_finite(f->table_slip[i]) && \is_finite(f->table_mu_ratio[i]) &&
        0.0 <= f->table_slip[i] <= 1.0 &&
        0.0 <= f->table_mu_ratio[i] <= 1.0) &&
    (\forall integer i; 1 <= i < f->table_count ==> f->table_slip[i] > 0.0) &&
    (\forall integer i; 0 <= i < f->table_count - 1 ==>
        f->table_slip[i + 1] - f->table_slip[i] >= 0x1.0c6f7a0b5ed8dp-20);

  // Friction parameters in their declared ranges (plant_params.h).
  predicate friction_params_ok(plant_friction_params_t *f) =
    \valid_read(f) &&
    (f->model == PLANT_MU_SHAPE || f->model == PLANT_MU_TABLE) &&
    \is_finite(f->mu_max_peak) && 0.0 <= f->mu_max_peak <= 1.25 &&
    \is_finite(f->slip_peak) && 0.04 <= f->slip_peak <= 0.25 &&
    \is_finite(f->locked_ratio) && 0.45 <= f->locked_ratio <= 0.85 &&
    \is_finite(f->slip_guard_speed_mps) && 0.05 <= f->slip_guard_speed_mps <= 10.0 &&
    \is_finite(f->wet_ref_speed_mps) && 5.0 <= f->wet_ref_speed_mps <= 200.0 &&
    \is_finite(f->wet_ratio_at_ref) && 0.05 <= f->wet_ratio_at_ref <= 1.0 &&
    \is_finite(f->patch_start_m) && 0.0 <= f->patch_start_m <= 1.0e+4 &&
    \is_finite(f->patch_length_m) && 0.0 <= f->patch_length_m <= 1.0e+4 &&
    \is_finite(f->patch_mu_max_peak) && 0.0 <= f->patch_mu_max_peak <= 1.25 &&
    (f->model == PLANT_MU_TABLE ==> mu_table_ok(f));

  // Hydraulic parameters in their declared ranges.
  predicate hydraulic_params_ok(plant_hydraulic_params_t *h) =
    \valid_read(h) &&
    \is_finite(h->supply_pressure_pa) && 4.0e+6 <= h->supply_pressure_pa <= 5.0e+7 &&
    \is_finite(h->return_pressure_pa) && 0.0 <= h->return_pressure_pa <= 3.0e+6 &&
    \is_finite(h->vapour_pressure_pa) && 0.0 <= h->vapour_pressure_pa <= 2.0e+5 &&
    h->vapour_pressure_pa <= h->return_pressure_pa &&
    \is_finite(h->bulk_modulus_pa) && 5.0e+7 <= h->bulk_modulus_pa <= 3.0e+9 &&
    \is_finite(h->fluid_density_kgpm3) && 500.0 <= h->fluid_density_kgpm3 <= 1200.0 &&
    \is_finite(h->valve_gain_mppa) && 1.0e-13 <= h->valve_gain_mppa <= 1.0e-7 &&
    \is_finite(h->valve_max_displacement_m) && 5.0e-5 <= h->valve_max_displacement_m <= 1.0e-2 &&
    \is_finite(h->valve_time_constant_s) && 5.0e-5 <= h->valve_time_constant_s <= 0.1 &&
    \is_finite(h->valve_flow_gain_m2pm) && 5.0e-5 <= h->valve_flow_gain_m2pm <= 0.2 &&
    \is_finite(h->orifice_transition_pa) && 500.0 <= h->orifice_transition_pa <= 2.0e+6 &&
    \is_finite(h->line_volume_m3) && 5.0e-7 <= h->line_volume_m3 <= 2.0e-3 &&
    \is_finite(h->line_resistance_pasm3) && 5.0e+5 <= h->line_resistance_pasm3 <= 2.0e+12 &&
    \is_finite(h->cylinder_dead_volume_m3) && 5.0e-7 <= h->cylinder_dead_volume_m3 <= 2.0e-3 &&
    \is_finite(h->piston_area_m2) && 5.0e-5 <= h->piston_area_m2 <= 0.2 &&
    \is_finite(h->piston_mass_kg) && 0.05 <= h->piston_mass_kg <= 100.0 &&
    \is_finite(h->piston_viscous_nspm) && 0.0 <= h->piston_viscous_nspm <= 2.0e+6 &&
    \is_finite(h->piston_dry_friction_n) && 0.0 <= h->piston_dry_friction_n <= 1.0e+5 &&
    \is_finite(h->piston_dry_velocity_mps) && 5.0e-7 <= h->piston_dry_velocity_mps <= 2.0e-2 &&
    \is_finite(h->running_clearance_m) && 0.0 <= h->running_clearance_m <= 1.0e-2 &&
    \is_finite(h->return_spring_npm) && 0.0 <= h->return_spring_npm <= 2.0e+7 &&
    \is_finite(h->return_spring_preload_n) && 0.0 <= h->return_spring_preload_n <= 1.0e+5 &&
    \is_finite(h->stack_stiffness_npm) && 5.0e+5 <= h->stack_stiffness_npm <= 2.0e+10 &&
    \is_finite(h->piston_travel_max_m) && 5.0e-4 <= h->piston_travel_max_m <= 0.1 &&
    h->running_clearance_m < h->piston_travel_max_m;

  // Brake parameters in their declared ranges.
  predicate brake_params_ok(plant_brake_params_t *b) =
    \valid_read(b) &&
    \is_finite(b->torque_gain_nmppa) && 5.0e-5 <= b->torque_gain_nmppa <= 0.2 &&
    \is_finite(b->hysteresis_pa) && 0.0 <= b->hysteresis_pa <= 5.0e+6 &&
    \is_finite(b->torque_capacity_nm) && 500.0 <= b->torque_capacity_nm <= 2.0e+6;

  // Strut parameters in their declared ranges.
  predicate strut_params_ok(plant_strut_params_t *s) =
    \valid_read(s) &&
    1 <= s->strut_count <= 8 &&
    \is_finite(s->attach_x_m) && -50.0 <= s->attach_x_m <= 50.0 &&
    \is_finite(s->extended_height_m) && 0.4 <= s->extended_height_m <= 10.0 &&
    \is_finite(s->stroke_max_m) && 0.04 <= s->stroke_max_m <= 1.25 &&
    \is_finite(s->gas_length_m) && 0.05 <= s->gas_length_m <= 2.5 &&
    s->stroke_max_m < s->gas_length_m &&
    \is_finite(s->polytropic_exponent) && 1.0 <= s->polytropic_exponent <= 1.5 &&
    \is_finite(s->spring_force_scale_n) && 500.0 <= s->spring_force_scale_n <= 2.0e+7 &&
    \is_finite(s->damping_linear_nspm) && 0.0 <= s->damping_linear_nspm <= 2.0e+7 &&
    \is_finite(s->damping_quad_ns2pm2) && 0.0 <= s->damping_quad_ns2pm2 <= 2.0e+8 &&
    \is_finite(s->rebound_factor) && 1.0 <= s->rebound_factor <= 12.0;

  // Wheel parameters in their declared ranges.
  predicate wheel_params_ok(plant_wheel_params_t *w) =
    \valid_read(w) &&
    \is_finite(w->radius_m) && 0.15 <= w->radius_m <= 1.25 &&
    \is_finite(w->inertia_kgm2) && 0.25 <= w->inertia_kgm2 <= 2.0e+3 &&
    \is_finite(w->rolling_resistance) && 0.0 <= w->rolling_resistance <= 0.125;

  // Aerodynamic, airframe and environment parameters (the part of
  // plant_params_t that aero_forces reads) in their declared ranges.
  predicate aero_params_ok(plant_params_t *p) =
    \valid_read(p) &&
    \is_finite(p->aero.cl0) && 0.0 <= p->aero.cl0 <= 4.0 &&
    \is_finite(p->aero.cl_alpha_per_rad) && 0.0 <= p->aero.cl_alpha_per_rad <= 10.0 &&
    \is_finite(p->aero.cd0) && 0.0 <= p->aero.cd0 <= 0.5 &&
    \is_finite(p->aero.cd_k) && 0.0 <= p->aero.cd_k <= 0.25 &&
    \is_finite(p->aero.cm0) && -1.0 <= p->aero.cm0 <= 1.0 &&
    \is_finite(p->aero.cm_alpha_per_rad) && -4.0 <= p->aero.cm_alpha_per_rad <= 0.0 &&
    \is_finite(p->aero.cm_q_per_rad) && -50.0 <= p->aero.cm_q_per_rad <= 0.0 &&
    \is_finite(p->aero.spoiler_cl_factor) && 0.0 <= p->aero.spoiler_cl_factor <= 1.0 &&
    \is_finite(p->aero.spoiler_cd_increment) && 0.0 <= p->aero.spoiler_cd_increment <= 0.5 &&
    \is_finite(p->airframe.chord_m) && 0.5 <= p->airframe.chord_m <= 20.0 &&
    \is_finite(p->airframe.wing_area_m2) && 5.0 <= p->airframe.wing_area_m2 <= 1.0e+3 &&
    \is_finite(p->env.air_density_kgpm3) && 0.25 <= p->env.air_density_kgpm3 <= 2.0;

  // Engine parameters in their declared ranges.
  predicate engine_params_ok(plant_engine_params_t *e) =
    \valid_read(e) &&
    0 <= e->engine_count <= 8 &&
    \is_finite(e->idle_thrust_n) && 0.0 <= e->idle_thrust_n <= 1.0e+5 &&
    \is_finite(e->thrust_angle_rad) && -0.25 <= e->thrust_angle_rad <= 0.25 &&
    \is_finite(e->thrust_arm_m) && -10.0 <= e->thrust_arm_m <= 10.0 &&
    \is_finite(e->reverse_thrust_n) && 0.0 <= e->reverse_thrust_n <= 5.0e+5;
*/

#endif /* SKIDPROOF_PLANT_ACSL_H */
