/* test_abs_config.c -- the [abs] INI mapping: SI -> fixed-point fields,
 * table defaults equal abs_params_default, unknown keys and bad values. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "abs_config.h"
#include "abs_unit.h"

static const abs_io_config_t IO = {2000u, 4096u, 560u, 4096u, 340u, 25000u, 20684u};

static void test_table_defaults_match_params_default(void **state)
{
    (void)state;
    abs_params_t p;
    abs_params_default(&p, &IO);
    assert_true(abs_config_key_count >= 20u);
    for (size_t i = 0; i < abs_config_key_count; i++) {
        const abs_config_key_t *k = &abs_config_keys[i];
        double field = abs_config_get(&p, k) * k->to_field;
        double expect = (double)(long)(k->default_si * k->to_field + 0.5);
        assert_true(field == expect);
        assert_true(k->min_si <= k->default_si && k->default_si <= k->max_si);
        assert_non_null(k->description);
    }
    abs_state_t s;
    assert_int_equal(abs_init(&s, &p), ABS_PARAM_OK);
}

static void test_si_conversion(void **state)
{
    (void)state;
    abs_params_t p;
    char err[256];
    abs_params_default(&p, &IO);
    assert_int_equal(abs_config_set(&p, "slip_enter", "0.15", err, sizeof err), 0);
    assert_int_equal(p.slip_enter_q10, 154u);
    assert_int_equal(abs_config_set(&p, "decel_enter_mps2", "20", err, sizeof err), 0);
    assert_int_equal(p.decel_enter_mmps2, 20000u);
    assert_int_equal(abs_config_set(&p, "release_rate_pa_per_s", "5e6", err, sizeof err), 0);
    assert_int_equal(p.release_rate_kpa_per_s, 5000u);
    assert_int_equal(abs_config_set(&p, "hold_s", "0.02", err, sizeof err), 0);
    assert_int_equal(p.hold_ms, 20u);
    assert_int_equal(abs_config_set(&p, "window_periods", "16", err, sizeof err), 0);
    assert_int_equal(p.window_periods, 16u);
}

static void test_errors(void **state)
{
    (void)state;
    abs_params_t p;
    char err[256];
    abs_params_default(&p, &IO);
    abs_params_t before = p;
    assert_int_equal(abs_config_set(&p, "slip_entr", "0.15", err, sizeof err), 1);
    assert_non_null(strstr(err, "slip_entr"));
    assert_int_equal(abs_config_set(&p, "slip_enter", "0.15x", err, sizeof err), 2);
    assert_int_equal(abs_config_set(&p, "slip_enter", "0.6", err, sizeof err), 2);
    assert_non_null(strstr(err, "out of range"));
    assert_int_equal(abs_config_set(&p, "decel_enter_mps2", "1.9", err, sizeof err), 2);
    assert_non_null(strstr(err, "m/s2"));
    assert_int_equal(abs_config_set(&p, "hold_s", "nan", err, sizeof err), 2);
    assert_memory_equal(&p, &before, sizeof p); /* nothing changed */
    /* cross-field order is left to abs_init */
    assert_int_equal(abs_config_set(&p, "slip_exit", "0.2", err, sizeof err), 0);
    abs_state_t s;
    assert_int_equal(abs_init(&s, &p), ABS_PARAM_SLIP);
}

/* Each key's static range (abs_param_table.h): its ends are accepted and
 * land on the row's field bounds, one step beyond is refused, and abs_init
 * accepts the ends unless a relation to another key forbids them. */
static void test_every_key_range_ends(void **state)
{
    (void)state;
    char err[256], text[64];
    for (size_t i = 0; i < abs_config_key_count; i++) {
        const abs_config_key_t *k = &abs_config_keys[i];
        const double ends[2] = {k->min_si, k->max_si};
        for (int e = 0; e < 2; e++) {
            abs_params_t p;
            abs_params_default(&p, &IO);
            (void)snprintf(text, sizeof text, "%.17g", ends[e]);
            assert_int_equal(abs_config_set(&p, k->name, text, err, sizeof err), 0);
            const double field = abs_config_get(&p, k) * k->to_field;
            assert_true(fabs(field - ends[e] * k->to_field) < 1e-6);
            const double beyond = e == 0 ? ends[0] - 1.0 / k->to_field : ends[1] + 1.0 / k->to_field;
            (void)snprintf(text, sizeof text, "%.17g", beyond);
            if (beyond >= 0.0) {
                assert_int_equal(abs_config_set(&p, k->name, text, err, sizeof err), 2);
            }
            abs_state_t s;
            const int rc = abs_init(&s, &p);
            const abs_config_key_t *bad = abs_config_first_violation(&p, err, sizeof err);
            /* a refusal is either a broken relation (named) or the
             * quantization / derived-constant groups, never a range */
            assert_true(rc == ABS_PARAM_OK || bad != NULL || rc == ABS_PARAM_QUANT ||
                        rc == ABS_PARAM_SCALING);
        }
    }
}

/* A broken relation names both keys with their SI values. */
static void test_first_violation_names_both_keys(void **state)
{
    (void)state;
    abs_params_t p;
    char err[256];
    abs_params_default(&p, &IO);
    assert_null(abs_config_first_violation(&p, err, sizeof err));
    assert_int_equal(abs_config_set(&p, "apply_rate_pa_per_s", "1e6", err, sizeof err), 0);
    const abs_config_key_t *k = abs_config_first_violation(&p, err, sizeof err);
    assert_non_null(k);
    assert_string_equal(k->name, "apply_rate_pa_per_s");
    assert_non_null(strstr(err, "at least reapply_rate_pa_per_s (1.5e+07 Pa/s)"));
    abs_state_t s;
    assert_int_equal(abs_init(&s, &p), ABS_PARAM_PRESSURE);
    abs_params_default(&p, &IO);
    assert_int_equal(abs_config_set(&p, "ref_fault_decel_mps2", "9", err, sizeof err), 0);
    k = abs_config_first_violation(&p, err, sizeof err);
    assert_non_null(k);
    assert_string_equal(k->name, "ref_fault_decel_mps2");
    assert_int_equal(abs_init(&s, &p), ABS_PARAM_SPEED);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_defaults_match_params_default),
        cmocka_unit_test(test_si_conversion),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_every_key_range_ends),
        cmocka_unit_test(test_first_violation_names_both_keys),
    };
    return cmocka_run_group_tests_name("abs_config", tests, NULL, NULL);
}
