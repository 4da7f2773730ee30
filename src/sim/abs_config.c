/* abs_config.c -- [abs] INI keys <-> abs_params_t fixed-point fields. */
#include "abs_config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "value_parse.h"

#define U16(f) offsetof(abs_params_t, f), ABS_FIELD_U16
#define U32(f) offsetof(abs_params_t, f), ABS_FIELD_U32

/* Ranges equal the ones abs_init accepts (src/controller/abs_init.c). */
const abs_config_key_t abs_config_keys[] = {
    {"window_periods", "periods", 8, 4, 32, 1, U16(window_periods),
     "speed/deceleration estimation window, control periods"},
    {"sensor_max_mps", "m/s", 150, 50, 250, 1000, U32(sensor_max_mmps),
     "pulse counts above this speed are out of range (sensor fault)"},
    {"ref_decel_limit_mps2", "m/s2", 8, 1, 30, 1000, U32(ref_decel_limit_mmps2),
     "fastest fall of the reference speed when the nose wheel reads lower (de-rotation, fault)"},
    {"ref_fault_decel_mps2", "m/s2", 4, 1, 30, 1000, U32(ref_fault_decel_mmps2),
     "fastest fall of the reference speed once the nose sensor has failed (<= ref_decel_limit_mps2)"},
    {"nose_dead_s", "s", 5, 1, 10, 1000, U16(nose_dead_ms),
     "nose sensor declared failed after no pulse for this long on the ground at spin-up speed"},
    {"wheel_dead_s", "s", 2, 0.5, 10, 1000, U16(wheel_dead_ms),
     "wheel sensor declared failed after reading locked (or faster than the nose wheel) this long "
     "on the ground with the unit armed: WHEEL fault, manual braking"},
    {"wheel_over_ratio", "-", 1.25, 1.075, 2.0, 1024, U16(wheel_over_ratio_q10),
     "a wheel reading faster than this multiple of the nose-wheel speed is implausible"},
    {"low_speed_mps", "m/s", 5, 1, 30, 1000, U32(low_speed_mmps),
     "below this reference speed the pedal passes through unmodulated (>= lock_min_speed_mps)"},
    {"spinup_speed_mps", "m/s", 15, 1, 60, 1000, U32(spinup_speed_mmps),
     "wheel speed that counts as spun up (2E ends)"},
    {"spinup_ratio", "-", 0.8, 0.5, 1.0, 1024, U16(spinup_ratio_q10),
     "spin-up also needs wheel speed >= this fraction of the reference"},
    {"spinup_timeout_s", "s", 3, 0, 10, 1000, U16(spinup_timeout_ms),
     "spin-up assumed this long after weight on wheels"},
    {"lock_enter_ratio", "-", 0.3, 0.1, 0.9, 1024, U16(lock_enter_ratio_q10),
     "3E locked wheel: wheel speed below this fraction of the reference"},
    {"lock_exit_ratio", "-", 0.7, 0.1, 1.0, 1024, U16(lock_exit_ratio_q10),
     "3E ends when wheel speed is back above this fraction (>= lock_enter_ratio)"},
    {"lock_min_speed_mps", "m/s", 5, 1, 30, 1000, U32(lock_min_speed_mmps),
     "3E only while the reference speed is at least this (<= low_speed_mps: no band where the "
     "unit modulates without lock detection)"},
    {"decel_enter_mps2", "m/s2", 40, 2, 200, 1000, U32(decel_enter_mmps2),
     "4E skid flag set at wheel-surface deceleration >= this"},
    {"decel_exit_mps2", "m/s2", 15, 0, 199, 1000, U32(decel_exit_mmps2),
     "4E skid flag cleared below this (< decel_enter_mps2)"},
    {"slip_enter", "-", 0.15, 0.01, 0.5, 1024, U16(slip_enter_q10),
     "5E skid flag set at slip >= this"},
    {"slip_exit", "-", 0.10, 0, 0.49, 1024, U16(slip_exit_q10),
     "5E skid flag cleared below this (< slip_enter)"},
    {"drop_ratio", "-", 0.85, 0, 0.999, 1024, U16(drop_ratio_q10),
     "6E initial pressure: this fraction of the pressure at skid onset"},
    {"drop_rate_pa_per_s", "Pa/s", 1e9, 1e6, 1e10, 1e-3, U32(drop_rate_kpa_per_s),
     "4E/5E/6E fast release rate towards the initial pressure"},
    {"release_rate_pa_per_s", "Pa/s", 1e7, 1e5, 1e9, 1e-3, U32(release_rate_kpa_per_s),
     "7E slow release rate while the skid persists"},
    {"hold_s", "s", 0.01, 0, 1, 1000, U16(hold_ms),
     "8E hold time after the skid clears"},
    {"reapply_ratio", "-", 0.95, 0, 1, 1024, U16(reapply_ratio_q10),
     "9E target: this fraction of the pressure at skid onset"},
    {"reapply_rate_pa_per_s", "Pa/s", 1.5e7, 1e5, 1e9, 1e-3, U32(reapply_rate_kpa_per_s),
     "9E slow re-apply rate"},
    {"apply_rate_pa_per_s", "Pa/s", 3e7, 1e5, 1e10, 1e-3, U32(apply_rate_kpa_per_s),
     "10E apply rate towards pilot demand (>= reapply_rate_pa_per_s)"},
};
const size_t abs_config_key_count = sizeof abs_config_keys / sizeof abs_config_keys[0];

static const abs_config_key_t *find_key(const char *key)
{
    for (size_t i = 0; i < abs_config_key_count; i++) {
        if (strcmp(abs_config_keys[i].name, key) == 0) {
            return &abs_config_keys[i];
        }
    }
    return NULL;
}

int abs_config_set(abs_params_t *p, const char *key, const char *value, char *err,
                   size_t err_len)
{
    const abs_config_key_t *k = find_key(key);
    if (k == NULL) {
        snprintf(err, err_len, "unknown [abs] key '%s'", key);
        return 1;
    }
    double v = 0.0;
    const char *why = NULL;
    if (value_parse_double(value, &v, &why) != 0) {
        snprintf(err, err_len, "%s: '%s' is not a valid value (%s); expected %s in [%g, %g]",
                 k->name, value, why != NULL ? why : "malformed", k->unit, k->min_si, k->max_si);
        return 2;
    }
    if (!(v >= k->min_si && v <= k->max_si)) {
        snprintf(err, err_len, "%s = %g %s is out of range [%g, %g] %s", k->name, v, k->unit,
                 k->min_si, k->max_si, k->unit);
        return 2;
    }
    double f = floor(v * k->to_field + 0.5);
    unsigned char *base = (unsigned char *)p + k->offset;
    if (k->type == ABS_FIELD_U16) {
        uint16_t u = (uint16_t)f;
        memcpy(base, &u, sizeof u);
    } else {
        uint32_t u = (uint32_t)f;
        memcpy(base, &u, sizeof u);
    }
    return 0;
}

double abs_config_get(const abs_params_t *p, const abs_config_key_t *k)
{
    const unsigned char *base = (const unsigned char *)p + k->offset;
    double f;
    if (k->type == ABS_FIELD_U16) {
        uint16_t u;
        memcpy(&u, base, sizeof u);
        f = (double)u;
    } else {
        uint32_t u;
        memcpy(&u, base, sizeof u);
        f = (double)u;
    }
    return f / k->to_field;
}
