/* hil_transport.c -- see hil_transport.h. */
#define _GNU_SOURCE /* ppoll: waits to the microsecond, for real-time deadlines */
#include "hil_transport.h"
#include "hil_serial.h"

#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

static int64_t now_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000 + (int64_t)ts.tv_nsec;
}

static int64_t now_us(void)
{
    return now_ns() / 1000;
}

hil_link_t hil_link_socket(int fd)
{
    hil_link_t l;
    memset(&l, 0, sizeof l);
    l.fd = fd;
    return l;
}

void hil_link_drain(const hil_link_t *l, int64_t timeout_us)
{
    if (l->fd < 0 || l->tty) {
        return; /* a pty keeps what was written while the unit holds its end */
    }
    const int64_t deadline = now_us() + timeout_us;
    int queued = 0;
    while (ioctl(l->fd, TIOCOUTQ, &queued) == 0 && queued > 0 && now_us() < deadline) {
        struct timespec pause = {0, 1000000L}; /* 1 ms */
        (void)nanosleep(&pause, NULL);
    }
}

void hil_link_close(hil_link_t *l)
{
    if (l->fd >= 0) {
        (void)close(l->fd);
    }
    l->fd = -1;
    l->rx_have = 0;
}

/* Waits for events on fd until the deadline: 1 ready, 0 timeout, -1 error.
 * ppoll, not poll: poll counts whole milliseconds, half a control period. */
static int wait_fd(int fd, short events, int64_t deadline_us)
{
    for (;;) {
        int64_t left = deadline_us - now_us();
        if (left <= 0) {
            return 0;
        }
        if (left > 60000000) {
            left = 60000000;
        }
        struct timespec ts = {(time_t)(left / 1000000), (long)(left % 1000000) * 1000L};
        struct pollfd p = {fd, events, 0};
        int rc = ppoll(&p, 1, &ts, NULL);
        if (rc > 0) {
            return 1;
        }
        if (rc < 0 && errno != EINTR) {
            return -1;
        }
    }
}

static void set_err(char *err, size_t len, const char *fmt, const char *a, const char *b)
{
    if (err != NULL && len > 0) {
        (void)snprintf(err, len, fmt, a, b);
    }
}

int hil_endpoint_parse(const char *spec, hil_transport_kind_t *kind, char *address,
                       size_t address_len, char *err, size_t err_len)
{
    const char *rest = NULL;
    if (strncmp(spec, "unix:", 5) == 0) {
        *kind = HIL_TRANSPORT_UNIX;
        rest = spec + 5;
    } else if (strncmp(spec, "tcp:", 4) == 0) {
        *kind = HIL_TRANSPORT_TCP;
        rest = spec + 4;
    } else if (strncmp(spec, "serial:", 7) == 0) {
        *kind = HIL_TRANSPORT_SERIAL;
        rest = spec + 7;
    } else {
        set_err(err, err_len, "endpoint '%s': expected unix:PATH, tcp:HOST:PORT or "
                "serial:DEVICE%s", spec, "");
        return -1;
    }
    size_t n = strlen(rest);
    if (n == 0 || n >= address_len || n >= HIL_ADDRESS_MAX) {
        /* the reason first: a long spec may not fit the message */
        set_err(err, err_len, "endpoint address empty or longer than %s bytes: '%s'", "107",
                spec);
        return -1;
    }
    memcpy(address, rest, n + 1);
    return 0;
}

/* IPv4 "a.b.c.d:port" (or "localhost:port") into *sa. */
static int tcp_address(const char *address, struct sockaddr_in *sa)
{
    const char *colon = strrchr(address, ':');
    if (colon == NULL || colon == address || colon[1] == '\0') {
        return -1;
    }
    char host[64];
    size_t hn = (size_t)(colon - address);
    if (hn >= sizeof host) {
        return -1;
    }
    memcpy(host, address, hn);
    host[hn] = '\0';
    char *end = NULL;
    long port = strtol(colon + 1, &end, 10);
    if (*end != '\0' || port < 1 || port > 65535) {
        return -1;
    }
    memset(sa, 0, sizeof *sa);
    sa->sin_family = AF_INET;
    sa->sin_port = htons((uint16_t)port);
    if (strcmp(host, "localhost") == 0) {
        (void)strcpy(host, "127.0.0.1");
    }
    return inet_pton(AF_INET, host, &sa->sin_addr) == 1 ? 0 : -1;
}

/* The socket address of an endpoint; 0, or -1 when it does not parse. */
static int endpoint_sockaddr(hil_transport_kind_t kind, const char *address,
                             struct sockaddr_storage *ss, socklen_t *sl)
{
    memset(ss, 0, sizeof *ss);
    if (kind == HIL_TRANSPORT_UNIX) {
        struct sockaddr_un *su = (struct sockaddr_un *)ss;
        size_t n = strlen(address);
        if (n == 0 || n >= sizeof su->sun_path) {
            return -1;
        }
        su->sun_family = AF_UNIX;
        memcpy(su->sun_path, address, n + 1);
        *sl = (socklen_t)sizeof *su;
        return 0;
    }
    if (tcp_address(address, (struct sockaddr_in *)ss) != 0) {
        return -1;
    }
    *sl = (socklen_t)sizeof(struct sockaddr_in);
    return 0;
}

/* Lock-step sends one small frame and waits for the answer: without
 * TCP_NODELAY, Nagle's algorithm would hold each frame for the ACK. */
static void tcp_nodelay(hil_transport_kind_t kind, int fd)
{
    if (kind == HIL_TRANSPORT_TCP) {
        int one = 1;
        (void)setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    }
}

int hil_listen(hil_transport_kind_t kind, const char *address, char *err, size_t err_len)
{
    struct sockaddr_storage ss;
    socklen_t sl = 0;
    if (endpoint_sockaddr(kind, address, &ss, &sl) != 0) {
        set_err(err, err_len, "listen address '%s' does not parse (%s)", address,
                kind == HIL_TRANSPORT_UNIX ? "socket path" : "IPv4-address:port");
        return -1;
    }
    int fd = socket(kind == HIL_TRANSPORT_UNIX ? AF_UNIX : AF_INET, SOCK_STREAM, 0);
    if (fd < 0) {
        set_err(err, err_len, "socket for '%s': %s", address, strerror(errno));
        return -1;
    }
    if (kind == HIL_TRANSPORT_UNIX) {
        (void)unlink(address); /* a socket file left by an earlier unit */
    } else {
        int one = 1;
        (void)setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    }
    if (bind(fd, (struct sockaddr *)&ss, sl) != 0 || listen(fd, 4) != 0) {
        set_err(err, err_len, "listen on '%s': %s", address, strerror(errno));
        (void)close(fd);
        return -1;
    }
    return fd;
}

int hil_accept(int listen_fd, int64_t timeout_us, hil_link_t *l)
{
    int w = wait_fd(listen_fd, POLLIN, now_us() + timeout_us);
    if (w <= 0) {
        return w == 0 ? HIL_ERR_TIMEOUT : HIL_ERR_IO;
    }
    int c = accept(listen_fd, NULL, NULL);
    if (c < 0) {
        return HIL_ERR_IO;
    }
    /* the unit's replies too: one small frame each (a Unix socket refuses
     * the option, harmlessly) */
    int one = 1;
    (void)setsockopt(c, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    *l = hil_link_socket(c);
    return HIL_OK;
}

int hil_connect(hil_transport_kind_t kind, const char *address, long baud, int64_t timeout_us,
                hil_link_t *l, char *err, size_t err_len)
{
    if (kind == HIL_TRANSPORT_SERIAL) {
        return hil_serial_open(address, baud, timeout_us, l, err, err_len);
    }
    struct sockaddr_storage ss;
    socklen_t sl = 0;
    if (endpoint_sockaddr(kind, address, &ss, &sl) != 0) {
        set_err(err, err_len, "unit address '%s' does not parse (%s)", address,
                kind == HIL_TRANSPORT_UNIX ? "socket path" : "IPv4-address:port");
        return HIL_ERR_IO;
    }
    const int64_t deadline = now_us() + timeout_us;
    for (;;) {
        int s = socket(kind == HIL_TRANSPORT_UNIX ? AF_UNIX : AF_INET, SOCK_STREAM, 0);
        if (s < 0) {
            set_err(err, err_len, "socket for '%s': %s", address, strerror(errno));
            return HIL_ERR_IO;
        }
        /* a blocking connect to loopback or a local socket answers at once:
         * refused (no listener yet) or accepted into the backlog */
        if (connect(s, (struct sockaddr *)&ss, sl) == 0) {
            tcp_nodelay(kind, s);
            *l = hil_link_socket(s);
            return HIL_OK;
        }
        int e = errno;
        (void)close(s);
        if ((e != ECONNREFUSED && e != ENOENT && e != EAGAIN) || now_us() >= deadline) {
            set_err(err, err_len, "connect to unit at '%s': %s", address,
                    now_us() >= deadline ? "no unit listening within timeout_us" : strerror(e));
            return now_us() >= deadline ? HIL_ERR_TIMEOUT : HIL_ERR_IO;
        }
        struct timespec pause = {0, 10000000L}; /* 10 ms between attempts */
        (void)nanosleep(&pause, NULL);
    }
}

/* A serial line's bytes take their line time, behind those still on the
 * wire: the write returns when the last one would have left, and its
 * bytes are delivered then (a receiver decodes only whole frames, so the
 * frame is complete at the same time as on a real line). */
static int line_time(hil_link_t *l, size_t n, int64_t deadline_us)
{
    if (l->byte_ns <= 0) {
        return HIL_OK;
    }
    int64_t start = now_ns();
    if (l->line_free_ns > start) {
        start = l->line_free_ns;
    }
    int64_t end = start + (int64_t)n * l->byte_ns;
    if (end / 1000 > deadline_us) {
        return HIL_ERR_TIMEOUT;
    }
    struct timespec ts = {(time_t)(end / 1000000000), (long)(end % 1000000000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
    }
    l->line_free_ns = end;
    return HIL_OK;
}

/* Never blocks (a tty is opened O_NONBLOCK): the caller polls only when
 * the buffer is full, not before every frame (a system call less per
 * frame, in a loop of two frames per control period). */
static ssize_t put(const hil_link_t *l, const uint8_t *b, size_t n)
{
    return l->tty ? write(l->fd, b, n) : send(l->fd, b, n, MSG_NOSIGNAL | MSG_DONTWAIT);
}

int hil_write_all(hil_link_t *l, const uint8_t *b, size_t n, int64_t timeout_us)
{
    const int64_t deadline = now_us() + timeout_us;
    int rc = line_time(l, n, deadline);
    if (rc != HIL_OK) {
        return rc;
    }
    size_t done = 0;
    while (done < n) {
        ssize_t k = put(l, b + done, n - done);
        if (k < 0) {
            if (errno == EINTR) {
                continue;
            }
            if (errno == EAGAIN || errno == EWOULDBLOCK) {
                int w = wait_fd(l->fd, POLLOUT, deadline);
                if (w <= 0) {
                    return w == 0 ? HIL_ERR_TIMEOUT : HIL_ERR_IO;
                }
                continue;
            }
            /* a tty whose other end is gone answers EIO */
            return errno == EPIPE || errno == ECONNRESET || (l->tty && errno == EIO)
                       ? HIL_ERR_CLOSED
                       : HIL_ERR_IO;
        }
        done += (size_t)k;
    }
    return HIL_OK;
}

int hil_send(hil_link_t *l, const hil_msg_t *m, int64_t timeout_us)
{
    uint8_t b[HIL_MAX_FRAME];
    size_t n = hil_encode(m, b, sizeof b);
    if (n == 0) {
        return HIL_ERR_TYPE;
    }
    return hil_write_all(l, b, n, timeout_us);
}

/* Reads exactly n bytes before the deadline. */
/* Reads into the link's receive buffer until it holds n bytes, never more
 * (the next frame's bytes stay in the stream). A timeout keeps what has
 * come: the next hil_recv goes on with the same frame, so a reply that
 * misses its deadline half way (real-time mode) leaves the stream in step. */
static int fill_to(hil_link_t *l, size_t n, int64_t deadline_us)
{
    while (l->rx_have < n) {
        uint8_t *b = l->rx + l->rx_have;
        size_t want = n - l->rx_have;
        /* A frame's first bytes are waited for; the rest comes with them,
         * so a socket tries to read it first and waits only if it is not
         * there (a system call less per frame). A raw tty reads 0 both for
         * "nothing yet" and for a hang-up, so it is read only once a poll
         * said there is something. */
        if (l->tty || l->rx_have == 0) {
            int w = wait_fd(l->fd, POLLIN, deadline_us);
            if (w <= 0) {
                return w == 0 ? HIL_ERR_TIMEOUT : HIL_ERR_IO;
            }
        }
        ssize_t k = l->tty ? read(l->fd, b, want) : recv(l->fd, b, want, MSG_DONTWAIT);
        if (k == 0) {
            return HIL_ERR_CLOSED; /* a socket's end of stream, a tty's hang-up */
        }
        if (k < 0) {
            if (errno == EINTR) {
                continue;
            }
            if (errno == EAGAIN || errno == EWOULDBLOCK) {
                int w = wait_fd(l->fd, POLLIN, deadline_us);
                if (w <= 0) {
                    return w == 0 ? HIL_ERR_TIMEOUT : HIL_ERR_IO;
                }
                continue;
            }
            return errno == ECONNRESET || (l->tty && errno == EIO) ? HIL_ERR_CLOSED : HIL_ERR_IO;
        }
        l->rx_have += (size_t)k;
    }
    return HIL_OK;
}

int hil_wait_readable(const hil_link_t *l, int64_t timeout_us)
{
    int w = wait_fd(l->fd, POLLIN, now_us() + timeout_us);
    return w > 0 ? HIL_OK : (w == 0 ? HIL_ERR_TIMEOUT : HIL_ERR_IO);
}

int hil_recv(hil_link_t *l, hil_msg_t *m, int64_t timeout_us)
{
    const int64_t deadline = now_us() + timeout_us;
    int rc = fill_to(l, HIL_HEADER_SIZE, deadline);
    if (rc != HIL_OK) {
        return rc;
    }
    size_t size = 0;
    rc = hil_header_check(l->rx, HIL_HEADER_SIZE, &size);
    if (rc == HIL_OK) {
        rc = fill_to(l, size, deadline);
        if (rc == HIL_ERR_TIMEOUT) {
            return rc; /* the rest of this frame may still come */
        }
    }
    /* bad magic, version, type or length: nothing more is read; a whole
     * frame, or a stream that ended: the buffer starts afresh */
    l->rx_have = 0;
    return rc == HIL_OK ? hil_decode(l->rx, size, m) : rc;
}
