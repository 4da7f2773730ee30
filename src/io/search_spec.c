/* search_spec.c -- see search_spec.h. */
#include "search_spec.h"

#include <math.h>
#include <string.h>

#include "value_parse.h"

/* Bound-constrained and derivative-free: the objective is a simulation,
 * with no gradient and, with the unit's discrete skid cycles, not smooth. */
static const char *const global_algorithms[] = {
    "GN_CRS2_LM", "GN_DIRECT_L", "GN_DIRECT_L_RAND", "GN_DIRECT", "GN_ISRES", "GN_ESCH",
};
static const char *const local_algorithms[] = {
    "LN_BOBYQA", "LN_COBYLA", "LN_SBPLX", "LN_NELDERMEAD", "none",
};
#define COUNT_OF(a) (sizeof(a) / sizeof((a)[0]))

static int name_in(const char *name, const char *const *list, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (strcmp(name, list[i]) == 0) {
            return 1;
        }
    }
    return 0;
}

static int set_algorithm(char *dst, const char *text, const char *const *list, size_t n,
                         char *msg, size_t msg_len)
{
    const char *t = text + strspn(text, " \t");
    size_t len = strcspn(t, " \t");
    if (t[len + strspn(t + len, " \t")] == '\0' && len < SEARCH_ALGORITHM_MAX) {
        char name[SEARCH_ALGORITHM_MAX];
        memcpy(name, t, len);
        name[len] = '\0';
        if (name_in(name, list, n)) {
            (void)snprintf(dst, SEARCH_ALGORITHM_MAX, "%s", name);
            return 0;
        }
    }
    size_t used = (size_t)snprintf(msg, msg_len, "value '%s': expected one of", text);
    for (size_t i = 0; i < n && used < msg_len; i++) {
        used += (size_t)snprintf(msg + used, msg_len - used, "%s %s", i > 0 ? "," : "", list[i]);
    }
    return 2;
}

static int set_count(size_t *dst, const char *text, unsigned long max, char *msg,
                     size_t msg_len)
{
    long v = 0;
    const char *why = NULL;
    if (value_parse_long(text, &v, &why) != 0 || v < 1 || (unsigned long)v > max) {
        (void)snprintf(msg, msg_len, "value '%s': not a whole number in [1, %lu]", text, max);
        return 2;
    }
    *dst = (size_t)v;
    return 0;
}

static int set_objective(search_spec_t *spec, const char *text, char *msg, size_t msg_len)
{
    const char *t = text + strspn(text, " \t");
    size_t len = strcspn(t, " \t");
    if (t[len + strspn(t + len, " \t")] == '\0') {
        const search_objective_t all[] = {SEARCH_STOP_MARGIN, SEARCH_LOCKED_TIME};
        for (size_t i = 0; i < COUNT_OF(all); i++) {
            const char *name = search_objective_name(all[i]);
            if (strlen(name) == len && strncmp(name, t, len) == 0) {
                spec->objective = all[i];
                spec->has_objective = 1;
                return 0;
            }
        }
    }
    (void)snprintf(msg, msg_len, "value '%s': expected stop_margin or locked_time", text);
    return 2;
}

static int set_double(double *dst, const char *text, double lo, double hi, int lo_open,
                      char *msg, size_t msg_len)
{
    double v = 0.0;
    const char *why = NULL;
    if (value_parse_double(text, &v, &why) != 0) {
        (void)snprintf(msg, msg_len, "value '%s': %s", text, why);
        return 2;
    }
    if ((lo_open ? !(v > lo) : !(v >= lo)) || !(v < hi)) {
        (void)snprintf(msg, msg_len, "value '%s': not in %s%.9g, %.9g)", text,
                       lo_open ? "(" : "[", lo, hi);
        return 2;
    }
    *dst = v;
    return 0;
}

/* "section.key = lo, hi": one side of the box. */
static int set_range(search_spec_t *spec, const char *name, const char *text, char *msg,
                     size_t msg_len)
{
    char buf[128];
    double v[2] = {0.0, 0.0};
    const char *comma = strchr(text, ',');
    if (comma == NULL || strchr(comma + 1, ',') != NULL || strlen(text) >= sizeof buf) {
        (void)snprintf(msg, msg_len, "value '%s': expected lo, hi (two numbers)", text);
        return 2;
    }
    memcpy(buf, text, (size_t)(comma - text));
    buf[comma - text] = '\0';
    const char *parts[2] = {buf, comma + 1};
    for (size_t i = 0; i < 2; i++) {
        const char *why = NULL;
        if (value_parse_double(parts[i], &v[i], &why) != 0) {
            (void)snprintf(msg, msg_len, "%s '%s': %s", i == 0 ? "lo" : "hi", parts[i], why);
            return 2;
        }
    }
    if (!(v[0] < v[1])) {
        (void)snprintf(msg, msg_len, "need lo < hi (got %.9g, %.9g)", v[0], v[1]);
        return 2;
    }
    /* its messages say "argument 1" for lo and "argument 2" for hi */
    return dispersion_add_range(&spec->box.disp, name, v[0], v[1], msg, msg_len) == 0 ? 0 : 2;
}

/* The [search] delegate (ini_delegate_fn). */
static int search_set(void *target, const char *name, const char *text, char *msg,
                      size_t msg_len)
{
    search_spec_t *spec = target;
    if (strchr(name, '.') != NULL) {
        return set_range(spec, name, text, msg, msg_len);
    }
    if (strcmp(name, "objective") == 0) {
        return set_objective(spec, text, msg, msg_len);
    }
    if (strcmp(name, "runway_m") == 0) {
        return set_double(&spec->runway_m, text, 0.0, 1.0e6, 1, msg, msg_len);
    }
    if (strcmp(name, "algorithm") == 0) {
        return set_algorithm(spec->algorithm, text, global_algorithms,
                             COUNT_OF(global_algorithms), msg, msg_len);
    }
    if (strcmp(name, "local_algorithm") == 0) {
        return set_algorithm(spec->local_algorithm, text, local_algorithms,
                             COUNT_OF(local_algorithms), msg, msg_len);
    }
    if (strcmp(name, "max_evals") == 0) {
        return set_count(&spec->max_evals, text, SEARCH_EVALS_MAX, msg, msg_len);
    }
    if (strcmp(name, "local_fraction") == 0) {
        return set_double(&spec->local_fraction, text, 0.0, 1.0, 0, msg, msg_len);
    }
    if (strcmp(name, "starts") == 0) {
        return set_count(&spec->starts, text, SEARCH_STARTS_MAX, msg, msg_len);
    }
    return 1;
}

static void spec_defaults(search_spec_t *spec, const char *path)
{
    memset(spec, 0, sizeof *spec);
    spec->box.path = path;
    dispersion_init(&spec->box.disp, scenario_keys, scenario_key_count);
    spec->runway_m = NAN;
    (void)snprintf(spec->algorithm, sizeof spec->algorithm, "%s", "GN_CRS2_LM");
    (void)snprintf(spec->local_algorithm, sizeof spec->local_algorithm, "%s", "LN_BOBYQA");
    spec->max_evals = 200;
    spec->local_fraction = 0.25;
    spec->starts = 1;
}

/* The relations between the [search] lines and with the base. */
static int check_spec(const search_spec_t *spec, char *err, size_t err_len)
{
    const char *path = spec->box.path;
    const ini_seen_t *seen = &spec->box.seen;
    if (!spec->has_objective) {
        ini_key_error(err, err_len, path, seen, SEARCH_SECTION, "objective",
                      "missing: objective = stop_margin or locked_time");
        return -1;
    }
    if (spec->objective == SEARCH_STOP_MARGIN && isnan(spec->runway_m)) {
        ini_key_error(err, err_len, path, seen, SEARCH_SECTION, "runway_m",
                      "missing: objective = stop_margin needs the runway available in m");
        return -1;
    }
    if (spec->objective != SEARCH_STOP_MARGIN && !isnan(spec->runway_m)) {
        ini_key_error(err, err_len, path, seen, SEARCH_SECTION, "runway_m",
                      "used only with objective = stop_margin");
        return -1;
    }
    if (spec->box.disp.count == 0) {
        (void)snprintf(err, err_len, "%s: [%s]: no searched keys (section.key = lo, hi lines): "
                       "nothing to search", path, SEARCH_SECTION);
        return -1;
    }
    if (spec->starts > spec->max_evals) {
        ini_key_error(err, err_len, path, seen, SEARCH_SECTION, "starts",
                      "more starts than max_evals: every start needs an evaluation");
        return -1;
    }
    if (spec->box.base.external.enabled) {
        ini_key_error(err, err_len, path, seen, "scenario", "abs_unit",
                      "external is not supported by search: one external unit serves one "
                      "run at a time, and the starts run in parallel");
        return -1;
    }
    return 0;
}

int search_spec_load(const char *path, search_spec_t *spec, char *err, size_t err_len)
{
    spec_defaults(spec, path);
    const ini_delegate_t extra = {SEARCH_SECTION, search_set, spec};
    if (scenario_file_load_ext(path, &spec->box.base, &extra, 1, &spec->box.seen, err,
                               err_len) != 0) {
        return -1;
    }
    return check_spec(spec, err, err_len);
}

int search_spec_budget(const search_spec_t *spec, size_t k, size_t *global_evals,
                       size_t *local_evals)
{
    if (spec->starts == 0 || spec->starts > spec->max_evals) {
        return -1;
    }
    size_t share = spec->max_evals / spec->starts + (k < spec->max_evals % spec->starts);
    size_t local = strcmp(spec->local_algorithm, "none") == 0
                       ? 0
                       : (size_t)floor((double)share * spec->local_fraction);
    *local_evals = local;
    *global_evals = share - local;
    return 0;
}

const char *search_objective_name(search_objective_t objective)
{
    return objective == SEARCH_LOCKED_TIME ? "locked_time" : "stop_margin";
}

int search_objective_maximised(search_objective_t objective)
{
    return objective == SEARCH_LOCKED_TIME;
}

double search_objective_value(const search_spec_t *spec, mc_sample_status_t status,
                              const sim_summary_t *s, double *cost)
{
    if (status != MC_SAMPLE_OK) {
        *cost = SEARCH_FAILED_COST;
        return NAN;
    }
    double v = 0.0;
    if (spec->objective == SEARCH_LOCKED_TIME) {
        v = s->locked_wheel_time_s;
    } else {
        v = spec->runway_m - s->stop_distance_m - (s->stopped ? 0.0 : SEARCH_NOT_STOPPED_PENALTY_M);
    }
    /* a metric that is not finite tells the optimiser nothing usable */
    if (!isfinite(v)) {
        *cost = SEARCH_FAILED_COST;
        return v;
    }
    *cost = search_objective_maximised(spec->objective) ? -v : v;
    return v;
}

void search_spec_round(const search_spec_t *spec, double *x)
{
    for (size_t i = 0; i < spec->box.disp.count; i++) {
        if (spec->box.disp.e[i].desc->type == KEY_INT) {
            x[i] = round(x[i]);
        }
    }
}

int search_spec_write_worst(const search_spec_t *spec, const double *values, size_t eval,
                            uint32_t seed, FILE *out, char *err, size_t err_len)
{
    char note[128];
    (void)snprintf(note, sizeof note, "skidproof search: worst case, evaluation %zu, seed %u",
                   eval, (unsigned)seed);
    return mc_spec_write_values(&spec->box, values, SEARCH_SECTION, "_worst", note, out, err,
                                err_len);
}
