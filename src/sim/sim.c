/*
 * sim.c -- closed-loop run: per control period, sample the I/O, run the
 * unit once, then integrate the plant over plant_substeps steps.
 */
#include "sim.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "abs_ideal.h"
#include "abs_exec.h"
#include "abs_unit.h"
#include "hwio.h"
#include "hyd_fault.h"
#include "metrics.h"
#include "param_fault.h"
#include "pedal.h"
#include "pulse_fault.h"
#include "range_check.h"
#include "sys_monitor.h"

/* Everything that changes during one run. */
typedef struct sim_run_ctx {
    const scenario_t *sc;
    abs_params_t abs_nvm;    /* the unit's parameters as loaded: its non-volatile store */
    abs_params_t abs;        /* the copy in use (RAM, which FM-37 corrupts) */
    abs_params_t abs_shadow; /* the second copy the executive compares it with (SR-24) */
    abs_state_t unit;
    abs_exec_t exec;         /* the unit's executive (SR-23..SR-25) */
    abs_retained_t retained; /* the unit's retained failure record (SR-22), after its last step */
    hwio_state_t hw;
    plant_state_t plant;
    plant_aux_t aux;
    metrics_t met;
    abs_output_t out;
    uint8_t wow;
    double pedal;
    uint16_t dac_out;     /* the count the valve-drive DAC outputs (FM-38 holds it) */
    double valve_cmd_pa;  /* the valve's command, after the injected valve faults */
    double plant_cmd_pa;  /* what the valve can hold the brake at: after the hydraulic faults */
    hyd_fault_t hyd;
    pulse_faults_t pulses;
    long steps;
    uint32_t faults_seen;
    long situation_periods[11];
    sys_monitor_t sys;
    double first_fault_t;
    double first_inop_t;
    double annunciated_t; /* first fault or inop at or after the fault onset */
    double next_miss_t;   /* run time from which the unit misses its next period (FM-35) */
    double last_sample_t; /* run time of the last frame the unit sampled (its sample timer) */
    int corrupt_done;     /* the injected parameter corruption (FM-37) has happened */
    int reset_done;       /* the injected unit reset (FM-36) has happened */
    const sim_unit_ops_t *ext; /* external unit, or NULL for the linked controller */
    sim_unit_view_t view;      /* the external unit's view after the last period */
    abs_output_t unit_out;     /* the external unit's last reply, as it gave it */
    long unit_missed;          /* periods the external unit's reply missed its deadline */
    double unit_lost_t;        /* run time the external unit was declared lost, -1 */
    uint32_t period;           /* control periods begun, the index sent to an external unit */
} sim_run_ctx_t;

#define SIM_FAULT_INDEX(f) SIM_FAULT_INDEX_##f,
enum { SIM_FAULT_FIELDS(SIM_FAULT_INDEX) SIM_FAULT_COUNT };
#undef SIM_FAULT_INDEX
_Static_assert(sizeof(sim_faults_t) == SIM_FAULT_COUNT * sizeof(double),
               "SIM_FAULT_FIELDS lists every field of sim_faults_t");

/* Earliest injected fault of the scenario, -1 if none. */
static double fault_onset(const sim_faults_t *f)
{
#define SIM_FAULT_TIME(field) f->field,
    const double t[] = {SIM_FAULT_FIELDS(SIM_FAULT_TIME)};
#undef SIM_FAULT_TIME
    double first = -1.0;
    for (size_t i = 0; i < sizeof t / sizeof t[0]; ++i) {
        if (t[i] >= 0.0 && (first < 0.0 || t[i] < first)) {
            first = t[i];
        }
    }
    return first;
}

/* What the crew sees: fault discretes and the antiskid-inop annunciation. */
static void note_annunciation(sim_run_ctx_t *c, double t)
{
    c->faults_seen |= c->out.faults;
    if (c->out.situation <= 10u) {
        c->situation_periods[c->out.situation]++;
    }
    if (c->out.faults != 0u && c->first_fault_t < 0.0) {
        c->first_fault_t = t;
    }
    if (c->out.antiskid_inop != 0u && c->first_inop_t < 0.0) {
        c->first_inop_t = t;
    }
    const double onset = fault_onset(&c->sc->faults);
    if (onset >= 0.0 && t >= onset && c->annunciated_t < 0.0 &&
        (c->out.faults != 0u || c->out.antiskid_inop != 0u)) {
        c->annunciated_t = t;
    }
}

static int fail(char *err, size_t len, int code, const char *msg, const char *detail)
{
    if (err && len > 0) {
        (void)snprintf(err, len, "%s%s%s", msg, detail ? ": " : "", detail ? detail : "");
    }
    return code;
}

typedef struct named_range {
    const char *name;
    double v;
    double lo;
    double hi;
} named_range_t;

/* 1 if the run/pedal/unit/I/O settings are usable; else 0 with the first
 * offending field, its value and range written into why. */
static int config_ok(const scenario_t *sc, char *why, size_t len)
{
    const sim_config_t *c = &sc->sim;
    const sim_pedal_t *pd = &sc->pedal;
    const sim_fault_params_t *fp = &sc->fault_params;
    double us = c->control_period_s * 1e6;
    const named_range_t r[] = {
        {"sim.control_period_s", c->control_period_s, 0.0005, 0.02},
        {"sim.control_period_s (whole microseconds)", us - floor(us + 0.5), -1e-6, 1e-6},
        {"sim.plant_substeps", (double)c->plant_substeps, 1.0, 100.0},
        {"sim.max_time_s", c->max_time_s, 1.0, 1000.0},
        {"sim.stop_speed_mps", c->stop_speed_mps, 0.1, 10.0},
        {"sim.trace_decimation", (double)c->trace_decimation, 1.0, 100000.0},
        {"sim.locked_slip", c->locked_slip, 0.5, 1.0},
        {"sim.locked_min_speed_mps", c->locked_min_speed_mps, 0.0, 50.0},
        {"sim.locked_min_time_s", c->locked_min_time_s, 0.0, 10.0},
        {"pedal.fraction", pd->fraction, 0.0, 1.0},
        {"pedal.apply_time_s", pd->apply_time_s, 0.0, 60.0},
        {"pedal.ramp_time_s", pd->ramp_time_s, 0.0, 10.0},
        {"pedal.before_touchdown", (double)pd->before_touchdown, 0.0, 1.0},
        {"abs_unit", (double)sc->abs_unit, (double)SIM_ABS_OFF, (double)SIM_ABS_ON},
        {"io.wheel_pulses_per_rev", (double)sc->io.wheel_pulses_per_rev, 1.0, 65535.0},
        {"io.nose_pulses_per_rev", (double)sc->io.nose_pulses_per_rev, 1.0, 65535.0},
        {"io.pressure_full_scale_pa", sc->io.pressure_full_scale_pa, 1e6, 6.5e7},
        {"io.wow_stroke_m", sc->io.wow_stroke_m, 0.0, 0.3},
        {"io.abs_switch", (double)sc->io.abs_switch, 0.0, 1.0},
        {"faults.fault_seed", (double)fp->fault_seed, 0.0, 999999999.0},
        {"faults.main_sensor_dropout_s", fp->main_sensor_dropout_s, 1e-5, 1.0},
        {"faults.main_sensor_dropout_gap_s", fp->main_sensor_dropout_gap_s, 1e-4, 100.0},
        {"faults.main_sensor_noise_rate_hz", fp->main_sensor_noise_rate_hz, 1.0, 1e6},
        {"faults.nose_sensor_noise_rate_hz", fp->nose_sensor_noise_rate_hz, 1.0, 1e6},
        {"faults.wow_invalid_value", (double)fp->wow_invalid_value, 2.0, 255.0},
        {"faults.supply_loss_tau_s", fp->supply_loss_tau_s, 0.0, 60.0},
        /* below the configured supply while the reduction is injected */
        {"faults.supply_reduced_pa", fp->supply_reduced_pa, 0.0,
         sc->faults.supply_reduced_time_s >= 0.0 ? sc->plant.hydraulics.supply_pressure_pa : 4e7},
        {"faults.brake_leak_flow_m3ps", fp->brake_leak_flow_m3ps, 1e-7, 1e-2},
        /* below the configured supply while the blockage is injected */
        {"faults.return_blocked_pa", fp->return_blocked_pa, 0.0,
         sc->faults.return_blocked_time_s >= 0.0 ? sc->plant.hydraulics.supply_pressure_pa : 4e7},
        {"faults.brake_leak_fluid_m3", fp->brake_leak_fluid_m3, 1e-5, 1.0},
        {"faults.unit_reset_warm", (double)fp->unit_reset_warm, 0.0, 1.0},
        {"faults.pressure_offset_pa", fp->pressure_offset_pa, -6.5e7, 6.5e7},
        {"faults.pressure_drift_paps", fp->pressure_drift_paps, -1e7, 1e7},
        {"faults.valve_dac_stuck_count", (double)fp->valve_dac_stuck_count, -1.0, 4095.0},
    };
    for (size_t i = 0; i < sizeof r / sizeof r[0]; ++i) {
        range_check_t one = {r[i].v, r[i].lo, r[i].hi};
        if (!ranges_ok(&one, 1)) {
            (void)snprintf(why, len, "%s = %g outside [%g, %g]", r[i].name, r[i].v, r[i].lo,
                           r[i].hi);
            return 0;
        }
    }
    return 1;
}

static void fill_row(const sim_run_ctx_t *c, sim_trace_row_t *r)
{
    const plant_state_t *s = &c->plant;
    const plant_params_t *p = &c->sc->plant;
    r->time_s = s->time_s;
    r->x_m = s->x_m;
    r->z_m = s->z_m;
    r->theta_rad = s->theta_rad;
    r->ground_speed_mps = s->xdot_mps;
    r->nose_wheel_speed_mps = s->nose_omega_radps * p->nose_wheel.radius_m;
    r->main_wheel_speed_mps = s->main_omega_radps * p->main_wheel.radius_m;
    r->main_slip = c->aux.main_slip;
    r->main_mu = c->aux.main_mu;
    r->mu_peak_available = c->aux.mu_peak_available;
    r->brake_pressure_pa = s->brake_pressure_pa;
    r->valve_command_pa = c->valve_cmd_pa;
    r->brake_torque_nm = c->aux.brake_torque_nm;
    r->brake_torque_applied_nm = c->aux.brake_torque_applied_nm;
    r->nose_strut_force_n = c->aux.nose_strut_force_n;
    r->main_strut_force_n = c->aux.main_strut_force_n;
    r->main_normal_n = c->aux.main_normal_n;
    r->nose_normal_n = c->aux.nose_normal_n;
    r->main_strut_stroke_m = c->aux.main_stroke_m;
    r->nose_strut_stroke_m = c->aux.nose_stroke_m;
    r->main_tyre_friction_n = c->aux.main_friction_n;
    r->nose_tyre_friction_n = c->aux.nose_friction_n;
    r->pedal_demand = c->pedal;
    r->spoiler_fraction = s->spoiler_fraction;
    r->net_thrust_n = c->aux.thrust_n;
    r->lift_n = c->aux.lift_n;
    r->drag_n = c->aux.drag_n;
    r->decel_g = -c->aux.xddot_mps2 / p->env.gravity_mps2;
    r->situation = c->out.situation;
    r->faults = c->out.faults;
    r->weight_on_wheels = c->wow;
    r->antiskid_inop = c->out.antiskid_inop;
    r->unit_decel_mps2 = 0.0;
    r->unit_slip = 0.0;
    r->decel_flag = 0u;
    r->slip_flag = 0u;
    r->modulating = 0u;
    if (c->ext != NULL) {
        const sim_unit_view_t *v = &c->view;
        r->unit_decel_mps2 = (double)v->decel_mmps2 * 1e-3;
        r->unit_slip = (double)abs_slip_q10(v->ref_mmps, v->wheel_mmps) / 1024.0;
        r->decel_flag = v->decel_flag;
        r->slip_flag = v->slip_flag;
        r->modulating = v->modulating;
    } else if (c->sc->abs_unit == SIM_ABS_ON) {
        const abs_state_t *u = &c->unit;
        r->unit_decel_mps2 = (double)u->decel_mmps2 * 1e-3;
        /* the slip the unit's hysteresis saw (Q10), as a fraction */
        r->unit_slip = (double)abs_slip_q10(u->ref_mmps, u->wheel_mmps) / 1024.0;
        r->decel_flag = u->decel_flag;
        r->slip_flag = u->slip_flag;
        r->modulating = u->modulating;
    }
}

/* The unit's decision for the coming period, with the injected unit and
 * valve faults: a missed period (the unit does not run: the valve keeps its
 * command and the next frame counts two periods of pulses), a reset, a
 * stuck valve or valve DAC, annunciation discretes stuck off or lost. */
static int unit_period(sim_run_ctx_t *c, char *err, size_t len)
{
    const scenario_t *sc = c->sc;
    const sim_faults_t *f = &sc->faults;
    abs_frame_t fr;
    double t = c->plant.time_s;
    const uint32_t period = c->period++;
    c->pedal = pedal_fraction_at(&sc->pedal, t, c->plant.main_touchdown_time_s);
    if (hwio_fault_active(f->missed_period_time_s, t) && t >= c->next_miss_t) {
        /* half a period early: the run time is a sum of periods, never exact */
        c->next_miss_t = (sc->fault_params.missed_period_repeat_s > 0.0)
                             ? t + sc->fault_params.missed_period_repeat_s -
                                   0.5 * sc->sim.control_period_s
                             : INFINITY;
        note_annunciation(c, t);
        return SIM_OK;
    }
    if (!c->corrupt_done && hwio_fault_active(f->param_corrupt_time_s, t)) {
        c->corrupt_done = 1;
        param_fault_apply(&c->abs, sc->fault_params.param_corrupt_row,
                          (uint32_t)sc->fault_params.param_corrupt_xor);
    }
    hwio_sample(&c->hw, sc, &c->plant, c->aux.main_stroke_m, c->pedal, t, &fr);
    /* the executive's inputs: the sample timer, and the discretes as the
     * aircraft received them last period (the wrap-around) */
    const abs_exec_in_t x = hwio_exec_inputs(t - c->last_sample_t, &c->out);
    c->last_sample_t = t;
    pulse_faults_apply(&c->pulses, sc, t, sc->sim.control_period_s, &fr);
    c->hw.last = fr; /* a stuck count holds what the counter delivered */
    c->wow = fr.weight_on_wheels;
    memset(&c->out, 0, sizeof c->out);
    if (c->ext != NULL && c->unit_lost_t < 0.0) {
        char why[200];
        if (!c->reset_done && hwio_fault_active(f->unit_reset_time_s, t)) {
            c->reset_done = 1;
            if (c->ext->reset(c->ext->ctx, period, why, sizeof why) != 0) {
                return fail(err, len, SIM_ERR_UNIT, "external unit failed at reset", why);
            }
        }
        int rc = c->ext->step(c->ext->ctx, period, &fr, &x, &c->out, &c->view, why, sizeof why);
        if (rc < 0) {
            char at[300];
            (void)snprintf(at, sizeof at, "%s (control period %lu, t = %.4f s)", why,
                           (unsigned long)period, t);
            return fail(err, len, SIM_ERR_UNIT, "external unit failed", at);
        }
        if (rc == SIM_UNIT_MISSED) {
            c->unit_missed++;
            c->out = c->unit_out; /* the drive holds the last command it was given */
        } else if (rc == SIM_UNIT_LOST) {
            c->unit_missed++;
            c->unit_lost_t = t; /* not called again: the safe state below from now on */
        } else {
            c->unit_out = c->out;
        }
    }
    if (c->unit_lost_t >= 0.0) {
        /* the lost unit's safe state: manual braking, annunciated */
        memset(&c->out, 0, sizeof c->out);
        memset(&c->view, 0, sizeof c->view);
        c->out.valve_dac = hwio_pedal_to_dac(fr.pedal_adc);
        c->out.antiskid_inop = 1u;
    } else if (c->ext != NULL) {
        /* the external unit's output stands */
    } else if (sc->abs_unit == SIM_ABS_ON) {
        if (!c->reset_done && hwio_fault_active(f->unit_reset_time_s, t)) {
            c->reset_done = 1;
            /* accepted at setup: the same parameters */
            /* a restart loads both copies from the store again */
            c->abs = c->abs_nvm;
            c->abs_shadow = c->abs_nvm;
            if (sc->fault_params.unit_reset_warm == 1) {
                (void)abs_restart(&c->unit, &c->abs, &c->retained);
            } else {
                (void)abs_init(&c->unit, &c->abs);
            }
            abs_exec_init(&c->exec);
        }
        c->out = abs_exec_step(&c->exec, &c->unit, &c->abs, &c->abs_shadow, &fr, &x);
        abs_retain(&c->unit, &c->retained);
    } else if (sc->abs_unit == SIM_ABS_OFF) {
        c->out.valve_dac = hwio_pedal_to_dac(fr.pedal_adc);
        c->out.antiskid_inop = 1u;
    }
    /* from here on the outputs are what the aircraft receives, so that the
     * record of the run counts an annunciation only where the crew sees it */
    hwio_discretes_at_aircraft(sc, t, &c->out);
    c->dac_out = hwio_valve_dac_out(sc, c->out.valve_dac, c->dac_out, t);
    c->valve_cmd_pa = hwio_valve_effective_pa(sc, hwio_valve_command_pa(sc, c->dac_out),
                                              c->valve_cmd_pa, t);
    note_annunciation(c, t);
    return SIM_OK;
}

/* plant_substeps plant steps over one control period. */
static int plant_period(sim_run_ctx_t *c, char *err, size_t len)
{
    const scenario_t *sc = c->sc;
    double dt = sc->sim.control_period_s / (double)sc->sim.plant_substeps;
    /* the hydraulic faults act between the valve and the brake, also in a
     * period the unit missed */
    const double t = c->plant.time_s;
    hyd_fault_period(&c->hyd, sc, t, sc->sim.control_period_s, c->plant.brake_pressure_pa);
    c->plant_cmd_pa = hyd_fault_pressure_pa(&c->hyd, sc, c->valve_cmd_pa, t);
    plant_inputs_t u = {c->plant_cmd_pa, sc->abs_unit == SIM_ABS_IDEAL, 0.0};
    for (int k = 0; k < sc->sim.plant_substeps; ++k) {
        if (u.torque_mode) {
            u.brake_torque_cmd_nm =
                abs_ideal_torque(&c->plant, &sc->plant, c->aux.main_normal_n, c->pedal, dt);
        }
        plant_state_t before = c->plant;
        int rc = plant_step(&c->plant, &sc->plant, &u, dt, &c->aux);
        if (rc != PLANT_OK) {
            char at[200];
            const char *field =
                (rc == PLANT_ERR_RANGE || rc == PLANT_ERR_NONFINITE) ? c->aux.range_field : NULL;
            (void)snprintf(at, sizeof at, "%s%s%s at t = %.4f s", plant_error_text(rc),
                           field ? ": " : "", field ? field : "", before.time_s);
            return fail(err, len, SIM_ERR_PLANT, "plant step failed", at);
        }
        ++c->steps;
        metrics_step(&c->met, &sc->sim, &before, &c->plant, &c->aux, c->pedal, dt);
    }
    const sys_sample_t smp = {c->plant.time_s,       c->plant.xdot_mps,
                              c->plant.main_omega_radps * sc->plant.main_wheel.radius_m,
                              c->aux.main_normal_n,  c->aux.mu_peak_available,
                              c->pedal,              c->plant_cmd_pa,
                              hwio_valve_command_pa(sc, c->out.valve_dac),
                              c->plant.brake_pressure_pa, c->out.situation,
                              c->out.faults,         c->out.antiskid_inop};
    sys_monitor_period(&c->sys, &smp);
    return SIM_OK;
}

/* The nominal system: the unit armed, no injected fault (what the run-level
 * requirements SYS-01, SYS-09 and SR-05 in closed loop are stated for). */
static int nominal_run(const scenario_t *sc)
{
    return sc->abs_unit == SIM_ABS_ON && sc->io.abs_switch && fault_onset(&sc->faults) < 0.0;
}

static int setup(sim_run_ctx_t *c, const scenario_t *sc, const sim_unit_ops_t *ext, char *err,
                 size_t len)
{
    memset(c, 0, sizeof *c);
    c->sc = sc;
    c->ext = ext;
    char why[128];
    if (!config_ok(sc, why, sizeof why)) {
        return fail(err, len, SIM_ERR_CONFIG, "invalid run configuration", why);
    }
    c->abs = sc->abs;
    if (scenario_io_config(sc, &c->abs.io) != 0) {
        return fail(err, len, SIM_ERR_CONFIG,
                    "I/O configuration does not fit the controller boundary", NULL);
    }
    if (ext != NULL && sc->abs_unit != SIM_ABS_ON) {
        return fail(err, len, SIM_ERR_CONFIG, "an external unit needs abs_unit = on semantics",
                    NULL);
    }
    if (ext != NULL) {
        char unit_why[200];
        if (ext->init(ext->ctx, &c->abs, unit_why, sizeof unit_why) != 0) {
            return fail(err, len, SIM_ERR_UNIT, "external unit refused the run", unit_why);
        }
    } else if (sc->abs_unit == SIM_ABS_ON) {
        int rc = abs_init(&c->unit, &c->abs);
        if (rc != 0) {
            return fail(err, len, SIM_ERR_ABS_PARAM, "abs_init refused the parameters",
                        abs_param_error_text(rc));
        }
        abs_exec_init(&c->exec);
    }
    c->abs_nvm = c->abs;
    c->abs_shadow = c->abs;
    c->next_miss_t = -INFINITY;

    int rc = plant_init(&c->plant, &sc->plant, &sc->initial);
    if (rc != PLANT_OK) {
        return fail(err, len, SIM_ERR_PLANT, "plant_init failed", plant_error_text(rc));
    }
    /* the first frame covers one period, as every on-time frame */
    c->last_sample_t = c->plant.time_s - sc->sim.control_period_s;
    hwio_init(&c->hw, &c->plant);
    hyd_fault_init(&c->hyd, sc);
    pulse_faults_init(&c->pulses, (uint32_t)sc->fault_params.fault_seed);
    c->first_fault_t = -1.0;
    c->first_inop_t = -1.0;
    c->unit_lost_t = -1.0;
    sys_monitor_init(&c->sys, sc->abs_unit != SIM_ABS_IDEAL);
    c->annunciated_t = -1.0;
    metrics_init(&c->met, &sc->plant);
    return SIM_OK;
}

static void summarise(const sim_run_ctx_t *c, int stopped, double stop_x, double stop_t,
                      sim_summary_t *out)
{
    const scenario_t *sc = c->sc;
    const metrics_t *m = &c->met;
    out->abs_unit = sc->abs_unit;
    out->stopped = stopped;
    out->stop_distance_m = m->touched_down ? stop_x - m->td_x_m : 0.0;
    out->stop_time_s = m->touched_down ? stop_t - m->td_time_s : 0.0;
    out->ideal_stop_distance_m = sc->abs_unit == SIM_ABS_IDEAL ? out->stop_distance_m : NAN;
    out->antiskid_efficiency = metrics_efficiency(m);
    out->friction_utilisation = metrics_friction_utilisation(m);
    out->braking_time_s = m->braking_time_s;
    out->tyre_limited_time_s = m->tyre_limited_time_s;
    out->torque_limited_time_s = m->braking_time_s - m->tyre_limited_time_s;
    out->max_slip_after_spinup = m->max_slip_after_spinup;
    out->spinup_slip_peak = m->spinup_slip_peak;
    out->spinup_slip_peak_time_s = m->spinup_slip_peak_time_s;
    out->spinup_end_time_s = m->spinup_end_time_s;
    out->locked_wheel_time_s = m->locked_time_s;
    out->wheels_locked = m->locked_time_s > sc->sim.locked_min_time_s;
    out->peak_pressure_pa = m->peak_pressure_pa;
    out->brake_energy_j = c->plant.brake_energy_j;
    if (m->touched_down) {
        sim_energy_ledger(&m->td_state, &c->plant, &sc->plant, &out->energy);
    } else {
        const double n = NAN;
        out->energy = (sim_energy_t){n, n, n, n, n, n, n, n, n, n};
    }
    out->runway_mu_max = sc->plant.friction.mu_max_peak;
    out->touchdown_time_s = m->td_time_s;
    out->touchdown_speed_mps = m->td_speed_mps;
    out->touchdown_sink_rate_mps = m->td_sink_mps;
    out->touchdown_pitch_rad = m->td_pitch_rad;
    out->nose_touchdown_time_s = c->plant.nose_touchdown_time_s;
    out->faults_seen = c->faults_seen;
    memcpy(out->situation_periods, c->situation_periods, sizeof out->situation_periods);
    out->first_fault_time_s = c->first_fault_t;
    out->first_inop_time_s = c->first_inop_t;
    out->fault_onset_time_s = fault_onset(&sc->faults);
    out->annunciation_latency_s =
        c->annunciated_t >= 0.0 ? c->annunciated_t - out->fault_onset_time_s : -1.0;
    sys_monitor_t sys = c->sys;
    sys_monitor_finish(&sys, nominal_run(sc), c->faults_seen, c->first_inop_t >= 0.0,
                       out->wheels_locked);
    out->violations = sys.violated;
    out->end_time_s = c->plant.time_s;
    out->plant_steps = c->steps;
    out->unit_missed_periods = c->unit_missed;
    out->unit_lost_time_s = c->unit_lost_t;
}

int sim_run_single_with_unit(const scenario_t *sc, const sim_unit_ops_t *unit,
                             sim_trace_fn on_row, void *ctx, sim_summary_t *out, char *err,
                             size_t err_len)
{
    sim_run_ctx_t c; /* zeroed by setup */
    memset(out, 0, sizeof *out);
    int rc = setup(&c, sc, unit, err, err_len);
    if (rc != SIM_OK) {
        return rc;
    }
    long period = 0;
    long traced = 0; /* period of the last trace row */
    int stopped = 0;
    double stop_x = c.plant.x_m;
    double stop_t = c.plant.time_s;
    sim_trace_row_t row;
    while (c.plant.time_s < sc->sim.max_time_s - 0.5 * sc->sim.control_period_s) {
        double x0 = c.plant.x_m;
        double v0 = c.plant.xdot_mps;
        double t0 = c.plant.time_s;
        rc = unit_period(&c, err, err_len);
        if (rc != SIM_OK) {
            break;
        }
        rc = plant_period(&c, err, err_len);
        if (rc != SIM_OK) {
            break;
        }
        ++period;
        double v1 = c.plant.xdot_mps;
        double vs = sc->sim.stop_speed_mps;
        stopped = c.met.touched_down && v1 <= vs;
        if (stopped) {
            /* linear interpolation of the crossing inside the period */
            double w = v0 > v1 ? (v0 - vs) / (v0 - v1) : 1.0;
            w = w < 0.0 ? 0.0 : (w > 1.0 ? 1.0 : w);
            stop_x = x0 + w * (c.plant.x_m - x0);
            stop_t = t0 + w * (c.plant.time_s - t0);
        } else {
            stop_x = c.plant.x_m;
            stop_t = c.plant.time_s;
        }
        if (on_row && (stopped || period % sc->sim.trace_decimation == 0)) {
            fill_row(&c, &row);
            traced = period;
            if (on_row(&row, ctx) != 0) {
                rc = fail(err, err_len, SIM_ERR_TRACE, "trace writer failed", NULL);
                break;
            }
        }
        if (stopped) {
            break;
        }
    }
    if (rc == SIM_OK && on_row && traced != period) {
        /* the run ended at max_time_s between decimated rows: emit the last state */
        fill_row(&c, &row);
        if (on_row(&row, ctx) != 0) {
            rc = fail(err, err_len, SIM_ERR_TRACE, "trace writer failed", NULL);
        }
    }
    summarise(&c, stopped, stop_x, stop_t, out);
    return rc;
}

int sim_run_single(const scenario_t *sc, sim_trace_fn on_row, void *ctx, sim_summary_t *out,
                   char *err, size_t err_len)
{
    return sim_run_single_with_unit(sc, NULL, on_row, ctx, out, err, err_len);
}

int sim_run(const scenario_t *sc, sim_trace_fn on_row, void *ctx, sim_summary_t *out,
            char *err, size_t err_len)
{
    return sim_run_with_unit(sc, NULL, on_row, ctx, out, err, err_len);
}

int sim_run_with_unit(const scenario_t *sc, const sim_unit_ops_t *unit, sim_trace_fn on_row,
                      void *ctx, sim_summary_t *out, char *err, size_t err_len)
{
    int rc = sim_run_single_with_unit(sc, unit, on_row, ctx, out, err, err_len);
    if (rc != SIM_OK || sc->abs_unit == SIM_ABS_IDEAL) {
        return rc;
    }
    scenario_t ideal = *sc; /* ~2 KB */
    ideal.abs_unit = SIM_ABS_IDEAL;
    sim_summary_t ref;
    rc = sim_run_single(&ideal, NULL, NULL, &ref, err, err_len);
    if (rc == SIM_OK) {
        out->ideal_stop_distance_m = ref.stop_distance_m;
        sys_monitor_stop_bound(&out->violations, nominal_run(sc), out->stopped,
                               out->stop_distance_m, ref.stop_distance_m);
    }
    return rc;
}
