/*
 * eva_main.c -- analysis-only entry points for Frama-C Eva (never compiled
 * into the simulator). Inputs range over the declared state ranges of
 * src/plant/plant.h around the reference aircraft (plant_params_default):
 *
 *   eva_plant_step   one plant_step from any state in the ranges below
 *                    (built-in mu shape; the table model is not analysed:
 *                    docs/proofs.md);
 *   eva_closed_loop  one closed-loop control period: I/O sampling, the ABS
 *                    unit (abs_exec_step around abs_step; the executive's
 *                    inputs anywhere in their type), the DAC command and plant_substeps
 *                    plant steps, as sim.c's unit_period/plant_period do.
 *
 * Select with -main. Eva then reports every possible NaN/infinity (with
 * -warn-special-float non-finite), overflow and invalid conversion.
 */
#ifdef __FRAMAC__
#include "__fc_builtin.h"

#include "abs_exec.h"
#include "abs_unit.h"
#include "hwio.h"
#include "plant.h"
#include "plant_params.h"
#include "scenario.h"

/* The declared ranges of plant.h as C conditions. plant_step returns
 * PLANT_OK only for a new state inside them (its range check), so a state
 * that fails this test cannot follow a PLANT_OK step: the test removes no
 * feasible path, it only hands the fact to the non-relational domain. */
/* Leave the caller with rc when *s is outside the declared ranges; one test
 * per bound, written in the caller, so that Eva reduces the state on each. */
#define LEAVE_UNLESS_DECLARED_RANGES(s, h, rc) \
    do { \
        if (!((s)->time_s >= 0.0)) { return (rc); } \
        if (!((s)->time_s <= 1e5)) { return (rc); } \
        if (!((s)->x_m >= -1e4)) { return (rc); } \
        if (!((s)->x_m <= 1e5)) { return (rc); } \
        if (!((s)->xdot_mps >= -10.0)) { return (rc); } \
        if (!((s)->xdot_mps <= 150.0)) { return (rc); } \
        if (!((s)->z_m >= -10.0)) { return (rc); } \
        if (!((s)->z_m <= 100.0)) { return (rc); } \
        if (!((s)->zdot_mps >= -20.0)) { return (rc); } \
        if (!((s)->zdot_mps <= 20.0)) { return (rc); } \
        if (!((s)->theta_rad >= -0.5)) { return (rc); } \
        if (!((s)->theta_rad <= 0.5)) { return (rc); } \
        if (!((s)->thetadot_radps >= -5.0)) { return (rc); } \
        if (!((s)->thetadot_radps <= 5.0)) { return (rc); } \
        if (!((s)->nose_omega_radps >= 0.0)) { return (rc); } \
        if (!((s)->nose_omega_radps <= 1000.0)) { return (rc); } \
        if (!((s)->main_omega_radps >= 0.0)) { return (rc); } \
        if (!((s)->main_omega_radps <= 1000.0)) { return (rc); } \
        if (!((s)->nose_angle_rad >= -1e15)) { return (rc); } \
        if (!((s)->nose_angle_rad <= 1e15)) { return (rc); } \
        if (!((s)->main_angle_rad >= -1e15)) { return (rc); } \
        if (!((s)->main_angle_rad <= 1e15)) { return (rc); } \
        if (!((s)->valve_spool_m >= -(h)->valve_max_displacement_m)) { return (rc); } \
        if (!((s)->valve_spool_m <= (h)->valve_max_displacement_m)) { return (rc); } \
        if (!((s)->line_pressure_pa >= (h)->vapour_pressure_pa)) { return (rc); } \
        if (!((s)->line_pressure_pa <= (h)->supply_pressure_pa)) { return (rc); } \
        if (!((s)->brake_pressure_pa >= (h)->vapour_pressure_pa)) { return (rc); } \
        if (!((s)->brake_pressure_pa <= (h)->supply_pressure_pa)) { return (rc); } \
        if (!((s)->piston_pos_m >= 0.0)) { return (rc); } \
        if (!((s)->piston_pos_m <= (h)->piston_travel_max_m)) { return (rc); } \
        if (!((s)->piston_vel_mps >= -100.0)) { return (rc); } \
        if (!((s)->piston_vel_mps <= 100.0)) { return (rc); } \
        if (!((s)->brake_play_pa >= 0.0)) { return (rc); } \
        if (!((s)->brake_play_pa <= 1e11)) { return (rc); } \
        if (!((s)->spoiler_fraction >= 0.0)) { return (rc); } \
        if (!((s)->spoiler_fraction <= 1.0)) { return (rc); } \
        if (!((s)->reverse_fraction >= 0.0)) { return (rc); } \
        if (!((s)->reverse_fraction <= 1.0)) { return (rc); } \
        if (!((s)->main_touchdown_time_s >= -1.0)) { return (rc); } \
        if (!((s)->main_touchdown_time_s <= 1e5)) { return (rc); } \
        if (!((s)->nose_touchdown_time_s >= -1.0)) { return (rc); } \
        if (!((s)->nose_touchdown_time_s <= 1e5)) { return (rc); } \
        if (!((s)->brake_energy_j >= -1e15)) { return (rc); } \
        if (!((s)->brake_energy_j <= 1e15)) { return (rc); } \
        if (!((s)->tyre_energy_j >= -1e15)) { return (rc); } \
        if (!((s)->tyre_energy_j <= 1e15)) { return (rc); } \
        if (!((s)->rolling_energy_j >= -1e15)) { return (rc); } \
        if (!((s)->rolling_energy_j <= 1e15)) { return (rc); } \
        if (!((s)->aero_work_j >= -1e15)) { return (rc); } \
        if (!((s)->aero_work_j <= 1e15)) { return (rc); } \
        if (!((s)->thrust_work_j >= -1e15)) { return (rc); } \
        if (!((s)->thrust_work_j <= 1e15)) { return (rc); } \
        if (!((s)->strut_work_j >= -1e15)) { return (rc); } \
        if (!((s)->strut_work_j <= 1e15)) { return (rc); } \
        if (!((s)->gravity_work_j >= -1e15)) { return (rc); } \
        if (!((s)->gravity_work_j <= 1e15)) { return (rc); } \
    } while (0)

/* A state inside the declared ranges, in the ground-roll envelope the
 * scenario campaign visits (speeds 0..95 m/s, struts loaded or not). */
static void any_state(plant_state_t *s, const plant_params_t *p)
{
    const plant_hydraulic_params_t *h = &p->hydraulics;
    s->time_s = Frama_C_double_interval(0.0, 120.0);
    s->x_m = Frama_C_double_interval(-100.0, 5000.0);
    s->xdot_mps = Frama_C_double_interval(0.0, 95.0);
    s->z_m = Frama_C_double_interval(2.0, 5.0);
    s->zdot_mps = Frama_C_double_interval(-4.0, 1.0);
    s->theta_rad = Frama_C_double_interval(-0.05, 0.25);
    s->thetadot_radps = Frama_C_double_interval(-0.5, 0.5);
    s->nose_omega_radps = Frama_C_double_interval(0.0, 300.0);
    s->nose_angle_rad = Frama_C_double_interval(0.0, 1e6);
    s->main_omega_radps = Frama_C_double_interval(0.0, 300.0);
    s->main_angle_rad = Frama_C_double_interval(0.0, 1e6);
    s->valve_spool_m = Frama_C_double_interval(-h->valve_max_displacement_m,
                                               h->valve_max_displacement_m);
    s->line_pressure_pa = Frama_C_double_interval(h->vapour_pressure_pa, h->supply_pressure_pa);
    s->brake_pressure_pa = Frama_C_double_interval(h->vapour_pressure_pa, h->supply_pressure_pa);
    s->piston_pos_m = Frama_C_double_interval(0.0, h->piston_travel_max_m);
    s->piston_vel_mps = Frama_C_double_interval(-1.0, 1.0);
    s->brake_play_pa = Frama_C_double_interval(0.0, 4e7);
    s->spoiler_fraction = Frama_C_double_interval(0.0, 1.0);
    s->reverse_fraction = Frama_C_double_interval(0.0, 1.0);
    s->main_touchdown_time_s = Frama_C_double_interval(-1.0, 120.0);
    s->nose_touchdown_time_s = Frama_C_double_interval(-1.0, 120.0);
    s->brake_energy_j = Frama_C_double_interval(0.0, 1e10);
    s->tyre_energy_j = Frama_C_double_interval(0.0, 1e10);
    s->rolling_energy_j = Frama_C_double_interval(0.0, 1e10);
    s->aero_work_j = Frama_C_double_interval(-1e10, 0.0);
    s->thrust_work_j = Frama_C_double_interval(-1e10, 1e10);
    s->strut_work_j = Frama_C_double_interval(-1e10, 1e10);
    s->gravity_work_j = Frama_C_double_interval(-1e10, 1e10);
}

int eva_plant_step(void)
{
    plant_params_t p;
    plant_params_default(&p);
    plant_params_set_runway(&p, Frama_C_double_interval(0.2, 0.8));
    plant_state_t s;
    any_state(&s, &p);
    plant_inputs_t u;
    u.valve_command_pa = Frama_C_double_interval(0.0, p.hydraulics.supply_pressure_pa);
    u.torque_mode = Frama_C_interval(0, 1);
    u.brake_torque_cmd_nm = Frama_C_double_interval(0.0, p.brake.torque_capacity_nm);
    plant_aux_t aux;
    return plant_step(&s, &p, &u, 0.001, &aux);
}

int eva_closed_loop(void)
{
    static scenario_t sc;
    scenario_default(&sc);
    plant_params_set_runway(&sc.plant, Frama_C_double_interval(0.2, 0.8));
    static abs_params_t ap;
    ap = sc.abs;
    if (scenario_io_config(&sc, &ap.io) != 0) {
        return -1;
    }
    static abs_state_t unit;
    if (abs_init(&unit, &ap) != 0) {
        return -1;
    }
    static abs_exec_t exec;
    abs_exec_init(&exec);
    static abs_params_t shadow;
    shadow = ap;
    plant_state_t s;
    any_state(&s, &sc.plant);
    hwio_state_t hw;
    hwio_init(&hw, &s);
    abs_frame_t fr;
    double pedal = Frama_C_double_interval(0.0, 1.0);
    double stroke = Frama_C_double_interval(0.0, 0.4);
    hwio_sample(&hw, &sc, &s, stroke, pedal, s.time_s, &fr);
    abs_output_t out;
    abs_exec_in_t x;
    x.elapsed_us = (uint16_t)Frama_C_interval(0, 65535);
    x.inop_readback = (uint8_t)Frama_C_interval(0, 255);
    x.faults_readback = (uint8_t)Frama_C_interval(0, 255);
    out = abs_exec_step(&exec, &unit, &ap, &shadow, &fr, &x);
    plant_inputs_t u = {hwio_valve_command_pa(&sc, out.valve_dac), 0, 0.0};
    double dt = sc.sim.control_period_s / (double)sc.sim.plant_substeps;
    plant_aux_t aux;
    for (int k = 0; k < sc.sim.plant_substeps; ++k) {
        int rc = plant_step(&s, &sc.plant, &u, dt, &aux);
        if (rc != PLANT_OK) {
            return rc;
        }
        /* unreachable after PLANT_OK (plant_step's range check) */
        LEAVE_UNLESS_DECLARED_RANGES(&s, &sc.plant.hydraulics, -2);
    }
    return 0;
}
#endif
