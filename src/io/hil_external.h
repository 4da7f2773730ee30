/*
 * hil_external.h -- the [external] section of a scenario: where the unit
 * of abs_unit = external listens and how long to wait for it.
 *
 *   [external]
 *   transport = unix | tcp
 *   address = /tmp/unit.sock | 127.0.0.1:5017
 *   timeout_us = 200000        (1000..60000000; default 1000000)
 *   mode = lockstep            (realtime: not implemented, refused)
 */
#ifndef SKIDPROOF_HIL_EXTERNAL_H
#define SKIDPROOF_HIL_EXTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "hil_transport.h"

#define HIL_TIMEOUT_US_MIN 1000
#define HIL_TIMEOUT_US_MAX 60000000
#define HIL_TIMEOUT_US_DEFAULT 1000000

typedef struct hil_external {
    int enabled;                  /* abs_unit = external */
    int keys_seen;                /* any [external] key was set */
    hil_transport_kind_t transport;
    char address[HIL_ADDRESS_MAX]; /* empty: not set */
    int64_t timeout_us;           /* bound of every wait for the unit */
} hil_external_t;

/* Defaults: disabled, unix, no address, HIL_TIMEOUT_US_DEFAULT. */
void hil_external_default(hil_external_t *x);

/* INI delegate of [external] (ini_loader.h): 0 ok, 1 unknown key, 2 bad value. */
int hil_external_set(void *target, const char *key, const char *value, char *msg,
                     size_t msg_len);

#endif /* SKIDPROOF_HIL_EXTERNAL_H */
