/*
 * test_sim_sys_monitor.c -- the closed-loop requirement monitors
 * (src/sim/sys_monitor.c) on synthetic period sequences: each fires on the
 * case its requirement forbids and stays quiet one step inside it.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "sys_monitor.h"

#define DT 0.002

/* A loaded wheel at 50 m/s, full pedal, brake at 10 MPa as commanded,
 * situation 10E, nothing annunciated. */
static sys_sample_t braking(double t)
{
    sys_sample_t s = {.t_s = t, .ground_speed_mps = 50.0, .wheel_speed_mps = 45.0,
                      .main_normal_n = 3e5, .mu_peak = 0.8, .pedal = 1.0,
                      .valve_command_pa = 10e6, .unit_command_pa = 10e6,
                      .brake_pressure_pa = 10e6, .situation = 10u, .faults = 0u,
                      .antiskid_inop = 0u};
    return s;
}

static uint32_t run(void (*edit)(sys_sample_t *, double), double seconds)
{
    sys_monitor_t m;
    sys_monitor_init(&m, 1);
    for (double t = 0.0; t < seconds; t += DT) {
        sys_sample_t s = braking(t);
        edit(&s, t);
        sys_monitor_period(&m, &s);
    }
    return m.violated;
}

static void none(sys_sample_t *s, double t) { (void)s; (void)t; }
/* braking withheld from 1 s on, never annunciated */
static void withheld(sys_sample_t *s, double t) { if (t >= 1.0) { s->valve_command_pa = 0.0; } }
/* withheld from 1 s, annunciated at 3.4 s (2.4 s after), restored at 3.9 s */
static void withheld_declared(sys_sample_t *s, double t)
{
    if (t >= 1.0 && t < 3.9) {
        s->valve_command_pa = 0.0;
    }
    if (t >= 3.4) {
        s->antiskid_inop = 1u;
    }
}
/* withheld, annunciated in time but never restored */
static void withheld_forever(sys_sample_t *s, double t)
{
    if (t >= 1.0) {
        s->valve_command_pa = 0.0;
    }
    if (t >= 2.0) {
        s->antiskid_inop = 1u;
    }
}
/* withheld on a section below mu 0.1: not a loss of braking */
static void withheld_low_mu(sys_sample_t *s, double t)
{
    withheld(s, t);
    s->mu_peak = 0.05;
}
static void lock_for(sys_sample_t *s, double t, double len)
{
    if (t >= 1.0 && t < 1.0 + len) {
        s->wheel_speed_mps = 10.0; /* 0.2 x ground */
    }
}
static void lock_120ms(sys_sample_t *s, double t) { lock_for(s, t, 0.12); }
static void lock_80ms(sys_sample_t *s, double t) { lock_for(s, t, 0.08); }
static void lock_annunciated(sys_sample_t *s, double t) { lock_for(s, t, 1.0); s->antiskid_inop = 1u; }
static void spinup_transient(sys_sample_t *s, double t)
{
    if (t < 0.5) {
        s->wheel_speed_mps = 50.0 * t; /* spinning up from 0 at touchdown */
    }
}
static void pressure_no_demand(sys_sample_t *s, double t)
{
    if (t >= 1.0) {
        s->pedal = 0.0;
        s->brake_pressure_pa = t >= 1.25 ? 2e6 : 10e6;
    }
}
static void pressure_decaying(sys_sample_t *s, double t)
{
    if (t >= 1.0) {
        s->pedal = 0.0;
        s->valve_command_pa = 0.0;
        s->unit_command_pa = 0.0;
        s->brake_pressure_pa = t >= 1.15 ? 0.2e6 : 10e6; /* released within the settle time */
    }
}

static void test_SYS_02_withheld_braking(void **state)
{
    (void)state;
    assert_int_equal(run(none, 5.0), 0u);
    assert_true(run(withheld, 5.0) & (1u << SYS_MON_BIT_SYS_02));
    assert_int_equal(run(withheld_declared, 5.0), 0u);
    assert_true(run(withheld_forever, 5.0) & (1u << SYS_MON_BIT_SYS_02));
    assert_int_equal(run(withheld_low_mu, 5.0), 0u);
}

static void test_SYS_05_lock_while_protected(void **state)
{
    (void)state;
    assert_true(run(lock_120ms, 2.0) & (1u << SYS_MON_BIT_SYS_05));
    assert_int_equal(run(lock_80ms, 2.0), 0u);
    assert_int_equal(run(lock_annunciated, 3.0) & (1u << SYS_MON_BIT_SYS_05), 0u);
    assert_int_equal(run(spinup_transient, 2.0), 0u);
}

static void test_SYS_06_pressure_without_demand(void **state)
{
    (void)state;
    assert_true(run(pressure_no_demand, 2.0) & (1u << SYS_MON_BIT_SYS_06));
    assert_int_equal(run(pressure_decaying, 2.0), 0u);
}

/* pressure lost from 1 s (the valve closed), never annunciated */
static void track_lost(sys_sample_t *s, double t) { if (t >= 1.0) { s->brake_pressure_pa = 0.0; } }
/* the same, a fault bit from 1.28 s (0.28 s after the start) */
static void track_lost_declared(sys_sample_t *s, double t)
{
    track_lost(s, t);
    if (t >= 1.28) { s->faults = 0x20u; }
}
/* the same, declared at 1.32 s: too late */
static void track_lost_late(sys_sample_t *s, double t)
{
    track_lost(s, t);
    if (t >= 1.32) { s->faults = 0x20u; }
}
/* 0.9 MPa above the command for ever, and a 1.5 MPa excursion of 0.28 s */
static void track_inside(sys_sample_t *s, double t)
{
    s->brake_pressure_pa = 10.9e6;
    if (t >= 1.0 && t < 1.28) { s->brake_pressure_pa = 11.5e6; }
}

/* the same, annunciated by inop raised at 1.28 s (the fault word not
 * received, SR-25) */
static void track_lost_inop(sys_sample_t *s, double t)
{
    track_lost(s, t);
    if (t >= 1.28) { s->antiskid_inop = 1u; }
}
/* inop on from the start (antiskid selected off, abs = off): it says
 * nothing about the disagreement */
static void track_lost_inop_before(sys_sample_t *s, double t)
{
    track_lost(s, t);
    s->antiskid_inop = 1u;
}

static void test_SYS_10_pressure_not_following_command(void **state)
{
    (void)state;
    const uint32_t bit = 1u << SYS_MON_BIT_SYS_10;
    assert_true(run(track_lost, 3.0) & bit);
    assert_false(run(track_lost_declared, 3.0) & bit);
    assert_true(run(track_lost_late, 3.0) & bit);
    assert_false(run(track_lost_inop, 3.0) & bit);
    assert_true(run(track_lost_inop_before, 3.0) & bit);
    assert_false(run(track_inside, 3.0) & bit);
    assert_false(run(none, 3.0) & bit);
}

/* 1E on the loaded gear with the pedal pressed: from 0 s on, or until 3.4 s */
static void airborne_on_ground(sys_sample_t *s, double t) { (void)t; s->situation = 1u; }
static void airborne_until_3p4(sys_sample_t *s, double t) { if (t < 3.4) { s->situation = 1u; } }
/* the same with the pedal released: nothing withheld */
static void airborne_no_pedal(sys_sample_t *s, double t) { (void)t; s->situation = 1u; s->pedal = 0.4; }

static void test_SYS_13_touchdown_protection_on_ground(void **state)
{
    (void)state;
    const uint32_t bit = 1u << SYS_MON_BIT_SYS_13;
    assert_true(run(airborne_on_ground, 5.0) & bit);
    assert_false(run(airborne_until_3p4, 5.0) & bit);
    assert_false(run(airborne_no_pedal, 5.0) & bit);
}

static void test_run_level_checks(void **state)
{
    (void)state;
    sys_monitor_t m;
    sys_monitor_init(&m, 1);
    sys_monitor_finish(&m, 1, 0x1u, 1, 0);
    assert_int_equal(m.violated, 1u << SYS_MON_BIT_SYS_09);
    sys_monitor_init(&m, 1);
    sys_monitor_finish(&m, 0, 0x1u, 1, 1); /* a fault was injected: not nominal */
    assert_int_equal(m.violated, 0u);
    sys_monitor_init(&m, 1);
    sys_monitor_finish(&m, 1, 0u, 0, 1);
    assert_int_equal(m.violated, 1u << SYS_MON_BIT_SR_05);
    uint32_t v = 0u;
    sys_monitor_stop_bound(&v, 1, 1, 1099.0, 1000.0);
    assert_int_equal(v, 0u);
    sys_monitor_stop_bound(&v, 1, 1, 1101.0, 1000.0);
    assert_int_equal(v, 1u << SYS_MON_BIT_SYS_01);
    v = 0u;
    sys_monitor_stop_bound(&v, 1, 0, 900.0, 1000.0); /* not stopped */
    assert_int_equal(v, 1u << SYS_MON_BIT_SYS_01);
    /* the ideal oracle is not monitored */
    sys_monitor_init(&m, 0);
    sys_sample_t s = braking(0.0);
    s.brake_pressure_pa = 5e6;
    s.pedal = 0.0;
    for (int i = 0; i < 500; i++) {
        s.t_s = i * DT;
        sys_monitor_period(&m, &s);
    }
    sys_monitor_finish(&m, 1, 1u, 1, 1);
    assert_int_equal(m.violated, 0u);
    assert_string_equal(sys_monitor_id(SYS_MON_BIT_SYS_05), "SYS-05");
    assert_null(sys_monitor_id(SYS_MON_COUNT));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_SYS_02_withheld_braking),
        cmocka_unit_test(test_SYS_05_lock_while_protected),
        cmocka_unit_test(test_SYS_06_pressure_without_demand),
        cmocka_unit_test(test_SYS_10_pressure_not_following_command),
        cmocka_unit_test(test_SYS_13_touchdown_protection_on_ground),
        cmocka_unit_test(test_run_level_checks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
