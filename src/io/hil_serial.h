/*
 * hil_serial.h -- the serial line of the HIL protocol: a tty in raw 8N1
 * (no parity, one stop bit, no flow control, no echo, no line editing) at
 * a standard baud rate.
 *
 * The simulator opens the device named by `[external] address`. The unit
 * (`skidproof unit --listen serial:PATH`) opens PATH when it is a
 * character device (a real port, e.g. /dev/ttyUSB0); otherwise it creates
 * a pseudo-terminal pair, serves the master side and makes PATH a
 * symbolic link to the slave, so that the simulator on the same machine
 * opens PATH as it would a bench's cable. A pseudo-terminal moves bytes at
 * memory speed and ignores the baud rate; the line time of hil_link_t
 * (hil_transport.h) supplies the delay a real line at that rate would
 * have.
 */
#ifndef SKIDPROOF_HIL_SERIAL_H
#define SKIDPROOF_HIL_SERIAL_H

#include <stddef.h>
#include <stdint.h>

#include "hil_transport.h"

#define HIL_BAUD_DEFAULT 115200L

/* 1 when baud is one of the termios rates 1200 .. 4000000, else 0. */
int hil_baud_supported(long baud);

/* Line time of one 8N1 byte (10 bits) at baud, in ns. */
int64_t hil_byte_ns(long baud);

/* Opens the serial device at path in raw 8N1 at baud and drops what its
 * input holds. A path that does not exist yet is retried every 10 ms
 * until timeout_us (the unit may not have made its link yet). HIL_OK and
 * *l, or HIL_ERR_TIMEOUT / HIL_ERR_IO with why. */
int hil_serial_open(const char *path, long baud, int64_t timeout_us, hil_link_t *l, char *err,
                    size_t err_len);

/* The unit's end of a serial line. */
typedef struct hil_serial_unit {
    hil_link_t link;             /* the device, or the pty master */
    int slave_fd;                /* the pty slave kept open (-1: a device) */
    char path[HIL_ADDRESS_MAX];  /* the link made at path ("" : none made) */
    char slave[HIL_ADDRESS_MAX]; /* the pty slave's name */
} hil_serial_unit_t;

/* The unit's side of `serial:PATH` (above). The pty's slave stays open in
 * the unit too: a master whose slave is closed polls as hung up, so
 * between two simulators the unit would otherwise spin. 0, or -1 with
 * why (PATH exists and is neither a symbolic link nor a character
 * device, or the pty cannot be made). */
int hil_serial_unit_open(const char *path, long baud, hil_serial_unit_t *u, char *err,
                         size_t err_len);

/* Closes both ends and removes the link (if it still points at this
 * unit's slave). */
void hil_serial_unit_close(hil_serial_unit_t *u);

/* Drops the bytes waiting in the line's input: after a session that ended
 * out of step, the next one starts at a frame boundary. */
void hil_serial_drop_input(const hil_link_t *l);

#endif /* SKIDPROOF_HIL_SERIAL_H */
