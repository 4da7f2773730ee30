/* mc_metrics.c -- see mc_metrics.h. */
#include "mc_metrics.h"

const char *mc_sample_status_text(mc_sample_status_t status)
{
    switch (status) {
    case MC_SAMPLE_OK: return "ok";
    case MC_SAMPLE_INVALID: return "INVALID";
    case MC_SAMPLE_SIM_FAILED:
    default: return "SIM-FAIL";
    }
}

int mc_violation_count(const sim_summary_t *s)
{
    int n = 0;
    for (uint32_t v = s->violations; v != 0u; v &= v - 1u) {
        n++;
    }
    return n;
}

static double stop_distance(const sim_summary_t *s) { return s->stop_distance_m; }
static double stop_time(const sim_summary_t *s) { return s->stop_time_s; }
static double ideal_stop(const sim_summary_t *s) { return s->ideal_stop_distance_m; }
static double locked_time(const sim_summary_t *s) { return s->locked_wheel_time_s; }
static double max_slip(const sim_summary_t *s) { return s->max_slip_after_spinup; }
static double efficiency(const sim_summary_t *s) { return s->antiskid_efficiency; }
static double td_time(const sim_summary_t *s) { return s->touchdown_time_s; }
static double td_speed(const sim_summary_t *s) { return s->touchdown_speed_mps; }
static double td_sink(const sim_summary_t *s) { return s->touchdown_sink_rate_mps; }
static double violations(const sim_summary_t *s) { return (double)mc_violation_count(s); }

/* The touchdown time, speed and sink rate are outputs, not inputs:
 * [touchdown] sets the state at the start of the run, and the flare before
 * contact depends on mass, speed and wind (issue 16 item 6); a late
 * touchdown shows a sample that floated. */
const mc_metric_t mc_metrics[] = {
    {"stop_distance_m", 1, stop_distance},
    {"stop_time_s", 1, stop_time},
    {"ideal_stop_distance_m", 0, ideal_stop},
    {"locked_wheel_time_s", 0, locked_time},
    {"max_slip_after_spinup", 0, max_slip},
    {"antiskid_efficiency", 0, efficiency},
    {"touchdown_time_s", 0, td_time},
    {"touchdown_speed_mps", 0, td_speed},
    {"touchdown_sink_rate_mps", 0, td_sink},
    {"violations_count", 0, violations},
};
const size_t mc_metric_count = sizeof mc_metrics / sizeof mc_metrics[0];
_Static_assert(sizeof mc_metrics / sizeof mc_metrics[0] <= MC_METRIC_MAX, "MC_METRIC_MAX");
