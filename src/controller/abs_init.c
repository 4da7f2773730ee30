/* abs_init.c -- parameter validation (SR-11) and the derived per-period
 * constants of the anti-skid unit. Contract of abs_init: abs_unit.h. */
#include "abs_defensive.h"
#include "abs_unit.h"

#define TWO_PI_E6 6283185ull /* 2 pi * 1e6, for integer scale derivation */
#define US_PER_S 1000000ull

/* The ranges are the rows of abs_param_table.h; the host names the
 * offending key and its range in SI (src/io/abs_config.c). */
static const char *const abs_param_texts[ABS_PARAM_COUNT] = {
    "parameters valid",
    "io (control period, sensor teeth, radii, pressure spans) out of range (abs_param_table.h)",
    "window_periods out of range (abs_param_table.h)",
    "speed group (sensor max, reference ramps, dead times, low/spin-up/lock speeds) out of range",
    "derived speed scale out of 32-bit range (teeth, radius or period too extreme)",
    "spin-up ratio or timeout out of range (abs_param_table.h)",
    "lock ratios or wheel over-speed ratio out of range or not ordered (abs_param_table.h)",
    "deceleration band out of range or not ordered (abs_param_table.h)",
    "slip band out of range or not ordered (abs_param_table.h)",
    "pressure ratios, rates or hold time out of range or not ordered (abs_param_table.h)",
    "sensor quantization too coarse for the detectors: need 4 x (deceleration of one wheel "
    "pulse over the window) <= decel_enter and 2 x it < decel_enter - decel_exit, the windowed "
    "speed of one pulse <= lock_enter_ratio x lock_min_speed / 4 and <= spinup_speed / 4, and "
    "window_periods x period <= 40 ms (change the control period, window_periods or the "
    "sensor teeth, or widen the thresholds)",
};

const char *abs_param_error_text(int code)
{
    if (code < 0 || code >= ABS_PARAM_COUNT) {
        return "unknown parameter error code";
    }
    return abs_param_texts[code];
}

/*@ assigns \nothing;
    ensures \result == (lo <= v && v <= hi ? 1 : 0);
*/
static int in_range_u32(uint32_t v, uint32_t lo, uint32_t hi)
{
    return (v >= lo && v <= hi) ? 1 : 0;
}

/* The rows of abs_param_table.h as C conditions over s (ABS_C_<kind>). */
#define ABS_C_ROW(s, g, f, t, k, lo, hi, o) ABS_C_##k(s, f, lo, hi, o)
#define ABS_C_IO_ROW(g, f, t, k, lo, hi, o) ABS_C_ROW(io, g, f, t, k, lo, hi, o)
#define ABS_C_SPEED_ROW(g, f, t, k, lo, hi, o, ...) ABS_IF_SPEED_##g(ABS_C_ROW(p, g, f, t, k, lo, hi, o))
/* a row outside the speed group: its group's code when it fails */
#define ABS_C_OTHER_CHECK(g, f, t, k, lo, hi, o, ...) \
    ABS_IF_NOT_SPEED_##g(if (!(ABS_C_ROW(p, g, f, t, k, lo, hi, o) 1)) { return ABS_PARAM_##g; })

/*@ requires \valid_read(io);
    assigns \nothing;
    ensures \result == ABS_PARAM_OK || \result == ABS_PARAM_IO;
    ensures \result == ABS_PARAM_OK <==> abs_io_ok(io);
*/
static int check_io(const abs_io_config_t *io)
{
    return (ABS_IO_TABLE(ABS_C_IO_ROW) 1) ? ABS_PARAM_OK : ABS_PARAM_IO;
}

/* The speed group on its own: each range condition adds the path of the
 * ones before it to every goal of the function, and one function with all
 * of them left z3 6 s per memory-access goal. */
/*@ requires \valid_read(p);
    assigns \nothing;
    ensures 0 <= \result <= 1 && (\result == 1 <==> abs_speed_params_ok(p));
*/
static int speed_params_ok(const abs_params_t *p)
{
    return (ABS_PARAM_TABLE(ABS_C_SPEED_ROW) 1) ? 1 : 0;
}

/* The other groups, row by row in table order: the first failing row's
 * group is the result. */
/*@ requires \valid_read(p);
    assigns \nothing;
    ensures 0 <= \result < ABS_PARAM_COUNT && \result != ABS_PARAM_IO && \result != ABS_PARAM_SCALING;
    ensures \result == ABS_PARAM_OK <==> abs_thresholds_ok(p);
*/
static int check_thresholds(const abs_params_t *p)
{
    if (speed_params_ok(p) == 0) {
        return ABS_PARAM_SPEED;
    }
    ABS_PARAM_TABLE(ABS_C_OTHER_CHECK)
    return ABS_PARAM_OK;
}

/* Pulses per period at speed v (mm/s), plus one count of quantization. */
/*@ requires v_mmps <= 250000 && 1 <= ppr <= 4096 && 100 <= r_mm <= 2000 && t_us <= 10000;
    assigns \nothing;
    ensures 1 <= \result <= 20000;
*/
static uint64_t max_pulses(uint64_t v_mmps, uint64_t ppr, uint64_t r_mm, uint64_t t_us)
{
    return (v_mmps * t_us * ppr) / (TWO_PI_E6 * r_mm) + 1u;
}

/* mm/s * 256 per pulse summed over n periods. */
/*@ requires 1 <= ppr <= 4096 && 100 <= r_mm <= 2000 && 1 <= n <= 32 && 500 <= t_us <= 10000;
    assigns \nothing;
    ensures \result <= TWO_PI_E6 * 2000 * 256 + 1;
*/
static uint64_t speed_scale_q8(uint64_t ppr, uint64_t r_mm, uint64_t n, uint64_t t_us)
{
    return (TWO_PI_E6 * r_mm * 256u + (ppr * n * t_us) / 2u) / (ppr * n * t_us);
}

/* DAC counts Q8 per period for a rate in kPa/s, at least 1, at most full scale. */
/*@ requires kpa_per_s <= 10000000 && t_us <= 10000 && 1000 <= supply_kpa <= 65535;
    assigns \nothing;
    ensures 1 <= \result <= ABS_CMD_Q8_MAX;
*/
static uint64_t rate_q8(uint64_t kpa_per_s, uint64_t t_us, uint64_t supply_kpa)
{
    uint64_t r = (kpa_per_s * t_us * ABS_DAC_MAX * 256u) / (US_PER_S * supply_kpa);
    if (r < 1u) {
        r = 1u;
    }
    if (r > (uint64_t)ABS_CMD_Q8_MAX) {
        r = (uint64_t)ABS_CMD_Q8_MAX;
    }
    return r;
}

/* Deceleration per pulse difference between windows, mm/s^2:
 * (speed per summed pulse) / (window time). */
/*@ requires 1 <= ppr <= 4096 && 100 <= r_mm <= 2000 && 4 <= n <= 32 && 500 <= t_us <= 10000;
    assigns \nothing;
    ensures \result == (TWO_PI_E6 * r_mm * US_PER_S) / (ppr * n * n * t_us * t_us);
*/
static uint64_t decel_k(uint64_t ppr, uint64_t r_mm, uint64_t n, uint64_t t_us)
{
    //@ assert ppr * n <= 4096 * 32;
    const uint64_t d1 = ppr * n;
    //@ assert d1 * n <= 4096 * 32 * 32;
    const uint64_t d2 = d1 * n;
    //@ assert d2 * t_us <= 4096 * 32 * 32 * 10000;
    const uint64_t d3 = d2 * t_us;
    //@ assert d3 * t_us <= 4096 * 32 * 32 * 10000 * 10000;
    const uint64_t den = d3 * t_us;
    //@ assert den >= 1;
    //@ assert TWO_PI_E6 * r_mm <= TWO_PI_E6 * 2000;
    const uint64_t num = TWO_PI_E6 * r_mm;
    //@ assert num * US_PER_S <= TWO_PI_E6 * 2000 * US_PER_S;
    return (num * US_PER_S) / den;
}

/* Pressure ADC count -> DAC count, Q12; at most 4 x 4095 x 4096 / 1023 < 65585
 * because the transducer span is at most 4 x the supply (abs_io_ok). */
/*@ requires 1000 <= fs_kpa <= 65535 && 1000 <= supply_kpa <= 65535;
    requires fs_kpa <= 4 * supply_kpa;
    assigns \nothing;
    ensures \result == (fs_kpa * ABS_DAC_MAX * 4096) / (ABS_ADC_MAX * supply_kpa);
    ensures \result <= 65600;
*/
static uint64_t press_scale(uint64_t fs_kpa, uint64_t supply_kpa)
{
    //@ assert fs_kpa * ABS_DAC_MAX <= 65535 * ABS_DAC_MAX;
    const uint64_t num = fs_kpa * ABS_DAC_MAX;
    //@ assert num * 4096 <= 65535 * ABS_DAC_MAX * 4096;
    //@ assert ABS_ADC_MAX * supply_kpa >= 1;
    //@ assert num * 4096 < 65585 * (ABS_ADC_MAX * supply_kpa);
    //@ assert ((num * 4096) / (ABS_ADC_MAX * supply_kpa)) * (ABS_ADC_MAX * supply_kpa) <= num * 4096;
    return (num * 4096u) / ((uint64_t)ABS_ADC_MAX * supply_kpa);
}

/* Whether the derived sensor constants keep the 32-bit step arithmetic in
 * range (abs_scaling_ok). Only the pulse limits and the 24-bit speed scales
 * can fail for valid parameters; the products and the deceleration constant
 * then always fit (exhaustive check of the parameter corners,
 * docs/controller.md "Proofs"), but WP proves the step from these bounds,
 * so they are checked, as defensive code the valid parameters never reach. */
/*@ requires 4 <= n <= 32 && 1 <= wmax <= 20000 && 1 <= nmax <= 20000;
    requires wscale <= TWO_PI_E6 * 2000 * 256 + 1 && nscale <= TWO_PI_E6 * 2000 * 256 + 1;
    assigns \nothing;
    ensures 0 <= \result <= 1;
    ensures \result == 1 <==>
      (1 <= wmax <= 4096 && 1 <= nmax <= 4096 && wscale <= 0xFFFFFF && nscale <= 0xFFFFFF &&
       dk <= 2147483647 && n * wmax * wscale < 256 * (ABS_SPEED_MAX + 1) &&
       n * nmax * nscale < 256 * (ABS_SPEED_MAX + 1) && n * wmax * dk <= 2147483647);
*/
static int scaling_fits(uint64_t n, uint64_t wmax, uint64_t nmax, uint64_t wscale,
                        uint64_t nscale, uint64_t dk)
{
    if (wmax > 4096u || nmax > 4096u || wscale > 0xFFFFFFu || nscale > 0xFFFFFFu) {
        return 0;
    }
    //@ assert n * wmax <= 32 * 4096 && n * nmax <= 32 * 4096;
    const uint64_t nw = n * wmax;
    const uint64_t nn = n * nmax;
    //@ assert nw * wscale <= 32 * 4096 * 0xFFFFFF && nn * nscale <= 32 * 4096 * 0xFFFFFF;
    /* NEVER: dk <= 3.3e7 and the products <= 2^29 - 1 whenever the scales are 24-bit */
    const uint64_t speed_sum_limit = 256u * ((uint64_t)ABS_SPEED_MAX + 1u); /* 2^29 */
    if (NEVER(dk > 2147483647u || nw * wscale >= speed_sum_limit || nn * nscale >= speed_sum_limit)) {
        return 0;
    }
    //@ assert nw * dk <= 32 * 4096 * 2147483647;
    if (NEVER(nw * dk > 2147483647u)) {
        return 0;
    }
    return 1;
}

/* SR-11: whether one sensor count is fine enough for the detector
 * thresholds (abs_quant_vals: why these relations). */
/*@ requires \valid_read(p) && abs_params_ok(p);
    requires wscale <= TWO_PI_E6 * 2000 * 256 + 1 && nscale <= TWO_PI_E6 * 2000 * 256 + 1;
    requires dk <= 2147483647;
    assigns \nothing;
    ensures 0 <= \result <= 1;
    ensures \result == 1 <==> abs_quant_ok(dk, wscale, nscale, p);
*/
static int quant_fits(const abs_params_t *p, uint64_t wscale, uint64_t nscale, uint64_t dk)
{
    const uint64_t lock_speed = (uint64_t)p->lock_enter_ratio_q10 * p->lock_min_speed_mmps;
    if (4u * dk > p->decel_enter_mmps2 ||
        2u * dk >= (uint64_t)p->decel_enter_mmps2 - p->decel_exit_mmps2 ||
        16u * wscale > lock_speed || 16u * nscale > lock_speed ||
        wscale > 64u * (uint64_t)p->spinup_speed_mmps ||
        (uint32_t)p->window_periods * p->io.period_us > 40000u) {
        return 0;
    }
    return 1;
}

/* Whole control periods in ms milliseconds (rounded down). */
/*@ requires ms <= 10000 && 500 <= t_us <= 10000;
    assigns \nothing;
    ensures \result == (ms * 1000) / t_us && \result <= 20000;
    ensures ms >= 10 ==> \result >= 1;
*/
static uint32_t periods_of_ms(uint32_t ms, uint32_t t_us)
{
    const uint32_t us = ms * 1000u;
    //@ assert (us / t_us) * t_us <= us <= 10000000;
    //@ assert (us / t_us) * 500 <= (us / t_us) * t_us;
    //@ assert us >= t_us ==> us / t_us >= 1;
    return us / t_us;
}

/* Reference fall per period, mm/s: decel * period, rounded. */
/*@ requires 1000 <= decel_mmps2 <= 30000 && 500 <= t_us <= 10000;
    assigns \nothing;
    ensures \result == (decel_mmps2 * t_us + 500000) / 1000000;
    ensures 1 <= \result <= 300;
*/
static uint32_t ramp_per_period(uint32_t decel_mmps2, uint32_t t_us)
{
    //@ assert 500000 <= decel_mmps2 * t_us <= 300000000;
    return (decel_mmps2 * t_us + (uint32_t)(US_PER_S / 2u)) / (uint32_t)US_PER_S;
}

/* SR-15: a sensor that dies at speed v reads a fall of v within one
 * window of n periods, a deceleration of v / (n x T); below
 * dropout x n x T a drop-out cannot show as one, mm/s (at most 1600 m/s,
 * inside the speed range: no saturation). */
/*@ requires 500000 <= dropout_mmps2 <= 5000000 && 4 <= n <= 32 && 500 <= t_us <= 10000;
    assigns \nothing;
    ensures \result == dropout_mmps2 * n * t_us / 1000000;
    ensures \result <= 1600000;
*/
static uint32_t drop_speed(uint64_t dropout_mmps2, uint64_t n, uint64_t t_us)
{
    //@ assert dropout_mmps2 * n * t_us <= 5000000 * 32 * 10000;
    return (uint32_t)((dropout_mmps2 * n * t_us) / US_PER_S);
}

/* SR-20: the largest second difference of a count that a wheel can show
 * with this sensor: jerk x T^3 in pulses plus 4, the counter's quantization
 * (a count is the difference of two floors of the tooth angle, so its
 * second difference is off by less than 4). jerk x T^2 / 1e6 first, so that
 * every product fits 64 bits (at most 1e11 x 1e4 x 4096); the quotient is at
 * most 4.1e18 / 6.28e14 = 6519. */
/*@ requires 1000000 <= jerk <= 1000000000 && 500 <= t_us <= 10000;
    requires 1 <= ppr <= 4096 && 100 <= r_mm <= 2000;
    assigns \nothing;
    ensures \result == 4 + ((jerk * t_us * t_us / 1000000) * t_us * ppr) / (1000000 * TWO_PI_E6 * r_mm);
    ensures 4 <= \result <= 8192;
*/
static uint32_t jerk_pulses(uint64_t jerk, uint64_t ppr, uint64_t r_mm, uint64_t t_us)
{
    //@ assert jerk * t_us <= 1000000000 * 10000;
    //@ assert jerk * t_us * t_us <= 1000000000 * 10000 * 10000;
    const uint64_t a = (jerk * t_us * t_us) / US_PER_S;
    //@ assert a <= 100000000000;
    //@ assert a * t_us <= 100000000000 * 10000;
    //@ assert a * t_us * ppr <= 100000000000 * 10000 * 4096;
    const uint64_t num = a * t_us * ppr;
    //@ assert 628318500000000 <= US_PER_S * TWO_PI_E6 * r_mm <= 12566370000000000;
    const uint64_t den = US_PER_S * TWO_PI_E6 * r_mm;
    const uint64_t q = num / den;
    //@ assert q * den <= num;
    //@ assert q * 628318500000000 <= q * den;
    //@ assert q <= 6519;
    return (uint32_t)(4u + q);
}

/* SR-20: the monitor level that declares a sensor: charge periods per jump
 * times the jumps (at most 64 x 100). */
/*@ requires 1 <= charge <= 64 && 2 <= jumps <= 100;
    assigns \nothing;
    ensures \result == charge * jumps && 2 <= \result <= 6400;
*/
static uint32_t jerk_fault_level(uint32_t charge, uint32_t jumps)
{
    //@ assert jumps <= charge * jumps <= 64 * jumps;
    return charge * jumps;
}

/* Derives every per-period constant of valid parameters into *s: pulse
 * limits, window sums, speed scales, the deceleration constant, the rates,
 * the pressure scale and the period counts. ABS_PARAM_SCALING if the sensor
 * scaling does not fit the step's 32-bit arithmetic, ABS_PARAM_QUANT if one
 * sensor count is too coarse for the detector thresholds (SR-11); the
 * derived constants are then stored all the same, for the error message.
 * Values first, stores last: all of *p is read before the first store into
 * *s, so the proof needs no frame argument between the two structs, and the
 * invariant is shown on the values (abs_scaling_vals, abs_rates_vals). */
/*@ requires \valid(s) && \valid_read(p) && \separated(s, p);
    requires abs_params_ok(p);
    assigns s->window, s->wheel_max_pulses, s->nose_max_pulses, s->wheel_sum_max,
            s->nose_sum_max, s->wheel_scale_q8, s->nose_scale_q8, s->wheel_decel_k,
            s->ref_ramp_mmps, s->press_scale_q12, s->drop_q8, s->release_q8, s->reapply_q8,
            s->apply_q8, s->spinup_periods, s->hold_periods, s->ref_fault_ramp_mmps,
            s->nose_dead_periods, s->wheel_dead_periods, s->stuck_periods, s->wow_dead_periods,
            s->press_fault_periods, s->press_tol_dac, s->wheel_drop_mmps, s->wheel_jerk_pulses,
            s->nose_jerk_pulses, s->jerk_charge, s->jerk_fault_periods;
    ensures \result == ABS_PARAM_OK || \result == ABS_PARAM_SCALING || \result == ABS_PARAM_QUANT;
    ensures \result == ABS_PARAM_OK ==>
              abs_quant_ok_old(s->wheel_decel_k, s->wheel_scale_q8, s->nose_scale_q8, p);
    ensures \result == ABS_PARAM_OK ==> 1 <= s->wheel_dead_periods <= 20000;
    ensures \result == ABS_PARAM_OK ==> abs_scaling_ok(s) && abs_rates_ok(s);
    ensures \result == ABS_PARAM_OK ==> 1 <= s->ref_fault_ramp_mmps <= s->ref_ramp_mmps &&
              1 <= s->nose_dead_periods <= 20000;
    ensures \result == ABS_PARAM_OK ==> 1 <= s->stuck_periods <= 20000 &&
              1 <= s->wow_dead_periods <= 20000 && 1 <= s->press_fault_periods <= 20000;
    ensures SR_17_tolerance: \result == ABS_PARAM_OK ==> s->press_tol_dac ==
              \old((p->press_fault_kpa * ABS_DAC_MAX) / p->io.supply_kpa);
    ensures SR_15_drop_speed: \result == ABS_PARAM_OK ==> s->wheel_drop_mmps <= 1600000 &&
              s->wheel_drop_mmps ==
                \old(p->wheel_dropout_mmps2 * p->window_periods * p->io.period_us / 1000000);
    ensures SR_20_jump_bounds: \result == ABS_PARAM_OK ==>
              s->wheel_jerk_pulses == \old(4 + ((p->wheel_jerk_mmps3 * p->io.period_us * p->io.period_us / 1000000)
                                               * p->io.period_us * p->io.wheel_pulses_per_rev) /
                                              (1000000 * TWO_PI_E6 * p->io.wheel_radius_mm)) &&
              s->nose_jerk_pulses == \old(4 + ((p->nose_jerk_mmps3 * p->io.period_us * p->io.period_us / 1000000)
                                              * p->io.period_us * p->io.nose_pulses_per_rev) /
                                             (1000000 * TWO_PI_E6 * p->io.nose_radius_mm));
    ensures SR_20_monitor_constants: \result == ABS_PARAM_OK ==>
              s->jerk_charge == \old(p->jerk_charge) &&
              s->jerk_fault_periods == \old(p->jerk_charge * p->jerk_fault_jumps);
    ensures \result == ABS_PARAM_OK ==> 4 <= s->wheel_jerk_pulses <= 8192 &&
              4 <= s->nose_jerk_pulses <= 8192 && 1 <= s->jerk_charge <= 64 &&
              1 <= s->jerk_fault_periods <= 20000;
*/
static int derive_constants(abs_state_t *s, const abs_params_t *p)
{
    /* derivation in 64-bit (init runs once; the step is 32-bit only) */
    const uint64_t t = p->io.period_us;
    const uint64_t n = p->window_periods;
    const uint64_t wmax = max_pulses(p->sensor_max_mmps, p->io.wheel_pulses_per_rev,
                                     p->io.wheel_radius_mm, t);
    const uint64_t nmax = max_pulses(p->sensor_max_mmps, p->io.nose_pulses_per_rev,
                                     p->io.nose_radius_mm, t);
    const uint64_t wscale = speed_scale_q8(p->io.wheel_pulses_per_rev, p->io.wheel_radius_mm, n, t);
    const uint64_t nscale = speed_scale_q8(p->io.nose_pulses_per_rev, p->io.nose_radius_mm, n, t);
    const uint64_t dk = decel_k(p->io.wheel_pulses_per_rev, p->io.wheel_radius_mm, n, t);
    if (scaling_fits(n, wmax, nmax, wscale, nscale, dk) == 0) {
        return ABS_PARAM_SCALING;
    }
    //@ assert n * wmax <= 32 * 4096 && n * nmax <= 32 * 4096;
    const uint64_t wsum = n * wmax;
    const uint64_t nsum = n * nmax;
    //@ assert wsum * wscale < 256 * (ABS_SPEED_MAX + 1) && nsum * nscale < 256 * (ABS_SPEED_MAX + 1);
    //@ assert wsum * dk <= 2147483647;
    //@ assert abs_scaling_vals(n, wmax, nmax, wsum, nsum, wscale, nscale, dk);
    /* *p is still unwritten: the reads below need no frame argument either */
    const uint32_t ramp = ramp_per_period(p->ref_decel_limit_mmps2, p->io.period_us);
    const uint64_t press = press_scale(p->io.pressure_full_scale_kpa, p->io.supply_kpa);
    const uint64_t drop = rate_q8(p->drop_rate_kpa_per_s, t, p->io.supply_kpa);
    const uint64_t release = rate_q8(p->release_rate_kpa_per_s, t, p->io.supply_kpa);
    const uint64_t reapply = rate_q8(p->reapply_rate_kpa_per_s, t, p->io.supply_kpa);
    const uint64_t apply = rate_q8(p->apply_rate_kpa_per_s, t, p->io.supply_kpa);
    const uint32_t spinup = periods_of_ms(p->spinup_timeout_ms, p->io.period_us);
    const uint32_t hold = periods_of_ms(p->hold_ms, p->io.period_us);
    /* SR-14: the slower ramp rounds to at most the normal one (same period) */
    const uint32_t fault_ramp = ramp_per_period(p->ref_fault_decel_mmps2, p->io.period_us);
    const uint32_t nose_dead = periods_of_ms(p->nose_dead_ms, p->io.period_us);
    const uint32_t wheel_dead = periods_of_ms(p->wheel_dead_ms, p->io.period_us);
    const uint32_t stuck = periods_of_ms(p->stuck_count_ms, p->io.period_us);
    const uint32_t wow_dead = periods_of_ms(p->wow_dead_ms, p->io.period_us);
    const uint32_t press_fault = periods_of_ms(p->press_fault_ms, p->io.period_us);
    /* SR-17: at most 10000 kPa x 4095 / 1000 kPa = 40950 counts */
    const uint32_t press_tol = ((uint32_t)p->press_fault_kpa * ABS_DAC_MAX) / p->io.supply_kpa;
    const uint32_t dspeed = drop_speed(p->wheel_dropout_mmps2, n, t);
    const uint32_t wjerk = jerk_pulses(p->wheel_jerk_mmps3, p->io.wheel_pulses_per_rev,
                                       p->io.wheel_radius_mm, t);
    const uint32_t njerk = jerk_pulses(p->nose_jerk_mmps3, p->io.nose_pulses_per_rev,
                                       p->io.nose_radius_mm, t);
    const uint16_t charge = p->jerk_charge;
    const uint32_t jerk_fault = jerk_fault_level(p->jerk_charge, p->jerk_fault_jumps);
    //@ assert fault_ramp <= ramp;
    //@ assert nose_dead >= 1 && wheel_dead >= 1;
    //@ assert stuck >= 1 && wow_dead >= 1 && press_fault >= 1 && press_tol <= 40950;
    //@ assert abs_rates_vals(ramp, press, drop, release, reapply, apply);
    /* the last read of *p: after it, only stores into *s */
    const int quant_ok = quant_fits(p, wscale, nscale, dk);
    s->window = (uint16_t)n;
    s->wheel_max_pulses = (uint16_t)wmax;
    s->nose_max_pulses = (uint16_t)nmax;
    s->wheel_sum_max = (uint32_t)wsum;
    s->nose_sum_max = (uint32_t)nsum;
    s->wheel_scale_q8 = (uint32_t)wscale;
    s->nose_scale_q8 = (uint32_t)nscale;
    s->wheel_decel_k = (uint32_t)dk;
    s->ref_ramp_mmps = ramp;
    s->press_scale_q12 = (uint32_t)press;
    s->drop_q8 = (uint32_t)drop;
    s->release_q8 = (uint32_t)release;
    s->reapply_q8 = (uint32_t)reapply;
    s->apply_q8 = (uint32_t)apply;
    s->spinup_periods = (uint16_t)spinup;
    s->hold_periods = (uint16_t)hold;
    s->ref_fault_ramp_mmps = fault_ramp;
    s->nose_dead_periods = (uint16_t)nose_dead;
    s->wheel_dead_periods = (uint16_t)wheel_dead;
    s->stuck_periods = (uint16_t)stuck;
    s->wow_dead_periods = (uint16_t)wow_dead;
    s->press_fault_periods = (uint16_t)press_fault;
    s->press_tol_dac = (uint16_t)press_tol;
    s->wheel_drop_mmps = dspeed;
    s->wheel_jerk_pulses = (uint16_t)wjerk;
    s->nose_jerk_pulses = (uint16_t)njerk;
    s->jerk_charge = charge;
    s->jerk_fault_periods = (uint16_t)jerk_fault;
    /*@ assert stored_scaling: s->window == n && s->wheel_max_pulses == wmax &&
               s->nose_max_pulses == nmax && s->wheel_sum_max == wsum &&
               s->nose_sum_max == nsum && s->wheel_scale_q8 == wscale &&
               s->nose_scale_q8 == nscale && s->wheel_decel_k == dk; */
    /*@ assert stored_rates: s->ref_ramp_mmps == ramp && s->press_scale_q12 == press &&
               s->drop_q8 == drop && s->release_q8 == release && s->reapply_q8 == reapply &&
               s->apply_q8 == apply; */
    /*@ assert stored_nose: s->ref_fault_ramp_mmps == fault_ramp &&
               s->nose_dead_periods == nose_dead && s->wheel_dead_periods == wheel_dead; */
    /*@ assert stored_fmea: s->stuck_periods == stuck && s->wow_dead_periods == wow_dead &&
               s->press_fault_periods == press_fault && s->press_tol_dac == press_tol &&
               s->wheel_drop_mmps == dspeed; */
    /*@ assert stored_jerk: s->wheel_jerk_pulses == wjerk && s->nose_jerk_pulses == njerk &&
               s->jerk_charge == charge && s->jerk_fault_periods == jerk_fault; */
    /* refused after the stores so that a refused set still shows the
     * derived steps it was refused for (the host names them in its message) */
    if (quant_ok == 0) {
        return ABS_PARAM_QUANT;
    }
    return ABS_PARAM_OK;
}

/* SR-21: the pedal disagreement tolerance, a fraction of the 819 counts of
 * travel (15..409 counts), and its period count. On its own (not in
 * derive_constants): its stores would add to that function's frame goals,
 * which time out already near 20 s. */
/*@ requires 20 <= q10 <= 512;
    assigns \nothing;
    ensures \result == q10 * (ABS_ADC_MAX - ABS_PEDAL_ZERO_ADC) / 1024 && 15 <= \result <= 409;
*/
static uint32_t pedal_tolerance(uint32_t q10)
{
    //@ assert 20 * 819 <= q10 * 819 <= 512 * 819;
    return (q10 * (ABS_ADC_MAX - ABS_PEDAL_ZERO_ADC)) / 1024u;
}

/*@ requires \valid(s) && \valid_read(p) && \separated(s, p);
    requires 20 <= p->pedal_disagree_q10 <= 512 && 20 <= p->pedal_disagree_ms <= 2000;
    requires 500 <= p->io.period_us <= 10000;
    assigns s->pedal_tol_adc, s->pedal_fault_periods;
    ensures SR_21_monitor_constants:
              s->pedal_tol_adc == \old(p->pedal_disagree_q10 * (ABS_ADC_MAX - ABS_PEDAL_ZERO_ADC) / 1024) &&
              s->pedal_fault_periods == \old(p->pedal_disagree_ms * 1000 / p->io.period_us);
    ensures 1 <= s->pedal_tol_adc <= ABS_ADC_MAX && 1 <= s->pedal_fault_periods <= 20000;
*/
static void derive_pedal(abs_state_t *s, const abs_params_t *p)
{
    const uint32_t tol = pedal_tolerance(p->pedal_disagree_q10);
    const uint32_t periods = periods_of_ms(p->pedal_disagree_ms, p->io.period_us);
    s->pedal_tol_adc = (uint16_t)tol;
    s->pedal_fault_periods = (uint16_t)periods;
}

/* SR-14: the period count of a rolled nose wheel's silence; on its own for
 * the reason derive_pedal is. */
/*@ requires \valid(s) && \valid_read(p) && \separated(s, p);
    requires 40 <= p->nose_drop_ms <= 1000 && 500 <= p->io.period_us <= 10000;
    assigns s->nose_drop_periods;
    ensures SR_14_drop_constant: s->nose_drop_periods == \old(p->nose_drop_ms * 1000 / p->io.period_us);
    ensures 1 <= s->nose_drop_periods <= 20000;
*/
static void derive_nose_drop(abs_state_t *s, const abs_params_t *p)
{
    s->nose_drop_periods = (uint16_t)periods_of_ms(p->nose_drop_ms, p->io.period_us);
}

/* Empty speed rings and the touchdown state of the situation logic. */
/*@ requires \valid(s);
    assigns s->wheel_ring[0 .. ABS_RING_SIZE - 1], s->nose_ring[0 .. ABS_RING_SIZE - 1],
            s->head, s->last_wheel_pulses, s->wheel_mmps, s->nose_mmps, s->ref_mmps,
            s->decel_mmps2, s->cmd_q8, s->onset_dac, s->reapply_target_dac, s->hold_left,
            s->since_wow, s->wow, s->spun_up, s->decel_flag, s->slip_flag, s->lock_flag,
            s->recovering, s->modulating, s->situation, s->nose_quiet, s->nose_dead,
            s->wheel_bad, s->wheel_dead, s->nose_same, s->wow_bad, s->wow_dead, s->press_bad,
            s->press_dead, s->wheel_same, s->wheel_seen, s->wheel_drop, s->wheel_jerk, s->nose_jerk,
            s->pedal_bad, s->pedal_dead, s->pedal_a_dead, s->pedal_b_dead, s->nose_rolled,
            s->press_last_adc, s->press_freeze_dac, s->press_still, s->td_armed;
    ensures \forall integer j; 0 <= j < ABS_RING_SIZE ==> s->wheel_ring[j] == 0 && s->nose_ring[j] == 0;
    ensures s->head == 0 && s->last_wheel_pulses == 0;
    ensures s->wheel_mmps == 0 && s->nose_mmps == 0 && s->ref_mmps == 0 && s->decel_mmps2 == 0;
    ensures s->cmd_q8 == 0 && s->onset_dac == 0 && s->reapply_target_dac == 0;
    ensures s->hold_left == 0 && s->since_wow == 0 && s->wow == 0 && s->spun_up == 0;
    ensures s->decel_flag == 0 && s->slip_flag == 0 && s->lock_flag == 0;
    ensures s->recovering == 0 && s->modulating == 0 && s->situation == ABS_SIT_AIRBORNE;
    ensures s->nose_quiet == 0 && s->nose_dead == 0 && s->wheel_bad == 0 && s->wheel_dead == 0;
    ensures s->nose_same == 0 && s->wow_bad == 0 && s->wow_dead == 0 && s->press_bad == 0 &&
            s->press_dead == 0 && s->wheel_same == 0;
    ensures s->wheel_seen == 0 && s->wheel_drop == 0;
    ensures s->wheel_jerk == 0 && s->nose_jerk == 0;
    ensures s->pedal_bad == 0 && s->pedal_dead == 0 && s->pedal_a_dead == 0 && s->pedal_b_dead == 0;
    ensures s->nose_rolled == 0;
    ensures s->press_last_adc == 0 && s->press_freeze_dac == 0 && s->press_still == 0;
    ensures SR_26_powered_on_ground: s->td_armed == 0;
*/
static void reset_dynamic(abs_state_t *s)
{
    /*@ loop invariant 0 <= i <= ABS_RING_SIZE;
        loop invariant \forall integer j; 0 <= j < i ==> s->wheel_ring[j] == 0 && s->nose_ring[j] == 0;
        loop assigns i, s->wheel_ring[0 .. ABS_RING_SIZE - 1], s->nose_ring[0 .. ABS_RING_SIZE - 1];
        loop variant ABS_RING_SIZE - i;
    */
    for (uint32_t i = 0u; i < ABS_RING_SIZE; i++) {
        s->wheel_ring[i] = 0;
        s->nose_ring[i] = 0;
    }
    s->head = 0u;
    s->last_wheel_pulses = 0u;
    s->wheel_mmps = 0;
    s->nose_mmps = 0;
    s->ref_mmps = 0;
    s->decel_mmps2 = 0;
    s->cmd_q8 = 0u;
    s->onset_dac = 0u;
    s->reapply_target_dac = 0u;
    s->hold_left = 0u;
    s->since_wow = 0u;
    s->wow = 0u;
    s->spun_up = 0u;
    s->decel_flag = 0u;
    s->slip_flag = 0u;
    s->lock_flag = 0u;
    s->recovering = 0u;
    s->modulating = 0u;
    s->situation = ABS_SIT_AIRBORNE;
    s->nose_quiet = 0u;
    s->nose_dead = 0u;
    s->wheel_bad = 0u;
    s->wheel_dead = 0u;
    s->nose_same = 0u;
    s->wow_bad = 0u;
    s->wow_dead = 0u;
    s->press_bad = 0u;
    s->press_dead = 0u;
    s->wheel_same = 0u;
    s->wheel_seen = 0u;
    s->wheel_drop = 0u;
    s->wheel_jerk = 0u;
    s->nose_jerk = 0u;
    s->pedal_bad = 0u;
    s->pedal_dead = 0u;
    s->pedal_a_dead = 0u;
    s->pedal_b_dead = 0u;
    s->nose_rolled = 0u;
    s->press_last_adc = 0u;
    s->press_freeze_dac = 0u;
    s->press_still = 0u;
    /* SR-26: a unit powered on the ground (parked, or at the start of a take-off
     * roll) has read no air: its spin-up timeout ends 2E as before */
    s->td_armed = 0u;
}

/* SR-11: "invalid parameters are refused at init". */
/*@ requires \valid_read(p);
    assigns \nothing;
    ensures 0 <= \result < ABS_PARAM_COUNT && \result != ABS_PARAM_SCALING;
    ensures SR_11_checked: \result == ABS_PARAM_OK <==> abs_params_ok(p);
*/
static int check_params(const abs_params_t *p)
{
    const int rc = check_io(&p->io);
    if (rc != ABS_PARAM_OK) {
        return rc;
    }
    return check_thresholds(p);
}

int abs_params_check(const abs_params_t *p)
{
    return check_params(p);
}

int abs_init(abs_state_t *s, const abs_params_t *p)
{
    s->initialized = 0u;
    const int rc = check_params(p);
    if (rc != ABS_PARAM_OK) {
        return rc;
    }
    const int drc = derive_constants(s, p);
    if (drc != ABS_PARAM_OK) {
        return drc;
    }
    derive_pedal(s, p);
    derive_nose_drop(s, p);
    reset_dynamic(s);
    s->initialized = 1u;
    return ABS_PARAM_OK;
}
