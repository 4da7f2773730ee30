/* test_abs_unit.c -- abs_init validation and abs_step over scripted wheel /
 * reference speed profiles: every situation and transition, the safety
 * requirements SR-01..SR-14 (test names carry the IDs), fault fallbacks. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "abs_rig.h"
#include "abs_unit.h"

/* ---------- init ---------- */

static void test_SR_11_defaults_accepted(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    assert_int_equal(r.s.situation, ABS_SIT_AIRBORNE);
    assert_int_equal(r.s.cmd_q8, 0u);
    assert_non_null(abs_param_error_text(0));
    assert_non_null(abs_param_error_text(99));
    assert_non_null(abs_param_error_text(-1));
}

static int init_with(void (*edit)(abs_params_t *))
{
    abs_params_t p;
    abs_state_t s;
    abs_params_default(&p, &RIG_IO);
    edit(&p);
    int rc = abs_init(&s, &p);
    if (rc != ABS_PARAM_OK) {
        assert_int_equal(s.initialized, 0u);
    }
    return rc;
}

static void e_period(abs_params_t *p) { p->io.period_us = 499u; }
static void e_ppr(abs_params_t *p) { p->io.wheel_pulses_per_rev = 0u; }
static void e_radius(abs_params_t *p) { p->io.nose_radius_mm = 2001u; }
static void e_span(abs_params_t *p) { p->io.pressure_full_scale_kpa = 999u; }
static void e_span_ratio(abs_params_t *p) { p->io.supply_kpa = 1000u; p->io.pressure_full_scale_kpa = 4001u; }
static void e_window(abs_params_t *p) { p->window_periods = 33u; }
static void e_window_lo(abs_params_t *p) { p->window_periods = 3u; }
static void e_sensor(abs_params_t *p) { p->sensor_max_mmps = 49999u; }
static void e_spinup(abs_params_t *p) { p->spinup_ratio_q10 = 511u; }
static void e_timeout(abs_params_t *p) { p->spinup_timeout_ms = 10001u; }
static void e_lock_order(abs_params_t *p) { p->lock_exit_ratio_q10 = (uint16_t)(p->lock_enter_ratio_q10 - 1u); }
static void e_decel_order(abs_params_t *p) { p->decel_exit_mmps2 = p->decel_enter_mmps2; }
static void e_slip_order(abs_params_t *p) { p->slip_exit_q10 = p->slip_enter_q10; }
static void e_slip_hi(abs_params_t *p) { p->slip_enter_q10 = 513u; }
static void e_drop(abs_params_t *p) { p->drop_ratio_q10 = 1024u; }
static void e_rates(abs_params_t *p) { p->apply_rate_kpa_per_s = p->reapply_rate_kpa_per_s - 1u; }
static void e_hold(abs_params_t *p) { p->hold_ms = 1001u; }
/* SR-17..SR-19 parameters, one LSB outside and exactly at each bound */
static void e_stuck_lo(abs_params_t *p) { p->stuck_count_ms = 99u; }
static void e_stuck_hi(abs_params_t *p) { p->stuck_count_ms = 5001u; }
static void e_wow_dead_lo(abs_params_t *p) { p->wow_dead_ms = 49u; }
static void e_wow_dead_hi(abs_params_t *p) { p->wow_dead_ms = 3001u; }
static void e_press_kpa_lo(abs_params_t *p) { p->press_fault_kpa = 199u; }
static void e_press_kpa_hi(abs_params_t *p) { p->press_fault_kpa = 10001u; }
static void e_press_ms_lo(abs_params_t *p) { p->press_fault_ms = 49u; }
static void e_press_ms_hi(abs_params_t *p) { p->press_fault_ms = 5001u; }
static void e_fmea_edges_lo(abs_params_t *p)
{
    p->stuck_count_ms = 100u;
    p->wow_dead_ms = 50u;
    p->press_fault_kpa = 200u;
    p->press_fault_ms = 50u;
}
static void e_fmea_edges_hi(abs_params_t *p)
{
    p->stuck_count_ms = 5000u;
    p->wow_dead_ms = 3000u;
    p->press_fault_kpa = 10000u;
    p->press_fault_ms = 5000u;
}
/* SR-04 and SR-15 discriminator parameters, one LSB outside and at each bound */
static void e_spinup_accel_lo(abs_params_t *p) { p->spinup_accel_mmps2 = 999u; }
static void e_spinup_accel_hi(abs_params_t *p) { p->spinup_accel_mmps2 = 200001u; }
static void e_dropout_lo(abs_params_t *p) { p->wheel_dropout_mmps2 = 499999u; }
static void e_dropout_hi(abs_params_t *p) { p->wheel_dropout_mmps2 = 5000001u; }
static void e_discr_edges_lo(abs_params_t *p)
{
    p->spinup_accel_mmps2 = 1000u;
    p->wheel_dropout_mmps2 = 500000u;
}
static void e_discr_edges_hi(abs_params_t *p)
{
    p->spinup_accel_mmps2 = 200000u;
    p->wheel_dropout_mmps2 = 5000000u;
}
/* SR-20 count-jump monitor parameters, one LSB outside and at each bound */
static void e_wheel_jerk_lo(abs_params_t *p) { p->wheel_jerk_mmps3 = 999999u; }
static void e_wheel_jerk_hi(abs_params_t *p) { p->wheel_jerk_mmps3 = 1000000001u; }
static void e_nose_jerk_lo(abs_params_t *p) { p->nose_jerk_mmps3 = 999999u; }
static void e_nose_jerk_hi(abs_params_t *p) { p->nose_jerk_mmps3 = 1000000001u; }
static void e_charge_lo(abs_params_t *p) { p->jerk_charge = 0u; }
static void e_charge_hi(abs_params_t *p) { p->jerk_charge = 65u; }
static void e_jumps_lo(abs_params_t *p) { p->jerk_fault_jumps = 1u; }
static void e_jumps_hi(abs_params_t *p) { p->jerk_fault_jumps = 101u; }
static void e_jerk_edges_lo(abs_params_t *p)
{
    p->wheel_jerk_mmps3 = 1000000u;
    p->nose_jerk_mmps3 = 1000000u;
    p->jerk_charge = 1u;
    p->jerk_fault_jumps = 2u;
}
static void e_jerk_edges_hi(abs_params_t *p)
{
    p->wheel_jerk_mmps3 = 1000000000u;
    p->nose_jerk_mmps3 = 1000000000u;
    p->jerk_charge = 64u;
    p->jerk_fault_jumps = 100u;
}
/* SR-21 pedal-monitor parameters, one LSB outside and at each bound */
static void e_pedal_tol_lo(abs_params_t *p) { p->pedal_disagree_q10 = 19u; }
static void e_pedal_tol_hi(abs_params_t *p) { p->pedal_disagree_q10 = 513u; }
static void e_pedal_ms_lo(abs_params_t *p) { p->pedal_disagree_ms = 19u; }
static void e_pedal_ms_hi(abs_params_t *p) { p->pedal_disagree_ms = 2001u; }
static void e_pedal_edges_lo(abs_params_t *p)
{
    p->pedal_disagree_q10 = 20u;
    p->pedal_disagree_ms = 20u;
    p->io.period_us = 10000u; /* 2 periods at the longest period */
    p->window_periods = 4u;
}
static void e_pedal_edges_hi(abs_params_t *p)
{
    p->pedal_disagree_q10 = 512u;
    p->pedal_disagree_ms = 2000u;
}
static void e_scaling(abs_params_t *p) { p->io.wheel_pulses_per_rev = 4096u; p->io.wheel_radius_mm = 100u; p->io.period_us = 10000u; p->sensor_max_mmps = 250000u; }
/* the nose scale alone beyond 24 bits (one tooth, large wheel, short window) */
static void e_scaling_nose(abs_params_t *p)
{
    p->io.nose_pulses_per_rev = 1u;
    p->io.nose_radius_mm = 2000u;
    p->io.period_us = 500u;
    p->window_periods = 4u;
}
static void e_nose_dead_lo(abs_params_t *p) { p->nose_dead_ms = 999u; }
static void e_nose_dead_hi(abs_params_t *p) { p->nose_dead_ms = 10001u; }
static void e_fault_ramp_lo(abs_params_t *p) { p->ref_fault_decel_mmps2 = 999u; }
static void e_fault_ramp_order(abs_params_t *p) { p->ref_fault_decel_mmps2 = p->ref_decel_limit_mmps2 + 1u; }
static void e_nose_edges_ok(abs_params_t *p) { p->nose_dead_ms = 1000u; p->ref_fault_decel_mmps2 = p->ref_decel_limit_mmps2; }
static void e_nose_edges_ok2(abs_params_t *p) { p->nose_dead_ms = 10000u; p->ref_fault_decel_mmps2 = 1000u; }
static void e_nose_drop_lo(abs_params_t *p) { p->nose_drop_ms = 39u; }
static void e_nose_drop_hi(abs_params_t *p) { p->nose_drop_ms = 1001u; }
static void e_nose_drop_edges_lo(abs_params_t *p) { p->nose_drop_ms = 40u; }
static void e_nose_drop_edges_hi(abs_params_t *p) { p->nose_drop_ms = 1000u; }
/* one per remaining range condition of check_io / check_thresholds, so that
 * each condition alone refuses (MC/DC without relying on the fuzz corpus) */
static void e_period_hi(abs_params_t *p) { p->io.period_us = 10001u; }
static void e_wppr_hi(abs_params_t *p) { p->io.wheel_pulses_per_rev = 4097u; }
static void e_nppr(abs_params_t *p) { p->io.nose_pulses_per_rev = 0u; }
static void e_wradius(abs_params_t *p) { p->io.wheel_radius_mm = 99u; }
static void e_supply(abs_params_t *p) { p->io.supply_kpa = 999u; }
/* the supply alone below its range: the span fits 4 x supply */
static void e_supply_alone(abs_params_t *p) { p->io.supply_kpa = 900u; p->io.pressure_full_scale_kpa = 3000u; }
static void e_ref_decel(abs_params_t *p) { p->ref_decel_limit_mmps2 = 30001u; }
static void e_low_speed(abs_params_t *p) { p->low_speed_mmps = 30001u; }
static void e_spinup_speed(abs_params_t *p) { p->spinup_speed_mmps = 999u; }
static void e_lock_min(abs_params_t *p) { p->lock_min_speed_mmps = 60001u; }
static void e_lock_enter(abs_params_t *p) { p->lock_enter_ratio_q10 = 101u; }
static void e_decel_enter(abs_params_t *p) { p->decel_enter_mmps2 = 1999u; p->decel_exit_mmps2 = 0u; }
static void e_reapply_ratio(abs_params_t *p) { p->reapply_ratio_q10 = 1025u; }
static void e_drop_rate(abs_params_t *p) { p->drop_rate_kpa_per_s = 999u; }
static void e_release_rate(abs_params_t *p) { p->release_rate_kpa_per_s = 1000001u; }
static void e_reapply_rate(abs_params_t *p) { p->reapply_rate_kpa_per_s = 99u; }
/* SR-15 parameters and the lock-gap relation (SR-11) */
static void e_wheel_dead_lo(abs_params_t *p) { p->wheel_dead_ms = 499u; }
static void e_wheel_dead_hi(abs_params_t *p) { p->wheel_dead_ms = 10001u; }
static void e_over_lo(abs_params_t *p) { p->wheel_over_ratio_q10 = 1099u; }
static void e_over_hi(abs_params_t *p) { p->wheel_over_ratio_q10 = 2049u; }
static void e_lock_gap(abs_params_t *p) { p->lock_min_speed_mmps = p->low_speed_mmps + 1u; }
static void e_wheel_edges_ok(abs_params_t *p) { p->wheel_dead_ms = 500u; p->wheel_over_ratio_q10 = 2048u; p->lock_min_speed_mmps = p->low_speed_mmps; }
static void e_wheel_edges_ok2(abs_params_t *p) { p->wheel_dead_ms = 10000u; p->wheel_over_ratio_q10 = 1100u; p->low_speed_mmps = 30000u; }
/* SR-11 quantization: each relation of abs_quant_vals broken alone */
static void e_quant_decel(abs_params_t *p) { p->io.period_us = 1000u; } /* 2 x 13.4 m/s2 >= 25 m/s2 band */
static void e_quant_decel_ok(abs_params_t *p) { p->io.period_us = 1500u; } /* 4 x 6.0 m/s2 <= 40 m/s2 */
static void e_quant_decel4(abs_params_t *p) { p->io.period_us = 1100u; } /* 4 x 11.1 > 40, 2 x 11.1 < 25 */
static void e_quant_band(abs_params_t *p) { p->decel_exit_mmps2 = 35000u; } /* 2 x 3.4 >= 5 m/s2 band */
static void e_quant_window(abs_params_t *p) { p->io.period_us = 5001u; } /* 8 x 5.001 ms > 40 ms */
static void e_quant_window_ok(abs_params_t *p) { p->io.period_us = 10000u; p->window_periods = 4u; }
static void e_quant_wheel(abs_params_t *p) { p->io.wheel_pulses_per_rev = 512u; p->decel_enter_mmps2 = 200000u; p->decel_exit_mmps2 = 0u; }
static void e_quant_nose(abs_params_t *p) { p->io.nose_pulses_per_rev = 256u; }
static void e_quant_spinup(abs_params_t *p)
{
    p->io.wheel_pulses_per_rev = 800u; /* 275 mm/s per count > spinup / 4 */
    p->decel_enter_mmps2 = 200000u;
    p->decel_exit_mmps2 = 0u;
    p->lock_enter_ratio_q10 = 922u;
    p->lock_exit_ratio_q10 = 1024u;
    p->spinup_speed_mmps = 1000u;
}
static void e_quant_spinup_ok(abs_params_t *p) { e_quant_spinup(p); p->spinup_speed_mmps = 1100u; }
static void e_edge_ok(abs_params_t *p) { p->window_periods = 32u; p->io.period_us = 1250u; /* 40 ms window */ p->slip_exit_q10 = (uint16_t)(p->slip_enter_q10 - 1u); }

static void test_SR_11_invalid_parameters_refused(void **state)
{
    (void)state;
    assert_int_equal(init_with(e_period), ABS_PARAM_IO);
    assert_int_equal(init_with(e_ppr), ABS_PARAM_IO);
    assert_int_equal(init_with(e_radius), ABS_PARAM_IO);
    assert_int_equal(init_with(e_span), ABS_PARAM_IO);
    assert_int_equal(init_with(e_span_ratio), ABS_PARAM_IO);
    assert_int_equal(init_with(e_window), ABS_PARAM_WINDOW);
    assert_int_equal(init_with(e_window_lo), ABS_PARAM_WINDOW);
    assert_int_equal(init_with(e_sensor), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_spinup), ABS_PARAM_SPINUP);
    assert_int_equal(init_with(e_timeout), ABS_PARAM_SPINUP);
    assert_int_equal(init_with(e_lock_order), ABS_PARAM_LOCK);
    assert_int_equal(init_with(e_decel_order), ABS_PARAM_DECEL);
    assert_int_equal(init_with(e_slip_order), ABS_PARAM_SLIP);
    assert_int_equal(init_with(e_slip_hi), ABS_PARAM_SLIP);
    assert_int_equal(init_with(e_drop), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_rates), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_hold), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_scaling), ABS_PARAM_SCALING);
    assert_int_equal(init_with(e_scaling_nose), ABS_PARAM_SCALING);
    assert_int_equal(init_with(e_edge_ok), ABS_PARAM_OK);
    assert_int_equal(init_with(e_period_hi), ABS_PARAM_IO);
    assert_int_equal(init_with(e_wppr_hi), ABS_PARAM_IO);
    assert_int_equal(init_with(e_nppr), ABS_PARAM_IO);
    assert_int_equal(init_with(e_wradius), ABS_PARAM_IO);
    assert_int_equal(init_with(e_supply), ABS_PARAM_IO);
    assert_int_equal(init_with(e_supply_alone), ABS_PARAM_IO);
    assert_int_equal(init_with(e_ref_decel), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_low_speed), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_spinup_speed), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_lock_min), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_lock_enter), ABS_PARAM_LOCK);
    assert_int_equal(init_with(e_decel_enter), ABS_PARAM_DECEL);
    assert_int_equal(init_with(e_reapply_ratio), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_drop_rate), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_release_rate), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_reapply_rate), ABS_PARAM_PRESSURE);
    /* SR-14 parameters, one LSB outside and exactly at each bound */
    assert_int_equal(init_with(e_nose_dead_lo), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_nose_dead_hi), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_fault_ramp_lo), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_fault_ramp_order), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_nose_edges_ok), ABS_PARAM_OK);
    assert_int_equal(init_with(e_nose_edges_ok2), ABS_PARAM_OK);
    assert_int_equal(init_with(e_nose_drop_lo), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_nose_drop_hi), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_nose_drop_edges_lo), ABS_PARAM_OK);
    assert_int_equal(init_with(e_nose_drop_edges_hi), ABS_PARAM_OK);
    assert_int_equal(init_with(e_wheel_dead_lo), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_wheel_dead_hi), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_over_lo), ABS_PARAM_LOCK);
    assert_int_equal(init_with(e_over_hi), ABS_PARAM_LOCK);
    assert_int_equal(init_with(e_wheel_edges_ok), ABS_PARAM_OK);
    assert_int_equal(init_with(e_wheel_edges_ok2), ABS_PARAM_OK);
    assert_int_equal(init_with(e_stuck_lo), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_stuck_hi), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_wow_dead_lo), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_wow_dead_hi), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_press_kpa_lo), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_press_kpa_hi), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_press_ms_lo), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_press_ms_hi), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_fmea_edges_lo), ABS_PARAM_OK);
    assert_int_equal(init_with(e_fmea_edges_hi), ABS_PARAM_OK);
    assert_int_equal(init_with(e_spinup_accel_lo), ABS_PARAM_SPINUP);
    assert_int_equal(init_with(e_spinup_accel_hi), ABS_PARAM_SPINUP);
    assert_int_equal(init_with(e_dropout_lo), ABS_PARAM_LOCK);
    assert_int_equal(init_with(e_dropout_hi), ABS_PARAM_LOCK);
    assert_int_equal(init_with(e_discr_edges_lo), ABS_PARAM_OK);
    assert_int_equal(init_with(e_discr_edges_hi), ABS_PARAM_OK);
    assert_int_equal(init_with(e_wheel_jerk_lo), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_wheel_jerk_hi), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_nose_jerk_lo), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_nose_jerk_hi), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_charge_lo), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_charge_hi), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_jumps_lo), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_jumps_hi), ABS_PARAM_SPEED);
    assert_int_equal(init_with(e_jerk_edges_lo), ABS_PARAM_OK);
    assert_int_equal(init_with(e_jerk_edges_hi), ABS_PARAM_OK);
    assert_int_equal(init_with(e_pedal_tol_lo), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_pedal_tol_hi), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_pedal_ms_lo), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_pedal_ms_hi), ABS_PARAM_PRESSURE);
    assert_int_equal(init_with(e_pedal_edges_lo), ABS_PARAM_OK);
    assert_int_equal(init_with(e_pedal_edges_hi), ABS_PARAM_OK);
}

/* A drop rate beyond full scale in one period saturates at 4095 counts
 * (the longest accepted period, the fastest documented rate). */
static void test_rate_saturates_at_full_scale_per_period(void **state)
{
    (void)state;
    abs_params_t p;
    abs_state_t s;
    abs_params_default(&p, &RIG_IO);
    p.io.period_us = 5000u;
    p.drop_rate_kpa_per_s = 10000000u;
    assert_int_equal(abs_init(&s, &p), ABS_PARAM_OK);
    assert_int_equal(s.drop_q8, ABS_CMD_Q8_MAX);
    assert_true(s.release_q8 < ABS_CMD_Q8_MAX);
    /* and one below a Q8 count per period is raised to one (a set the
     * quantization check then refuses, with its constants derived) */
    abs_params_default(&p, &RIG_IO);
    p.io.period_us = 600u;
    p.io.supply_kpa = 65535u;
    p.release_rate_kpa_per_s = 100u;
    assert_int_equal(abs_init(&s, &p), ABS_PARAM_QUANT);
    assert_int_equal(s.release_q8, 1u);
}

/* SR-11: "no lock gap": lock detection starts at or below the speed at
 * which modulation starts, so no reference speed modulates without it. */
static void test_SR_11_lock_gap_refused(void **state)
{
    (void)state;
    assert_int_equal(init_with(e_lock_gap), ABS_PARAM_SPEED);
    abs_params_t p;
    abs_params_default(&p, &RIG_IO);
    assert_true(p.lock_min_speed_mmps <= p.low_speed_mmps);
}

/* SR-11: parameter sets whose quantization makes a detector meaningless are
 * refused, each relation on its own, and accepted one step inside it. */
static void test_SR_11_coarse_quantization_refused(void **state)
{
    (void)state;
    assert_int_equal(init_with(e_quant_decel), ABS_PARAM_QUANT);
    assert_int_equal(init_with(e_quant_decel_ok), ABS_PARAM_OK);
    assert_int_equal(init_with(e_quant_decel4), ABS_PARAM_QUANT);
    assert_int_equal(init_with(e_quant_band), ABS_PARAM_QUANT);
    assert_int_equal(init_with(e_quant_window), ABS_PARAM_QUANT);
    assert_int_equal(init_with(e_quant_window_ok), ABS_PARAM_OK);
    assert_int_equal(init_with(e_quant_wheel), ABS_PARAM_QUANT);
    assert_int_equal(init_with(e_quant_nose), ABS_PARAM_QUANT);
    assert_int_equal(init_with(e_quant_spinup), ABS_PARAM_QUANT);
    assert_int_equal(init_with(e_quant_spinup_ok), ABS_PARAM_OK);
    /* the accepted set satisfies every relation (abs_quant_vals) */
    rig_t r;
    rig_init(&r);
    assert_true(4u * r.s.wheel_decel_k <= r.p.decel_enter_mmps2);
    assert_true(2u * r.s.wheel_decel_k < r.p.decel_enter_mmps2 - r.p.decel_exit_mmps2);
    assert_true(16u * r.s.wheel_scale_q8 <= (uint32_t)r.p.lock_enter_ratio_q10 * r.p.lock_min_speed_mmps);
    assert_true(16u * r.s.nose_scale_q8 <= (uint32_t)r.p.lock_enter_ratio_q10 * r.p.lock_min_speed_mmps);
    assert_non_null(strstr(abs_param_error_text(ABS_PARAM_QUANT), "decel_enter - decel_exit"));
}

/* ---------- prohibitions ---------- */

static void test_SR_03_airborne_full_release(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    for (int i = 0; i < 500; i++) {
        const abs_output_t *o = rig_step(&r, 70.0, 0.0, 1023u, 0u, 1u);
        assert_int_equal(o->situation, ABS_SIT_AIRBORNE);
        assert_int_equal(o->valve_dac, 0u);
    }
    /* also after braking on ground, a bounce releases at once */
    rig_rollout(&r, 60.0);
    const abs_output_t *o = rig_step(&r, 58.0, 60.0, 1023u, 0u, 1u);
    assert_int_equal(o->situation, ABS_SIT_AIRBORNE);
    assert_int_equal(o->valve_dac, 0u);
}

static void test_SR_04_no_spinup_release_until_timeout(void **state)
{
    (void)state;
    rig_t r;
    memset(&r, 0, sizeof r);
    abs_params_default(&r.p, &RIG_IO);
    /* a timeout shorter than the wheel-sensor monitor's (SR-15), which would
     * otherwise declare a wheel that never turns a failed sensor first */
    r.p.spinup_timeout_ms = 1000u;
    assert_int_equal(abs_init(&r.s, &r.p), ABS_PARAM_OK);
    /* touchdown: weight on wheels, wheels not turning, nose turning */
    const uint32_t timeout = (uint32_t)r.p.spinup_timeout_ms * 1000u / RIG_IO.period_us;
    for (uint32_t i = 1; i < timeout; i++) {
        const abs_output_t *o = rig_step(&r, 0.0, 70.0, 1023u, 1u, 1u);
        assert_int_equal(o->situation, ABS_SIT_NO_SPINUP);
        assert_int_equal(o->valve_dac, 0u);
    }
    /* the window elapses: spin-up assumed; a still-stopped wheel is then locked */
    const abs_output_t *o = rig_step(&r, 0.0, 70.0, 1023u, 1u, 1u);
    assert_int_equal(o->situation, ABS_SIT_LOCKED);
    assert_int_equal(o->valve_dac, 0u);
}

static void test_spinup_by_wheel_speed(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    int spun = -1;
    for (int i = 0; i < 100; i++) {
        const abs_output_t *o = rig_step(&r, 69.0, 0.0, 1023u, 1u, 1u); /* nose not down yet */
        if (o->situation != ABS_SIT_NO_SPINUP && spun < 0) {
            spun = i;
        }
    }
    assert_true(spun > 0 && spun < 20); /* within the estimation window, not the 3 s timeout */
    assert_int_equal(r.s.spun_up, 1u);
    /* de-rotation: nose wheel still at 0, the reference holds on the wheel and ramp */
    assert_true(r.s.ref_mmps >= r.s.wheel_mmps);
    assert_int_not_equal(r.out.situation, ABS_SIT_LOCKED);
}

/* A long taxi: the periods-since-touchdown counter saturates instead of
 * wrapping (a wrap would re-arm the spin-up timeout logic). */
static void test_since_wow_saturates_on_long_ground_roll(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    for (uint32_t i = 0; i < 65600u; i++) {
        rig_step(&r, 5.0, 5.0, ABS_PEDAL_ZERO_ADC, 1u, 1u);
    }
    assert_int_equal(r.s.since_wow, UINT16_MAX);
    assert_int_equal(r.s.spun_up, 1u);
    rig_step(&r, 5.0, 5.0, ABS_PEDAL_ZERO_ADC, 1u, 1u);
    assert_int_equal(r.s.since_wow, UINT16_MAX);
    /* lift-off clears it */
    rig_step(&r, 5.0, 5.0, ABS_PEDAL_ZERO_ADC, 0u, 1u);
    assert_int_equal(r.s.since_wow, 0u);
    assert_int_equal(r.s.spun_up, 0u);
}

static void test_SR_05_locked_wheel_released_within_one_period(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 50.0);
    int released = 0;
    for (int i = 0; i < 60 && !released; i++) {
        const abs_output_t *o = rig_step(&r, 5.0, 50.0, 1023u, 1u, 1u); /* wheel at 0.1 of ref */
        if (r.s.lock_flag) {
            /* the period the lock is detected: full release, situation 3E */
            assert_int_equal(o->situation, ABS_SIT_LOCKED);
            assert_int_equal(o->valve_dac, 0u);
            released = 1;
        }
    }
    assert_true(released);
    /* recovery above the exit ratio clears 3E */
    for (int i = 0; i < 40; i++) {
        rig_step(&r, 47.0, 50.0, 1023u, 1u, 1u);
    }
    assert_int_equal(r.s.lock_flag, 0u);
    assert_int_not_equal(r.out.situation, ABS_SIT_LOCKED);
}

/* ---------- skid cycle: 10E -> 4E -> 6E -> 7E -> 8E -> 9E -> 10E ---------- */

static void test_skid_cycle_transitions(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    int seen[11] = {0};
    int order[16];
    int n = 0;
    uint8_t last = r.out.situation;
    double w = 58.2;
    /* wheel decelerates hard (skid onset), stays slipping, then recovers */
    for (int i = 0; i < 600; i++) {
        if (i < 25) {
            w -= 0.6; /* 300 m/s2 at the tyre surface */
        } else if (i < 60) {
            /* hold the skid */
        } else if (w < 58.2) {
            w += 0.3;
        }
        const abs_output_t *o = rig_step(&r, w, 60.0, 1023u, 1u, 1u);
        seen[o->situation]++;
        if (o->situation != last && n < 16) {
            order[n++] = o->situation;
            last = o->situation;
        }
    }
    assert_true(n >= 5);
    assert_int_equal(order[0], ABS_SIT_DECEL);
    assert_true(seen[ABS_SIT_DROP] > 0);
    assert_true(seen[ABS_SIT_SLOW_DOWN] > 0);
    assert_true(seen[ABS_SIT_FINISH] > 0);
    assert_true(seen[ABS_SIT_SLOW_UP] > 0);
    assert_int_equal(r.out.situation, ABS_SIT_INCREASE);
    assert_int_equal(r.out.valve_dac, 4095u);
}

static void test_skid_onset_by_slip_is_5E(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    /* slow slip growth: deceleration stays below the 4E band */
    double w = 58.2;
    int first = 0;
    for (int i = 0; i < 2000 && !first; i++) {
        w -= 0.01; /* 5 m/s2 */
        const abs_output_t *o = rig_step(&r, w, 60.0, 1023u, 1u, 1u);
        if (o->situation != ABS_SIT_INCREASE) {
            first = o->situation;
        }
    }
    assert_int_equal(first, ABS_SIT_SLIP);
    assert_int_equal(r.s.decel_flag, 0u);
    assert_int_equal(r.s.slip_flag, 1u);
}

/* SR-06: while a skid flag is set the command falls every period until 0. */
static void test_SR_06_skid_gives_lower_command_each_period(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    double w = 58.2;
    int skid_periods = 0;
    for (int i = 0; i < 4000; i++) {
        if (w > 40.0) {
            w -= 0.6;
        }
        uint16_t before = r.out.valve_dac;
        const abs_output_t *o = rig_step(&r, w, 60.0, 1023u, 1u, 1u);
        if (r.s.decel_flag || r.s.slip_flag) {
            skid_periods++;
            if (before > 0u) {
                assert_true(o->valve_dac < before);
            } else {
                assert_int_equal(o->valve_dac, 0u);
            }
        }
    }
    assert_true(skid_periods > 100);
    assert_int_equal(r.out.valve_dac, 0u); /* persistent skid: released to the floor */
}

/* SR-07: deceleration exactly one LSB either side of enter / exit, in the step. */
static void test_SR_07_decel_flag_changes_only_at_outer_thresholds(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    /* drive the wheel with a varying deceleration; check every flag change */
    double w = 58.2;
    int sets = 0, clears = 0;
    for (int i = 0; i < 2000; i++) {
        double a = (i / 40) % 2 == 0 ? 0.12 : -0.12; /* +-60 m/s2 */
        if (w - a > 20.0 && w - a < 59.5) {
            w -= a;
        }
        uint8_t before = r.s.decel_flag;
        rig_step(&r, w, 60.0, 1023u, 1u, 1u);
        if (!before && r.s.decel_flag) {
            assert_true(r.s.decel_mmps2 >= (int32_t)r.p.decel_enter_mmps2);
            sets++;
        }
        if (before && !r.s.decel_flag) {
            assert_true(r.s.decel_mmps2 < (int32_t)r.p.decel_exit_mmps2 || !r.s.modulating);
            clears++;
        }
    }
    assert_true(sets > 3 && clears > 3);
}

/* SR-08: after the skid clears, demand is reached again within
 * hold + ceil(full scale / 9E rate) + 1 periods (the 10E rate is faster). */
static void test_SR_08_recovery_to_demand_within_bound(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    double w = 58.2;
    for (int i = 0; i < 60; i++) {
        w -= 0.4;
        rig_step(&r, w, 60.0, 1023u, 1u, 1u);
    }
    /* recover the wheel at once to low slip and keep it there */
    int cleared_at = -1, reached_at = -1;
    for (int i = 0; i < 20000 && reached_at < 0; i++) {
        rig_step(&r, 58.8, 60.0, 1023u, 1u, 1u);
        if (cleared_at < 0 && !r.s.decel_flag && !r.s.slip_flag) {
            cleared_at = i;
        }
        if (cleared_at >= 0 && r.out.valve_dac == 4095u) {
            reached_at = i;
        }
    }
    assert_true(cleared_at >= 0 && reached_at >= 0);
    const uint32_t bound = r.s.hold_periods + (ABS_CMD_Q8_MAX + r.s.reapply_q8 - 1u) / r.s.reapply_q8 + 1u;
    assert_true((uint32_t)(reached_at - cleared_at) <= bound);
}

/* ---------- pedal, low speed, pass-through ---------- */

static void test_SR_01_no_pedal_no_braking(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    for (int i = 0; i < 3000; i++) {
        double v = 70.0 - 0.01 * i;
        const abs_output_t *o = rig_step(&r, v * ((i / 100) % 3 == 0 ? 0.5 : 0.98), v, ABS_PEDAL_ZERO_ADC,
                                         (uint8_t)(i > 50), (uint8_t)((i / 700) % 2 == 0));
        assert_int_equal(o->valve_dac, 0u);
    }
}

/* SR-02, SR-21: pseudo-random frames (including out-of-range counts and
 * disagreeing pedal channels): never above the demand of a usable channel,
 * nothing when neither is usable. */
static void test_SR_02_never_above_demand_random_frames(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    uint32_t x = 12345u;
    for (int i = 0; i < 50000; i++) {
        abs_frame_t f;
        x = x * 1103515245u + 12345u;
        f.wheel_pulses = (uint16_t)((x >> 8) % 400u);
        x = x * 1103515245u + 12345u;
        f.nose_pulses = (uint16_t)((x >> 8) % 700u);
        x = x * 1103515245u + 12345u;
        f.pedal_adc = (uint16_t)((x >> 8) % 1100u);
        x = x * 1103515245u + 12345u;
        f.pedal_b_adc = (x >> 28) == 0u ? (uint16_t)((x >> 8) % 1100u) : f.pedal_adc;
        x = x * 1103515245u + 12345u;
        f.brake_pressure_adc = (uint16_t)((x >> 8) % 1100u);
        f.weight_on_wheels = (uint8_t)((x >> 20) % 5u == 0u ? 0u : ((x >> 22) % 17u == 0u ? 2u : 1u));
        f.abs_switch = (uint8_t)((x >> 24) % 13u == 0u ? 0u : 1u);
        const int a_ok = r.s.pedal_a_dead == 0u && f.pedal_adc >= ABS_PEDAL_OPEN_ADC &&
                         f.pedal_adc <= ABS_ADC_MAX;
        const int b_ok = r.s.pedal_b_dead == 0u && f.pedal_b_adc >= ABS_PEDAL_OPEN_ADC &&
                         f.pedal_b_adc <= ABS_ADC_MAX;
        abs_step(&r.s, &r.p, &f, &r.out);
        if (a_ok) {
            assert_true(r.out.valve_dac <= abs_pedal_to_dac(f.pedal_adc));
        }
        if (b_ok) {
            assert_true(r.out.valve_dac <= abs_pedal_to_dac(f.pedal_b_adc));
        }
        if (!a_ok && !b_ok) {
            assert_int_equal(r.out.valve_dac, 0u);
        }
        assert_true(r.out.valve_dac <= ABS_DAC_MAX);
        assert_true(r.out.situation >= 1u && r.out.situation <= 10u); /* SR-09 */
    }
}

static void test_SR_02_partial_pedal_limits_command(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    for (int i = 0; i < 400; i++) {
        rig_step(&r, 58.0, 60.0, 400u, 1u, 1u);
    }
    assert_int_equal(r.out.valve_dac, abs_pedal_to_dac(400u));
    /* pedal released: the command follows at once */
    rig_step(&r, 58.0, 60.0, 300u, 1u, 1u);
    assert_int_equal(r.out.valve_dac, abs_pedal_to_dac(300u));
}

static void test_SR_13_low_speed_pass_through(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 20.0);
    /* below low_speed: pedal passes through even with a stopped wheel */
    for (int i = 0; i < 2000; i++) {
        rig_step(&r, 0.5, 4.0, 700u, 1u, 1u);
    }
    assert_int_equal(r.out.situation, ABS_SIT_INCREASE);
    assert_int_equal(r.out.valve_dac, abs_pedal_to_dac(700u));
    assert_int_equal(r.out.antiskid_inop, 0u);
}

static void test_SR_13_disarmed_pass_through(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    const abs_output_t *o = NULL;
    for (int i = 0; i < 100; i++) {
        o = rig_step(&r, 10.0, 60.0, 1023u, 1u, 0u); /* deep skid, antiskid off */
        assert_int_equal(o->valve_dac, 4095u);
        assert_int_equal(o->antiskid_inop, 1u);
        assert_int_equal(o->situation, ABS_SIT_INCREASE);
    }
}

/* ---------- SR-10: invalid sensor data ---------- */

static void test_SR_10_wheel_count_out_of_range(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    abs_frame_t f = {500u, 1023u, (uint16_t)(r.s.wheel_max_pulses + 1u), 115u, 1u, 1u, 1023u};
    abs_step(&r.s, &r.p, &f, &r.out);
    assert_true(r.out.faults & ABS_FAULT_WHEEL_SENSOR);
    assert_int_equal(r.out.antiskid_inop, 1u);
    assert_int_equal(r.out.situation, ABS_SIT_INCREASE); /* manual braking */
    assert_int_equal(r.out.valve_dac, 4095u);
    /* the bad count is not used: speed estimate continuous */
    assert_true(r.s.wheel_mmps > 55000 && r.s.wheel_mmps < 62000);
    /* latched (SYS-04): an in-range count again does not re-arm the unit */
    assert_int_equal(r.s.wheel_dead, 1u);
    for (int i = 0; i < 200; i++) {
        rig_step(&r, 58.0, 60.0, 1023u, 1u, 1u); /* good counts again */
        if (r.out.faults != ABS_FAULT_WHEEL_SENSOR) {
            fail_msg("period %d: faults 0x%x", i, r.out.faults);
        }
        assert_int_equal(r.out.antiskid_inop, 1u);
        assert_int_equal(r.out.valve_dac, 4095u);
    }
}

static void test_SR_10_nose_sensor_invalid_reference_fallback(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    int32_t ref0 = r.s.ref_mmps;
    abs_frame_t f = {500u, 1023u, 100u, (uint16_t)(r.s.nose_max_pulses + 1u), 1u, 1u, 1023u};
    for (int i = 0; i < 50; i++) {
        abs_step(&r.s, &r.p, &f, &r.out);
        assert_true(r.out.faults & ABS_FAULT_NOSE_SENSOR);
        assert_int_equal(r.out.antiskid_inop, 0u); /* degraded, still protecting */
    }
    /* reference falls no faster than the (fault) ramp limit, never below the wheel */
    int32_t ramp = (int32_t)r.s.ref_fault_ramp_mmps;
    assert_true(r.s.ref_fault_ramp_mmps < r.s.ref_ramp_mmps);
    assert_true(r.s.ref_mmps >= ref0 - 50 * ramp);
    assert_true(r.s.ref_mmps >= r.s.wheel_mmps);
}

/* Rolls with the nose sensor silent (in-range count 0) for `periods`. */
static void silent_nose_periods(rig_t *r, int periods, double wheel_mps)
{
    for (int i = 0; i < periods; i++) {
        rig_step(r, wheel_mps, 0.0, 1023u, 1u, 1u);
    }
}

/* SR-15: a wheel sensor that reads locked for wheel_dead_periods with the
 * unit armed and the reference at speed is declared failed: latched WHEEL
 * fault, antiskid inop, manual braking (command = demand). */
static void test_SR_15_dead_wheel_sensor_declared_failed(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    const int n = (int)r.s.wheel_dead_periods;
    assert_int_equal(n, 1000); /* 2 s of 2 ms periods */
    /* the windowed speed falls below lock_enter_ratio x reference within
     * the window; from then on every period counts */
    int first = -1;
    for (int i = 0; i < (int)r.s.window && first < 0; i++) {
        rig_step(&r, 0.0, 55.0, 1023u, 1u, 1u);
        if (r.s.wheel_bad == 1u) {
            first = i;
        }
    }
    assert_true(first >= 0);
    for (int i = 1; i < n - 1; i++) {
        rig_step(&r, 0.0, 55.0, 1023u, 1u, 1u);
    }
    /* one period short: a locked wheel, released (3E), no fault yet */
    assert_int_equal(r.s.wheel_bad, (unsigned)(n - 1));
    assert_int_equal(r.s.wheel_dead, 0u);
    assert_int_equal(r.out.situation, ABS_SIT_LOCKED);
    assert_int_equal(r.out.valve_dac, 0u);
    assert_int_equal(r.out.faults, 0u);
    rig_step(&r, 0.0, 55.0, 1023u, 1u, 1u);
    assert_int_equal(r.s.wheel_bad, (unsigned)n);
    assert_int_equal(r.s.wheel_dead, 1u);
    assert_int_equal(r.out.faults, ABS_FAULT_WHEEL_SENSOR);
    assert_int_equal(r.out.antiskid_inop, 1u);
    assert_int_equal(r.out.situation, ABS_SIT_INCREASE); /* manual braking */
    assert_int_equal(r.out.valve_dac, 4095u);
    /* latched: a sensor that comes back is not trusted again */
    for (int i = 0; i < 100; i++) {
        rig_step(&r, 50.0, 50.0, 1023u, 1u, 1u);
    }
    assert_int_equal(r.s.wheel_dead, 1u);
    assert_int_equal(r.out.faults, ABS_FAULT_WHEEL_SENSOR);
    assert_int_equal(r.out.valve_dac, 4095u);
    /* and pedal demand still rules: no pedal, no brake */
    rig_step(&r, 50.0, 50.0, ABS_PEDAL_ZERO_ADC, 1u, 1u);
    assert_int_equal(r.out.valve_dac, 0u);
    /* an out-of-range count on top of the declared failure: one WHEEL bit */
    abs_frame_t f = {500u, 1023u, (uint16_t)(r.s.wheel_max_pulses + 1u), 115u, 1u, 1u, 1023u};
    abs_step(&r.s, &r.p, &f, &r.out);
    assert_int_equal(r.out.faults, ABS_FAULT_WHEEL_SENSOR);
    assert_int_equal(r.out.antiskid_inop, 1u);
    assert_int_equal(r.s.wheel_dead, 1u);
}

/* SR-15: a physical lock that the release ends (the wheel spins up again)
 * restarts the count: no declaration however often it happens. */
static void test_SR_15_recovering_lock_not_declared(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    const int n = (int)r.s.wheel_dead_periods;
    for (int k = 0; k < 3; k++) {
        for (int i = 0; i < n - 1; i++) {
            rig_step(&r, 0.0, 55.0, 1023u, 1u, 1u);
        }
        for (int i = 0; i < 40; i++) {
            rig_step(&r, 55.0, 55.0, 1023u, 1u, 1u);
        }
        assert_int_equal(r.s.wheel_bad, 0u);
        assert_int_equal(r.s.wheel_dead, 0u);
    }
    assert_int_equal(r.out.faults, 0u);
    assert_int_equal(r.out.antiskid_inop, 0u);
}

/* SR-15: a count stuck high reads faster than the nose wheel by more than
 * wheel_over_ratio: declared failed after the same time. */
static void test_SR_15_stuck_high_wheel_declared_failed(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    const int n = (int)r.s.wheel_dead_periods;
    for (int i = 0; i < n + 20; i++) {
        rig_step(&r, 60.0, 40.0, 1023u, 1u, 1u); /* 60 > 1.25 x 40 */
    }
    assert_int_equal(r.s.wheel_dead, 1u);
    assert_true(r.out.faults & ABS_FAULT_WHEEL_SENSOR);
    assert_int_equal(r.out.antiskid_inop, 1u);
    /* 1.2 x the nose speed is plausible (rolling-radius spread, nose-wheel bounce) */
    rig_t q;
    rig_init(&q);
    rig_rollout(&q, 60.0);
    for (int i = 0; i < 2 * n; i++) {
        rig_step(&q, 48.0, 40.0, 1023u, 1u, 1u);
    }
    assert_int_equal(q.s.wheel_dead, 0u);
    assert_int_equal(q.s.wheel_bad, 0u);
}

/* SR-15: no count while the unit is not in charge (disarmed: the crew's
 * own braking may lock the wheel; below low speed; airborne), and none while
 * the nose wheel is not yet turning (de-rotation). */
static void test_SR_15_no_count_when_not_in_charge(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    const int n = (int)r.s.wheel_dead_periods;
    for (int i = 0; i < 2 * n; i++) {
        rig_step(&r, 0.0, 55.0, 1023u, 1u, 0u); /* disarmed */
    }
    assert_int_equal(r.s.wheel_bad, 0u);
    rig_t slow;
    rig_init(&slow);
    rig_rollout(&slow, 4.0); /* below low_speed: pass-through */
    for (int i = 0; i < 2 * n; i++) {
        rig_step(&slow, 0.0, 4.0, 1023u, 1u, 1u);
    }
    assert_int_equal(slow.s.wheel_bad, 0u);
    assert_int_equal(slow.s.wheel_dead, 0u);
    for (int i = 0; i < 2 * n; i++) {
        rig_step(&r, 0.0, 55.0, 1023u, 0u, 1u); /* airborne */
    }
    assert_int_equal(r.s.wheel_bad, 0u);
    rig_t q;
    rig_init(&q);
    for (int i = 0; i < 2 * n; i++) {
        rig_step(&q, 69.0, 0.0, 1023u, 1u, 1u); /* nose not down: not "faster than the nose" */
    }
    assert_int_equal(q.s.wheel_dead, 0u);
    assert_int_equal(r.s.wheel_dead, 0u);
    assert_int_equal(r.out.faults, 0u);
}

/* A unit reset on the ground at speed (abs_init mid-rollout, e.g. a power
 * interrupt) recovers without a lock: the empty window reads low for at
 * most one window (2E, released, not 3E), then the unit modulates again,
 * raises no fault and re-applies towards demand. */
static void test_reset_at_speed_recovers_without_lock(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    assert_int_equal(abs_init(&r.s, &r.p), ABS_PARAM_OK);
    int released = 0;
    for (int i = 0; i < 400; i++) {
        const abs_output_t *o = rig_step(&r, 58.0, 60.0, 1023u, 1u, 1u);
        assert_int_not_equal(o->situation, ABS_SIT_LOCKED);
        assert_int_equal(o->faults, 0u);
        assert_int_equal(o->antiskid_inop, 0u);
        if (o->situation == ABS_SIT_NO_SPINUP) {
            released++;
        }
    }
    /* the deceleration estimate compares two windows: until both hold counts
     * the refilling window reads as a wheel still spinning up (SR-04) */
    assert_true(released <= 2 * (int)r.s.window);
    assert_int_equal(r.s.spun_up, 1u);
    assert_int_equal(r.s.modulating, 1u);
    assert_true(r.out.valve_dac > 0u);
}

/* SR-14 before de-rotation: the nose wheel not yet down, the braked wheel
 * at speed; only nose_dead of silence declares the sensor failed. */
static void test_SR_14_silent_nose_sensor_declared_failed(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout_nose_up(&r, 60.0);
    assert_int_equal(r.s.nose_rolled, 0u);
    const int n = (int)r.s.nose_dead_periods;
    assert_int_equal(n, 2500); /* 5 s of 2 ms periods */
    const int q0 = (int)r.s.nose_quiet; /* the rollout's own silent periods */
    assert_true(q0 > 0 && q0 < n);
    silent_nose_periods(&r, n - 1 - q0, 55.0);
    assert_int_equal(r.s.nose_quiet, (unsigned)(n - 1));
    assert_int_equal(r.s.nose_dead, 0u);
    assert_false(r.out.faults & ABS_FAULT_NOSE_SENSOR); /* one period short: not yet */
    silent_nose_periods(&r, 1, 55.0);
    assert_int_equal(r.s.nose_dead, 1u);
    assert_int_equal(r.out.faults, ABS_FAULT_NOSE_SENSOR);
    assert_int_equal(r.out.antiskid_inop, 0u); /* degraded, still protecting */
    silent_nose_periods(&r, 1, 55.0); /* the count saturates at nose_dead */
    assert_int_equal(r.s.nose_quiet, (unsigned)n);
    assert_int_equal(r.out.faults, ABS_FAULT_NOSE_SENSOR);
}

static void test_SR_14_nose_pulse_restarts_the_count(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout_nose_up(&r, 60.0);
    const int n = (int)r.s.nose_dead_periods;
    silent_nose_periods(&r, n - 1 - (int)r.s.nose_quiet, 55.0);
    assert_int_equal(r.s.nose_quiet, (unsigned)(n - 1));
    abs_frame_t f = {500u, 1023u, 100u, 1u, 1u, 1u, 1023u}; /* one nose pulse */
    abs_step(&r.s, &r.p, &f, &r.out);
    assert_int_equal(r.s.nose_quiet, 0u);
    assert_int_equal(r.s.nose_rolled, 0u); /* one pulse is not a rolling wheel */
    silent_nose_periods(&r, n - 1, 55.0);
    assert_int_equal(r.s.nose_dead, 0u);
    assert_int_equal(r.out.faults, 0u);
}

static void test_SR_14_no_declaration_below_spinup_speed_or_airborne(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout_nose_up(&r, 60.0);
    const int n = (int)r.s.nose_dead_periods;
    /* before de-rotation with the wheel just below spin-up speed (15 m/s) */
    silent_nose_periods(&r, n + 10, 14.5);
    assert_int_equal(r.s.nose_quiet, 0u);
    assert_int_equal(r.s.nose_dead, 0u);
    /* a failed wheel sensor (count out of range) gives no speed to compare with */
    silent_nose_periods(&r, 10, 55.0);
    assert_int_equal(r.s.nose_quiet, 10u);
    abs_frame_t bad_wheel = {500u, 1023u, (uint16_t)(r.s.wheel_max_pulses + 1u), 0u, 1u, 1u, 1023u};
    abs_step(&r.s, &r.p, &bad_wheel, &r.out);
    assert_int_equal(r.s.nose_quiet, 0u);
    /* airborne (no weight on wheels): the nose wheel does not turn (a unit
     * without the wheel failure, which SR-10 latches) */
    rig_t q;
    rig_init(&q);
    rig_rollout(&q, 60.0);
    for (int i = 0; i < n + 10; i++) {
        rig_step(&q, 60.0, 0.0, ABS_PEDAL_ZERO_ADC, 0u, 1u);
    }
    assert_int_equal(q.s.nose_rolled, 0u);
    assert_int_equal(q.s.nose_dead, 0u);
    assert_int_equal(q.out.faults, 0u);
}

/* SR-14 after the nose wheel has rolled: "an unbraked wheel that rolls
 * cannot stop in nose_drop". A sensor that dies at 10 m/s (FM-07 at low
 * speed, where the wheel is below spin-up speed and the 5 s timer never
 * ran) is declared after nose_drop_periods of silence, not one sooner. */
static void test_SR_14_rolled_nose_silent_declared_after_drop(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 10.0);
    assert_int_equal(r.s.nose_rolled, 1u);
    const int d = (int)r.s.nose_drop_periods;
    assert_int_equal(d, 50); /* 0.1 s of 2 ms periods */
    silent_nose_periods(&r, d - 1, 9.7);
    assert_int_equal(r.s.nose_quiet, (unsigned)(d - 1));
    assert_int_equal(r.s.nose_dead, 0u);
    assert_int_equal(r.out.faults, 0u);
    silent_nose_periods(&r, 1, 9.7);
    assert_int_equal(r.s.nose_dead, 1u);
    assert_int_equal(r.out.faults, ABS_FAULT_NOSE_SENSOR);
    assert_int_equal(r.out.antiskid_inop, 0u);
    assert_true(r.s.ref_mmps >= 5000); /* declared with the reference still at speed */
}

/* SR-14: the rolled latch clears in the air (the next touchdown waits for
 * de-rotation again), and a nose wheel that slows with the aircraft to a
 * stop is no failure: its count thins out only below low_speed, where the
 * reference is below low_speed too. */
static void test_SR_14_rolled_cleared_in_air_and_stop_not_a_failure(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    assert_int_equal(r.s.nose_rolled, 1u);
    rig_step(&r, 60.0, 0.0, ABS_PEDAL_ZERO_ADC, 0u, 1u); /* a bounce: gear in the air */
    assert_int_equal(r.s.nose_rolled, 0u);
    for (int i = 0; i < 20; i++) { /* 40 ms: the window empties of nose pulses */
        rig_step(&r, 60.0, 0.0, ABS_PEDAL_ZERO_ADC, 0u, 1u);
    }
    for (int i = 0; i < 2 * (int)r.s.nose_drop_periods; i++) {
        rig_step(&r, 60.0, 0.0, 1023u, 1u, 1u); /* down again, nose wheel not yet */
    }
    assert_int_equal(r.s.nose_rolled, 0u);
    assert_int_equal(r.s.nose_dead, 0u);
    rig_t q;
    rig_init(&q);
    rig_rollout(&q, 10.0);
    for (double v = 10.0; v > 0.0; v -= 2.0 * 0.002) { /* 2 m/s^2 to a stop */
        rig_step(&q, 0.97 * v, v, 1023u, 1u, 1u);
    }
    for (int i = 0; i < 2 * (int)q.s.nose_dead_periods; i++) {
        rig_step(&q, 0.0, 0.0, 1023u, 1u, 1u); /* stopped on the brakes */
    }
    assert_int_equal(q.s.nose_rolled, 1u);
    assert_int_equal(q.s.nose_dead, 0u);
    assert_int_equal(q.out.faults, 0u);
}

/* SR-10 with SR-14: a nose count out of range declares the sensor failed
 * for the rest of the landing, as the wheel's does (a sensor that has read
 * the impossible is not trusted when it reads plausibly again). */
static void test_SR_10_nose_over_range_latched(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    abs_frame_t bad_nose = {500u, 1023u, 100u, (uint16_t)(r.s.nose_max_pulses + 1u), 1u, 1u, 1023u};
    abs_step(&r.s, &r.p, &bad_nose, &r.out);
    assert_int_equal(r.out.faults, ABS_FAULT_NOSE_SENSOR);
    assert_int_equal(r.s.nose_dead, 1u);
    for (int i = 0; i < 100; i++) {
        rig_step(&r, 55.0, 80.0, 1023u, 1u, 1u);
        assert_int_equal(r.out.faults, ABS_FAULT_NOSE_SENSOR);
    }
    assert_true(r.s.ref_mmps < 60000); /* not the 80 m/s nose reading */
    assert_int_equal(r.out.antiskid_inop, 0u);
}

static void test_SR_14_failure_latched_and_fault_ramp_used(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    silent_nose_periods(&r, (int)r.s.nose_dead_periods, 55.0);
    assert_int_equal(r.s.nose_dead, 1u);
    /* the sensor reads again: still failed, reference ignores it */
    for (int i = 0; i < 100; i++) {
        rig_step(&r, 55.0, 80.0, 1023u, 1u, 1u);
        assert_true(r.out.faults & ABS_FAULT_NOSE_SENSOR);
    }
    assert_int_equal(r.s.nose_dead, 1u);
    assert_true(r.s.ref_mmps < 60000); /* not the 80 m/s nose reading */
    /* a count out of range as well: the NOSE bit once, not twice */
    abs_frame_t bad_nose = {500u, 1023u, 100u, (uint16_t)(r.s.nose_max_pulses + 1u), 1u, 1u, 1023u};
    abs_step(&r.s, &r.p, &bad_nose, &r.out);
    assert_int_equal(r.out.faults, ABS_FAULT_NOSE_SENSOR);
    /* wheel stops: the reference falls by the fault ramp per period */
    int32_t ref0 = r.s.ref_mmps;
    abs_frame_t f = {500u, 1023u, 0u, 0u, 1u, 1u, 1023u};
    abs_step(&r.s, &r.p, &f, &r.out);
    assert_int_equal(r.s.ref_mmps, ref0 - (int32_t)r.s.ref_fault_ramp_mmps);
    assert_int_equal(r.s.ref_fault_ramp_mmps, 8u); /* 4 m/s^2 x 2 ms */
    /* until abs_init: a new landing starts with a trusted sensor */
    assert_int_equal(abs_init(&r.s, &r.p), ABS_PARAM_OK);
    assert_int_equal(r.s.nose_dead, 0u);
    assert_int_equal(r.s.nose_quiet, 0u);
}

static void test_SR_10_pressure_adc_saturated(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    abs_frame_t f = {1023u, 1023u, 100u, 110u, 1u, 1u, 1023u};
    abs_step(&r.s, &r.p, &f, &r.out);
    assert_true(r.out.faults & ABS_FAULT_PRESSURE_SENSOR);
    assert_false(r.out.faults & ~ABS_FAULT_PRESSURE_SENSOR & ABS_FAULT_ALL & ~ABS_FAULT_PRESSURE_SENSOR);
}

/* SR-10: the discretes (the pedal channels' range is SR-21's,
 * test_abs_pedal.c) */
static void test_SR_10_discretes_out_of_range(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_rollout(&r, 60.0);
    /* invalid WOW keeps the last valid value (on ground) */
    abs_frame_t g = {500u, 1023u, 100u, 110u, 7u, 1u, 1023u};
    abs_step(&r.s, &r.p, &g, &r.out);
    assert_true(r.out.faults & ABS_FAULT_INPUT_RANGE);
    assert_int_not_equal(r.out.situation, ABS_SIT_AIRBORNE);
    /* invalid switch: disarmed */
    abs_frame_t h = {500u, 1023u, 100u, 110u, 1u, 9u, 1023u};
    abs_step(&r.s, &r.p, &h, &r.out);
    assert_true(r.out.faults & ABS_FAULT_INPUT_RANGE);
    assert_int_equal(r.out.antiskid_inop, 1u);
    /* all valid: no fault bits */
    abs_frame_t k = {500u, 1023u, 100u, 110u, 1u, 1u, 1023u};
    abs_step(&r.s, &r.p, &k, &r.out);
    assert_int_equal(r.out.faults, 0u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_SR_11_defaults_accepted),
        cmocka_unit_test(test_SR_11_invalid_parameters_refused),
        cmocka_unit_test(test_SR_11_lock_gap_refused),
        cmocka_unit_test(test_rate_saturates_at_full_scale_per_period),
        cmocka_unit_test(test_SR_11_coarse_quantization_refused),
        cmocka_unit_test(test_SR_15_dead_wheel_sensor_declared_failed),
        cmocka_unit_test(test_SR_15_recovering_lock_not_declared),
        cmocka_unit_test(test_SR_15_stuck_high_wheel_declared_failed),
        cmocka_unit_test(test_SR_15_no_count_when_not_in_charge),
        cmocka_unit_test(test_reset_at_speed_recovers_without_lock),
        cmocka_unit_test(test_SR_03_airborne_full_release),
        cmocka_unit_test(test_since_wow_saturates_on_long_ground_roll),
        cmocka_unit_test(test_SR_04_no_spinup_release_until_timeout),
        cmocka_unit_test(test_spinup_by_wheel_speed),
        cmocka_unit_test(test_SR_05_locked_wheel_released_within_one_period),
        cmocka_unit_test(test_skid_cycle_transitions),
        cmocka_unit_test(test_skid_onset_by_slip_is_5E),
        cmocka_unit_test(test_SR_06_skid_gives_lower_command_each_period),
        cmocka_unit_test(test_SR_07_decel_flag_changes_only_at_outer_thresholds),
        cmocka_unit_test(test_SR_08_recovery_to_demand_within_bound),
        cmocka_unit_test(test_SR_01_no_pedal_no_braking),
        cmocka_unit_test(test_SR_02_never_above_demand_random_frames),
        cmocka_unit_test(test_SR_02_partial_pedal_limits_command),
        cmocka_unit_test(test_SR_13_low_speed_pass_through),
        cmocka_unit_test(test_SR_13_disarmed_pass_through),
        cmocka_unit_test(test_SR_10_wheel_count_out_of_range),
        cmocka_unit_test(test_SR_10_nose_sensor_invalid_reference_fallback),
        cmocka_unit_test(test_SR_10_pressure_adc_saturated),
        cmocka_unit_test(test_SR_14_silent_nose_sensor_declared_failed),
        cmocka_unit_test(test_SR_14_nose_pulse_restarts_the_count),
        cmocka_unit_test(test_SR_14_no_declaration_below_spinup_speed_or_airborne),
        cmocka_unit_test(test_SR_14_rolled_nose_silent_declared_after_drop),
        cmocka_unit_test(test_SR_14_rolled_cleared_in_air_and_stop_not_a_failure),
        cmocka_unit_test(test_SR_10_nose_over_range_latched),
        cmocka_unit_test(test_SR_14_failure_latched_and_fault_ramp_used),
        cmocka_unit_test(test_SR_10_discretes_out_of_range),
    };
    return cmocka_run_group_tests_name("abs_unit", tests, NULL, NULL);
}
