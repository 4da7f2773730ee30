/* scenario_ini.c -- load and check scenario files (see scenario_ini.h). */
#include "scenario_ini.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "abs_config.h"
#include "abs_unit.h"
#include "ini_loader.h"
#include "plant_error.h"

void scenario_file_default(scenario_file_t *f)
{
    memset(f, 0, sizeof *f);
    scenario_default(&f->sc);
    hil_external_default(&f->external);
}

int scenario_group_from_name(const char *name, char *group, size_t len)
{
    static const char *const suffixes[] = {"_off", "_ideal", "_on"};
    size_t n = strlen(name);
    for (size_t i = 0; i < sizeof suffixes / sizeof suffixes[0]; i++) {
        size_t sl = strlen(suffixes[i]);
        if (n > sl && strcmp(name + n - sl, suffixes[i]) == 0) {
            n -= sl;
            break;
        }
    }
    if (n + 1 > len) {
        return -1;
    }
    memcpy(group, name, n);
    group[n] = '\0';
    return 0;
}

/* [abs] keys belong to the controller's configuration module. */
static int abs_delegate(void *target, const char *key, const char *value, char *msg,
                        size_t msg_len)
{
    return abs_config_set(target, key, value, msg, msg_len);
}

typedef struct check_ctx {
    const char *path;
    const ini_seen_t *seen;
    char *err;
    size_t err_len;
} check_ctx_t;

static int bad(const check_ctx_t *c, const char *section, const char *key, const char *msg)
{
    ini_key_error(c->err, c->err_len, c->path, c->seen, section, key, msg);
    return -1;
}

static int check_strut(const check_ctx_t *c, const char *section, const plant_strut_params_t *s)
{
    if (!(s->gas_length_m > s->stroke_max_m)) {
        return bad(c, section, "gas_length_m", "must be greater than stroke_max_m");
    }
    return 0;
}

/* The I/O limits of abs_init (ABS_IO_TABLE) that a scenario key sets
 * directly, checked here only to name the key; abs_init stays the authority. */
static int check_controller_io(const check_ctx_t *c, const scenario_t *sc)
{
    char msg[160];
    const double period_max_s = (double)abs_io_limit("period_us")->hi * 1e-6;
    if (sc->sim.control_period_s > period_max_s + 1e-12) {
        (void)snprintf(msg, sizeof msg, "must be at most %g s with abs_unit = on (controller limit)",
                       period_max_s);
        return bad(c, "sim", "control_period_s", msg);
    }
    /* the [io] key and the abs_io_config_t field have the same name */
    static const char *const teeth[2] = {"wheel_pulses_per_rev", "nose_pulses_per_rev"};
    const int counts[2] = {sc->io.wheel_pulses_per_rev, sc->io.nose_pulses_per_rev};
    for (size_t i = 0; i < 2; i++) {
        const long hi = abs_io_limit(teeth[i])->hi;
        if (counts[i] > hi) {
            (void)snprintf(msg, sizeof msg,
                           "must be at most %ld with abs_unit = on (controller limit)", hi);
            return bad(c, "io", teeth[i], msg);
        }
    }
    if (sc->io.pressure_full_scale_pa >
        (double)ABS_IO_SPAN_PER_SUPPLY * sc->plant.hydraulics.supply_pressure_pa) {
        (void)snprintf(msg, sizeof msg,
                       "must be at most %d x [hydraulics] supply_pressure_pa with abs_unit = on",
                       ABS_IO_SPAN_PER_SUPPLY);
        return bad(c, "io", "pressure_full_scale_pa", msg);
    }
    return 0;
}

/* What the simulation itself would refuse, found before anything runs so
 * that it is an input error (status 2), not a failed simulation. */
static int check_with_models(const check_ctx_t *c, const scenario_t *sc)
{
    static abs_params_t abs;
    static abs_state_t unit;
    static plant_state_t state;
    abs = sc->abs;
    if (scenario_io_config(sc, &abs.io) != 0) {
        return bad(c, "io", "pressure_full_scale_pa",
                   "I/O configuration does not fit the controller boundary "
                   "(kPa/mm/us fields of abs_io_config_t)");
    }
    if (sc->abs_unit == SIM_ABS_ON && check_controller_io(c, sc) != 0) {
        return -1;
    }
    /* The sim initialises the controller only for abs_unit = on. */
    int arc = sc->abs_unit == SIM_ABS_ON ? abs_init(&unit, &abs) : 0;
    if (arc == ABS_PARAM_QUANT) {
        /* SR-11: name the figures and the keys that set them */
        char msg[640];
        (void)snprintf(msg, sizeof msg,
                       "too coarse for the detectors with abs_unit = on: one wheel pulse over the "
                       "window is %.1f m/s2 of deceleration (4 x that must be at most [abs] "
                       "decel_enter_mps2 = %.1f m/s2, 2 x that below decel_enter_mps2 - "
                       "decel_exit_mps2 = %.1f m/s2) and %.3f m/s of wheel speed, %.3f m/s of "
                       "nose speed (each at most [abs] lock_enter_ratio x lock_min_speed_mps / 4 "
                       "= %.3f m/s and spinup_speed_mps / 4 = %.3f m/s); the window spans %.1f ms "
                       "(at most 40 ms); change control_period_s, [abs] window_periods or [io] "
                       "*_pulses_per_rev",
                       (double)unit.wheel_decel_k * 1e-3, (double)abs.decel_enter_mmps2 * 1e-3,
                       (double)(abs.decel_enter_mmps2 - abs.decel_exit_mmps2) * 1e-3,
                       (double)unit.wheel_scale_q8 / 256.0 * 1e-3,
                       (double)unit.nose_scale_q8 / 256.0 * 1e-3,
                       (double)abs.lock_enter_ratio_q10 / 1024.0 * (double)abs.lock_min_speed_mmps *
                           0.25e-3,
                       (double)abs.spinup_speed_mmps * 0.25e-3,
                       (double)abs.window_periods * (double)abs.io.period_us * 1e-3);
        /* name the first of the keys involved that the file sets */
        static const char *const keys[][2] = {
            {"sim", "control_period_s"},     {"io", "wheel_pulses_per_rev"},
            {"io", "nose_pulses_per_rev"},   {"abs", "window_periods"},
            {"abs", "decel_enter_mps2"},     {"abs", "decel_exit_mps2"},
            {"abs", "lock_enter_ratio"},     {"abs", "lock_min_speed_mps"},
            {"abs", "spinup_speed_mps"},
        };
        size_t k = 0;
        while (k + 1 < sizeof keys / sizeof keys[0] &&
               ini_seen_line(c->seen, keys[k][0], keys[k][1]) <= 0) {
            k++;
        }
        if (ini_seen_line(c->seen, keys[k][0], keys[k][1]) <= 0) {
            k = 0; /* none set: the defaults' period */
        }
        return bad(c, keys[k][0], keys[k][1], msg);
    }
    if (arc != 0) {
        /* a broken relation between two [abs] keys: name the first */
        char msg[256];
        const abs_config_key_t *k = abs_config_first_violation(&abs, msg, sizeof msg);
        if (k != NULL) {
            return bad(c, "abs", k->name, msg);
        }
        (void)snprintf(c->err, c->err_len, "%s: [abs]: parameters inconsistent: %s", c->path,
                       abs_param_error_text(arc));
        return -1;
    }
    int prc = plant_params_check(&sc->plant);
    if (prc != PLANT_OK) {
        (void)snprintf(c->err, c->err_len, "%s: plant parameters inconsistent: %s", c->path,
                       plant_error_text(prc));
        return -1;
    }
    prc = plant_init(&state, &sc->plant, &sc->initial);
    if (prc != PLANT_OK) {
        (void)snprintf(c->err, c->err_len, "%s: [touchdown]: initial conditions refused: %s",
                       c->path, plant_error_text(prc));
        return -1;
    }
    return 0;
}

/* Relations between keys that single-key ranges cannot express. Each
 * message names the key whose value should change. */
static int check_cross_fields(const check_ctx_t *c, const scenario_file_t *f)
{
    const scenario_t *sc = &f->sc;
    const plant_friction_params_t *fr = &sc->plant.friction;
    double period_us = sc->sim.control_period_s * 1e6;
    if (fabs(period_us - round(period_us)) > 1e-6) {
        return bad(c, "sim", "control_period_s", "must be a whole number of microseconds");
    }
    if (fr->patch_enabled && !(fr->patch_length_m > 0.0)) {
        return bad(c, "runway", "patch_length_m", "must be > 0 when patch_enabled is true");
    }
    if (fr->patch_enabled && !(fr->patch_mu_max_peak < fr->mu_max_peak)) {
        return bad(c, "runway", "patch_mu_max", "must be below mu_max (a low-friction patch)");
    }
    /* a reduction that does not reduce would be a silent no-fault run */
    if (sc->faults.supply_reduced_time_s >= 0.0 &&
        !(sc->fault_params.supply_reduced_pa < sc->plant.hydraulics.supply_pressure_pa)) {
        return bad(c, "faults", "supply_reduced_pa",
                   "must be below [hydraulics] supply_pressure_pa (a reduced supply)");
    }
    if (check_strut(c, "nose_strut", &sc->plant.nose_strut) != 0
        || check_strut(c, "main_strut", &sc->plant.main_strut) != 0) {
        return -1;
    }
    return check_with_models(c, sc);
}

static int fill_labels(const char *path, const ini_seen_t *seen, scenario_file_t *f, char *err,
                       size_t err_len)
{
    if (f->name[0] == '\0') {
        const char *base = strrchr(path, '/');
        base = base != NULL ? base + 1 : path;
        size_t n = strlen(base);
        if (n > 4 && strcmp(base + n - 4, ".ini") == 0) {
            n -= 4;
        }
        if (n == 0 || n >= sizeof f->name) {
            (void)snprintf(err, err_len, "%s: [scenario] name: file name too long for a "
                           "scenario name (set name)", path);
            return -1;
        }
        memcpy(f->name, base, n);
        f->name[n] = '\0';
    }
    /* The name becomes a directory under --out: keep it a plain word. */
    for (const char *p = f->name; *p != '\0'; p++) {
        if (*p == '/' || (*p == '.' && p == f->name)) {
            char why[160];
            (void)snprintf(why, sizeof why, "'%s' must not contain '/' or start with '.'",
                           f->name);
            /* file:line when the name was set, the file alone when it came from it */
            ini_key_error(err, err_len, path, seen, "scenario", "name", why);
            return -1;
        }
    }
    if (f->group[0] == '\0'
        && scenario_group_from_name(f->name, f->group, sizeof f->group) != 0) {
        (void)snprintf(err, err_len, "%s: [scenario] group: too long", path);
        return -1;
    }
    return 0;
}

/* abs_unit = external: the controller of abs_unit = on, behind [external]. */
static int resolve_external(const check_ctx_t *c, scenario_file_t *f)
{
    if ((int)f->sc.abs_unit == SCENARIO_ABS_EXTERNAL) {
        if (f->external.address[0] == '\0') {
            return bad(c, "external", "address",
                       "required with abs_unit = external (socket path or IPv4-address:port)");
        }
        f->external.enabled = 1;
        f->sc.abs_unit = SIM_ABS_ON;
    } else if (f->external.keys_seen) {
        return bad(c, "scenario", "abs_unit", "must be external when an [external] section is given");
    }
    return 0;
}

int scenario_file_load_ext(const char *path, scenario_file_t *f, const ini_delegate_t *extra,
                           size_t extra_count, ini_seen_t *seen, char *err, size_t err_len)
{
    scenario_file_default(f);
    ini_delegate_t delegates[2 + SCENARIO_EXTRA_SECTIONS_MAX] = {
        {"abs", abs_delegate, &f->sc.abs}, {"external", hil_external_set, &f->external}};
    size_t n = 2;
    if (extra_count > SCENARIO_EXTRA_SECTIONS_MAX) {
        (void)snprintf(err, err_len, "%s: too many extra sections", path);
        return -1;
    }
    for (size_t i = 0; i < extra_count; i++) {
        delegates[n++] = extra[i];
    }
    const ini_schema_t schema = {
        .keys = scenario_keys,
        .key_count = scenario_key_count,
        .target = f,
        .delegates = delegates,
        .delegate_count = n,
    };
    if (ini_load(path, &schema, seen, err, err_len) != 0) {
        return -1;
    }
    if (fill_labels(path, seen, f, err, err_len) != 0) {
        return -1;
    }
    const check_ctx_t c = {path, seen, err, err_len};
    if (resolve_external(&c, f) != 0) {
        return -1;
    }
    return check_cross_fields(&c, f);
}

int scenario_file_load(const char *path, scenario_file_t *f, char *err, size_t err_len)
{
    static ini_seen_t seen; /* large; the loader is not re-entrant anyway (inih globals) */
    return scenario_file_load_ext(path, f, NULL, 0, &seen, err, err_len);
}

int scenario_file_check(const char *path, const ini_seen_t *seen, const scenario_file_t *f,
                        char *err, size_t err_len)
{
    err[0] = '\0'; /* no stale message when the checks pass (err_len > 0, as for ini_load) */
    const check_ctx_t c = {path, seen, err, err_len};
    return check_cross_fields(&c, f);
}

int scenario_load(const char *path, scenario_t *sc, char *err, size_t err_len)
{
    static scenario_file_t f;
    if (scenario_file_load(path, &f, err, err_len) != 0) {
        return -1;
    }
    *sc = f.sc;
    return 0;
}
