/* summary_json.c -- see summary_json.h. */
#include "summary_json.h"

#include "json_writer.h"
#include "sys_monitor.h"

const char *summary_abs_unit_name(sim_abs_kind_t kind)
{
    switch (kind) {
    case SIM_ABS_OFF: return "off";
    case SIM_ABS_IDEAL: return "ideal";
    case SIM_ABS_ON: return "on";
    default: return "unknown";
    }
}

static void write_touchdown(json_writer_t *w, const sim_summary_t *s)
{
    json_key_object_begin(w, "touchdown");
    json_key_double(w, "time_s", s->touchdown_time_s);
    json_key_double(w, "speed_mps", s->touchdown_speed_mps);
    json_key_double(w, "sink_rate_mps", s->touchdown_sink_rate_mps);
    json_key_double(w, "pitch_rad", s->touchdown_pitch_rad);
    json_key_double(w, "nose_touchdown_time_s", s->nose_touchdown_time_s);
    json_object_end(w);
}

static void write_quantiles(json_writer_t *w, const char *key, const hil_hist_t *h)
{
    json_key_object_begin(w, key);
    json_key_int(w, "samples", (long)h->n);
    json_key_int(w, "p50", (long)hil_hist_quantile(h, 0.50));
    json_key_int(w, "p99", (long)hil_hist_quantile(h, 0.99));
    json_key_int(w, "max", (long)h->max_us);
    json_object_end(w);
}

/* The bench's record of a real-time run (docs/protocol.md "Real time"). */
static void write_realtime(json_writer_t *w, const scenario_file_t *f, const sim_summary_t *s,
                           const hil_rt_t *rt)
{
    static const char *const kinds[] = {"unix", "tcp", "serial"};
    json_key_object_begin(w, "external");
    json_key_string(w, "mode", "realtime");
    json_key_string(w, "transport", kinds[f->external.transport]);
    if (f->external.transport == HIL_TRANSPORT_SERIAL) {
        json_key_int(w, "baud", f->external.baud);
    }
    json_key_double(w, "pace", f->external.pace);
    json_key_double(w, "wall_period_s", (double)rt->period_ns * 1e-9);
    json_key_int(w, "periods", rt->periods);
    json_key_int(w, "missed_deadlines", s->unit_missed_periods);
    json_key_int(w, "late_replies", rt->late_replies);
    json_key_int(w, "bench_overruns", rt->overruns);
    json_key_int(w, "max_consecutive_misses", rt->max_consecutive);
    json_key_int(w, "lost_after", rt->lost_after);
    json_key_bool(w, "unit_lost", s->unit_lost_time_s >= 0.0);
    json_key_double(w, "unit_lost_time_s", s->unit_lost_time_s);
    write_quantiles(w, "jitter_us", &rt->jitter_us);
    write_quantiles(w, "response_us", &rt->response_us);
    json_object_end(w);
}

int summary_json_write(FILE *fp, const scenario_file_t *f, const char *source_path,
                       const sim_summary_t *s)
{
    return summary_json_write_rt(fp, f, source_path, s, NULL);
}

int summary_json_write_rt(FILE *fp, const scenario_file_t *f, const char *source_path,
                          const sim_summary_t *s, const hil_rt_t *rt)
{
    json_writer_t w;
    json_begin(&w, fp);
    json_key_string(&w, "scenario", f->name);
    json_key_string(&w, "group", f->group);
    if (source_path != NULL) {
        json_key_string(&w, "source", source_path);
    }
    json_key_string(&w, "abs_unit", summary_abs_unit_name(s->abs_unit));
    json_key_bool(&w, "stopped", s->stopped);
    json_key_double(&w, "stop_speed_mps", f->sc.sim.stop_speed_mps);
    json_key_double(&w, "stop_distance_m", s->stop_distance_m);
    json_key_double(&w, "stop_time_s", s->stop_time_s);
    json_key_double(&w, "ideal_stop_distance_m", s->ideal_stop_distance_m);
    json_key_double(&w, "antiskid_efficiency", s->antiskid_efficiency);
    json_key_double(&w, "friction_utilisation", s->friction_utilisation);
    json_key_double(&w, "braking_time_s", s->braking_time_s);
    json_key_double(&w, "tyre_limited_time_s", s->tyre_limited_time_s);
    json_key_double(&w, "torque_limited_time_s", s->torque_limited_time_s);
    json_key_double(&w, "torque_limited_share",
                    s->braking_time_s > 0.0 ? s->torque_limited_time_s / s->braking_time_s : 0.0);
    /* after the spin-up transient; the transient's own peak beside it */
    json_key_double(&w, "max_slip_after_spinup", s->max_slip_after_spinup);
    json_key_double(&w, "spinup_slip_peak", s->spinup_slip_peak);
    json_key_double(&w, "spinup_slip_peak_time_s", s->spinup_slip_peak_time_s);
    json_key_double(&w, "spinup_end_time_s", s->spinup_end_time_s);
    json_key_double(&w, "locked_wheel_time_s", s->locked_wheel_time_s);
    json_key_bool(&w, "wheels_locked", s->wheels_locked);
    json_key_double(&w, "peak_pressure_pa", s->peak_pressure_pa);
    json_key_double(&w, "brake_energy_j", s->brake_energy_j);
    /* from main-gear touchdown to the end of the run (src/sim/energy.h) */
    json_key_object_begin(&w, "energy");
    json_key_double(&w, "kinetic_touchdown_j", s->energy.kinetic_touchdown_j);
    json_key_double(&w, "kinetic_end_j", s->energy.kinetic_end_j);
    json_key_double(&w, "brake_j", s->energy.brake_j);
    json_key_double(&w, "tyre_slip_j", s->energy.tyre_slip_j);
    json_key_double(&w, "rolling_j", s->energy.rolling_j);
    json_key_double(&w, "aero_work_j", s->energy.aero_work_j);
    json_key_double(&w, "thrust_work_j", s->energy.thrust_work_j);
    json_key_double(&w, "strut_work_j", s->energy.strut_work_j);
    json_key_double(&w, "gravity_work_j", s->energy.gravity_work_j);
    json_key_double(&w, "residual_j", s->energy.residual_j);
    json_object_end(&w);
    json_key_double(&w, "runway_mu_max", s->runway_mu_max);
    write_touchdown(&w, s);
    /* control periods per situation: "0" for units without situation
     * logic (off, ideal), "1".."10" for 1E..10E */
    json_key_object_begin(&w, "situation_periods");
    for (int k = 0; k <= 10; k++) {
        char key[4];
        (void)snprintf(key, sizeof key, "%d", k);
        json_key_int(&w, key, s->situation_periods[k]);
    }
    json_object_end(&w);
    const char *violated[32];
    size_t nv = 0;
    for (int k = 0; sys_monitor_id(k) != NULL && nv < 32; k++) {
        if (s->violations & (1u << k)) {
            violated[nv++] = sys_monitor_id(k);
        }
    }
    /* closed-loop requirement monitors (src/sim/sys_monitor.h) */
    json_key_string_list(&w, "violations", violated, nv);
    json_key_object_begin(&w, "annunciation");
    json_key_int(&w, "faults_seen", (long)s->faults_seen);
    json_key_double(&w, "first_fault_time_s", s->first_fault_time_s);
    json_key_double(&w, "first_inop_time_s", s->first_inop_time_s);
    json_key_double(&w, "fault_onset_time_s", s->fault_onset_time_s);
    json_key_double(&w, "latency_s", s->annunciation_latency_s);
    json_object_end(&w);
    json_key_double(&w, "end_time_s", s->end_time_s);
    json_key_int(&w, "plant_steps", s->plant_steps);
    if (rt != NULL && rt->on) {
        write_realtime(&w, f, s, rt);
    }
    json_end(&w);
    return json_ok(&w) ? 0 : -1;
}
