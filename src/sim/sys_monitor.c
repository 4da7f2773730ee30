/* sys_monitor.c -- see sys_monitor.h; thresholds from spec/hazards.md. */
#include "sys_monitor.h"

#define WITHHELD_PEDAL 0.5
#define WITHHELD_SPEED_MPS 6.0
#define WITHHELD_COMMAND_PA 1.0e6
#define LOW_MU 0.1
#define WITHHELD_LONG_S 1.0
#define ANNUNCIATE_BY_S 2.5
#define RESTORE_BY_S 3.0
#define LOCK_RATIO 0.3
#define LOCK_SPEED_MPS 6.0
#define LOCK_MAX_S 0.1
#define SPUN_UP_SLIP 0.2
#define SPUN_UP_BY_S 3.0
#define QUIET_SETTLE_S 0.2
#define QUIET_PRESSURE_PA 0.5e6
#define STOP_RATIO_MAX 1.10
#define TRACK_TOL_PA 1.0e6
#define TRACK_ANNUNCIATE_BY_S 0.3
#define WOW_LOADED_S 3.5

#define SYS_MON_TEXT(id, text) text,
static const char *const ids[SYS_MON_COUNT] = {SYS_MON_IDS(SYS_MON_TEXT)};
#undef SYS_MON_TEXT

const char *sys_monitor_id(int k)
{
    return (k >= 0 && k < SYS_MON_COUNT) ? ids[k] : NULL;
}

void sys_monitor_init(sys_monitor_t *m, int enabled)
{
    m->enabled = enabled;
    m->violated = 0u;
    m->withheld_start_s = -1.0;
    m->withheld_annunciated = 0;
    m->lock_start_s = -1.0;
    m->loaded_since_s = -1.0;
    m->spun_up = 0;
    m->quiet_start_s = -1.0;
    m->track_start_s = -1.0;
    m->track_annunciated = 0;
    m->loaded_run_s = -1.0;
}

static void flag(sys_monitor_t *m, int bit)
{
    m->violated |= 1u << bit;
}

/* SYS-02: a long withholding of braking must be annunciated and end. */
static void check_withheld(sys_monitor_t *m, const sys_sample_t *s, int annunciated)
{
    const int withheld = s->pedal > WITHHELD_PEDAL && s->main_normal_n > 0.0 &&
                         s->ground_speed_mps > WITHHELD_SPEED_MPS &&
                         s->valve_command_pa < WITHHELD_COMMAND_PA && s->mu_peak >= LOW_MU;
    if (!withheld) {
        m->withheld_start_s = -1.0;
        return;
    }
    if (m->withheld_start_s < 0.0) {
        m->withheld_start_s = s->t_s;
        m->withheld_annunciated = 0;
    }
    m->withheld_annunciated |= annunciated;
    const double d = s->t_s - m->withheld_start_s;
    if (d > WITHHELD_LONG_S && ((d >= ANNUNCIATE_BY_S && !m->withheld_annunciated) ||
                                d > RESTORE_BY_S)) {
        flag(m, SYS_MON_BIT_SYS_02);
    }
}

/* SYS-05: no lock while the unit claims to protect the wheel. */
static void check_lock(sys_monitor_t *m, const sys_sample_t *s, int annunciated)
{
    const int loaded = s->main_normal_n > 0.0;
    if (loaded && m->loaded_since_s < 0.0) {
        m->loaded_since_s = s->t_s;
    }
    if (!m->spun_up && m->loaded_since_s >= 0.0 &&
        ((loaded && s->wheel_speed_mps > (1.0 - SPUN_UP_SLIP) * s->ground_speed_mps) ||
         s->t_s - m->loaded_since_s > SPUN_UP_BY_S)) {
        m->spun_up = 1;
    }
    const int locked = m->spun_up && !annunciated && loaded &&
                       s->ground_speed_mps > LOCK_SPEED_MPS && s->mu_peak >= LOW_MU &&
                       s->wheel_speed_mps < LOCK_RATIO * s->ground_speed_mps;
    if (!locked) {
        m->lock_start_s = -1.0;
        return;
    }
    if (m->lock_start_s < 0.0) {
        m->lock_start_s = s->t_s;
    }
    if (s->t_s - m->lock_start_s > LOCK_MAX_S) {
        flag(m, SYS_MON_BIT_SYS_05);
    }
}

/* SYS-06: no brake pressure without demand or airborne (after settling). */
static void check_quiet(sys_monitor_t *m, const sys_sample_t *s)
{
    const int quiet = !(s->pedal > 0.0) || !(s->main_normal_n > 0.0);
    if (!quiet) {
        m->quiet_start_s = -1.0;
        return;
    }
    if (m->quiet_start_s < 0.0) {
        m->quiet_start_s = s->t_s;
    }
    if (s->t_s - m->quiet_start_s >= QUIET_SETTLE_S && s->brake_pressure_pa > QUIET_PRESSURE_PA) {
        flag(m, SYS_MON_BIT_SYS_06);
    }
}

/* SYS-10: a pressure that does not follow the command is annunciated: by
 * a fault discrete, or by antiskid inop raised after it started (where the
 * unit found its fault word not received, SR-25, the crew sees the lamp
 * instead); an inop already on, as abs = off's, announces nothing new. */
static void check_tracking(sys_monitor_t *m, const sys_sample_t *s)
{
    const double dev = s->brake_pressure_pa - s->unit_command_pa;
    if (!(dev > TRACK_TOL_PA || dev < -TRACK_TOL_PA)) {
        m->track_start_s = -1.0;
        return;
    }
    if (m->track_start_s < 0.0) {
        m->track_start_s = s->t_s;
        m->track_annunciated = 0;
        m->track_inop_before = s->antiskid_inop != 0u;
    }
    m->track_annunciated |= s->faults != 0u || (s->antiskid_inop != 0u && !m->track_inop_before);
    if (s->t_s - m->track_start_s >= TRACK_ANNUNCIATE_BY_S && !m->track_annunciated) {
        flag(m, SYS_MON_BIT_SYS_10);
    }
}

/* SYS-13: on the ground for 3.5 s with the pedal pressed, never 1E. */
static void check_touchdown_protection(sys_monitor_t *m, const sys_sample_t *s)
{
    if (!(s->main_normal_n > 0.0)) {
        m->loaded_run_s = -1.0;
        return;
    }
    if (m->loaded_run_s < 0.0) {
        m->loaded_run_s = s->t_s;
    }
    if (s->t_s - m->loaded_run_s >= WOW_LOADED_S && s->pedal > WITHHELD_PEDAL &&
        s->situation == 1u) {
        flag(m, SYS_MON_BIT_SYS_13);
    }
}

void sys_monitor_period(sys_monitor_t *m, const sys_sample_t *s)
{
    if (!m->enabled) {
        return;
    }
    const int annunciated = s->antiskid_inop != 0u || s->faults != 0u;
    check_withheld(m, s, annunciated);
    check_lock(m, s, annunciated);
    check_quiet(m, s);
    check_tracking(m, s);
    check_touchdown_protection(m, s);
}

void sys_monitor_finish(sys_monitor_t *m, int nominal, uint32_t faults_seen, int inop_seen,
                        int wheels_locked)
{
    if (!m->enabled || !nominal) {
        return;
    }
    if (faults_seen != 0u || inop_seen) {
        flag(m, SYS_MON_BIT_SYS_09);
    }
    if (wheels_locked) {
        flag(m, SYS_MON_BIT_SR_05);
    }
}

void sys_monitor_stop_bound(uint32_t *violated, int nominal, int stopped, double stop_m,
                            double ideal_m)
{
    if (nominal && (!stopped || !(stop_m <= STOP_RATIO_MAX * ideal_m))) {
        *violated |= 1u << SYS_MON_BIT_SYS_01;
    }
}
