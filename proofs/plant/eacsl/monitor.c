/*
 * monitor.c -- E-ACSL assertion handler for the `make eacsl` build (never in
 * the simulator proper). It replaces the RTL's print-and-abort handler
 * (E_ACSL_EXTERNAL_ASSERT) so that one run counts every check and every
 * violation per property instead of stopping at the first, and writes one
 * line per property to $EACSL_REPORT at exit: "name<TAB>kind<TAB>checks<TAB>violations".
 * It also starts the RTL's memory model, since main is not instrumented.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "e_acsl.h"

#define MONITOR_MAX 128

typedef struct monitor_entry {
    const char *name;
    const char *kind;
    unsigned long checks;
    unsigned long violations;
} monitor_entry_t;

static monitor_entry_t monitor_table[MONITOR_MAX];
static int monitor_used;

static void monitor_write(void)
{
    const char *path = getenv("EACSL_REPORT");
    FILE *out = path != NULL ? fopen(path, "w") : stderr;
    if (out == NULL) {
        return;
    }
    for (int i = 0; i < monitor_used; ++i) {
        fprintf(out, "%s\t%s\t%lu\t%lu\n", monitor_table[i].name, monitor_table[i].kind,
                monitor_table[i].checks, monitor_table[i].violations);
    }
    if (out != stderr) {
        fclose(out);
    }
}

__attribute__((constructor)) static void monitor_init(void)
{
    eacsl_memory_init(NULL, NULL, sizeof(void *));
    atexit(monitor_write);
}

void eacsl_runtime_assert(int predicate, eacsl_assert_data_t *data)
{
    const char *name = data->name != NULL ? data->name : data->pred_txt;
    int i = 0;
    while (i < monitor_used && !(strcmp(monitor_table[i].name, name) == 0 &&
                                 strcmp(monitor_table[i].kind, data->kind) == 0)) {
        ++i;
    }
    if (i == monitor_used) {
        if (monitor_used == MONITOR_MAX) {
            return;
        }
        monitor_table[i].name = name;
        monitor_table[i].kind = data->kind;
        ++monitor_used;
    }
    monitor_table[i].checks++;
    if (!predicate) {
        monitor_table[i].violations++;
    }
}
