/*
 * test_sim_io_faults.c -- the I/O fault models of FM-12 (pressure
 * transducer offset and drift), FM-22 (antiskid switch stuck armed), FM-38
 * (valve-drive DAC stuck) and FM-41 (fault discretes lost): each in the
 * frame or output it corrupts, with its onset, sign and magnitude, and in
 * closed loop, where what the aircraft sees is what the run records.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "hwio.h"
#include "scenario_ini.h"
#include "sim.h"
#include "sys_monitor.h"

#define FULL_SCALE_PA 25.0e6

static uint16_t pressure_count(const scenario_t *sc, double brake_pa, double t_s)
{
    plant_state_t s;
    memset(&s, 0, sizeof s);
    s.brake_pressure_pa = brake_pa;
    hwio_state_t h;
    hwio_init(&h, &s);
    abs_frame_t fr;
    hwio_sample(&h, sc, &s, 0.1, 0.5, t_s, &fr);
    return fr.brake_pressure_adc;
}

/* FM-12: the reading is shifted by the signed offset from the onset on,
 * not before. */
static void test_pressure_offset_shifts_the_reading_from_its_onset(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    assert_true(sc.fault_params.pressure_offset_pa == -1.5e6); /* the documented default */
    sc.faults.pressure_offset_time_s = 2.0;
    assert_int_equal(pressure_count(&sc, 5e6, 1.998), hwio_adc10(5e6, FULL_SCALE_PA));
    assert_int_equal(pressure_count(&sc, 5e6, 2.0), hwio_adc10(3.5e6, FULL_SCALE_PA));
    assert_int_equal(pressure_count(&sc, 5e6, 30.0), hwio_adc10(3.5e6, FULL_SCALE_PA));
    sc.fault_params.pressure_offset_pa = +2.0e6;
    assert_int_equal(pressure_count(&sc, 5e6, 2.0), hwio_adc10(7e6, FULL_SCALE_PA));
}

/* FM-12: the drift grows with the time since the onset, with its sign. */
static void test_pressure_drift_grows_from_the_onset(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.faults.pressure_offset_time_s = 4.0;
    sc.fault_params.pressure_offset_pa = 0.0;
    sc.fault_params.pressure_drift_paps = 2.0e5;
    assert_int_equal(pressure_count(&sc, 5e6, 4.0), hwio_adc10(5e6, FULL_SCALE_PA));
    assert_int_equal(pressure_count(&sc, 5e6, 14.0), hwio_adc10(7e6, FULL_SCALE_PA));
    sc.fault_params.pressure_offset_pa = -1.0e6;
    sc.fault_params.pressure_drift_paps = -1.0e5;
    /* -1 MPa - 0.1 MPa/s x 10 s */
    assert_int_equal(pressure_count(&sc, 5e6, 14.0), hwio_adc10(3e6, FULL_SCALE_PA));
}

/* FM-12: the shift is on the analog signal, so the ADC rounds and clamps
 * the shifted value (not the count plus a rounded shift). */
static void test_pressure_offset_is_applied_before_quantization(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.faults.pressure_offset_time_s = 0.0;
    const double count_pa = FULL_SCALE_PA / (double)ABS_ADC_MAX;
    sc.fault_params.pressure_offset_pa = 0.3 * count_pa;
    /* 100.3 counts read 100 without the fault; with 0.3 counts more, 101 */
    assert_int_equal(hwio_adc10(100.3 * count_pa, FULL_SCALE_PA), 100);
    assert_int_equal(pressure_count(&sc, 100.3 * count_pa, 1.0), 101);
    /* a negative shift larger than the pressure reads 0, not a wrapped count */
    sc.fault_params.pressure_offset_pa = -1.5e6;
    assert_int_equal(pressure_count(&sc, 1.0e6, 1.0), 0);
    /* a positive one near full scale saturates at 1023 */
    sc.fault_params.pressure_offset_pa = 2.0e6;
    assert_int_equal(pressure_count(&sc, 24.0e6, 1.0), ABS_ADC_MAX);
}

static uint8_t switch_at(const scenario_t *sc, double t_s)
{
    plant_state_t s;
    memset(&s, 0, sizeof s);
    hwio_state_t h;
    hwio_init(&h, &s);
    abs_frame_t fr;
    hwio_sample(&h, sc, &s, 0.1, 0.5, t_s, &fr);
    return fr.abs_switch;
}

/* FM-22: from the onset the discrete reads armed whatever the crew selects. */
static void test_switch_stuck_armed_overrides_the_crew(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.faults.abs_switch_off_time_s = 1.0;
    sc.faults.abs_switch_stuck_armed_time_s = 2.0;
    assert_int_equal(switch_at(&sc, 0.5), 1);
    assert_int_equal(switch_at(&sc, 1.5), 0); /* the crew's off, before the onset */
    assert_int_equal(switch_at(&sc, 2.0), 1);
    assert_int_equal(switch_at(&sc, 50.0), 1);
    sc.io.abs_switch = 0; /* selected off from the start */
    sc.faults.abs_switch_off_time_s = -1.0;
    assert_int_equal(switch_at(&sc, 1.998), 0);
    assert_int_equal(switch_at(&sc, 2.0), 1);
}

/* FM-38: the DAC passes the unit's count before the onset, then holds the
 * previous period's output, or the fixed count when one is given. */
static void test_valve_dac_stuck_holds_its_output(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.faults.valve_dac_stuck_time_s = 3.0;
    assert_int_equal(hwio_valve_dac_out(&sc, 1234, 777, 2.998), 1234);
    assert_int_equal(hwio_valve_dac_out(&sc, 1234, 777, 3.0), 777);
    assert_int_equal(hwio_valve_dac_out(&sc, 0, 777, 60.0), 777);
    sc.fault_params.valve_dac_stuck_count = 4095;
    assert_int_equal(hwio_valve_dac_out(&sc, 10, 777, 3.0), 4095);
    sc.fault_params.valve_dac_stuck_count = 0;
    assert_int_equal(hwio_valve_dac_out(&sc, 3000, 777, 3.0), 0);
    assert_int_equal(hwio_valve_dac_out(&sc, 3000, 777, 2.0), 3000);
}

/* FM-41 and FM-39: the aircraft reads 0 on the lost lines only. */
static void test_discretes_at_aircraft(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.faults.fault_discretes_lost_time_s = 2.0;
    abs_output_t out = {1000u, 3u, ABS_FAULT_WHEEL_SENSOR | ABS_FAULT_BRAKE_PRESSURE, 1u};
    hwio_discretes_at_aircraft(&sc, 1.998, &out);
    assert_int_equal(out.faults, ABS_FAULT_WHEEL_SENSOR | ABS_FAULT_BRAKE_PRESSURE);
    hwio_discretes_at_aircraft(&sc, 2.0, &out);
    assert_int_equal(out.faults, 0);
    assert_int_equal(out.antiskid_inop, 1);
    assert_int_equal(out.valve_dac, 1000);
    assert_int_equal(out.situation, 3);
    sc.faults.inop_stuck_off_time_s = 2.0;
    hwio_discretes_at_aircraft(&sc, 2.0, &out);
    assert_int_equal(out.antiskid_inop, 0);
}

/* FM-40: the inop line reads on from its onset whatever the unit drives;
 * stuck off (FM-39) wins when both are injected. */
static void test_inop_stuck_on(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.faults.inop_stuck_on_time_s = 2.0;
    abs_output_t out = {1000u, 10u, 0u, 0u};
    hwio_discretes_at_aircraft(&sc, 1.998, &out);
    assert_int_equal(out.antiskid_inop, 0);
    hwio_discretes_at_aircraft(&sc, 2.0, &out);
    assert_int_equal(out.antiskid_inop, 1);
    assert_int_equal(out.faults, 0);
    assert_int_equal(out.valve_dac, 1000);
    out.antiskid_inop = 0u;
    sc.faults.inop_stuck_off_time_s = 3.0;
    hwio_discretes_at_aircraft(&sc, 3.0, &out);
    assert_int_equal(out.antiskid_inop, 0);
}

/* The wet runway of the default campaign: the unit modulates below the
 * supply there, where a frozen command and a lost switch-off both show. */
static void load_wet(scenario_t *sc)
{
    static scenario_file_t file;
    char err[512] = "";
    if (scenario_file_load("scenarios/wet_on.ini", &file, err, sizeof err) != 0) {
        fail_msg("scenarios/wet_on.ini: %s", err);
    }
    *sc = file.sc;
}

static void run(const scenario_t *sc, sim_trace_fn on_row, void *ctx, sim_summary_t *out)
{
    char err[256];
    if (sim_run_single(sc, on_row, ctx, out, err, sizeof err) != SIM_OK) {
        fail_msg("sim_run_single: %s", err);
    }
}

/* FM-12 in closed loop: the low reading disagrees with the command by more
 * than the unit's tolerance while it brakes, so the unit raises
 * BRAKE_PRESSURE; without the fault the same run raises nothing. */
static void test_pressure_offset_in_closed_loop_is_seen_by_the_unit(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.faults.pressure_offset_time_s = 5.0;
    sim_summary_t out;
    run(&sc, NULL, NULL, &out);
    assert_true(out.faults_seen & ABS_FAULT_BRAKE_PRESSURE);
    assert_true(out.annunciation_latency_s >= 0.0 && out.annunciation_latency_s < 1.0);
    /* a shift that keeps inside the tolerance stays unseen */
    sc.fault_params.pressure_offset_pa = -0.5e6;
    run(&sc, NULL, NULL, &out);
    assert_int_equal(out.faults_seen, 0u);
}

/* FM-22 with FM-21 on wet: the crew's switch-off at 5 s is lost, the unit
 * stays armed (no inop, the fault-free stop); FM-21 alone gives inop at
 * 5 s and the longer manual stop. */
static void test_switch_stuck_armed_loses_the_crews_off(void **state)
{
    (void)state;
    static scenario_t sc;
    load_wet(&sc);
    sim_summary_t free_run;
    run(&sc, NULL, NULL, &free_run);
    sc.faults.abs_switch_off_time_s = 5.0;
    sim_summary_t off;
    run(&sc, NULL, NULL, &off);
    assert_true(off.first_inop_time_s >= 5.0 && off.first_inop_time_s < 5.01);
    sc.faults.abs_switch_stuck_armed_time_s = 0.0;
    sim_summary_t stuck;
    run(&sc, NULL, NULL, &stuck);
    assert_true(stuck.first_inop_time_s < 0.0);
    assert_true(stuck.annunciation_latency_s < 0.0);
    assert_float_equal(stuck.stop_distance_m, free_run.stop_distance_m, 0.05);
    assert_true(fabs(off.stop_distance_m - free_run.stop_distance_m) > 10.0);
}

typedef struct valve_log {
    double onset_s;
    double before_pa;  /* last valve command before the onset */
    double min_pa;     /* extremes of the valve command after the onset */
    double max_pa;
    int rows_after;
} valve_log_t;

static int log_valve(const sim_trace_row_t *row, void *ctx)
{
    valve_log_t *v = ctx;
    /* a row ends a period: the one ending at the onset carries the command
     * of the last period before it */
    if (row->time_s < v->onset_s + 0.001) {
        v->before_pa = row->valve_command_pa;
    } else {
        v->min_pa = row->valve_command_pa < v->min_pa ? row->valve_command_pa : v->min_pa;
        v->max_pa = row->valve_command_pa > v->max_pa ? row->valve_command_pa : v->max_pa;
        v->rows_after++;
    }
    return 0;
}

/* FM-38 in closed loop on wet: from the onset the valve command does not move
 * while the unit keeps modulating, and the unit raises BRAKE_PRESSURE (the
 * pressure follows the frozen DAC, not its command); a fixed count of 0
 * commands full release. */
static void test_valve_dac_stuck_in_closed_loop(void **state)
{
    (void)state;
    static scenario_t sc;
    load_wet(&sc);
    sc.sim.trace_decimation = 1;
    sc.sim.max_time_s = 20.0;
    sc.faults.valve_dac_stuck_time_s = 5.0;
    valve_log_t v = {5.0, -1.0, 1e12, -1e12, 0};
    sim_summary_t out;
    run(&sc, log_valve, &v, &out);
    assert_true(v.rows_after > 100);
    assert_true(v.before_pa > 1e6);
    assert_true(v.min_pa == v.before_pa && v.max_pa == v.before_pa);
    assert_true(out.faults_seen & ABS_FAULT_BRAKE_PRESSURE);
    sc.fault_params.valve_dac_stuck_count = 0;
    valve_log_t z = {5.0, -1.0, 1e12, -1e12, 0};
    run(&sc, log_valve, &z, &out);
    assert_true(z.max_pa == 0.0);
    assert_int_equal(out.stopped, 0);
}

typedef struct fault_log {
    uint32_t faults_or;
} fault_log_t;

static int log_faults(const sim_trace_row_t *row, void *ctx)
{
    ((fault_log_t *)ctx)->faults_or |= row->faults;
    return 0;
}

/* FM-41 with FM-26: the valve stuck closed is annunciated by the fault word
 * alone; with the fault discretes lost no fault bit reaches the aircraft
 * (none in the trace, none seen), and before SR-25 nothing did: not
 * annunciated, SYS-10's and SYS-02's annunciation deadlines missed. With
 * the wrap-around the unit finds its fault word not read back and drives
 * inop instead, within SYS-10's 0.3 s; SYS-02 stays violated as for the
 * valve alone (no alternate brake restores braking in the model). */
static void test_lost_fault_discretes_annunciated_by_inop(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.sim.max_time_s = 30.0;
    sc.faults.valve_closed_time_s = 5.0;
    sim_summary_t shown;
    run(&sc, NULL, NULL, &shown);
    assert_true(shown.faults_seen & ABS_FAULT_BRAKE_PRESSURE);
    assert_true(shown.annunciation_latency_s >= 0.0 && shown.annunciation_latency_s < 0.3);
    assert_false(shown.violations & (1u << SYS_MON_BIT_SYS_10));
    assert_true(shown.first_inop_time_s < 0.0);
    sc.faults.fault_discretes_lost_time_s = 5.0;
    sim_summary_t lost;
    fault_log_t log = {0u};
    run(&sc, log_faults, &log, &lost);
    assert_int_equal(lost.faults_seen, 0u);
    assert_true(lost.first_fault_time_s < 0.0);
    assert_int_equal(log.faults_or, 0u);
    assert_true(lost.first_inop_time_s >= 5.0);
    assert_true(lost.annunciation_latency_s >= 0.0 && lost.annunciation_latency_s < 0.3);
    assert_false(lost.violations & (1u << SYS_MON_BIT_SYS_10));
    assert_true(lost.violations & (1u << SYS_MON_BIT_SYS_02));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pressure_offset_shifts_the_reading_from_its_onset),
        cmocka_unit_test(test_pressure_drift_grows_from_the_onset),
        cmocka_unit_test(test_pressure_offset_is_applied_before_quantization),
        cmocka_unit_test(test_switch_stuck_armed_overrides_the_crew),
        cmocka_unit_test(test_valve_dac_stuck_holds_its_output),
        cmocka_unit_test(test_discretes_at_aircraft),
        cmocka_unit_test(test_inop_stuck_on),
        cmocka_unit_test(test_pressure_offset_in_closed_loop_is_seen_by_the_unit),
        cmocka_unit_test(test_switch_stuck_armed_loses_the_crews_off),
        cmocka_unit_test(test_valve_dac_stuck_in_closed_loop),
        cmocka_unit_test(test_lost_fault_discretes_annunciated_by_inop),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
