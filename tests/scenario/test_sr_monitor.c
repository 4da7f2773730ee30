/*
 * test_sr_monitor.c -- the controller's safety requirements watched in
 * closed loop: every abs_unit = on scenario of scenarios/ runs with a trace
 * row per control period, and a run-time monitor checks the requirement
 * predicates on each row (the unit's decision and the inputs it was made
 * from). The unit tests prove each SR on chosen frames; this shows that the
 * frames the simulated aircraft really produces keep them too.
 */
#include <dirent.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "abs_frame.h"
#include "scenario_ini.h"
#include "sim.h"
#include "test_files.h"

#define MAX_SCENARIOS 64

typedef struct monitor {
    const scenario_t *sc;
    double dac_lsb_pa;   /* one valve DAC count */
    double adc_lsb_pa;   /* one pedal ADC count, as a pressure demand */
    long rows;
    long sr01_checked;   /* rows with no pedal demand */
    long sr03_checked;   /* rows airborne */
    long sr06_checked;   /* rows in a skid situation */
    long sr10_fault_rows;
    long sr14_fault_rows; /* rows with the nose sensor declared failed */
    long sr13_checked;   /* rows after the crew disarmed antiskid */
    int nose_rolled;     /* the nose wheel has turned at low_speed + 1 m/s on the ground */
    double nose_rolled_fail_s; /* the nose sensor failed after that, with the aircraft that fast; < 0: not */
    double sr08_bound_s; /* recovery bound of SR-08 for these parameters */
    double recovering_s; /* time since the last skid with command below demand */
    double max_recovering_s;
    int has_prev;
    double prev_cmd_pa;
    int prev_situation;
    double prev_pedal;
    uint32_t prev_decel_flag;
    uint32_t prev_slip_flag;
    long sr07_changes;   /* flag transitions checked */
    char failure[512];   /* first violation, empty if none */
} monitor_t;

static int violation(monitor_t *m, const sim_trace_row_t *r, const char *what)
{
    if (m->failure[0] == '\0') {
        (void)snprintf(m->failure, sizeof m->failure,
                       "t = %.3f s: %s (situation %u, cmd %.0f Pa, pedal %.4f, wow %u, faults 0x%02x)",
                       r->time_s, what, r->situation, r->valve_command_pa, r->pedal_demand,
                       r->weight_on_wheels, r->faults);
    }
    return 0; /* keep simulating; the first violation is reported */
}

static int on_row(const sim_trace_row_t *r, void *ctx)
{
    monitor_t *m = ctx;
    double supply = m->sc->plant.hydraulics.supply_pressure_pa;
    double demand_pa = r->pedal_demand * supply;
    m->rows++;
    /* SR-09: every input maps to exactly one situation 1E..10E */
    if (r->situation < 1u || r->situation > 10u) {
        return violation(m, r, "SR-09: situation outside 1..10");
    }
    /* SR-01: no braking without pedal demand (a pedal below half an ADC count
     * quantizes to 0) */
    if (r->pedal_demand * (double)ABS_ADC_MAX < 0.5) {
        m->sr01_checked++;
        if (r->valve_command_pa > 0.0) {
            return violation(m, r, "SR-01: brake command without pedal demand");
        }
    }
    /* SR-02: never above the pilot's demand (one ADC count of quantization
     * plus one DAC count of rounding) nor the supply */
    if (r->valve_command_pa > demand_pa + m->adc_lsb_pa + m->dac_lsb_pa ||
        r->valve_command_pa > supply + 1e-6) {
        return violation(m, r, "SR-02: command above pilot demand");
    }
    /* SR-03 / SR-04 / SR-05: 1E, 2E and 3E command a full release */
    if (r->situation <= 3u && r->valve_command_pa != 0.0) {
        return violation(m, r, "SR-03/04/05: release situation with a non-zero command");
    }
    if (r->weight_on_wheels == 0u) {
        m->sr03_checked++;
        if (r->situation != 1u) {
            return violation(m, r, "SR-03: airborne but not in 1E");
        }
    }
    /* SR-06: in a skid (4E/5E onset, 6E drop, 7E slow release) the command is
     * strictly lower than in the previous period unless that was the floor */
    if (m->has_prev && r->situation >= 4u && r->situation <= 7u) {
        m->sr06_checked++;
        if (m->prev_cmd_pa > 0.0 && !(r->valve_command_pa < m->prev_cmd_pa)) {
            return violation(m, r, "SR-06: skid without a lower command");
        }
    }
    /* SR-10: a fault bit only with a cause; saturation flagged once injected */
    double sat_t = m->sc->faults.pressure_saturate_time_s;
    if ((r->faults & ABS_FAULT_PRESSURE_SENSOR) != 0u) {
        m->sr10_fault_rows++;
        if (sat_t < 0.0 || r->time_s < sat_t) {
            return violation(m, r, "SR-10: pressure fault without a saturated transducer");
        }
    }
    if ((r->faults & ABS_FAULT_WHEEL_SENSOR) != 0u && m->sc->faults.main_sensor_fail_time_s < 0.0) {
        return violation(m, r, "SR-10: wheel-sensor fault without a failed sensor");
    }
    if (sat_t >= 0.0 && r->time_s >= sat_t + 2.0 * m->sc->sim.control_period_s &&
        (r->faults & ABS_FAULT_PRESSURE_SENSOR) == 0u) {
        return violation(m, r, "SR-10: saturated pressure transducer not flagged");
    }
    /* SR-14: the NOSE fault only for a failed nose sensor, and a silent
     * sensor (failed at speed on the ground) declared within nose_dead of
     * failing, plus two periods of sampling; within nose_drop if the nose
     * wheel had rolled and the aircraft was 1 m/s above low_speed (the
     * reference falls at most ref_decel_limit x nose_drop = 0.8 m/s meanwhile) */
    double nose_t = m->sc->faults.nose_sensor_fail_time_s;
    const double low_mps = (double)m->sc->abs.low_speed_mmps * 1e-3;
    if (r->weight_on_wheels == 1u && r->nose_wheel_speed_mps >= low_mps + 1.0 &&
        (nose_t < 0.0 || r->time_s < nose_t)) {
        m->nose_rolled = 1;
    }
    if (nose_t >= 0.0 && m->nose_rolled_fail_s < 0.0 && r->time_s >= nose_t && m->nose_rolled &&
        r->weight_on_wheels == 1u && r->ground_speed_mps >= low_mps + 1.0) {
        m->nose_rolled_fail_s = r->time_s;
    }
    if (m->nose_rolled_fail_s >= 0.0 &&
        r->time_s >= m->nose_rolled_fail_s + (double)m->sc->abs.nose_drop_ms * 1e-3 +
                         2.0 * m->sc->sim.control_period_s &&
        (r->faults & ABS_FAULT_NOSE_SENSOR) == 0u) {
        return violation(m, r, "SR-14: silent nose sensor of a rolled nose wheel not declared");
    }
    if ((r->faults & ABS_FAULT_NOSE_SENSOR) != 0u) {
        m->sr14_fault_rows++;
        if (nose_t < 0.0 || r->time_s < nose_t) {
            return violation(m, r, "SR-14: nose-sensor fault without a failed sensor");
        }
    }
    double declare_by = nose_t + (double)m->sc->abs.nose_dead_ms * 1e-3 +
                        2.0 * m->sc->sim.control_period_s;
    if (nose_t >= 0.0 && r->time_s >= declare_by && (r->faults & ABS_FAULT_NOSE_SENSOR) == 0u) {
        return violation(m, r, "SR-14: silent nose sensor not declared failed");
    }
    /* SR-08: once a skid has cleared (8E/9E/10E, on the ground, demand
     * unchanged) the command reaches demand again within the bound */
    int below = r->valve_command_pa < demand_pa - m->adc_lsb_pa - m->dac_lsb_pa;
    int recovering = r->situation >= 8u && r->weight_on_wheels == 1u && below &&
                     m->has_prev && r->pedal_demand == m->prev_pedal;
    m->recovering_s = recovering ? m->recovering_s + m->sc->sim.control_period_s : 0.0;
    if (m->recovering_s > m->max_recovering_s) {
        m->max_recovering_s = m->recovering_s;
    }
    if (m->recovering_s > m->sr08_bound_s) {
        return violation(m, r, "SR-08: command not back at demand within the bound");
    }
    /* SR-13: disarmed by the crew, the pedal passes through unmodulated */
    double off_t = m->sc->faults.abs_switch_off_time_s;
    if (off_t >= 0.0 && r->time_s >= off_t + 2.0 * m->sc->sim.control_period_s) {
        m->sr13_checked++;
        if (r->situation != 10u ||
            fabs(r->valve_command_pa - demand_pa) > m->adc_lsb_pa + m->dac_lsb_pa) {
            return violation(m, r, "SR-13: disarmed but the pedal does not pass through");
        }
    }
    /* SR-07: a skid flag is set only at or above its band's entry threshold
     * and cleared only below its exit threshold (or when the skid logic
     * stops running), on the unit's own measured values (its Q10 slip) */
    const abs_params_t *ap = &m->sc->abs;
    if (m->has_prev && r->decel_flag != m->prev_decel_flag) {
        m->sr07_changes++;
        double dec_mmps2 = floor(r->unit_decel_mps2 * 1e3 + 0.5); /* integer mm/s^2 */
        if (r->decel_flag == 1u && dec_mmps2 < (double)ap->decel_enter_mmps2) {
            return violation(m, r, "SR-07: 4E flag set below decel_enter");
        }
        if (r->decel_flag == 0u && r->modulating == 1u &&
            dec_mmps2 >= (double)ap->decel_exit_mmps2) {
            return violation(m, r, "SR-07: 4E flag cleared at or above decel_exit");
        }
    }
    if (m->has_prev && r->slip_flag != m->prev_slip_flag) {
        m->sr07_changes++;
        double slip_q10 = r->unit_slip * 1024.0;
        if (r->slip_flag == 1u && slip_q10 < (double)ap->slip_enter_q10) {
            return violation(m, r, "SR-07: 5E flag set below slip_enter");
        }
        if (r->slip_flag == 0u && r->modulating == 1u && slip_q10 >= (double)ap->slip_exit_q10 + 1.0) {
            return violation(m, r, "SR-07: 5E flag cleared at or above slip_exit");
        }
    }
    m->prev_decel_flag = r->decel_flag;
    m->prev_slip_flag = r->slip_flag;
    m->prev_pedal = r->pedal_demand;
    m->has_prev = 1;
    m->prev_cmd_pa = r->valve_command_pa;
    m->prev_situation = (int)r->situation;
    return 0;
}

static int is_on_scenario(const char *name)
{
    size_t n = strlen(name);
    return n > 7 && strcmp(name + n - 7, "_on.ini") == 0;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* Run every scenarios/NAME_on.ini under the monitor; fail on the first
 * violation with the scenario and the row that broke it. */
static void run_all(long *sr06_rows, long *sr07_changes, long *sr10_rows, long *sr13_rows,
                    long *sr14_rows)
{
    static char names[MAX_SCENARIOS][256];
    const char *sorted[MAX_SCENARIOS];
    size_t count = 0;
    DIR *d = opendir("scenarios");
    assert_non_null(d);
    const struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (is_on_scenario(e->d_name)) {
            assert_true(count < MAX_SCENARIOS);
            int n = snprintf(names[count], sizeof names[count], "scenarios/%s", e->d_name);
            assert_true(n > 0 && (size_t)n < sizeof names[count]);
            sorted[count] = names[count];
            count++;
        }
    }
    (void)closedir(d);
    assert_true(count >= 4); /* the four runways at least */
    qsort(sorted, count, sizeof sorted[0], cmp_str);
    *sr06_rows = 0;
    *sr07_changes = 0;
    *sr10_rows = 0;
    *sr14_rows = 0;
    *sr13_rows = 0;
    for (size_t i = 0; i < count; ++i) {
        static scenario_file_t f;
        char err[1024] = "";
        if (scenario_file_load(sorted[i], &f, err, sizeof err) != 0) {
            fail_msg("%s", err);
        }
        f.sc.sim.trace_decimation = 1; /* every control period */
        monitor_t m;
        memset(&m, 0, sizeof m);
        m.sc = &f.sc;
        m.nose_rolled_fail_s = -1.0;
        m.dac_lsb_pa = f.sc.plant.hydraulics.supply_pressure_pa / (double)ABS_DAC_MAX;
        m.adc_lsb_pa = f.sc.plant.hydraulics.supply_pressure_pa / (double)ABS_ADC_MAX;
        /* SR-08 bound: 8E hold, 9E/10E from 0 to full supply at the slower
         * re-apply rate, one period of sampling */
        m.sr08_bound_s = (double)f.sc.abs.hold_ms * 1e-3 +
                         f.sc.plant.hydraulics.supply_pressure_pa /
                             ((double)f.sc.abs.reapply_rate_kpa_per_s * 1e3) +
                         2.0 * f.sc.sim.control_period_s;
        sim_summary_t sum;
        if (sim_run_single(&f.sc, on_row, &m, &sum, err, sizeof err) != SIM_OK) {
            fail_msg("%s: %s", sorted[i], err);
        }
        if (m.failure[0] != '\0') {
            fail_msg("%s: %s", sorted[i], m.failure);
        }
        assert_true(m.rows > 1000);
        assert_true(m.sr03_checked > 0); /* each run starts airborne */
        assert_true(m.sr01_checked > 0); /* and before the pedal is pressed */
        *sr06_rows += m.sr06_checked;
        *sr07_changes += m.sr07_changes;
        *sr10_rows += m.sr10_fault_rows;
        *sr14_rows += m.sr14_fault_rows;
        *sr13_rows += m.sr13_checked;
        print_message("%-36s rows %6ld  skid rows %5ld  longest recovery %.3f s (bound %.3f s)\n",
                      sorted[i], m.rows, m.sr06_checked, m.max_recovering_s, m.sr08_bound_s);
    }
}

static void test_SR_01_SR_02_SR_03_SR_04_SR_05_SR_06_SR_07_SR_08_SR_09_SR_10_SR_13_SR_14_closed_loop_monitor(void **state)
{
    (void)state;
    long sr06_rows;
    long sr07_changes;
    long sr10_rows;
    long sr13_rows;
    long sr14_rows;
    run_all(&sr06_rows, &sr07_changes, &sr10_rows, &sr13_rows, &sr14_rows);
    /* the campaign must really exercise the skid, fault and disarm predicates */
    assert_true(sr06_rows > 0);
    assert_true(sr07_changes > 0);
    assert_true(sr10_rows > 0);
    assert_true(sr13_rows > 0);
    assert_true(sr14_rows > 0);
}

/* SR-11 at the simulator boundary: a unit whose parameters abs_init refuses
 * is never run; the simulation stops before the first period with the
 * controller's reason, and the scenario loader refuses such a file. */
static void test_SR_11_simulator_refuses_invalid_abs_parameters(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.abs.slip_exit_q10 = sc.abs.slip_enter_q10; /* exit band not below entry */
    sim_summary_t sum;
    char err[512] = "";
    assert_int_equal(sim_run_single(&sc, NULL, NULL, &sum, err, sizeof err), SIM_ERR_ABS_PARAM);
    assert_true(err[0] != '\0');

    char dir[TEST_PATH_MAX];
    char path[TEST_PATH_MAX];
    test_make_scratch_dir(dir, sizeof dir);
    assert_int_equal(test_write_file(dir, "sr11_invalid_abs.ini",
                                     "[scenario]\nabs_unit = on\n[abs]\nslip_enter = 0.15\nslip_exit = 0.2\n",
                                     path, sizeof path),
                     0);
    static scenario_file_t sf;
    assert_int_not_equal(scenario_file_load(path, &sf, err, sizeof err), 0);
    assert_non_null(strstr(err, "slip_exit"));
    test_remove_tree(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_SR_01_SR_02_SR_03_SR_04_SR_05_SR_06_SR_07_SR_08_SR_09_SR_10_SR_13_SR_14_closed_loop_monitor),
        cmocka_unit_test(test_SR_11_simulator_refuses_invalid_abs_parameters),
    };
    return cmocka_run_group_tests_name("sr_monitor", tests, NULL, NULL);
}
