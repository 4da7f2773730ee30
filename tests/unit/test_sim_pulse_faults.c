/*
 * test_sim_pulse_faults.c -- the wheel-speed sensor fault models of
 * src/sim/pulse_fault.c (FM-03 intermittent signal, FM-04 and FM-09
 * spurious pulses): the seeded generator is reproducible, a dropout takes
 * exactly the pulses it covers and they stay lost, spurious pulses have the
 * stated mean, and the frames the unit receives carry these effects only
 * from the onset.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hwio.h"
#include "pulse_fault.h"

#define PERIOD_S 0.002

static void test_rng_is_reproducible_and_seed_dependent(void **state)
{
    (void)state;
    fault_rng_t a;
    fault_rng_t b;
    fault_rng_t c;
    fault_rng_seed(&a, 1u, 1u);
    fault_rng_seed(&b, 1u, 1u);
    fault_rng_seed(&c, 2u, 1u);
    int differ = 0;
    for (int i = 0; i < 1000; ++i) {
        const double u = fault_rng_uniform(&a);
        assert_true(u > 0.0 && u < 1.0); /* log(u) is always finite */
        assert_true(u == fault_rng_uniform(&b));
        differ |= u != fault_rng_uniform(&c);
    }
    assert_true(differ);
}

static void test_streams_of_one_seed_are_independent(void **state)
{
    (void)state;
    fault_rng_t s1;
    fault_rng_t s2;
    fault_rng_seed(&s1, 7u, 1u);
    fault_rng_seed(&s2, 7u, 2u);
    int same = 0;
    for (int i = 0; i < 1000; ++i) {
        same += fault_rng_uniform(&s1) == fault_rng_uniform(&s2);
    }
    assert_int_equal(same, 0);
}

/* Sample mean of n draws within 4 standard errors of the Poisson mean. */
static void check_poisson_mean(double mean)
{
    fault_rng_t r;
    fault_rng_seed(&r, 11u, 1u);
    const int n = 20000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        sum += (double)fault_rng_poisson(&r, mean);
    }
    const double se = sqrt(mean / (double)n);
    if (fabs(sum / (double)n - mean) > 4.0 * se) {
        fail_msg("Poisson(%g): sample mean %g", mean, sum / (double)n);
    }
}

static void test_poisson_draws_have_the_stated_mean(void **state)
{
    (void)state;
    check_poisson_mean(0.2);
    check_poisson_mean(4.0);   /* 2000 Hz over 2 ms: the default noise */
    check_poisson_mean(29.0);  /* last exact mean */
    check_poisson_mean(200.0); /* normal approximation */
    fault_rng_t r;
    fault_rng_seed(&r, 1u, 1u);
    assert_int_equal(fault_rng_poisson(&r, 0.0), 0);
    assert_int_equal(fault_rng_poisson(&r, -3.0), 0);
}

static void test_dropout_takes_the_pulses_it_covers(void **state)
{
    (void)state;
    pulse_dropout_t d;
    pulse_dropout_init(&d, 1u);
    /* onset 1.0005 s, 0.5 ms dropouts, gaps far longer than the test */
    const double lost = pulse_dropout_lost_s(&d, 1.0005, 0.0005, 100.0, 0.999, 1.001);
    assert_true(fabs(lost - 0.0005) < 1e-12);
    assert_int_equal(pulse_after_dropout(160u, lost, PERIOD_S), 120u); /* a quarter lost */
    /* the next period: no dropout, nothing made up */
    assert_true(pulse_dropout_lost_s(&d, 1.0005, 0.0005, 100.0, 1.001, 1.003) == 0.0);
    assert_int_equal(pulse_after_dropout(160u, 0.0, PERIOD_S), 160u);
}

static void test_dropout_longer_than_a_period_reads_zero(void **state)
{
    (void)state;
    pulse_dropout_t d;
    pulse_dropout_init(&d, 1u);
    /* a 5 ms dropout from 1.0 s spans periods 1.000-1.002-1.004 fully */
    double l1 = pulse_dropout_lost_s(&d, 1.0, 0.005, 100.0, 1.0, 1.002);
    double l2 = pulse_dropout_lost_s(&d, 1.0, 0.005, 100.0, 1.002, 1.004);
    double l3 = pulse_dropout_lost_s(&d, 1.0, 0.005, 100.0, 1.004, 1.006);
    assert_int_equal(pulse_after_dropout(160u, l1, PERIOD_S), 0u);
    assert_int_equal(pulse_after_dropout(160u, l2, PERIOD_S), 0u);
    assert_true(fabs(l3 - 0.001) < 1e-12); /* ends half-way through the third */
    assert_int_equal(pulse_after_dropout(160u, l3, PERIOD_S), 80u);
}

static void test_dropout_gaps_have_the_stated_mean(void **state)
{
    (void)state;
    pulse_dropout_t d;
    pulse_dropout_init(&d, 3u);
    const double dur = 0.0005;
    const double gap = 0.05;
    double lost = 0.0;
    const long periods = 500000; /* 1000 s */
    for (long k = 0; k < periods; ++k) {
        lost += pulse_dropout_lost_s(&d, 0.0, dur, gap, (double)k * PERIOD_S,
                                     (double)(k + 1) * PERIOD_S);
    }
    /* share of time without signal: dur / (dur + mean gap) */
    const double want = dur / (dur + gap);
    const double got = lost / ((double)periods * PERIOD_S);
    if (fabs(got - want) > 0.05 * want) {
        fail_msg("dropout share %g, expected %g", got, want);
    }
}

static void test_noise_adds_pulses_and_saturates(void **state)
{
    (void)state;
    fault_rng_t r;
    fault_rng_seed(&r, 5u, 1u);
    double extra = 0.0;
    const int n = 10000;
    for (int i = 0; i < n; ++i) {
        const uint16_t c = pulse_with_noise(&r, 100u, 2000.0, PERIOD_S);
        assert_true(c >= 100u); /* a counter only counts up */
        extra += (double)(c - 100u);
    }
    assert_true(fabs(extra / (double)n - 4.0) < 4.0 * sqrt(4.0 / (double)n));
    assert_int_equal(pulse_with_noise(&r, 65530u, 1e6, PERIOD_S), 65535u);
}

/* The frames the unit receives: counts of a wheel at a constant speed,
 * with the given fault onsets. */
typedef struct frames {
    uint16_t wheel[400];
    uint16_t nose[400];
} frames_t;

static void sample_frames(const scenario_t *sc, frames_t *fr)
{
    plant_state_t s;
    memset(&s, 0, sizeof s);
    hwio_state_t h;
    hwio_init(&h, &s);
    pulse_faults_t pf;
    pulse_faults_init(&pf, (uint32_t)sc->fault_params.fault_seed);
    const double omega = 125.0; /* rad/s: 70 m/s on 0.56 m */
    for (int k = 0; k < 400; ++k) {
        const double t = (double)(k + 1) * PERIOD_S;
        s.main_angle_rad = omega * t;
        s.nose_angle_rad = omega * t;
        abs_frame_t f;
        hwio_sample(&h, sc, &s, 0.1, 1.0, t, &f);
        pulse_faults_apply(&pf, sc, t, PERIOD_S, &f);
        fr->wheel[k] = f.wheel_pulses;
        fr->nose[k] = f.nose_pulses;
    }
}

static long sum_from(const uint16_t *c, int from, int to)
{
    long s = 0;
    for (int k = from; k < to; ++k) {
        s += c[k];
    }
    return s;
}

static void test_frames_lose_pulses_only_from_the_dropout_onset(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    static frames_t clean;
    static frames_t bad;
    sample_frames(&sc, &clean);
    sc.faults.main_sensor_dropout_time_s = 0.401; /* inside period 200, [0.400, 0.402) */
    sample_frames(&sc, &bad);
    assert_memory_equal(clean.wheel, bad.wheel, 200 * sizeof clean.wheel[0]);
    assert_memory_equal(clean.nose, bad.nose, sizeof clean.nose); /* the nose is not affected */
    /* the first dropout covers 0.5 ms of the period at 81.5 pulses/ms */
    assert_true(abs((int)clean.wheel[200] - (int)bad.wheel[200] - 41) <= 1);
    const long lost = sum_from(clean.wheel, 200, 400) - sum_from(bad.wheel, 200, 400);
    /* 0.4 s of dropouts of 0.5 ms, mean gap 50 ms: ~8 dropouts of ~41 pulses */
    assert_true(lost > 41 * 3 && lost < 41 * 20);
}

static void test_noise_frames_are_reproducible_per_seed(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.faults.main_sensor_noise_time_s = 0.2;
    sc.faults.nose_sensor_noise_time_s = 0.4;
    static frames_t a;
    static frames_t b;
    static frames_t clean;
    static scenario_t sc0;
    scenario_default(&sc0);
    sample_frames(&sc0, &clean);
    sample_frames(&sc, &a);
    sample_frames(&sc, &b);
    assert_memory_equal(&a, &b, sizeof a);
    assert_memory_equal(clean.wheel, a.wheel, 99 * sizeof a.wheel[0]);
    assert_memory_equal(clean.nose, a.nose, 199 * sizeof a.nose[0]);
    /* 2000 Hz over 301 (wheel) and 201 (nose) periods: ~4 per period */
    const long extra_w = sum_from(a.wheel, 99, 400) - sum_from(clean.wheel, 99, 400);
    const long extra_n = sum_from(a.nose, 199, 400) - sum_from(clean.nose, 199, 400);
    assert_true(labs(extra_w - 4 * 301) < 4 * 35);
    assert_true(labs(extra_n - 4 * 201) < 4 * 29);
    sc.fault_params.fault_seed = 2;
    sample_frames(&sc, &b);
    assert_true(memcmp(&a, &b, sizeof a) != 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rng_is_reproducible_and_seed_dependent),
        cmocka_unit_test(test_streams_of_one_seed_are_independent),
        cmocka_unit_test(test_poisson_draws_have_the_stated_mean),
        cmocka_unit_test(test_dropout_takes_the_pulses_it_covers),
        cmocka_unit_test(test_dropout_longer_than_a_period_reads_zero),
        cmocka_unit_test(test_dropout_gaps_have_the_stated_mean),
        cmocka_unit_test(test_noise_adds_pulses_and_saturates),
        cmocka_unit_test(test_frames_lose_pulses_only_from_the_dropout_onset),
        cmocka_unit_test(test_noise_frames_are_reproducible_per_seed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
