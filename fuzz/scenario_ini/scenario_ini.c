/*
 * scenario_ini.c -- libFuzzer harness of scenario INI parsing and checking.
 *
 * Targets: scenario_file_load (src/io/scenario_ini.c) and through it
 * ini_load (ini_loader.c, libinih's ini_parse_stream), key_table_set and
 * value_parse (every key type), abs_config_set ([abs], src/io/abs_config.c),
 * scenario_group_from_name, and the cross-field checks (abs_init,
 * plant_params_check, plant_init).
 *
 * The loader takes a path and reads it with fopen/getline. Writing each
 * input to a file first (tmpfs) spent about half of the run time in the
 * kernel (ftruncate, pwrite, open, fstat, read, close), so the harness
 * defines fopen: INPUT_PATH opens a read-only stream over the input bytes
 * (fopencookie); any other path goes on to the C library's (or the
 * sanitizer's) fopen. The loader's own code runs unchanged: getline, line
 * counting, ferror, fclose.
 *
 * Oracle (scenario_ini.h, ini_loader.h, BRIEF "bad input"; aborts):
 *  - the result is 0 or -1;
 *  - -1: a NUL-terminated, non-empty message that starts with "path:"
 *    (it names the file; ini_loader.h adds line and [section] key);
 *  - 0: the scenario is one the simulation accepts: the controller boundary
 *    fits (scenario_io_config), abs_init succeeds when abs_unit = on (the
 *    only case in which the simulation initialises the unit), abs_unit is
 *    off/ideal/on, plant_params_check and plant_init succeed; name non-empty, without '/', not starting with '.'; the labels
 *    are NUL-terminated inside their arrays;
 *  - loading the same bytes again gives the same result and message (no
 *    state leaks from one load into the next); checked for one input in 8,
 *    chosen by a hash of the bytes (deterministic), to keep the exec rate.
 */
#define _GNU_SOURCE
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dlfcn.h>
#include <sys/types.h>

#include "abs_unit.h"
#include "plant.h"
#include "scenario_ini.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void fail(const char *what, const char *err)
{
    fprintf(stderr, "scenario_ini oracle violated: %s (message: \"%s\")\n", what, err);
    abort();
}

/* A path no file has: only the harness's fopen can open it. Its base name
 * is what the loader makes the scenario name of when the input sets none. */
#define INPUT_PATH "/nonexistent/skidproof-fuzz/scenario-input.ini"

static struct {
    const uint8_t *data;
    size_t size;
    size_t pos;
} input;

static ssize_t input_read(void *cookie, char *buf, size_t len)
{
    (void)cookie;
    size_t n = input.size - input.pos;
    if (n > len) {
        n = len;
    }
    memcpy(buf, input.data + input.pos, n);
    input.pos += n;
    return (ssize_t)n;
}

static int input_close(void *cookie)
{
    (void)cookie;
    return 0;
}

FILE *fopen(const char *restrict path, const char *restrict mode)
{
    static FILE *(*next_fopen)(const char *, const char *);
    if (strcmp(path, INPUT_PATH) == 0 && strcmp(mode, "r") == 0) {
        const cookie_io_functions_t io = {input_read, NULL, NULL, input_close};
        input.pos = 0;
        return fopencookie(&input, "r", io);
    }
    if (next_fopen == NULL) {
        next_fopen = (FILE * (*)(const char *, const char *)) dlsym(RTLD_NEXT, "fopen");
        if (next_fopen == NULL) {
            abort();
        }
    }
    return next_fopen(path, mode);
}

static int terminated(const char *s, size_t cap)
{
    return memchr(s, '\0', cap) != NULL;
}

static void check_accepted(const scenario_file_t *f)
{
    static abs_params_t abs;
    static abs_state_t unit;
    static plant_state_t st;
    if (!terminated(f->name, sizeof f->name) || !terminated(f->group, sizeof f->group) ||
        !terminated(f->description, sizeof f->description)) {
        fail("accepted scenario with an unterminated label", "");
    }
    if (f->name[0] == '\0' || f->name[0] == '.' || strchr(f->name, '/') != NULL) {
        fail("accepted scenario with an unusable name", f->name);
    }
    abs = f->sc.abs;
    if (scenario_io_config(&f->sc, &abs.io) != 0) {
        fail("accepted scenario whose I/O does not fit the controller boundary", "");
    }
    /* The simulation initialises the unit only for abs_unit = on (sim.h,
     * scenario_ini.c): [abs] values of an off/ideal scenario are not used. */
    if (f->sc.abs_unit == SIM_ABS_ON && abs_init(&unit, &abs) != ABS_PARAM_OK) {
        fail("accepted abs_unit = on scenario that abs_init refuses", "");
    }
    if (f->sc.abs_unit != SIM_ABS_OFF && f->sc.abs_unit != SIM_ABS_IDEAL &&
        f->sc.abs_unit != SIM_ABS_ON) {
        fail("accepted scenario with an unknown abs_unit", "");
    }
    if (plant_params_check(&f->sc.plant) != PLANT_OK) {
        fail("accepted scenario that plant_params_check refuses", "");
    }
    if (plant_init(&st, &f->sc.plant, &f->sc.initial) != PLANT_OK) {
        fail("accepted scenario that plant_init refuses", "");
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static scenario_file_t f;
    static char err[1024];
    static char err2[1024];
    input.data = data;
    input.size = size;
    memset(err, 0x55, sizeof err);
    err[sizeof err - 1] = '\0';
    const int rc = scenario_file_load(INPUT_PATH, &f, err, sizeof err);
    if (rc != 0 && rc != -1) {
        fail("scenario_file_load returned neither 0 nor -1", "");
    }
    if (rc == -1) {
        if (!terminated(err, sizeof err) || err[0] == '\0' || err[0] == 0x55) {
            fail("error without a message", "");
        }
        const size_t n = strlen(INPUT_PATH);
        if (strncmp(err, INPUT_PATH, n) != 0 || err[n] != ':') {
            fail("error message does not start with the file name", err);
        }
    } else {
        check_accepted(&f);
    }
    uint32_t h = 2166136261u; /* FNV-1a */
    for (size_t i = 0; i < size; i++) {
        h = (h ^ data[i]) * 16777619u;
    }
    if ((h & 7u) != 0u) {
        return 0;
    }
    memset(err2, 0x55, sizeof err2);
    err2[sizeof err2 - 1] = '\0';
    const int rc2 = scenario_file_load(INPUT_PATH, &f, err2, sizeof err2);
    if (rc2 != rc || (rc == -1 && strcmp(err, err2) != 0)) {
        fail("a second load of the same bytes gave another result", err2);
    }
    return 0;
}
