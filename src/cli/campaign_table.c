/* campaign_table.c -- see campaign_table.h. */
#include "campaign_table.h"

#include <math.h>
#include <string.h>

#include "cli.h"
#include "json_writer.h"
#include "summary_json.h"
#include "sys_monitor.h"

/* "ok", or the requirements the run violated ("SR-05,SYS-02"), into buf. */
static const char *run_status(const sim_summary_t *s, char *buf, size_t len)
{
    if (s->violations == 0u) {
        return "ok";
    }
    size_t used = 0;
    buf[0] = '\0';
    for (int k = 0; sys_monitor_id(k) != NULL; k++) {
        if ((s->violations & (1u << k)) == 0u) {
            continue;
        }
        int n = snprintf(buf + used, len - used, "%s%s", used > 0 ? "," : "", sys_monitor_id(k));
        if (n < 0 || (size_t)n >= len - used) {
            break;
        }
        used += (size_t)n;
    }
    return buf;
}

static const char *status_text(int status)
{
    switch (status) {
    case CLI_EXIT_OK: return "ok";
    case CLI_EXIT_SIM: return "SIM-FAIL";
    case CLI_EXIT_OUTPUT: return "OUT-FAIL";
    default: return "FAIL";
    }
}

int campaign_print_table(FILE *fp, const campaign_entry_t *e, size_t n)
{
    int rc = fprintf(fp, "%-24s %-5s %6s %9s %9s %7s %6s %6s %7s %9s %s\n", "scenario", "abs",
                     "mu_max", "stop_m", "ideal_m", "time_s", "eff", "slip", "lock_s",
                     "p_max_MPa", "status");
    int bad = rc < 0;
    for (size_t i = 0; i < n; i++) {
        const sim_summary_t *s = &e[i].result.summary;
        const scenario_file_t *f = &e[i].file;
        char viol[96];
        if (e[i].result.status != CLI_EXIT_OK) {
            rc = fprintf(fp, "%-24s %-5s %6.2f %9s %9s %7s %6s %6s %7s %9s %s\n", f->name,
                         summary_abs_unit_name(f->sc.abs_unit), f->sc.plant.friction.mu_max_peak,
                         "-", "-", "-", "-", "-", "-", "-", status_text(e[i].result.status));
            bad |= rc < 0;
            continue;
        }
        rc = fprintf(fp, "%-24s %-5s %6.2f %9.1f %9.1f %7.2f %6.3f %6.3f %7.2f %9.2f %s%s\n",
                     f->name, summary_abs_unit_name(s->abs_unit), s->runway_mu_max,
                     s->stop_distance_m, s->ideal_stop_distance_m, s->stop_time_s,
                     s->antiskid_efficiency, s->max_slip_after_spinup, s->locked_wheel_time_s,
                     s->peak_pressure_pa / 1e6, run_status(s, viol, sizeof viol),
                     s->stopped ? "" : " (not stopped)");
        bad |= rc < 0;
    }
    return bad ? -1 : 0;
}

/* Index of the entry of group g with unit kind, or -1. */
static long find_member(const campaign_entry_t *e, size_t n, const char *g, sim_abs_kind_t kind)
{
    for (size_t i = 0; i < n; i++) {
        if (strcmp(e[i].file.group, g) == 0 && e[i].file.sc.abs_unit == kind) {
            return (long)i;
        }
    }
    return -1;
}

/* A run that reached max_time_s before stopping has no stopping distance,
 * only the distance it covered: shown as ">covered" and kept out of every
 * ratio, so that a run that never stopped cannot read as a short stop. */
static int print_metres(FILE *fp, double m, int stopped)
{
    if (stopped) {
        return fprintf(fp, " %9.1f", m);
    }
    char buf[32];
    (void)snprintf(buf, sizeof buf, ">%.1f", m);
    return fprintf(fp, " %9s", buf);
}

static int print_distance(FILE *fp, const campaign_entry_t *e, size_t n, const char *g,
                          sim_abs_kind_t kind)
{
    long i = find_member(e, n, g, kind);
    if (i < 0) {
        return fprintf(fp, " %9s", "-");
    }
    if (e[i].result.status != CLI_EXIT_OK) {
        return fprintf(fp, " %9s", "failed");
    }
    const sim_summary_t *s = &e[i].result.summary;
    return print_metres(fp, s->stop_distance_m, s->stopped);
}

/* Ideal distance of group g: its abs=ideal member, else the ideal reference
 * run sim_run made for any successful member. NAN if neither exists;
 * *stopped is 0 when the abs=ideal member never stopped (the reference run
 * reports its distance only). */
static double group_ideal_m(const campaign_entry_t *e, size_t n, const char *g, int *stopped)
{
    *stopped = 1;
    long k = find_member(e, n, g, SIM_ABS_IDEAL);
    if (k >= 0) {
        if (e[k].result.status != CLI_EXIT_OK) {
            return NAN;
        }
        *stopped = e[k].result.summary.stopped;
        return e[k].result.summary.stop_distance_m;
    }
    for (size_t i = 0; i < n; i++) {
        if (strcmp(e[i].file.group, g) == 0 && e[i].result.status == CLI_EXIT_OK) {
            return e[i].result.summary.ideal_stop_distance_m;
        }
    }
    return NAN;
}

static int print_ratio(FILE *fp, const campaign_entry_t *e, size_t n, const char *g,
                       sim_abs_kind_t kind)
{
    long i = find_member(e, n, g, kind);
    int ideal_stopped;
    double ideal_m = group_ideal_m(e, n, g, &ideal_stopped);
    if (i < 0 || e[i].result.status != CLI_EXIT_OK || !e[i].result.summary.stopped ||
        !ideal_stopped || !(ideal_m > 0.0)) {
        return fprintf(fp, " %9s", "-");
    }
    return fprintf(fp, " %9.3f", e[i].result.summary.stop_distance_m / ideal_m);
}

/* One comparison row for group g (first seen at entry i). Every write is
 * checked; a failed one makes the row fail. */
static int print_group_row(FILE *fp, const campaign_entry_t *e, size_t n, size_t i)
{
    const char *g = e[i].file.group;
    int ideal_stopped;
    double ideal_m = group_ideal_m(e, n, g, &ideal_stopped);
    int bad = fprintf(fp, "%-20s %6.2f", g, e[i].file.sc.plant.friction.mu_max_peak) < 0;
    bad |= print_distance(fp, e, n, g, SIM_ABS_OFF) < 0;
    bad |= (isfinite(ideal_m) ? print_metres(fp, ideal_m, ideal_stopped)
                              : fprintf(fp, " %9s", "-")) < 0;
    bad |= print_distance(fp, e, n, g, SIM_ABS_ON) < 0;
    bad |= print_ratio(fp, e, n, g, SIM_ABS_OFF) < 0;
    bad |= print_ratio(fp, e, n, g, SIM_ABS_ON) < 0;
    bad |= fputc('\n', fp) == EOF;
    return bad ? -1 : 0;
}

static int any_not_stopped(const campaign_entry_t *e, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (e[i].result.status == CLI_EXIT_OK && !e[i].result.summary.stopped) {
            return 1;
        }
    }
    return 0;
}

/* The ideal column is the group's abs=ideal scenario, or else the ideal
 * reference run sim_run made for its other members (same scenario, oracle). */
int campaign_print_comparison(FILE *fp, const campaign_entry_t *e, size_t n)
{
    int bad = fprintf(fp, "%-20s %6s %9s %9s %9s %9s %9s\n", "group", "mu_max", "off_m",
                      "ideal_m", "on_m", "off/ideal", "on/ideal") < 0;
    for (size_t i = 0; i < n; i++) {
        int first = 1;
        for (size_t j = 0; j < i && first; j++) {
            first = strcmp(e[j].file.group, e[i].file.group) != 0;
        }
        if (first) {
            bad |= print_group_row(fp, e, n, i) != 0;
        }
    }
    if (any_not_stopped(e, n)) {
        bad |= fputs(">: not stopped by max_time_s, the distance covered (no ratio)\n", fp) < 0;
    }
    return bad ? -1 : 0;
}

/* CSV text field: quoted only when needed (RFC 4180). */
static int csv_text(FILE *fp, const char *s)
{
    if (strpbrk(s, ",\"\n\r") == NULL) {
        return fputs(s, fp) < 0 ? -1 : 0;
    }
    if (fputc('"', fp) == EOF) {
        return -1;
    }
    for (const char *p = s; *p != '\0'; p++) {
        if ((*p == '"' && fputc('"', fp) == EOF) || fputc(*p, fp) == EOF) {
            return -1;
        }
    }
    return fputc('"', fp) == EOF ? -1 : 0;
}

static int csv_num(FILE *fp, double v)
{
    if (fputc(',', fp) == EOF) {
        return -1;
    }
    return isfinite(v) ? (fprintf(fp, "%.9g", v) < 0 ? -1 : 0) : 0;
}

static int csv_row(FILE *fp, const campaign_entry_t *e)
{
    const sim_summary_t *s = &e->result.summary;
    int ok = e->result.status == CLI_EXIT_OK;
    double nan_or = NAN;
    int rc = csv_text(fp, e->file.name);
    rc |= fputc(',', fp) == EOF;
    rc |= csv_text(fp, e->file.group);
    char viol[96];
    rc |= fprintf(fp, ",%s,", summary_abs_unit_name(e->file.sc.abs_unit)) < 0;
    /* quoted when it lists more than one violated requirement (a comma between) */
    rc |= csv_text(fp, ok ? run_status(s, viol, sizeof viol) : status_text(e->result.status));
    rc |= fprintf(fp, ",%d", ok ? s->stopped : 0) < 0;
    rc |= csv_num(fp, e->file.sc.plant.friction.mu_max_peak);
    rc |= csv_num(fp, ok ? s->stop_distance_m : nan_or);
    rc |= csv_num(fp, ok ? s->stop_time_s : nan_or);
    rc |= csv_num(fp, ok ? s->ideal_stop_distance_m : nan_or);
    rc |= csv_num(fp, ok ? s->antiskid_efficiency : nan_or);
    rc |= csv_num(fp, ok ? s->max_slip_after_spinup : nan_or);
    rc |= csv_num(fp, ok ? s->locked_wheel_time_s : nan_or);
    rc |= csv_num(fp, ok ? s->peak_pressure_pa : nan_or);
    rc |= csv_num(fp, ok ? s->brake_energy_j : nan_or);
    rc |= csv_num(fp, ok ? s->touchdown_speed_mps : nan_or);
    rc |= csv_num(fp, ok ? s->touchdown_sink_rate_mps : nan_or);
    rc |= csv_num(fp, ok ? s->spinup_slip_peak : nan_or);
    rc |= csv_num(fp, ok ? s->spinup_end_time_s : nan_or);
    rc |= fputc('\n', fp) == EOF;
    return rc ? -1 : 0;
}

int campaign_write_csv(FILE *fp, const campaign_entry_t *e, size_t n)
{
    if (fputs("scenario,group,abs_unit,status,stopped,runway_mu_max [1],stop_distance_m [m],"
              "stop_time_s [s],ideal_stop_distance_m [m],antiskid_efficiency [1],"
              "max_slip_after_spinup [1],locked_wheel_time_s [s],peak_pressure_pa [Pa],"
              "brake_energy_j [J],touchdown_speed_mps [m/s],touchdown_sink_rate_mps [m/s],"
              "spinup_slip_peak [1],spinup_end_time_s [s]\n",
              fp) < 0) {
        return -1;
    }
    for (size_t i = 0; i < n; i++) {
        if (csv_row(fp, &e[i]) != 0) {
            return -1;
        }
    }
    return 0;
}
