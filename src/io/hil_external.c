/* hil_external.c -- see hil_external.h. */
#include "hil_external.h"

#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "hil_serial.h"
#include "value_parse.h"

void hil_external_default(hil_external_t *x)
{
    memset(x, 0, sizeof *x);
    x->transport = HIL_TRANSPORT_UNIX;
    x->timeout_us = HIL_TIMEOUT_US_DEFAULT;
    x->baud = HIL_BAUD_DEFAULT;
    x->mode = HIL_MODE_LOCKSTEP;
    x->pace = 1.0;
    x->lost_after = HIL_LOST_AFTER_DEFAULT;
}

/* A whole number in [lo, hi] (value_parse's syntax), or -1 with *v untouched. */
static int whole(const char *value, double lo, double hi, double *v)
{
    const char *why = NULL;
    double d = 0.0;
    if (value_parse_double(value, &d, &why) != 0 || !(d >= lo) || !(d <= hi) ||
        d != (double)(int64_t)d) {
        return -1;
    }
    *v = d;
    return 0;
}

int hil_external_set(void *target, const char *key, const char *value, char *msg,
                     size_t msg_len)
{
    hil_external_t *x = target;
    x->keys_seen = 1;
    if (strcmp(key, "transport") == 0) {
        if (strcasecmp(value, "unix") == 0) {
            x->transport = HIL_TRANSPORT_UNIX;
        } else if (strcasecmp(value, "tcp") == 0) {
            x->transport = HIL_TRANSPORT_TCP;
        } else if (strcasecmp(value, "serial") == 0) {
            x->transport = HIL_TRANSPORT_SERIAL;
        } else {
            (void)snprintf(msg, msg_len, "transport: '%s' is not one of unix, tcp, serial",
                           value);
            return 2;
        }
        return 0;
    }
    if (strcmp(key, "address") == 0) {
        size_t n = strlen(value);
        if (n == 0 || n >= sizeof x->address) {
            (void)snprintf(msg, msg_len, "address: must be 1..%zu characters (socket path, "
                           "IPv4-address:port or serial device)", sizeof x->address - 1);
            return 2;
        }
        memcpy(x->address, value, n + 1);
        return 0;
    }
    if (strcmp(key, "baud") == 0) {
        double v = 0.0;
        if (whole(value, 1.0, 4000000.0, &v) != 0 || !hil_baud_supported((long)v)) {
            (void)snprintf(msg, msg_len, "baud: '%s' is not a termios rate (1200, 2400, 4800, "
                           "9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, 576000, "
                           "921600, 1000000, 1152000, 1500000, 2000000 .. 4000000 in steps of "
                           "500000)", value);
            return 2;
        }
        x->baud = (long)v;
        return 0;
    }
    if (strcmp(key, "timeout_us") == 0) {
        double v = 0.0;
        if (whole(value, HIL_TIMEOUT_US_MIN, HIL_TIMEOUT_US_MAX, &v) != 0) {
            (void)snprintf(msg, msg_len, "timeout_us: '%s' is not a whole number of us in "
                           "[%d, %d]", value, HIL_TIMEOUT_US_MIN, HIL_TIMEOUT_US_MAX);
            return 2;
        }
        x->timeout_us = (int64_t)v;
        return 0;
    }
    if (strcmp(key, "mode") == 0) {
        if (strcasecmp(value, "lockstep") == 0) {
            x->mode = HIL_MODE_LOCKSTEP;
        } else if (strcasecmp(value, "realtime") == 0) {
            x->mode = HIL_MODE_REALTIME;
        } else {
            (void)snprintf(msg, msg_len, "mode: '%s' is not one of lockstep, realtime", value);
            return 2;
        }
        return 0;
    }
    if (strcmp(key, "pace") == 0) {
        double v = 0.0;
        const char *why = NULL;
        if (value_parse_double(value, &v, &why) != 0 || !(v >= HIL_PACE_MIN) ||
            !(v <= HIL_PACE_MAX)) {
            (void)snprintf(msg, msg_len, "pace: '%s' is not a number in [%g, %g] (plant periods "
                           "per period of wall time)", value, HIL_PACE_MIN, HIL_PACE_MAX);
            return 2;
        }
        x->pace = v;
        return 0;
    }
    if (strcmp(key, "lost_after") == 0) {
        double v = 0.0;
        if (whole(value, HIL_LOST_AFTER_MIN, HIL_LOST_AFTER_MAX, &v) != 0) {
            (void)snprintf(msg, msg_len, "lost_after: '%s' is not a whole number of consecutive "
                           "missed deadlines in [%d, %d]", value, HIL_LOST_AFTER_MIN,
                           HIL_LOST_AFTER_MAX);
            return 2;
        }
        x->lost_after = (int)v;
        return 0;
    }
    (void)snprintf(msg, msg_len, "unknown [external] key '%s' (transport, address, baud, "
                   "timeout_us, mode, pace, lost_after)", key);
    return 1;
}
