/*
 * hil_external.h -- the [external] section of a scenario: where the unit
 * of abs_unit = external listens and how long to wait for it.
 *
 *   [external]
 *   transport = unix | tcp | serial
 *   address = /tmp/unit.sock | 127.0.0.1:5017 | /dev/ttyUSB0
 *   baud = 115200              (serial: a termios rate 1200..4000000)
 *   timeout_us = 200000        (1000..60000000; default 1000000)
 *   mode = lockstep | realtime
 *   pace = 1                   (realtime: k periods of plant time per period
 *                               of wall time, 0.01..100)
 *   lost_after = 10            (realtime: consecutive missed deadlines that
 *                               declare the unit lost, 1..1000)
 */
#ifndef SKIDPROOF_HIL_EXTERNAL_H
#define SKIDPROOF_HIL_EXTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "hil_transport.h"

#define HIL_TIMEOUT_US_MIN 1000
#define HIL_TIMEOUT_US_MAX 60000000
#define HIL_TIMEOUT_US_DEFAULT 1000000
#define HIL_PACE_MIN 0.01
#define HIL_PACE_MAX 100.0
#define HIL_LOST_AFTER_MIN 1
#define HIL_LOST_AFTER_MAX 1000
#define HIL_LOST_AFTER_DEFAULT 10

typedef enum hil_mode {
    HIL_MODE_LOCKSTEP = 0, /* the plant waits for each reply: deterministic */
    HIL_MODE_REALTIME = 1  /* the plant paced on the wall clock; a late reply misses */
} hil_mode_t;

typedef struct hil_external {
    int enabled;                  /* abs_unit = external */
    int keys_seen;                /* any [external] key was set */
    hil_transport_kind_t transport;
    char address[HIL_ADDRESS_MAX]; /* empty: not set */
    long baud;                    /* serial line rate */
    int64_t timeout_us;           /* bound of every wait for the unit (realtime: of HELLO) */
    hil_mode_t mode;
    double pace;                  /* realtime: plant periods per wall-clock period */
    int lost_after;               /* realtime: consecutive misses that lose the unit */
} hil_external_t;

/* Defaults: disabled, unix, no address, HIL_BAUD_DEFAULT, HIL_TIMEOUT_US_DEFAULT,
 * lockstep, pace 1, HIL_LOST_AFTER_DEFAULT. */
void hil_external_default(hil_external_t *x);

/* INI delegate of [external] (ini_loader.h): 0 ok, 1 unknown key, 2 bad value. */
int hil_external_set(void *target, const char *key, const char *value, char *msg,
                     size_t msg_len);

#endif /* SKIDPROOF_HIL_EXTERNAL_H */
