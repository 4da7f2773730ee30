/* abs_params.c -- documented defaults of the anti-skid parameters. */
#include "abs_params.h"

void abs_params_default(abs_params_t *p, const abs_io_config_t *io)
{
    /* The thresholds are physical (mm/s, mm/s^2, kPa/s, ms); abs_init
     * derives their per-period and per-count forms from io. Values tuned in
     * closed loop on the four reference runways (docs/controller.md); the
     * starting values of system.md section 4 are given in the comments of
     * abs_params.h where they differ. */
    p->io = *io;
    p->window_periods = 8u;
    p->sensor_max_mmps = 150000u;
    p->ref_decel_limit_mmps2 = 8000u;
    p->nose_dead_ms = 5000u;
    p->ref_fault_decel_mmps2 = 4000u;
    p->wheel_dead_ms = 2000u;
    p->wheel_over_ratio_q10 = 1280u;
    p->low_speed_mmps = 5000u;
    p->spinup_speed_mmps = 15000u;
    p->spinup_ratio_q10 = 819u;
    p->spinup_timeout_ms = 3000u;
    p->lock_enter_ratio_q10 = 307u;
    p->lock_exit_ratio_q10 = 717u;
    p->lock_min_speed_mmps = 5000u;
    p->decel_enter_mmps2 = 40000u;
    p->decel_exit_mmps2 = 15000u;
    p->slip_enter_q10 = 154u;
    p->slip_exit_q10 = 102u;
    p->drop_ratio_q10 = 870u;
    p->drop_rate_kpa_per_s = 1000000u;
    p->release_rate_kpa_per_s = 10000u;
    p->hold_ms = 10u;
    p->reapply_ratio_q10 = 973u;
    p->reapply_rate_kpa_per_s = 15000u;
    p->apply_rate_kpa_per_s = 30000u;
}
