/* key_doc.c -- see key_doc.h. */
#include "key_doc.h"

#include <string.h>

#include "abs_config.h"
#include "hil_external.h"
#include "hil_serial.h"
#include "scenario_ini.h"

typedef struct section_blurb {
    const char *section;
    const char *text;
} section_blurb_t;

static const section_blurb_t blurbs[] = {
    {"scenario", "Labels and the ABS unit under test."},
    {"airframe", "Mass and geometry of the aircraft."},
    {"aero", "Aerodynamics in ground-roll configuration, ground spoilers."},
    {"engine", "Idle thrust and optional thrust reversers."},
    {"nose_strut", "Nose landing-gear strut (air-oil shock absorber)."},
    {"main_strut", "Main landing-gear struts (air-oil shock absorbers)."},
    {"nose_wheel", "Unbraked nose wheels (the reference-speed source)."},
    {"main_wheel", "Braked main wheels, as one equivalent wheel."},
    {"runway", "Tyre-runway friction mu(slip): peak, shape or table, wet speed "
               "dependence, low-friction (hydroplaning) patch."},
    {"hydraulics", "Remote pressure control system: servo valve, pipeline, brake cylinder."},
    {"brake", "Brake torque from clamp pressure, with hysteresis."},
    {"environment", "Gravity, air density, wind."},
    {"touchdown", "Initial conditions of the run."},
    {"sim", "Run control and metric thresholds."},
    {"pedal", "Pilot brake pedal."},
    {"io", "Sensors and discretes between plant and ABS unit."},
    {"faults", "Fault injection: the onsets (`*_time_s`, run times in s since start), then the "
              "magnitudes, durations and seed of the fault models (\"Fault models\" above)."},
};

static const char *type_name(const key_desc_t *d)
{
    switch (d->type) {
    case KEY_DOUBLE: return "number";
    case KEY_INT: return "integer";
    case KEY_BOOL: return "boolean";
    case KEY_ENUM: return "choice";
    case KEY_STRING: return "text";
    case KEY_CUSTOM:
    default: return "list";
    }
}

/* Markdown table cells must not contain '|'. */
static int cell(FILE *fp, const char *text)
{
    for (const char *p = text; *p != '\0'; p++) {
        if ((*p == '|' ? fputs("\\|", fp) : fputc(*p, fp)) < 0) {
            return -1;
        }
    }
    return 0;
}

static int write_key(FILE *fp, const key_desc_t *d, const scenario_file_t *defaults)
{
    char def[512];
    char range[256];
    if (key_table_format(d, defaults, def, sizeof def) != 0) {
        (void)snprintf(def, sizeof def, "(too long)");
    }
    if (d->type == KEY_STRING && def[0] == '\0') {
        (void)snprintf(def, sizeof def, "(none)");
    }
    if (key_table_range(d, range, sizeof range) != 0) {
        range[0] = '\0';
    }
    int rc = 0;
    rc |= fputs("| `", fp) < 0;
    rc |= cell(fp, d->key);
    rc |= fputs("` | ", fp) < 0;
    rc |= fputs(type_name(d), fp) < 0;
    rc |= fputs(" | ", fp) < 0;
    rc |= cell(fp, d->unit);
    rc |= fputs(" | ", fp) < 0;
    rc |= cell(fp, def);
    rc |= fputs(" | ", fp) < 0;
    rc |= cell(fp, range);
    rc |= fputs(" | ", fp) < 0;
    rc |= cell(fp, d->description);
    rc |= fputs(" |\n", fp) < 0;
    return rc ? -1 : 0;
}

static const char *blurb_of(const char *section)
{
    for (size_t i = 0; i < sizeof blurbs / sizeof blurbs[0]; i++) {
        if (strcmp(blurbs[i].section, section) == 0) {
            return blurbs[i].text;
        }
    }
    return "";
}

static int write_section(FILE *fp, const char *section, const scenario_file_t *defaults)
{
    if (fprintf(fp, "\n### [%s]\n\n%s\n\n", section, blurb_of(section)) < 0
        || fputs("| key | type | unit | default | range | description |\n"
                 "|---|---|---|---|---|---|\n", fp) < 0) {
        return -1;
    }
    for (size_t i = 0; i < scenario_key_count; i++) {
        if (strcmp(scenario_keys[i].section, section) == 0
            && write_key(fp, &scenario_keys[i], defaults) != 0) {
            return -1;
        }
    }
    return 0;
}

/* [abs] comes from the controller's own table (abs_config.h). */
static int write_abs_section(FILE *fp, const scenario_file_t *defaults)
{
    if (fputs("\n### [abs]\n\nAnti-skid controller thresholds and rates in SI units; "
              "converted to the unit's fixed-point parameters by abs_config_set "
              "(src/io/abs_config.c). Used when abs_unit = on.\n\n"
              "| key | type | unit | default | range | description |\n"
              "|---|---|---|---|---|---|\n", fp) < 0) {
        return -1;
    }
    for (size_t i = 0; i < abs_config_key_count; i++) {
        const abs_config_key_t *k = &abs_config_keys[i];
        int rc = fputs("| `", fp) < 0;
        rc |= cell(fp, k->name);
        rc |= fprintf(fp, "` | number | ") < 0;
        rc |= cell(fp, k->unit);
        rc |= fprintf(fp, " | %.9g | [%.9g, %.9g] | ", abs_config_get(&defaults->sc.abs, k),
                      k->min_si, k->max_si) < 0;
        rc |= cell(fp, k->description);
        rc |= fputs(" |\n", fp) < 0;
        if (rc) {
            return -1;
        }
    }
    return 0;
}

/* [external] is parsed by hil_external_set (src/io/hil_external.c). */
static int write_external_section(FILE *fp)
{
    int rc = fputs("\n### [external]\n\nThe unit of abs_unit = external: the controller served "
                   "by `skidproof unit --listen` (or any unit speaking docs/protocol.md). "
                   "Required with abs_unit = external, refused otherwise.\n\n"
                   "| key | type | unit | default | range | description |\n"
                   "|---|---|---|---|---|---|\n"
                   "| `transport` | enum | - | unix | unix, tcp, serial | byte stream to the "
                   "unit |\n"
                   "| `address` | text | - | (none) | 1..107 characters | socket path (unix), "
                   "IPv4-address:port (tcp), e.g. 127.0.0.1:5017, or the serial device "
                   "(serial: a port, or the link `skidproof unit --listen serial:PATH` made) |\n",
                   fp) < 0;
    rc |= fprintf(fp, "| `baud` | integer | bit/s | %ld | a termios rate 1200..4000000 | serial: "
                  "line rate, 8N1; each frame takes 10 bits a byte on the line |\n",
                  (long)HIL_BAUD_DEFAULT) < 0;
    rc |= fprintf(fp, "| `timeout_us` | integer | us | %d | [%d, %d] | bound of every wait for "
                  "the unit (connect, HELLO; in lockstep each reply); a late reply ends a "
                  "lockstep run |\n", HIL_TIMEOUT_US_DEFAULT, HIL_TIMEOUT_US_MIN,
                  HIL_TIMEOUT_US_MAX) < 0;
    rc |= fputs("| `mode` | enum | - | lockstep | lockstep, realtime | lockstep: the plant waits "
                "for each reply (deterministic); realtime: one control period per period of "
                "wall time / pace, a reply after its period's end is a missed deadline |\n",
                fp) < 0;
    rc |= fprintf(fp, "| `pace` | real | - | 1 | [%g, %g] | realtime: plant periods per period "
                  "of wall time (2: twice as fast as real time) |\n", HIL_PACE_MIN,
                  HIL_PACE_MAX) < 0;
    rc |= fprintf(fp, "| `lost_after` | integer | periods | %d | [%d, %d] | realtime: "
                  "consecutive missed deadlines that declare the unit lost (then: the brake "
                  "in its safe state, docs/protocol.md) |\n", HIL_LOST_AFTER_DEFAULT,
                  HIL_LOST_AFTER_MIN, HIL_LOST_AFTER_MAX) < 0;
    return rc ? -1 : 0;
}

int key_doc_write(FILE *fp)
{
    static scenario_file_t defaults;
    scenario_file_default(&defaults);
    if (fputs("## Key reference\n", fp) < 0) {
        return -1;
    }
    /* Sections in the order they first appear in the table. */
    for (size_t i = 0; i < scenario_key_count; i++) {
        const char *sec = scenario_keys[i].section;
        int first = 1;
        for (size_t j = 0; j < i && first; j++) {
            first = strcmp(scenario_keys[j].section, sec) != 0;
        }
        if (first && write_section(fp, sec, &defaults) != 0) {
            return -1;
        }
    }
    if (write_abs_section(fp, &defaults) != 0) {
        return -1;
    }
    return write_external_section(fp);
}
