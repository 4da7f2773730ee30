/*
 * hil_transport.h -- byte streams for the HIL protocol: a Unix domain
 * socket, TCP (IPv4 loopback) or a serial line (hil_serial.h), and whole
 * frames over them.
 *
 * Every wait is bounded: connect, accept, send and receive take a timeout
 * in microseconds and end with HIL_ERR_TIMEOUT when it passes (poll on
 * CLOCK_MONOTONIC deadlines, so a slow trickle of bytes cannot stretch a
 * wait either). Socket writes use MSG_NOSIGNAL: a peer that went away is
 * HIL_ERR_CLOSED, not a SIGPIPE. A serial line holds each write for the
 * time its bytes take on the wire at the line's baud rate (hil_link_t).
 */
#ifndef SKIDPROOF_HIL_TRANSPORT_H
#define SKIDPROOF_HIL_TRANSPORT_H

#include <stddef.h>
#include <stdint.h>

#include "hil_codec.h"

typedef enum hil_transport_kind {
    HIL_TRANSPORT_UNIX = 0,  /* address: socket path */
    HIL_TRANSPORT_TCP = 1,   /* address: IPv4-address:port, e.g. 127.0.0.1:5017 */
    HIL_TRANSPORT_SERIAL = 2 /* address: the serial device (or the unit's pty link) */
} hil_transport_kind_t;

#define HIL_ADDRESS_MAX 108 /* sun_path of Linux, NUL included */

/* One connection. A serial line is a tty: read/write instead of
 * recv/send, and a write completes only after the time its bytes take at
 * 10 bits each (start, 8 data, stop) at the baud rate, queued behind the
 * bytes still on the line, so that a pseudo-terminal, which moves bytes at
 * memory speed, delays a frame as a bench's serial adapter would. */
typedef struct hil_link {
    int fd;               /* -1: closed */
    int tty;              /* 1: serial line; 0: stream socket */
    int64_t byte_ns;      /* serial: one 8N1 byte on the wire; 0: no line time */
    int64_t line_free_ns; /* serial: CLOCK_MONOTONIC time the line's last byte ends */
    uint8_t rx[HIL_MAX_FRAME]; /* the frame being received */
    size_t rx_have;            /* bytes of it received so far */
} hil_link_t;

/* A connected stream socket (or one end of a socketpair). */
hil_link_t hil_link_socket(int fd);

/* Waits, at most timeout_us, until the peer has read what was written to
 * a Unix socket (TIOCOUTQ: bytes the receiver has not consumed). A peer
 * that hangs up at the first sign of a closed connection, as qemu's
 * socket character device does, would otherwise lose the tail of the last
 * frame. TCP and serial lines return at once. */
void hil_link_drain(const hil_link_t *l, int64_t timeout_us);

/* Closes the descriptor (if open) and marks the link closed. */
void hil_link_close(hil_link_t *l);

/* "unix:PATH", "tcp:HOST:PORT" or "serial:DEVICE" -> kind and address.
 * 0, or -1 with why. */
int hil_endpoint_parse(const char *spec, hil_transport_kind_t *kind, char *address,
                       size_t address_len, char *err, size_t err_len);

/* Listening socket on the endpoint (a stale Unix socket file is replaced).
 * The descriptor, or -1 with why. */
int hil_listen(hil_transport_kind_t kind, const char *address, char *err, size_t err_len);

/* One connection from the listening socket within timeout_us: HIL_OK and
 * *l, or HIL_ERR_TIMEOUT / HIL_ERR_IO. */
int hil_accept(int listen_fd, int64_t timeout_us, hil_link_t *l);

/* Connects within timeout_us (a refused connection, or a serial device
 * that does not exist yet, is retried until then: a unit started beside
 * the simulator may not be listening yet). baud: the serial line's rate
 * (hil_serial.h), unused for sockets. HIL_OK and *l, or HIL_ERR_TIMEOUT /
 * HIL_ERR_IO with why. */
int hil_connect(hil_transport_kind_t kind, const char *address, long baud, int64_t timeout_us,
                hil_link_t *l, char *err, size_t err_len);

/* Waits up to timeout_us for a byte to read: HIL_OK, HIL_ERR_TIMEOUT or
 * HIL_ERR_IO. */
int hil_wait_readable(const hil_link_t *l, int64_t timeout_us);

/* Writes all n bytes within timeout_us (on a serial line: and waits for
 * their line time). HIL_OK, HIL_ERR_TIMEOUT, HIL_ERR_CLOSED or HIL_ERR_IO. */
int hil_write_all(hil_link_t *l, const uint8_t *b, size_t n, int64_t timeout_us);

/* Encodes and writes *m. */
int hil_send(hil_link_t *l, const hil_msg_t *m, int64_t timeout_us);

/* Reads one frame (header, then the length it announces) within
 * timeout_us and decodes it. HIL_OK and *m, or an HIL_ERR_* code: a codec
 * error (the stream is then out of step: close it), HIL_ERR_TIMEOUT (the
 * bytes of the frame received so far are kept in *l: a later call
 * completes it), HIL_ERR_CLOSED or HIL_ERR_IO. */
int hil_recv(hil_link_t *l, hil_msg_t *m, int64_t timeout_us);

#endif /* SKIDPROOF_HIL_TRANSPORT_H */
