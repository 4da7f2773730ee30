/*
 * test_sim_hyd_faults.c -- the hydraulic fault models of src/sim/hyd_fault.c
 * (FM-28 supply loss, FM-29 reduced supply, FM-31 brake-line leak): the
 * supply decays with its time constant, a reduced supply caps the brake,
 * the leak lowers the pressure the valve can hold by the flow balance of
 * the valve and the leak, and the fluid it loses ends in a supply loss;
 * in closed loop the brake pressure follows.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>

#include "hyd_fault.h"
#include "sim.h"

#define PERIOD_S 0.002

static scenario_t g_sc;

static int setup(void **state)
{
    (void)state;
    scenario_default(&g_sc);
    return 0;
}

/* Run the model from 0 to t_end_s with the brake held at brake_pa. */
static void run_to(hyd_fault_t *h, double t_end_s, double brake_pa)
{
    hyd_fault_init(h, &g_sc);
    for (long k = 1; (double)k * PERIOD_S <= t_end_s + 1e-9; ++k) {
        hyd_fault_period(h, &g_sc, (double)k * PERIOD_S, PERIOD_S, brake_pa);
    }
}

static void test_no_fault_passes_the_command(void **state)
{
    (void)state;
    hyd_fault_t h;
    run_to(&h, 1.0, 10e6);
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, 12.5e6, 1.0) == 12.5e6);
    assert_true(h.supply_pa == g_sc.plant.hydraulics.supply_pressure_pa);
}

static void test_supply_loss_decays_with_its_time_constant(void **state)
{
    (void)state;
    g_sc.faults.supply_loss_time_s = 1.0;
    g_sc.fault_params.supply_loss_tau_s = 0.5;
    const double ps = g_sc.plant.hydraulics.supply_pressure_pa;
    const double pr = g_sc.plant.hydraulics.return_pressure_pa;
    hyd_fault_t h;
    run_to(&h, 0.998, 0.0);
    assert_true(h.supply_pa == ps);
    run_to(&h, 1.5, 0.0); /* one time constant after the onset */
    assert_true(fabs(h.supply_pa - (pr + (ps - pr) * exp(-1.0))) < 1.0);
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, ps, 1.5) == h.supply_pa);
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, 2e6, 1.5) == 2e6); /* below: unaffected */
    run_to(&h, 6.0, 0.0); /* ten time constants */
    assert_true(h.supply_pa - pr < 1e-4 * (ps - pr));
    g_sc.fault_params.supply_loss_tau_s = 0.0; /* at once */
    run_to(&h, 1.0, 0.0);
    assert_true(h.supply_pa == pr);
}

static void test_reduced_supply_caps_the_brake(void **state)
{
    (void)state;
    g_sc.faults.supply_reduced_time_s = 2.0;
    g_sc.fault_params.supply_reduced_pa = 8e6;
    hyd_fault_t h;
    run_to(&h, 1.9, 0.0);
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, 15e6, 1.9) == 15e6);
    run_to(&h, 2.0, 0.0);
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, 15e6, 2.0) == 8e6);
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, 5e6, 2.0) == 5e6);
}

/* FM-30: from the onset the brake releases only down to the pressure
 * behind the blockage; a command above it is unaffected, and the floor is
 * never above the supply that is left. */
static void test_return_blockage_holds_a_residual_pressure(void **state)
{
    (void)state;
    g_sc.faults.return_blocked_time_s = 2.0;
    g_sc.fault_params.return_blocked_pa = 2e6;
    hyd_fault_t h;
    run_to(&h, 1.9, 0.0);
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, 0.0, 1.9) == 0.0);
    run_to(&h, 2.0, 0.0);
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, 0.0, 2.0) == 2e6);
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, 1e6, 2.0) == 2e6);
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, 5e6, 2.0) == 5e6);
    g_sc.faults.supply_reduced_time_s = 2.0;
    g_sc.fault_params.supply_reduced_pa = 1.5e6;
    run_to(&h, 2.0, 0.0);
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, 0.0, 2.0) == 1.5e6);
}

static void test_leak_flow_follows_the_orifice_law(void **state)
{
    (void)state;
    const plant_hydraulic_params_t *hp = &g_sc.plant.hydraulics;
    const double q = g_sc.fault_params.brake_leak_flow_m3ps;
    assert_true(fabs(hyd_leak_flow_m3ps(&g_sc, hp->supply_pressure_pa) - q) < 1e-12);
    const double half = hp->return_pressure_pa +
                        0.25 * (hp->supply_pressure_pa - hp->return_pressure_pa);
    assert_true(fabs(hyd_leak_flow_m3ps(&g_sc, half) - 0.5 * q) < 1e-12);
    assert_true(hyd_leak_flow_m3ps(&g_sc, hp->return_pressure_pa) == 0.0);
}

static void test_leak_lowers_the_pressure_by_the_flow_balance(void **state)
{
    (void)state;
    g_sc.faults.brake_leak_time_s = 0.0;
    hyd_fault_t h;
    run_to(&h, 0.002, 0.0);
    const double p10 = hyd_fault_pressure_pa(&h, &g_sc, 10e6, 0.002);
    const double pmax = hyd_fault_pressure_pa(&h, &g_sc, 30e6, 0.002);
    /* docs/scenarios.md: about 0.8 MPa below 10 MPa, 2 MPa below supply */
    if (!(10e6 - p10 > 0.6e6 && 10e6 - p10 < 1.0e6)) {
        fail_msg("leak droop at 10 MPa: %.3f MPa", (10e6 - p10) * 1e-6);
    }
    const double ps = g_sc.plant.hydraulics.supply_pressure_pa;
    if (!(ps - pmax > 1.5e6 && ps - pmax < 2.5e6)) {
        fail_msg("leak droop at full supply: %.3f MPa", (ps - pmax) * 1e-6);
    }
    /* a larger leak lowers it further; a command at the return stays there */
    g_sc.fault_params.brake_leak_flow_m3ps *= 4.0;
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, 10e6, 0.002) < p10 - 1e6);
    const double pr = g_sc.plant.hydraulics.return_pressure_pa;
    assert_true(hyd_fault_pressure_pa(&h, &g_sc, pr, 0.002) == pr);
}

static void test_leak_empties_the_reservoir_then_the_supply_is_lost(void **state)
{
    (void)state;
    g_sc.faults.brake_leak_time_s = 1.0;
    g_sc.fault_params.brake_leak_fluid_m3 = 1e-3;
    g_sc.fault_params.supply_loss_tau_s = 0.0;
    const double p_brake = 10e6;
    const double q = hyd_leak_flow_m3ps(&g_sc, p_brake);
    const double dry_s = 1.0 + 1e-3 / q; /* when 1 L has leaked */
    hyd_fault_t h;
    run_to(&h, dry_s - 0.01, p_brake);
    assert_true(h.dry_time_s < 0.0);
    assert_true(h.supply_pa == g_sc.plant.hydraulics.supply_pressure_pa);
    run_to(&h, dry_s + 0.01, p_brake);
    assert_true(fabs(h.dry_time_s - dry_s) < 0.005);
    assert_true(h.supply_pa == g_sc.plant.hydraulics.return_pressure_pa);
}

/* Closed loop on the default dry landing: the brake never exceeds the
 * reduced supply once it is in force. */
typedef struct peak {
    double after_s;
    double max_pa;
} peak_t;

static int track_peak(const sim_trace_row_t *row, void *ctx)
{
    peak_t *p = ctx;
    if (row->time_s >= p->after_s && row->brake_pressure_pa > p->max_pa) {
        p->max_pa = row->brake_pressure_pa;
    }
    return 0;
}

static void test_closed_loop_brake_stays_below_the_reduced_supply(void **state)
{
    (void)state;
    g_sc.faults.supply_reduced_time_s = 3.0;
    g_sc.fault_params.supply_reduced_pa = 6e6;
    g_sc.sim.trace_decimation = 1;
    peak_t pk = {3.1, 0.0}; /* the valve needs a few ms to bring it down */
    sim_summary_t out;
    char err[256];
    assert_int_equal(sim_run_single(&g_sc, track_peak, &pk, &out, err, sizeof err), SIM_OK);
    assert_true(pk.max_pa <= 6e6 + 1e3);
    assert_true(out.peak_pressure_pa > 10e6); /* before the fault the unit braked harder */
    assert_true(out.faults_seen & ABS_FAULT_BRAKE_PRESSURE); /* SR-17 sees the disagreement */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_no_fault_passes_the_command, setup),
        cmocka_unit_test_setup(test_supply_loss_decays_with_its_time_constant, setup),
        cmocka_unit_test_setup(test_reduced_supply_caps_the_brake, setup),
        cmocka_unit_test_setup(test_return_blockage_holds_a_residual_pressure, setup),
        cmocka_unit_test_setup(test_leak_flow_follows_the_orifice_law, setup),
        cmocka_unit_test_setup(test_leak_lowers_the_pressure_by_the_flow_balance, setup),
        cmocka_unit_test_setup(test_leak_empties_the_reservoir_then_the_supply_is_lost, setup),
        cmocka_unit_test_setup(test_closed_loop_brake_stays_below_the_reduced_supply, setup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
