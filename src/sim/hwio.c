/* hwio.c -- I/O emulation and fault injection; see hwio.h. */
#include "hwio.h"

#include <math.h>

#include "abs_law.h"

#define TWO_PI 6.28318530717958647692

void hwio_init(hwio_state_t *h, const plant_state_t *s)
{
    h->main_angle_rad = s->main_angle_rad;
    h->nose_angle_rad = s->nose_angle_rad;
    h->main_frac = 0.0;
    h->nose_frac = 0.0;
    h->last = (abs_frame_t){0u, 0u, 0u, 0u, 0u, 0u, 0u};
}

uint16_t hwio_adc10(double v, double full_scale)
{
    double c = floor(v / full_scale * (double)ABS_ADC_MAX + 0.5);
    if (!(c > 0.0)) {
        return 0u;
    }
    return c >= (double)ABS_ADC_MAX ? (uint16_t)ABS_ADC_MAX : (uint16_t)c;
}

uint16_t hwio_pulses(double d_angle_rad, int pulses_per_rev, double *frac)
{
    double exact = d_angle_rad / TWO_PI * (double)pulses_per_rev + *frac;
    if (!(exact > 0.0)) {
        *frac = 0.0;
        return 0u;
    }
    double whole = floor(exact);
    *frac = exact - whole;
    return whole >= 65535.0 ? (uint16_t)65535u : (uint16_t)whole;
}

int hwio_fault_active(double fail_time_s, double t_s)
{
    return fail_time_s >= 0.0 && t_s >= fail_time_s;
}

/* A transducer's reading with its faults: dead reads 0, stuck holds the
 * last period's value. */
static uint16_t reading(uint16_t truth, uint16_t last, double dead_t, double stuck_t, double t)
{
    if (hwio_fault_active(dead_t, t)) {
        return 0u;
    }
    return hwio_fault_active(stuck_t, t) ? last : truth;
}

/* What the pressure transducer puts on the ADC input: the brake pressure
 * plus a shifted zero and a drift that grows from the onset (FM-12). The
 * shift acts on the analog signal, so the ADC's rounding and its clamping
 * to 0..1023 apply to it as to any pressure: a negative offset reads 0 while
 * the brake holds less than the offset, a positive one reads above 0 at
 * rest. */
static double transducer_pa(const scenario_t *sc, double true_pa, double t_s)
{
    const double onset = sc->faults.pressure_offset_time_s;
    if (!hwio_fault_active(onset, t_s)) {
        return true_pa;
    }
    const sim_fault_params_t *fp = &sc->fault_params;
    return true_pa + fp->pressure_offset_pa + fp->pressure_drift_paps * (t_s - onset);
}

/* FM-16: transducer A's count with uniform noise of +-amplitude counts
 * (xorshift64*, its own stream, so that it shifts no other model's draws). */
static uint16_t pedal_noisy(hwio_state_t *h, const scenario_t *sc, uint16_t count)
{
    if (h->noise_rng == 0u) {
        h->noise_rng = 0x9E3779B97F4A7C15ull ^ (uint64_t)(sc->fault_params.fault_seed + 1);
    }
    h->noise_rng ^= h->noise_rng >> 12;
    h->noise_rng ^= h->noise_rng << 25;
    h->noise_rng ^= h->noise_rng >> 27;
    const double u = (double)((h->noise_rng * 0x2545F4914F6CDD1Dull) >> 11) / 9007199254740992.0;
    const int a = sc->fault_params.pedal_noise_counts;
    const long v = (long)count + (long)floor((2.0 * u - 1.0) * a + 0.5);
    return (uint16_t)(v < 0 ? 0 : (v > (long)ABS_ADC_MAX ? (long)ABS_ADC_MAX : v));
}

void hwio_sample(hwio_state_t *h, const scenario_t *sc, const plant_state_t *s,
                 double main_stroke_m, double pedal_fraction, double t_s, abs_frame_t *out)
{
    const sim_faults_t *f = &sc->faults;
    uint16_t wp = hwio_pulses(s->main_angle_rad - h->main_angle_rad, sc->io.wheel_pulses_per_rev,
                              &h->main_frac);
    uint16_t np = hwio_pulses(s->nose_angle_rad - h->nose_angle_rad, sc->io.nose_pulses_per_rev,
                              &h->nose_frac);
    h->main_angle_rad = s->main_angle_rad;
    h->nose_angle_rad = s->nose_angle_rad;
    const abs_frame_t *l = &h->last;
    out->wheel_pulses =
        reading(wp, l->wheel_pulses, f->main_sensor_fail_time_s, f->main_sensor_stuck_time_s, t_s);
    out->nose_pulses =
        reading(np, l->nose_pulses, f->nose_sensor_fail_time_s, f->nose_sensor_stuck_time_s, t_s);
    out->brake_pressure_adc =
        hwio_fault_active(f->pressure_saturate_time_s, t_s)
            ? (uint16_t)ABS_ADC_MAX
            : reading(hwio_adc10(transducer_pa(sc, s->brake_pressure_pa, t_s),
                                 sc->io.pressure_full_scale_pa),
                      l->brake_pressure_adc, f->pressure_zero_time_s, f->pressure_stuck_time_s,
                      t_s);
    /* two transducers on the one pedal, each with a live zero; an open
     * circuit reads 0, below it (the input is pulled down) */
    const uint16_t pedal = hwio_pedal_adc(pedal_fraction);
    out->pedal_adc = reading(pedal, l->pedal_adc, f->pedal_open_time_s, f->pedal_stuck_time_s, t_s);
    if (hwio_fault_active(f->pedal_noise_time_s, t_s)) {
        out->pedal_adc = pedal_noisy(h, sc, out->pedal_adc);
    }
    if (hwio_fault_active(f->pedal_overrange_time_s, t_s)) {
        out->pedal_adc = (uint16_t)sc->fault_params.pedal_overrange_count;
    }
    out->pedal_b_adc =
        reading(pedal, l->pedal_b_adc, f->pedal_b_open_time_s, f->pedal_b_stuck_time_s, t_s);
    uint8_t wow = main_stroke_m > sc->io.wow_stroke_m ? 1u : 0u;
    if (hwio_fault_active(f->wow_stuck_air_time_s, t_s)) {
        wow = 0u;
    } else if (hwio_fault_active(f->wow_stuck_ground_time_s, t_s)) {
        wow = 1u;
    } else if (hwio_fault_active(f->wow_invalid_time_s, t_s)) {
        /* e.g. the two complementary WOW lines disagree: neither 0 nor 1 */
        const int v = sc->fault_params.wow_invalid_value;
        wow = (uint8_t)(v < 2 ? 2 : (v > 255 ? 255 : v));
    }
    out->weight_on_wheels = wow;
    /* a switch stuck armed (welded contacts, a shorted line) reads armed
     * whatever the crew selects: their selection of off is lost (FM-22) */
    out->abs_switch =
        (hwio_fault_active(f->abs_switch_stuck_armed_time_s, t_s) ||
         (sc->io.abs_switch && !hwio_fault_active(f->abs_switch_off_time_s, t_s)))
            ? 1u
            : 0u;
    if (hwio_fault_active(f->abs_switch_invalid_time_s, t_s)) {
        /* e.g. the two poles of the switch disagree: neither off nor armed */
        const int v = sc->fault_params.abs_switch_invalid_value;
        out->abs_switch = (uint8_t)(v < 2 ? 2 : (v > 255 ? 255 : v));
    }
    h->last = *out;
}

double hwio_valve_command_pa(const scenario_t *sc, uint16_t dac)
{
    unsigned d = dac > ABS_DAC_MAX ? ABS_DAC_MAX : dac;
    return (double)d / (double)ABS_DAC_MAX * sc->plant.hydraulics.supply_pressure_pa;
}

uint16_t hwio_valve_dac_out(const scenario_t *sc, uint16_t unit_dac, uint16_t last_dac,
                            double t_s)
{
    if (!hwio_fault_active(sc->faults.valve_dac_stuck_time_s, t_s)) {
        return unit_dac;
    }
    const int fixed = sc->fault_params.valve_dac_stuck_count;
    if (fixed < 0) {
        return last_dac;
    }
    return fixed > (int)ABS_DAC_MAX ? (uint16_t)ABS_DAC_MAX : (uint16_t)fixed;
}

void hwio_discretes_at_aircraft(const scenario_t *sc, double t_s, abs_output_t *out)
{
    const sim_faults_t *f = &sc->faults;
    if (hwio_fault_active(f->inop_stuck_off_time_s, t_s)) {
        out->antiskid_inop = 0u;
    }
    /* a line shorted to its active level; stuck off wins when both are
     * injected (an open driver cannot also be shorted) */
    if (hwio_fault_active(f->inop_stuck_on_time_s, t_s) &&
        !hwio_fault_active(f->inop_stuck_off_time_s, t_s)) {
        out->antiskid_inop = 1u;
    }
    if (hwio_fault_active(f->fault_discretes_lost_time_s, t_s)) {
        out->faults = 0u;
    }
    /* lines shorted to a pattern; lost wins when both are injected (an
     * open connector reads 0 whatever is shorted behind it) */
    if (hwio_fault_active(f->fault_discretes_stuck_time_s, t_s) &&
        !hwio_fault_active(f->fault_discretes_lost_time_s, t_s)) {
        out->faults = (uint8_t)sc->fault_params.fault_discretes_stuck_value;
    }
}

abs_exec_in_t hwio_exec_inputs(double elapsed_s, const abs_output_t *at_aircraft)
{
    abs_exec_in_t x;
    const double us = floor(elapsed_s * 1e6 + 0.5);
    x.elapsed_us = (us <= 0.0) ? 0u : (us >= 65535.0) ? 65535u : (uint16_t)us;
    x.inop_readback = at_aircraft->antiskid_inop;
    x.faults_readback = at_aircraft->faults;
    return x;
}

double hwio_valve_effective_pa(const scenario_t *sc, double command_pa, double last_pa,
                               double t_s)
{
    const sim_faults_t *f = &sc->faults;
    if (hwio_fault_active(f->valve_open_time_s, t_s)) {
        return sc->plant.hydraulics.supply_pressure_pa;
    }
    if (hwio_fault_active(f->valve_closed_time_s, t_s)) {
        return 0.0;
    }
    return hwio_fault_active(f->valve_stuck_time_s, t_s) ? last_pa : command_pa;
}

uint16_t hwio_pedal_adc(double fraction)
{
    const double span = (double)(ABS_ADC_MAX - ABS_PEDAL_ZERO_ADC);
    double c = floor((double)ABS_PEDAL_ZERO_ADC + fraction * span + 0.5);
    if (!(c > (double)ABS_PEDAL_ZERO_ADC)) {
        return (uint16_t)ABS_PEDAL_ZERO_ADC;
    }
    return c >= (double)ABS_ADC_MAX ? (uint16_t)ABS_ADC_MAX : (uint16_t)c;
}

uint16_t hwio_pedal_to_dac(uint16_t pedal_adc)
{
    /* the transducer's own scaling (live zero included: an open circuit and
     * a released pedal alike command nothing), with no unit behind it */
    return abs_pedal_to_dac(pedal_adc > ABS_ADC_MAX ? (uint16_t)ABS_ADC_MAX : pedal_adc);
}
