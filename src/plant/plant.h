/*
 * plant.h -- the 5-DOF landing/braking plant: state, inputs, one fixed step.
 *
 * Big contour: airframe x, z, theta (6th order) with aerodynamics, engines
 * and the nose/main strut reactions. Little contour: nose (unbraked) and main
 * (braked, equivalent) wheel rotation, RPCS hydraulics and the brake.
 * Equations and the integration method: docs/model.md.
 *
 * Declared state ranges (plant_step returns PLANT_ERR_NONFINITE for NaN/inf
 * and PLANT_ERR_RANGE outside them, for every field):
 *  time_s in [0, 1e5], x_m in [-1e4, 1e5], xdot_mps in [-10, 150],
 *  z_m in [-10, 100], zdot_mps in [-20, 20], theta_rad in [-0.5, 0.5],
 *  thetadot_radps in [-5, 5], wheel speeds in [0, 1000] rad/s,
 *  valve_spool_m in [-valve_max_displacement_m, +valve_max_displacement_m],
 *  line and brake pressures in [vapour, supply], piston_pos_m in
 *  [0, piston_travel_max_m], piston_vel_mps in [-100, 100],
 *  brake_play_pa in [0, 1e11], spoiler and reverse fractions in [0, 1],
 *  touchdown times in [-1, 1e5], angles and energy accumulators in
 *  [-1e15, 1e15].
 */
#ifndef SKIDPROOF_PLANT_H
#define SKIDPROOF_PLANT_H

#include "plant_acsl.h"
#include "plant_error.h"
#include "plant_params.h"

/* Dynamic state. */
typedef struct plant_state {
    double time_s;             /* plant time since plant_init */
    /* big contour (CG, earth frame) */
    double x_m;                /* runway distance of the CG from its initial position */
    double xdot_mps;           /* ground speed */
    double z_m;                /* CG height above the runway */
    double zdot_mps;           /* vertical speed (up positive) */
    double theta_rad;          /* pitch angle, nose up positive */
    double thetadot_radps;     /* pitch rate */
    /* little contour: wheels */
    double nose_omega_radps;   /* nose-wheel angular speed (>= 0) */
    double nose_angle_rad;     /* nose-wheel angle, accumulated (drives the sensor) */
    double main_omega_radps;   /* braked main-wheel angular speed (>= 0) */
    double main_angle_rad;     /* main-wheel angle, accumulated */
    /* little contour: RPCS */
    double valve_spool_m;      /* servo-valve spool displacement (+ = supply to line) */
    double line_pressure_pa;   /* pipeline pressure at the valve outlet */
    double brake_pressure_pa;  /* brake-cylinder pressure (the transducer reads this) */
    double piston_pos_m;       /* brake piston travel from its retracted stop */
    double piston_vel_mps;     /* brake piston velocity */
    double brake_play_pa;      /* play-operator output (hysteresis state), clamp pressure */
    /* configuration surfaces */
    double spoiler_fraction;   /* 0 retracted .. 1 fully deployed */
    double reverse_fraction;   /* 0 idle forward .. 1 full reverse */
    /* events (negative = not yet) */
    double main_touchdown_time_s; /* first main-strut compression */
    double nose_touchdown_time_s; /* first nose-strut compression */
    /* energy accumulators (J, work done ON the aircraft is negative when it brakes) */
    double brake_energy_j;     /* dissipated in the brake, integral of T_br omega */
    double tyre_energy_j;      /* dissipated by tyre slip, integral of Ff (V - omega R) */
    double rolling_energy_j;   /* dissipated by rolling resistance */
    double aero_work_j;        /* work of aerodynamic forces and moment */
    double thrust_work_j;      /* work of engine thrust and its moment */
    double strut_work_j;       /* work of the strut (spring, damping, projection) forces */
    double gravity_work_j;     /* work of gravity */
} plant_state_t;

/*@ // PR-13: every field of *s finite and inside the declared ranges of plant.h.
    predicate plant_state_ok(plant_state_t *s, plant_hydraulic_params_t *h) =
      \is_finite(s->time_s) && 0.0 <= s->time_s <= 1.0e+5 &&
      \is_finite(s->x_m) && -1.0e+4 <= s->x_m <= 1.0e+5 &&
      \is_finite(s->xdot_mps) && -10.0 <= s->xdot_mps <= 150.0 &&
      \is_finite(s->z_m) && -10.0 <= s->z_m <= 100.0 &&
      \is_finite(s->zdot_mps) && -20.0 <= s->zdot_mps <= 20.0 &&
      \is_finite(s->theta_rad) && -0.5 <= s->theta_rad <= 0.5 &&
      \is_finite(s->thetadot_radps) && -5.0 <= s->thetadot_radps <= 5.0 &&
      \is_finite(s->nose_omega_radps) && 0.0 <= s->nose_omega_radps <= 1000.0 &&
      \is_finite(s->nose_angle_rad) && -1.0e+15 <= s->nose_angle_rad <= 1.0e+15 &&
      \is_finite(s->main_omega_radps) && 0.0 <= s->main_omega_radps <= 1000.0 &&
      \is_finite(s->main_angle_rad) && -1.0e+15 <= s->main_angle_rad <= 1.0e+15 &&
      \is_finite(s->valve_spool_m) &&
      -h->valve_max_displacement_m <= s->valve_spool_m <= h->valve_max_displacement_m &&
      \is_finite(s->line_pressure_pa) &&
      h->vapour_pressure_pa <= s->line_pressure_pa <= h->supply_pressure_pa &&
      \is_finite(s->brake_pressure_pa) &&
      h->vapour_pressure_pa <= s->brake_pressure_pa <= h->supply_pressure_pa &&
      \is_finite(s->piston_pos_m) && 0.0 <= s->piston_pos_m <= h->piston_travel_max_m &&
      \is_finite(s->piston_vel_mps) && -100.0 <= s->piston_vel_mps <= 100.0 &&
      \is_finite(s->brake_play_pa) && 0.0 <= s->brake_play_pa <= 1.0e+11 &&
      \is_finite(s->spoiler_fraction) && 0.0 <= s->spoiler_fraction <= 1.0 &&
      \is_finite(s->reverse_fraction) && 0.0 <= s->reverse_fraction <= 1.0 &&
      \is_finite(s->main_touchdown_time_s) && -1.0 <= s->main_touchdown_time_s <= 1.0e+5 &&
      \is_finite(s->nose_touchdown_time_s) && -1.0 <= s->nose_touchdown_time_s <= 1.0e+5 &&
      \is_finite(s->brake_energy_j) && -1.0e+15 <= s->brake_energy_j <= 1.0e+15 &&
      \is_finite(s->tyre_energy_j) && -1.0e+15 <= s->tyre_energy_j <= 1.0e+15 &&
      \is_finite(s->rolling_energy_j) && -1.0e+15 <= s->rolling_energy_j <= 1.0e+15 &&
      \is_finite(s->aero_work_j) && -1.0e+15 <= s->aero_work_j <= 1.0e+15 &&
      \is_finite(s->thrust_work_j) && -1.0e+15 <= s->thrust_work_j <= 1.0e+15 &&
      \is_finite(s->strut_work_j) && -1.0e+15 <= s->strut_work_j <= 1.0e+15 &&
      \is_finite(s->gravity_work_j) && -1.0e+15 <= s->gravity_work_j <= 1.0e+15;
*/

/* Inputs held over one step. The pedal is NOT a plant input (it goes to the unit). */
typedef struct plant_inputs {
    double valve_command_pa;   /* servo-valve pressure command from the DAC, 0..supply */
    int torque_mode;           /* 1 = ideal oracle: brake torque imposed, hydraulics bypassed */
    double brake_torque_cmd_nm;/* commanded total brake torque in torque mode, clamped 0..capacity */
} plant_inputs_t;

/* Per-step outputs and diagnostics: the values that acted during the step. */
typedef struct plant_aux {
    double airspeed_mps;       /* ground speed + head wind */
    double main_slip;          /* braked wheel slip in [-1, 1] */
    double nose_slip;          /* nose wheel slip in [-1, 1] */
    double main_mu;            /* friction coefficient used on the main wheel */
    double nose_mu;            /* friction coefficient used on the nose wheel */
    double mu_peak_available;  /* mu_max at the main wheel's position/speed */
    double main_normal_n;      /* vertical runway load on the main wheels */
    double nose_normal_n;      /* vertical runway load on the nose wheels */
    double main_strut_force_n; /* main strut axial force (all struts) */
    double nose_strut_force_n; /* nose strut axial force */
    double main_stroke_m;      /* main strut compression along its axis from full extension,
                                  >= 0 (0 off the runway) */
    double nose_stroke_m;      /* nose strut compression, the same convention */
    double main_friction_n;    /* braking friction force on the main wheels (>0 retards) */
    double nose_friction_n;    /* tyre friction force on the unbraked nose wheels (>0 retards):
                                  the spin-up at nose touchdown, then rolling resistance less
                                  what the slowing wheel's inertia gives back */
    double brake_torque_nm;    /* torque the brake develops (K_T * play output, or the oracle's
                                  clamped command): the brake's friction-torque limit */
    double brake_torque_applied_nm; /* part of it that acted on the wheel (less while the
                                  brake holds a stopped wheel) */
    double lift_n;             /* aerodynamic lift */
    double drag_n;             /* aerodynamic drag */
    double thrust_n;           /* total engine thrust along the thrust line (reverse < 0) */
    double xddot_mps2;         /* horizontal acceleration of the CG */
    const char *range_field;   /* on PLANT_ERR_RANGE / PLANT_ERR_NONFINITE: the state field that
                                  would have left its range (the only member written on an
                                  error), else NULL */
} plant_aux_t;

/* Touchdown initial conditions. */
typedef struct plant_initial {
    int on_ground;             /* 1 = start in static equilibrium on both gears at theta 0 */
    double main_gear_height_m; /* main wheel bottom above the runway (ignored on ground); range 0..10 */
    double ground_speed_mps;   /* forward ground speed; range 0..120 */
    double sink_rate_mps;      /* descent rate, positive down (ignored on ground); range 0..4 */
    double pitch_rad;          /* pitch attitude (ignored on ground); range -0.1..0.25 */
    int wheels_spun_up;        /* 1 = wheels start rolling at ground speed (no spin-up) */
} plant_initial_t;

/* Defaults: 0.3 m above ground, 70 m/s, 0.8 m/s sink, 5 deg pitch, wheels at rest. */
void plant_initial_default(plant_initial_t *ic);

/* Set *s from *ic (on-ground: solved for static strut equilibrium). Returns
 * PLANT_OK, a plant_params_check code, or PLANT_ERR_INITIAL (a value out of
 * range, or an airborne start whose attitude puts a gear into the runway). */
int plant_init(plant_state_t *s, const plant_params_t *p, const plant_initial_t *ic);

/* Advance *s by dt_s (1e-6..0.01 s). aux may be NULL. Returns PLANT_OK, or
 * an error code leaving *s unchanged when the new state would be non-finite
 * or outside the declared ranges. p must have passed plant_params_check. */
int plant_step(plant_state_t *s, const plant_params_t *p, const plant_inputs_t *u,
               double dt_s, plant_aux_t *aux);

/* Name of the first state field non-finite or outside its declared range
 * (see the top of this file), or NULL when all are inside. */
/*@ requires \valid_read(s) && \valid_read(p);
    assigns \nothing;
    ensures PR_13_out_of_range_sound: \result == \null ==> plant_state_ok(s, &p->hydraulics);
*/
const char *plant_state_out_of_range(const plant_state_t *s, const plant_params_t *p);

#endif /* SKIDPROOF_PLANT_H */
