/* search_opt.c -- one start of `skidproof search` with NLopt (see
 * search_cli.h).
 *
 * NLopt minimises: the cost of search_objective_value, the margin itself
 * or the negative locked time. Its global algorithms sample the whole box
 * and the local one then refines the best of them; the polish is what
 * lands a worst case that sits on a bound (most of them do: less
 * friction, more mass, more speed are each worse) exactly on it, which the
 * global algorithms approach but never reach. The optimiser's own best
 * point is not used: the start keeps its own, the lowest cost it was told,
 * so the global phase's result does not depend on what NLopt returns when
 * it stops early. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <nlopt.h>

#include "cli.h"
#include "run_one.h"
#include "search_cli.h"

/* The polish's first steps: a tenth of each side, large enough to reach
 * a bound from the global best in a few steps, and its end: steps a
 * 1e-4th of a side, below any input resolution that matters. */
#define SEARCH_LOCAL_STEP 0.1
#define SEARCH_LOCAL_XTOL 1.0e-4
#define SEARCH_MESSAGES_MAX 3 /* failed evaluations of a start reported on stderr */

typedef struct start_ctx {
    const search_spec_t *spec;
    size_t start;
    search_phase_t phase;
    search_sink_fn sink;
    void *sink_ctx;
    nlopt_opt opt;         /* the phase running */
    size_t phase_budget;   /* its share of the evaluations */
    size_t phase_evals;
    size_t evals;
    size_t failures;
    double best_cost;
    double best_x[DISPERSION_MAX];
} start_ctx_t;

/* Simulate point x (a copy, integer keys rounded) as a Monte-Carlo sample
 * with those values would be. */
static void evaluate(start_ctx_t *c, const double *x, search_eval_t *e)
{
    static scenario_file_t f;
    static sim_summary_t s;
    char msg[RUN_ERR_MAX];
    mc_sample_status_t status = MC_SAMPLE_OK;
    if (mc_spec_sample(&c->spec->box, x, &f, msg, sizeof msg) != 0) {
        status = MC_SAMPLE_INVALID;
    } else if (sim_run(&f.sc, NULL, NULL, &s, msg, sizeof msg) != SIM_OK) {
        status = MC_SAMPLE_SIM_FAILED;
    }
    /* the rows of evals.csv say which points failed; the first few
     * messages say why */
    if (status != MC_SAMPLE_OK && c->failures++ < SEARCH_MESSAGES_MAX) {
        (void)fprintf(stderr, "skidproof: search: start %zu, its evaluation %zu: %s: %s\n",
                      c->start, c->evals, status == MC_SAMPLE_INVALID ? "values refused"
                                                                       : "simulation failed",
                      msg);
    }
    search_eval_fill(e, c->spec, c->start, c->phase, x, status, &s);
}

/* The nlopt_func: derivative-free algorithms pass no gradient (grad is
 * not const only because nlopt_func's type says so). */
static double cost_of(unsigned n, const double *x_in,
                      double *grad, // NOLINT(readability-non-const-parameter)
                      void *data)
{
    (void)grad;
    start_ctx_t *c = data;
    if (c->phase_evals >= c->phase_budget) {
        /* CRS2 tries a few more points than maxeval before it looks at
         * the count; the share is a hard limit, so the point is neither
         * simulated nor recorded, and the phase ends FORCED_STOP */
        (void)nlopt_force_stop(c->opt);
        return SEARCH_FAILED_COST;
    }
    c->phase_evals++;
    double x[DISPERSION_MAX];
    memcpy(x, x_in, n * sizeof x[0]);
    search_spec_round(c->spec, x);
    search_eval_t e;
    evaluate(c, x, &e);
    c->sink(&e, c->sink_ctx);
    c->evals++;
    if (e.cost < c->best_cost) {
        c->best_cost = e.cost;
        memcpy(c->best_x, x, n * sizeof x[0]);
    }
    return e.cost;
}

const char *search_result_name(int code)
{
    if (code == 0) {
        return "not run";
    }
    const char *name = nlopt_result_to_string((nlopt_result)code);
    return name != NULL ? name : "unknown";
}

int search_check_algorithms(const search_spec_t *spec, char *err, size_t err_len)
{
    const char *names[] = {spec->algorithm, spec->local_algorithm};
    for (size_t i = 0; i < 2; i++) {
        if (strcmp(names[i], "none") != 0 && (int)nlopt_algorithm_from_string(names[i]) < 0) {
            int major = 0;
            int minor = 0;
            int bugfix = 0;
            nlopt_version(&major, &minor, &bugfix);
            (void)snprintf(err, err_len, "%s: algorithm %s: not in this NLopt (%d.%d.%d)",
                           spec->box.path, names[i], major, minor, bugfix);
            return -1;
        }
    }
    return 0;
}

/* One phase: algorithm name over the box from x, at most evals
 * evaluations. The nlopt_result, or a negative one NLopt gave for the
 * set-up. */
static int run_phase(start_ctx_t *c, const char *name, size_t evals, const double *step,
                     double *x)
{
    const dispersion_t *d = &c->spec->box.disp;
    unsigned n = (unsigned)d->count;
    nlopt_opt opt = nlopt_create(nlopt_algorithm_from_string(name), n);
    if (opt == NULL) {
        return NLOPT_OUT_OF_MEMORY;
    }
    c->opt = opt;
    c->phase_budget = evals;
    c->phase_evals = 0;
    double lo[DISPERSION_MAX];
    double hi[DISPERSION_MAX];
    double xtol[DISPERSION_MAX];
    for (unsigned i = 0; i < n; i++) {
        lo[i] = d->e[i].lo;
        hi[i] = d->e[i].hi;
        xtol[i] = SEARCH_LOCAL_XTOL * (hi[i] - lo[i]);
    }
    nlopt_result rc = nlopt_set_lower_bounds(opt, lo);
    const nlopt_result set[] = {
        nlopt_set_upper_bounds(opt, hi),
        nlopt_set_min_objective(opt, cost_of, c),
        nlopt_set_maxeval(opt, (int)evals),
        step != NULL ? nlopt_set_initial_step(opt, step) : NLOPT_SUCCESS,
        step != NULL ? nlopt_set_xtol_abs(opt, xtol) : NLOPT_SUCCESS,
    };
    for (size_t i = 0; i < sizeof set / sizeof set[0]; i++) {
        rc = rc < 0 ? rc : set[i];
    }
    if (rc >= 0) {
        double f = 0.0;
        rc = nlopt_optimize(opt, x, &f);
    }
    nlopt_destroy(opt);
    return (int)rc;
}

int search_start_run(const search_spec_t *spec, size_t k, uint32_t nlopt_seed,
                     search_sink_fn sink, void *sink_ctx, search_start_out_t *out, char *err,
                     size_t err_len)
{
    static start_ctx_t c;
    memset(&c, 0, sizeof c);
    memset(out, 0, sizeof *out);
    c.spec = spec;
    c.start = k;
    c.sink = sink;
    c.sink_ctx = sink_ctx;
    c.best_cost = INFINITY;
    size_t global_evals = 0;
    size_t local_evals = 0;
    if (search_spec_budget(spec, k, &global_evals, &local_evals) != 0) {
        (void)snprintf(err, err_len, "%s: more starts than evaluations", spec->box.path);
        return -1;
    }
    const dispersion_t *d = &spec->box.disp;
    double x[DISPERSION_MAX];
    double step[DISPERSION_MAX];
    for (size_t i = 0; i < d->count; i++) {
        x[i] = 0.5 * (d->e[i].lo + d->e[i].hi); /* where DIRECT starts anyway */
        step[i] = SEARCH_LOCAL_STEP * (d->e[i].hi - d->e[i].lo);
    }
    nlopt_srand(nlopt_seed);
    c.phase = SEARCH_PHASE_GLOBAL;
    out->global_code = global_evals > 0 ? run_phase(&c, spec->algorithm, global_evals, NULL, x)
                                        : 0;
    if (out->global_code < 0 && c.evals == 0) {
        (void)snprintf(err, err_len, "start %zu: %s refused the problem: %s", k, spec->algorithm,
                       search_result_name(out->global_code));
        return -1;
    }
    if (local_evals > 0 && c.evals > 0) {
        memcpy(x, c.best_x, d->count * sizeof x[0]);
        c.phase = SEARCH_PHASE_LOCAL;
        out->local_code = run_phase(&c, spec->local_algorithm, local_evals, step, x);
    }
    out->evals = c.evals;
    return 0;
}
