/*
 * test_sim_trace_loads.c -- the trace's gear and tyre columns hold what
 * their names say: the strut strokes are the strokes the strut force model
 * turns into the traced strut forces, the main tyre force is mu(slip) times
 * the main normal load, and the unbraked nose tyre only carries its rolling
 * resistance and the slowing wheel's inertia. Each check compares a column
 * with the plant's model evaluated on other columns, so a column that held
 * another gear's value, or another quantity, fails it.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "sim.h"
#include "strut.h"
#include "test_scenarios.h"

/* The first trace row of a run, and how many rows there were. */
typedef struct first_row {
    sim_trace_row_t row;
    int rows;
} first_row_t;

static int keep_first(const sim_trace_row_t *row, void *ctx)
{
    first_row_t *f = ctx;
    if (f->rows++ == 0) {
        f->row = *row;
    }
    return 0;
}

static void assert_rel(double got, double want, double rel, const char *what)
{
    if (!(fabs(got - want) <= rel * fabs(want))) {
        fail_msg("%s: %.6g, expected %.6g within %.1f %%", what, got, want, 100.0 * rel);
    }
}

/* Start at rest in static equilibrium on both gears (plant_init's
 * on_ground): after one control period the struts have not moved, so
 * damping is nil and each strut force is its gas spring at the traced
 * stroke. The main and nose springs differ by a factor of about four at
 * these strokes, so swapped stroke columns fail by far. */
static void test_strokes_give_the_traced_strut_forces_at_rest(void **state)
{
    (void)state;
    static scenario_t sc;
    scenario_default(&sc);
    sc.initial.on_ground = 1;
    sc.initial.ground_speed_mps = 5.0; /* a dynamic pressure 0.5 % of the landing's */
    sc.sim.trace_decimation = 1;
    first_row_t f = {0};
    sim_summary_t s;
    char err[256];
    assert_int_equal(sim_run_single(&sc, keep_first, &f, &s, err, sizeof err), SIM_OK);
    assert_true(f.rows > 0);
    const sim_trace_row_t *r = &f.row;
    const plant_params_t *p = &sc.plant;
    assert_true(r->main_strut_stroke_m > 0.0 && r->main_strut_stroke_m < p->main_strut.stroke_max_m);
    assert_true(r->nose_strut_stroke_m > 0.0 && r->nose_strut_stroke_m < p->nose_strut.stroke_max_m);
    assert_rel(strut_spring_force(&p->main_strut, r->main_strut_stroke_m), r->main_strut_force_n,
               0.01, "main spring at the traced main stroke");
    assert_rel(strut_spring_force(&p->nose_strut, r->nose_strut_stroke_m), r->nose_strut_force_n,
               0.01, "nose spring at the traced nose stroke");
}

/* Every row of a landing: a strut carries force exactly when it is
 * compressed, never beyond its stroke limit. */
typedef struct stroke_watch {
    const plant_params_t *p;
    int airborne_rows;  /* main gear off the runway */
    int bad;
    double bad_t;
} stroke_watch_t;

static int watch_strokes(const sim_trace_row_t *r, void *ctx)
{
    stroke_watch_t *w = ctx;
    int main_ok = (r->main_strut_stroke_m > 0.0) == (r->main_strut_force_n > 0.0) &&
                  r->main_strut_stroke_m >= 0.0 &&
                  r->main_strut_stroke_m < w->p->main_strut.stroke_max_m;
    int nose_ok = (r->nose_strut_stroke_m > 0.0) == (r->nose_strut_force_n > 0.0) &&
                  r->nose_strut_stroke_m >= 0.0 &&
                  r->nose_strut_stroke_m < w->p->nose_strut.stroke_max_m;
    if (!(main_ok && nose_ok) && !w->bad) {
        w->bad = 1;
        w->bad_t = r->time_s;
    }
    w->airborne_rows += r->main_strut_stroke_m == 0.0;
    return 0;
}

static void test_strokes_zero_exactly_when_the_gear_is_unloaded(void **state)
{
    (void)state;
    plant_params_t p; /* scenarios/dry_on.ini keeps the default gear */
    plant_params_default(&p);
    stroke_watch_t w = {&p, 0, 0, 0.0};
    sim_summary_t s;
    test_run_scenario_traced("scenarios/dry_on.ini", watch_strokes, &w, &s);
    if (w.bad) {
        fail_msg("stroke and strut force disagree at t = %.3f s", w.bad_t);
    }
    assert_true(w.airborne_rows > 0); /* the run starts before touchdown */
}

/* Over a braked stop, on every row above 10 m/s once the gear's
 * touchdown spin-up is over (0.3 s main, 0.5 s nose, from its first load):
 * the main tyre force is mu(slip) N: within 0.5 % on nine rows in ten, and
 * within 3 % of the peak friction while the wheel speed changes fast (brake
 * onset, skids: the wheel step's implicit correction); the nose tyre force is the nose
 * wheel's rolling resistance less the torque that slows its inertia with
 * the aircraft, within 5 % of the rolling resistance, and a few per cent of
 * the main tyre force at most while braking. */
typedef struct tyre_watch {
    const plant_params_t *p;
    double main_td_s;   /* first row with main (nose) normal load, -1 before */
    double nose_td_s;
    int main_rows;
    int main_exact;     /* rows with |F - mu N| <= 0.5 % of mu N */
    int nose_rows;
    double worst_main;  /* |F - mu N| / (mu_peak N) */
    double worst_nose;  /* |F - expected| / (C_rr N) */
    double worst_share; /* nose force / main force while braking at full pedal */
} tyre_watch_t;

static void watch_main_tyre(tyre_watch_t *w, const sim_trace_row_t *r)
{
    double mu_n = r->main_mu * r->main_normal_n;
    double e = fabs(r->main_tyre_friction_n - mu_n);
    w->worst_main = fmax(w->worst_main, e / (r->mu_peak_available * r->main_normal_n));
    w->main_exact += e <= 5e-3 * fabs(mu_n);
    w->main_rows++;
}

static void watch_nose_tyre(tyre_watch_t *w, const sim_trace_row_t *r)
{
    const plant_wheel_params_t *nw = &w->p->nose_wheel;
    double roll_n = nw->rolling_resistance * r->nose_normal_n;
    double decel = r->decel_g * w->p->env.gravity_mps2;
    double inertia_n = nw->inertia_kgm2 * decel / (nw->radius_m * nw->radius_m);
    w->worst_nose = fmax(w->worst_nose, fabs(r->nose_tyre_friction_n - (roll_n - inertia_n)) / roll_n);
    w->nose_rows++;
    if (r->pedal_demand >= 1.0 && r->main_tyre_friction_n > 0.0) {
        w->worst_share = fmax(w->worst_share, fabs(r->nose_tyre_friction_n) / r->main_tyre_friction_n);
    }
}

static int watch_tyres(const sim_trace_row_t *r, void *ctx)
{
    tyre_watch_t *w = ctx;
    if (w->main_td_s < 0.0 && r->main_normal_n > 0.0) {
        w->main_td_s = r->time_s;
    }
    if (w->nose_td_s < 0.0 && r->nose_normal_n > 0.0) {
        w->nose_td_s = r->time_s;
    }
    if (r->ground_speed_mps <= 10.0) {
        return 0;
    }
    if (r->main_normal_n > 0.0 && r->time_s > w->main_td_s + 0.3) {
        watch_main_tyre(w, r);
    }
    if (r->nose_normal_n > 0.0 && r->time_s > w->nose_td_s + 0.5) {
        watch_nose_tyre(w, r);
    }
    return 0;
}

static void check_tyres(const char *path)
{
    plant_params_t p; /* the runway scenarios keep the default wheels */
    plant_params_default(&p);
    tyre_watch_t w;
    memset(&w, 0, sizeof w);
    w.p = &p;
    w.main_td_s = -1.0;
    w.nose_td_s = -1.0;
    sim_summary_t s;
    test_run_scenario_traced(path, watch_tyres, &w, &s);
    assert_true(w.main_rows > 100 && w.nose_rows > 100);
    if (w.main_exact < 0.9 * w.main_rows) {
        fail_msg("%s: main tyre force within 0.5 %% of mu N on only %d of %d rows", path, w.main_exact,
                 w.main_rows);
    }
    if (w.worst_main > 0.03) {
        fail_msg("%s: main tyre force off mu N by %.3f of the peak friction", path, w.worst_main);
    }
    if (w.worst_nose > 0.05) {
        fail_msg("%s: nose tyre force off its rolling resistance by %.3f", path, w.worst_nose);
    }
    if (w.worst_share > 0.05) {
        fail_msg("%s: nose tyre force %.3f of the main one while braking", path, w.worst_share);
    }
}

static void test_tyre_forces_dry(void **state)
{
    (void)state;
    check_tyres("scenarios/dry_on.ini");
}

static void test_tyre_forces_snow(void **state)
{
    (void)state;
    check_tyres("scenarios/snow_on.ini");
}

/* The load columns come after every earlier column (readers by position
 * and traces compared across versions keep their columns), in this order
 * and with these units. */
static void test_load_columns_are_appended_last(void **state)
{
    (void)state;
    static const char *const names[4][2] = {
        {"main_strut_stroke_m", "m"},
        {"nose_strut_stroke_m", "m"},
        {"main_tyre_friction_n", "N"},
        {"nose_tyre_friction_n", "N"},
    };
    const size_t n = sim_trace_column_count;
    assert_true(n > 4);
    assert_string_equal(sim_trace_columns[n - 5].name, "modulating");
    for (size_t i = 0; i < 4; i++) {
        assert_string_equal(sim_trace_columns[n - 4 + i].name, names[i][0]);
        assert_string_equal(sim_trace_columns[n - 4 + i].unit, names[i][1]);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_strokes_give_the_traced_strut_forces_at_rest),
        cmocka_unit_test(test_strokes_zero_exactly_when_the_gear_is_unloaded),
        cmocka_unit_test(test_tyre_forces_dry),
        cmocka_unit_test(test_tyre_forces_snow),
        cmocka_unit_test(test_load_columns_are_appended_last),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
