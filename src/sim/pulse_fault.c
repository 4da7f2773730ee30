/* pulse_fault.c -- wheel-speed sensor fault models; see pulse_fault.h. */
#include "pulse_fault.h"

#include <math.h>

#include "hwio.h"

/* splitmix64 (Steele, Lea, Flood 2014): full period, good enough for
 * fault timing, and fully specified so that runs agree across platforms. */
static uint64_t next_u64(fault_rng_t *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

void fault_rng_seed(fault_rng_t *r, uint32_t seed, uint32_t stream)
{
    r->s = ((uint64_t)stream << 32) | (uint64_t)seed;
    (void)next_u64(r); /* decorrelate neighbouring seeds */
}

double fault_rng_uniform(fault_rng_t *r)
{
    /* 53 random bits, offset by half a step: strictly inside (0, 1) */
    return ((double)(next_u64(r) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

uint32_t fault_rng_poisson(fault_rng_t *r, double mean)
{
    if (!(mean > 0.0)) {
        return 0u;
    }
    if (mean < 30.0) {
        const double limit = exp(-mean);
        double p = fault_rng_uniform(r);
        uint32_t k = 0u;
        while (p > limit) {
            p *= fault_rng_uniform(r);
            ++k;
        }
        return k;
    }
    /* Box-Muller; above mean 30 the normal approximation is within a few %
     * of the Poisson tail probabilities, which is all a noise model needs */
    const double g = sqrt(-2.0 * log(fault_rng_uniform(r))) *
                     cos(6.28318530717958647692 * fault_rng_uniform(r));
    const double k = floor(mean + sqrt(mean) * g + 0.5);
    if (!(k > 0.0)) {
        return 0u;
    }
    return k >= 4294967295.0 ? 4294967295u : (uint32_t)k;
}

void pulse_dropout_init(pulse_dropout_t *d, uint32_t seed)
{
    fault_rng_seed(&d->rng, seed, 3u);
    d->start_s = 0.0;
    d->end_s = 0.0;
    d->started = 0;
}

static double overlap(double a0, double a1, double b0, double b1)
{
    double lo = a0 > b0 ? a0 : b0;
    double hi = a1 < b1 ? a1 : b1;
    return hi > lo ? hi - lo : 0.0;
}

double pulse_dropout_lost_s(pulse_dropout_t *d, double onset_s, double dur_s, double gap_s,
                            double t0_s, double t1_s)
{
    if (!d->started) {
        d->started = 1;
        d->start_s = onset_s;
        d->end_s = onset_s + dur_s;
    }
    double lost = 0.0;
    for (;;) {
        lost += overlap(d->start_s, d->end_s, t0_s, t1_s);
        if (d->end_s >= t1_s) {
            break; /* the current dropout reaches into the next period */
        }
        /* the next dropout after an exponential gap; counted here if it
         * starts in this period, else kept for a later one */
        d->start_s = d->end_s - gap_s * log(fault_rng_uniform(&d->rng));
        d->end_s = d->start_s + dur_s;
        if (d->start_s >= t1_s) {
            break;
        }
    }
    return lost;
}

uint16_t pulse_after_dropout(uint16_t count, double lost_s, double period_s)
{
    if (!(lost_s > 0.0) || !(period_s > 0.0)) {
        return count;
    }
    const double share = lost_s >= period_s ? 1.0 : lost_s / period_s;
    const double lost = floor((double)count * share + 0.5);
    return (uint16_t)((double)count - lost);
}

uint16_t pulse_with_noise(fault_rng_t *r, uint16_t count, double rate_hz, double period_s)
{
    const uint32_t extra = fault_rng_poisson(r, rate_hz * period_s);
    const uint32_t sum = (uint32_t)count + (extra > 65535u ? 65535u : extra);
    return sum > 65535u ? (uint16_t)65535u : (uint16_t)sum;
}

void pulse_faults_init(pulse_faults_t *p, uint32_t seed)
{
    fault_rng_seed(&p->main_noise, seed, 1u);
    fault_rng_seed(&p->nose_noise, seed, 2u);
    pulse_dropout_init(&p->main_dropout, seed);
}

void pulse_faults_apply(pulse_faults_t *p, const scenario_t *sc, double t_s, double period_s,
                        abs_frame_t *fr)
{
    const sim_faults_t *f = &sc->faults;
    const sim_fault_params_t *fp = &sc->fault_params;
    if (hwio_fault_active(f->main_sensor_dropout_time_s, t_s)) {
        const double lost =
            pulse_dropout_lost_s(&p->main_dropout, f->main_sensor_dropout_time_s,
                                 fp->main_sensor_dropout_s, fp->main_sensor_dropout_gap_s,
                                 t_s - period_s, t_s);
        fr->wheel_pulses = pulse_after_dropout(fr->wheel_pulses, lost, period_s);
    }
    if (hwio_fault_active(f->main_sensor_noise_time_s, t_s)) {
        fr->wheel_pulses =
            pulse_with_noise(&p->main_noise, fr->wheel_pulses, fp->main_sensor_noise_rate_hz,
                             period_s);
    }
    if (hwio_fault_active(f->nose_sensor_noise_time_s, t_s)) {
        fr->nose_pulses =
            pulse_with_noise(&p->nose_noise, fr->nose_pulses, fp->nose_sensor_noise_rate_hz,
                             period_s);
    }
}
