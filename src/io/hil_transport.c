/* hil_transport.c -- see hil_transport.h. */
#include "hil_transport.h"

#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

static int64_t now_us(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + (int64_t)ts.tv_nsec / 1000;
}

/* Waits for events on fd until the deadline: 1 ready, 0 timeout, -1 error.
 * poll counts milliseconds: the remainder is rounded up, never down to a
 * busy 0 ms wait. */
static int wait_fd(int fd, short events, int64_t deadline_us)
{
    for (;;) {
        int64_t left = deadline_us - now_us();
        if (left <= 0) {
            return 0;
        }
        int64_t ms = (left + 999) / 1000;
        struct pollfd p = {fd, events, 0};
        int rc = poll(&p, 1, ms > 60000 ? 60000 : (int)ms);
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
    } else {
        set_err(err, err_len, "endpoint '%s': expected unix:PATH or tcp:HOST:PORT%s", spec, "");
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

int hil_accept(int listen_fd, int64_t timeout_us, int *fd)
{
    int w = wait_fd(listen_fd, POLLIN, now_us() + timeout_us);
    if (w <= 0) {
        return w == 0 ? HIL_ERR_TIMEOUT : HIL_ERR_IO;
    }
    int c = accept(listen_fd, NULL, NULL);
    if (c < 0) {
        return HIL_ERR_IO;
    }
    *fd = c;
    return HIL_OK;
}

int hil_connect(hil_transport_kind_t kind, const char *address, int64_t timeout_us, int *fd,
                char *err, size_t err_len)
{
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
            *fd = s;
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

int hil_write_all(int fd, const uint8_t *b, size_t n, int64_t timeout_us)
{
    const int64_t deadline = now_us() + timeout_us;
    size_t done = 0;
    while (done < n) {
        int w = wait_fd(fd, POLLOUT, deadline);
        if (w <= 0) {
            return w == 0 ? HIL_ERR_TIMEOUT : HIL_ERR_IO;
        }
        ssize_t k = send(fd, b + done, n - done, MSG_NOSIGNAL);
        if (k < 0) {
            if (errno == EINTR || errno == EAGAIN) {
                continue;
            }
            return errno == EPIPE || errno == ECONNRESET ? HIL_ERR_CLOSED : HIL_ERR_IO;
        }
        done += (size_t)k;
    }
    return HIL_OK;
}

int hil_send(int fd, const hil_msg_t *m, int64_t timeout_us)
{
    uint8_t b[HIL_MAX_FRAME];
    size_t n = hil_encode(m, b, sizeof b);
    if (n == 0) {
        return HIL_ERR_TYPE;
    }
    return hil_write_all(fd, b, n, timeout_us);
}

/* Reads exactly n bytes before the deadline. */
static int read_exact(int fd, uint8_t *b, size_t n, int64_t deadline_us)
{
    size_t done = 0;
    while (done < n) {
        int w = wait_fd(fd, POLLIN, deadline_us);
        if (w <= 0) {
            return w == 0 ? HIL_ERR_TIMEOUT : HIL_ERR_IO;
        }
        ssize_t k = recv(fd, b + done, n - done, 0);
        if (k == 0) {
            return HIL_ERR_CLOSED;
        }
        if (k < 0) {
            if (errno == EINTR || errno == EAGAIN) {
                continue;
            }
            return errno == ECONNRESET ? HIL_ERR_CLOSED : HIL_ERR_IO;
        }
        done += (size_t)k;
    }
    return HIL_OK;
}

int hil_recv(int fd, hil_msg_t *m, int64_t timeout_us)
{
    const int64_t deadline = now_us() + timeout_us;
    uint8_t b[HIL_MAX_FRAME];
    int rc = read_exact(fd, b, HIL_HEADER_SIZE, deadline);
    if (rc != HIL_OK) {
        return rc;
    }
    size_t size = 0;
    rc = hil_header_check(b, HIL_HEADER_SIZE, &size);
    if (rc != HIL_OK) {
        return rc; /* bad magic, version, type or length: nothing more is read */
    }
    rc = read_exact(fd, b + HIL_HEADER_SIZE, size - HIL_HEADER_SIZE, deadline);
    if (rc != HIL_OK) {
        return rc;
    }
    return hil_decode(b, size, m);
}
