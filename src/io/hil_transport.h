/*
 * hil_transport.h -- byte streams for the HIL protocol: a Unix domain
 * socket or TCP (IPv4 loopback), and whole frames over them.
 *
 * Every wait is bounded: connect, accept, send and receive take a timeout
 * in microseconds and end with HIL_ERR_TIMEOUT when it passes (poll on
 * CLOCK_MONOTONIC deadlines, so a slow trickle of bytes cannot stretch a
 * wait either). Writes use MSG_NOSIGNAL: a peer that went away is
 * HIL_ERR_CLOSED, not a SIGPIPE.
 */
#ifndef SKIDPROOF_HIL_TRANSPORT_H
#define SKIDPROOF_HIL_TRANSPORT_H

#include <stddef.h>
#include <stdint.h>

#include "hil_codec.h"

typedef enum hil_transport_kind {
    HIL_TRANSPORT_UNIX = 0, /* address: socket path */
    HIL_TRANSPORT_TCP = 1   /* address: IPv4-address:port, e.g. 127.0.0.1:5017 */
} hil_transport_kind_t;

#define HIL_ADDRESS_MAX 108 /* sun_path of Linux, NUL included */

/* "unix:PATH" or "tcp:HOST:PORT" -> kind and address. 0, or -1 with why. */
int hil_endpoint_parse(const char *spec, hil_transport_kind_t *kind, char *address,
                       size_t address_len, char *err, size_t err_len);

/* Listening socket on the endpoint (a stale Unix socket file is replaced).
 * The descriptor, or -1 with why. */
int hil_listen(hil_transport_kind_t kind, const char *address, char *err, size_t err_len);

/* One connection from the listening socket within timeout_us: HIL_OK and
 * *fd, or HIL_ERR_TIMEOUT / HIL_ERR_IO. */
int hil_accept(int listen_fd, int64_t timeout_us, int *fd);

/* Connects within timeout_us (a refused connection is retried until then:
 * a unit started beside the simulator may not be listening yet). HIL_OK
 * and *fd, or HIL_ERR_TIMEOUT / HIL_ERR_IO with why. */
int hil_connect(hil_transport_kind_t kind, const char *address, int64_t timeout_us, int *fd,
                char *err, size_t err_len);

/* Writes all n bytes within timeout_us. HIL_OK, HIL_ERR_TIMEOUT,
 * HIL_ERR_CLOSED or HIL_ERR_IO. */
int hil_write_all(int fd, const uint8_t *b, size_t n, int64_t timeout_us);

/* Encodes and writes *m. */
int hil_send(int fd, const hil_msg_t *m, int64_t timeout_us);

/* Reads one frame (header, then the length it announces) within
 * timeout_us and decodes it. HIL_OK and *m, or an HIL_ERR_* code: a codec
 * error (the stream is then out of step: close it), HIL_ERR_TIMEOUT,
 * HIL_ERR_CLOSED or HIL_ERR_IO. */
int hil_recv(int fd, hil_msg_t *m, int64_t timeout_us);

#endif /* SKIDPROOF_HIL_TRANSPORT_H */
