/*
 * scenario_ini.h -- scenario INI files: the key table, loading, checking.
 *
 * A scenario file sets any subset of the keys listed by `skidproof keys`
 * (docs/scenarios.md); every other value keeps its scenario_default().
 * The [abs] section is delegated to the controller's abs_config_set().
 */
#ifndef SKIDPROOF_SCENARIO_INI_H
#define SKIDPROOF_SCENARIO_INI_H

#include <stddef.h>
#include <stdio.h>

#include "hil_external.h"
#include "ini_loader.h"
#include "key_table.h"
#include "scenario.h"

#define SCENARIO_NAME_MAX 64
#define SCENARIO_TEXT_MAX 160
/* abs_unit = external as the key table stores it; the loader turns it into
 * SIM_ABS_ON with external.enabled set (the same controller, run by a unit
 * behind the HIL protocol), so the simulator never sees this value. */
#define SCENARIO_ABS_EXTERNAL 3

/* A scenario as written in a file: the simulation input plus the labels
 * the campaign reports with. */
typedef struct scenario_file {
    scenario_t sc;
    char name[SCENARIO_NAME_MAX];         /* [scenario] name; default: file basename */
    char group[SCENARIO_NAME_MAX];        /* [scenario] group; default: name without _off/_ideal/_on */
    char description[SCENARIO_TEXT_MAX];  /* [scenario] description; default empty */
    hil_external_t external;              /* [external]: the unit of abs_unit = external */
} scenario_file_t;

extern const key_desc_t scenario_keys[];
extern const size_t scenario_key_count;

/* scenario_default() plus empty labels. */
void scenario_file_default(scenario_file_t *f);

/* Load path over the defaults, then run the cross-field checks.
 * 0 ok; -1 on error with "path:line: [section] key: reason" in err. */
int scenario_file_load(const char *path, scenario_file_t *f, char *err, size_t err_len);

/* Sections a caller may add to a scenario file (scenario_file_load_ext). */
#define SCENARIO_EXTRA_SECTIONS_MAX 2

/* scenario_file_load with extra delegated sections (the [dispersion] of a
 * Monte-Carlo spec, which is a scenario file plus that section); seen
 * receives what the file set, with lines, for later messages. */
int scenario_file_load_ext(const char *path, scenario_file_t *f, const ini_delegate_t *extra,
                           size_t extra_count, ini_seen_t *seen, char *err, size_t err_len);

/* The cross-field checks of scenario_file_load, again, on a scenario whose
 * values changed after loading (a Monte-Carlo sample): the relations that
 * single-key ranges cannot express. Messages name path and the lines of
 * seen. 0 ok, -1 with the message in err. */
int scenario_file_check(const char *path, const ini_seen_t *seen, const scenario_file_t *f,
                        char *err, size_t err_len);

/* Same, for callers that need only the simulation input. */
int scenario_load(const char *path, scenario_t *sc, char *err, size_t err_len);

/* Default group of a scenario name: the name without a trailing
 * "_off", "_ideal" or "_on". 0 ok, -1 truncated. */
int scenario_group_from_name(const char *name, char *group, size_t len);

#endif /* SKIDPROOF_SCENARIO_INI_H */
