/* hil_external.c -- see hil_external.h. */
#include "hil_external.h"

#include <stdio.h>
#include <string.h>

#include "value_parse.h"

void hil_external_default(hil_external_t *x)
{
    memset(x, 0, sizeof *x);
    x->transport = HIL_TRANSPORT_UNIX;
    x->timeout_us = HIL_TIMEOUT_US_DEFAULT;
}

int hil_external_set(void *target, const char *key, const char *value, char *msg,
                     size_t msg_len)
{
    hil_external_t *x = target;
    x->keys_seen = 1;
    if (strcmp(key, "transport") == 0) {
        if (strcmp(value, "unix") == 0) {
            x->transport = HIL_TRANSPORT_UNIX;
        } else if (strcmp(value, "tcp") == 0) {
            x->transport = HIL_TRANSPORT_TCP;
        } else {
            (void)snprintf(msg, msg_len, "transport: '%s' is not one of unix, tcp (serial: not "
                           "implemented yet)", value);
            return 2;
        }
        return 0;
    }
    if (strcmp(key, "address") == 0) {
        size_t n = strlen(value);
        if (n == 0 || n >= sizeof x->address) {
            (void)snprintf(msg, msg_len, "address: must be 1..%zu characters (socket path or "
                           "IPv4-address:port)", sizeof x->address - 1);
            return 2;
        }
        memcpy(x->address, value, n + 1);
        return 0;
    }
    if (strcmp(key, "timeout_us") == 0) {
        double v = 0.0;
        const char *why = NULL;
        if (value_parse_double(value, &v, &why) != 0 || !(v >= HIL_TIMEOUT_US_MIN) ||
            !(v <= HIL_TIMEOUT_US_MAX) || v != (double)(int64_t)v) {
            (void)snprintf(msg, msg_len, "timeout_us: '%s' is not a whole number of us in "
                           "[%d, %d]", value, HIL_TIMEOUT_US_MIN, HIL_TIMEOUT_US_MAX);
            return 2;
        }
        x->timeout_us = (int64_t)v;
        return 0;
    }
    if (strcmp(key, "mode") == 0) {
        if (strcmp(value, "lockstep") == 0) {
            return 0;
        }
        (void)snprintf(msg, msg_len, "mode: '%s' is not supported (lockstep only; realtime is "
                       "not implemented yet)", value);
        return 2;
    }
    (void)snprintf(msg, msg_len, "unknown [external] key '%s' (transport, address, timeout_us, "
                   "mode)", key);
    return 1;
}
