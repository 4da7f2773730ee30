/*
 * test_plant_friction.c -- mu(slip) shape, presets, table, slip guard, wet
 * runway speed factor and hydroplaning patch (src/plant/friction.c).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>

#include "friction.h"
#include "plant_error.h"
#include "plant_params.h"

/* cmocka 1.1 only compares floats: a double comparison that reports both values. */
#define assert_close(a, b, tol) check_close((a), (b), (tol), #a, __FILE__, __LINE__)
static void check_close(double a, double b, double tol, const char *what, const char *file,
                        int line)
{
    if (!(fabs(a - b) <= tol)) {
        print_error("%s:%d: %s = %.12g, expected %.12g +- %.3g\n", file, line, what, a, b, tol);
        fail();
    }
}

static const double presets[4] = {0.8, 0.6, 0.4, 0.2};

/* Argmax and max of mu over slip 0..1 on a fine grid. */
static void scan_peak(const plant_friction_params_t *f, double mu_max, double *s_pk, double *mu_pk)
{
    *s_pk = 0.0;
    *mu_pk = -1.0;
    for (int i = 0; i <= 100000; ++i) {
        double s = (double)i * 1e-5;
        double mu = mu_of_slip(f, s, mu_max);
        assert_true(mu >= 0.0 && mu <= mu_max);
        if (mu > *mu_pk) {
            *mu_pk = mu;
            *s_pk = s;
        }
    }
}

static void test_mu_peak_position_and_value_per_preset(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    for (int k = 0; k < 4; ++k) {
        plant_params_set_runway(&p, presets[k]);
        const plant_friction_params_t *f = &p.friction;
        double s_pk;
        double mu_pk;
        scan_peak(f, presets[k], &s_pk, &mu_pk);
        assert_close(s_pk, f->slip_peak, 1e-4);
        assert_close(mu_pk, presets[k], 1e-12);
        assert_true(f->slip_peak >= 0.05 && f->slip_peak <= 0.2);
        assert_close(mu_of_slip(f, 0.0, presets[k]), 0.0, 1e-15);
        assert_close(mu_of_slip(f, 1.0, presets[k]), f->locked_ratio * presets[k], 1e-12);
        assert_true(f->locked_ratio >= 0.5 && f->locked_ratio <= 0.8);
    }
}

static void test_mu_rises_to_peak_then_falls(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    const plant_friction_params_t *f = &p.friction;
    double prev = mu_of_slip(f, 0.0, 0.8);
    for (int i = 1; i <= 1000; ++i) {
        double s = (double)i * 1e-3;
        double mu = mu_of_slip(f, s, 0.8);
        if (s <= f->slip_peak) {
            assert_true(mu >= prev);
        } else {
            assert_true(mu <= prev + 1e-15);
        }
        prev = mu;
    }
}

static void test_mu_is_odd_in_slip(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    for (int i = 0; i <= 100; ++i) {
        double s = (double)i * 0.01;
        assert_close(mu_of_slip(&p.friction, -s, 0.6), -mu_of_slip(&p.friction, s, 0.6),
                           1e-15);
    }
}

static void test_mu_slope_matches_finite_difference(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    for (int m = 0; m < 2; ++m) {
        p.friction.model = m == 0 ? PLANT_MU_SHAPE : PLANT_MU_TABLE;
        for (int i = 1; i < 99; ++i) {
            double s = (double)i * 0.01 + 0.0031; /* off the table knots */
            double h = 1e-7;
            double fd = (mu_ratio_of_slip(&p.friction, s + h) - mu_ratio_of_slip(&p.friction, s - h)) /
                        (2.0 * h);
            assert_close(mu_ratio_slope(&p.friction, s), fd, 1e-5);
        }
    }
}

static void test_mu_table_sldemo_peak_at_0_2(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    p.friction.model = PLANT_MU_TABLE;
    assert_int_equal(plant_params_check(&p), 0);
    double s_pk;
    double mu_pk;
    scan_peak(&p.friction, 0.4, &s_pk, &mu_pk);
    assert_close(s_pk, 0.2, 1e-9);
    assert_close(mu_pk, 0.4, 1e-12);
    assert_close(mu_peak_slip(&p.friction), 0.2, 1e-12);
    assert_close(mu_of_slip(&p.friction, 1.0, 0.4), 0.7 * 0.4, 1e-12);
}

static void test_mu_table_malformed_is_refused(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    p.friction.model = PLANT_MU_TABLE;
    p.friction.table_slip[5] = p.friction.table_slip[4]; /* not increasing */
    assert_int_equal(plant_params_check(&p), PLANT_ERR_PARAM_TABLE);
    plant_params_default(&p);
    p.friction.model = PLANT_MU_TABLE;
    p.friction.table_count = 1;
    assert_int_equal(plant_params_check(&p), PLANT_ERR_PARAM_TABLE);
}

static void test_slip_bounded_and_guarded_near_standstill(void **state)
{
    (void)state;
    assert_close(slip_of(0.0, 0.0, 1.0), 0.0, 0.0);
    assert_close(slip_of(0.5, 0.0, 1.0), 0.5, 1e-15); /* guard denominator */
    assert_close(slip_of(50.0, 0.0, 1.0), 1.0, 1e-15);
    assert_close(slip_of(50.0, 45.0, 1.0), 0.1, 1e-15);
    assert_close(slip_of(10.0, 40.0, 1.0), -1.0, 0.0); /* clamped */
    for (int i = 0; i < 200; ++i) {
        double s = slip_of(0.01 * (double)i, 0.013 * (double)i, 0.5);
        assert_true(s >= -1.0 && s <= 1.0);
    }
}

static void test_wet_runway_mu_falls_with_speed(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    plant_params_set_runway(&p, 0.69);
    p.friction.wet_speed_enabled = 1;
    assert_close(mu_max_at(&p.friction, 0.0, 0.0), 0.69, 1e-12);
    assert_close(mu_max_at(&p.friction, 0.0, p.friction.wet_ref_speed_mps),
                       0.69 * p.friction.wet_ratio_at_ref, 1e-12);
    double prev = 1.0;
    for (int v = 0; v <= 80; ++v) {
        double mu = mu_max_at(&p.friction, 0.0, (double)v);
        assert_true(mu <= prev && mu > 0.0);
        prev = mu;
    }
}

static void test_hydroplaning_patch_lowers_mu_on_patch_only(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    p.friction.patch_enabled = 1;
    double start = p.friction.patch_start_m;
    double len = p.friction.patch_length_m;
    assert_close(mu_max_at(&p.friction, start - 1.0, 50.0), 0.8, 0.0);
    assert_close(mu_max_at(&p.friction, start + 0.5 * len, 50.0),
                       p.friction.patch_mu_max_peak, 0.0);
    assert_close(mu_max_at(&p.friction, start + len + 1.0, 50.0), 0.8, 0.0);
}

/* PR-01 shape (proved over the reals: friction.h PR_01_rising / PR_01_falling):
 * in double arithmetic mu_shape is non-decreasing on [-slip_peak, slip_peak]
 * and |mu| non-increasing in |slip| beyond the peak, on either side, for
 * peak slips and locked ratios across plant_params_check's ranges. Adjacent
 * points of a dense grid (plus the doubles next to the peak), compared
 * exactly: no rounding tolerance is needed here. */
static void check_shape_monotone(double sp, double r)
{
    const int n = 20000;
    double prev_s = -1.25;
    double prev = mu_shape(prev_s, sp, r);
    for (int i = 1; i <= n; ++i) {
        double s = -1.25 + 2.5 * (double)i / (double)n;
        double mu = mu_shape(s, sp, r);
        if (prev_s >= -sp && s <= sp) {
            assert_true(prev <= mu); /* rising through zero up to the peak */
        } else if (prev_s >= sp) {
            assert_true(mu <= prev); /* falling beyond the positive peak */
        } else if (s <= -sp) {
            assert_true(mu <= prev); /* mu from -locked_ratio down to -1: |mu| rising to the peak */
        }
        prev_s = s;
        prev = mu;
    }
    /* around the peaks, step by step through neighbouring doubles */
    for (int side = -1; side <= 1; side += 2) {
        double pk = (double)side * sp;
        double a = pk;
        double b = pk;
        for (int k = 0; k < 64; ++k) {
            double a1 = nextafter(a, 0.0);        /* towards zero: rising side */
            double b1 = nextafter(b, 2.0 * pk);   /* away from zero: falling side */
            assert_true(fabs(mu_shape(a1, sp, r)) <= fabs(mu_shape(a, sp, r)));
            assert_true(fabs(mu_shape(b1, sp, r)) <= fabs(mu_shape(b, sp, r)));
            a = a1;
            b = b1;
        }
        assert_true(mu_shape(pk, sp, r) == (double)side);
    }
}

static void test_PR_01_shape_monotone(void **state)
{
    (void)state;
    static const double peaks[] = {0.04, 0.05, 0.08, 0.1, 0.12, 0.15, 0.2, 0.25};
    static const double locked[] = {0.45, 0.5, 0.6, 0.7, 0.8, 0.85};
    for (size_t i = 0; i < sizeof peaks / sizeof peaks[0]; ++i) {
        for (size_t j = 0; j < sizeof locked / sizeof locked[0]; ++j) {
            check_shape_monotone(peaks[i], locked[j]);
        }
    }
    /* and through the parameter block, for each runway preset */
    plant_params_t p;
    plant_params_default(&p);
    for (int k = 0; k < 4; ++k) {
        plant_params_set_runway(&p, presets[k]);
        const plant_friction_params_t *f = &p.friction;
        check_shape_monotone(f->slip_peak, f->locked_ratio);
        for (int i = -1000; i <= 1000; ++i) {
            double s = (double)i * 1e-3;
            assert_true(mu_ratio_of_slip(f, s) == mu_shape(s, f->slip_peak, f->locked_ratio));
        }
    }
}

/* The pure functions stay bounded even outside plant_params_check's ranges. */
static void test_pure_functions_clamp_out_of_range_arguments(void **state)
{
    (void)state;
    plant_params_t p;
    plant_params_default(&p);
    assert_close(slip_of(0.0, 0.0, 0.0), 0.0, 0.0);
    assert_close(mu_of_slip(&p.friction, 0.1, -0.5), 0.0, 0.0);
    assert_close(mu_shape(3.0, 0.1, 0.7), 0.7, 1e-15);
    assert_close(mu_shape(-3.0, 0.1, 0.7), -0.7, 1e-15);
    p.friction.mu_max_peak = -0.2;
    assert_close(mu_max_at(&p.friction, 0.0, 10.0), 0.0, 0.0);
    p.friction.model = PLANT_MU_TABLE;
    assert_close(mu_ratio_of_slip(&p.friction, 2.0), 0.7, 1e-15);
    assert_close(mu_ratio_of_slip(&p.friction, -0.2), -1.0, 1e-15);
    assert_close(mu_ratio_slope(&p.friction, -0.02), 8.0, 1e-12); /* (0.4 - 0)/0.05 */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mu_peak_position_and_value_per_preset),
        cmocka_unit_test(test_mu_rises_to_peak_then_falls),
        cmocka_unit_test(test_mu_is_odd_in_slip),
        cmocka_unit_test(test_mu_slope_matches_finite_difference),
        cmocka_unit_test(test_mu_table_sldemo_peak_at_0_2),
        cmocka_unit_test(test_mu_table_malformed_is_refused),
        cmocka_unit_test(test_slip_bounded_and_guarded_near_standstill),
        cmocka_unit_test(test_wet_runway_mu_falls_with_speed),
        cmocka_unit_test(test_hydroplaning_patch_lowers_mu_on_patch_only),
        cmocka_unit_test(test_pure_functions_clamp_out_of_range_arguments),
        cmocka_unit_test(test_PR_01_shape_monotone),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
