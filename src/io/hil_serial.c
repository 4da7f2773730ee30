/* hil_serial.c -- see hil_serial.h. */
#define _XOPEN_SOURCE 700 /* posix_openpt, grantpt, unlockpt, ptsname */
#define _DEFAULT_SOURCE   /* the termios rates above 38400, CRTSCTS */
#include "hil_serial.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

typedef struct baud_row {
    long baud;
    speed_t code;
} baud_row_t;

static const baud_row_t k_bauds[] = {
    {1200L, B1200},       {2400L, B2400},       {4800L, B4800},       {9600L, B9600},
    {19200L, B19200},     {38400L, B38400},     {57600L, B57600},     {115200L, B115200},
    {230400L, B230400},   {460800L, B460800},   {500000L, B500000},   {576000L, B576000},
    {921600L, B921600},   {1000000L, B1000000}, {1152000L, B1152000}, {1500000L, B1500000},
    {2000000L, B2000000}, {2500000L, B2500000}, {3000000L, B3000000}, {3500000L, B3500000},
    {4000000L, B4000000},
};

static int baud_code(long baud, speed_t *code)
{
    for (size_t i = 0; i < sizeof k_bauds / sizeof k_bauds[0]; i++) {
        if (k_bauds[i].baud == baud) {
            *code = k_bauds[i].code;
            return 0;
        }
    }
    return -1;
}

int hil_baud_supported(long baud)
{
    speed_t code;
    return baud_code(baud, &code) == 0;
}

int64_t hil_byte_ns(long baud)
{
    return baud > 0 ? (10LL * 1000000000LL + baud / 2) / baud : 0;
}

static void set_err(char *err, size_t len, const char *fmt, const char *a, const char *b)
{
    if (err != NULL && len > 0) {
        (void)snprintf(err, len, fmt, a, b);
    }
}

/* Raw 8N1 at the rate, no flow control; reads never block in the driver
 * (VMIN = VTIME = 0: the transport polls with its own deadlines). */
static int make_raw(int fd, long baud)
{
    speed_t code;
    struct termios t;
    if (baud_code(baud, &code) != 0 || tcgetattr(fd, &t) != 0) {
        return -1;
    }
    t.c_iflag &= ~(tcflag_t)(IGNBRK | BRKINT | PARMRK | ISTRIP | INLCR | IGNCR | ICRNL | IXON |
                             IXOFF | IXANY | INPCK);
    t.c_oflag &= ~(tcflag_t)OPOST;
    t.c_lflag &= ~(tcflag_t)(ECHO | ECHONL | ICANON | ISIG | IEXTEN);
    t.c_cflag &= ~(tcflag_t)(CSIZE | PARENB | CSTOPB | CRTSCTS);
    t.c_cflag |= (tcflag_t)(CS8 | CREAD | CLOCAL);
    t.c_cc[VMIN] = 0;
    t.c_cc[VTIME] = 0;
    if (cfsetispeed(&t, code) != 0 || cfsetospeed(&t, code) != 0 ||
        tcsetattr(fd, TCSANOW, &t) != 0) {
        return -1;
    }
    /* a port that cannot run at the rate keeps another one: say so */
    struct termios back;
    if (tcgetattr(fd, &back) != 0 || cfgetospeed(&back) != code) {
        return -1;
    }
    (void)tcflush(fd, TCIOFLUSH);
    return 0;
}

static void line_link(hil_link_t *l, int fd, long baud)
{
    /* a frame's line time is tens of us: the default 50 us timer slack of
     * Linux would be most of it */
    (void)prctl(PR_SET_TIMERSLACK, 1000UL, 0UL, 0UL, 0UL);
    memset(l, 0, sizeof *l);
    l->fd = fd;
    l->tty = 1;
    l->byte_ns = hil_byte_ns(baud);
}

static int open_device(const char *path, long baud, hil_link_t *l, char *err, size_t err_len)
{
    int fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) {
        set_err(err, err_len, "open serial line '%s': %s", path, strerror(errno));
        return errno == ENOENT ? HIL_ERR_TIMEOUT : HIL_ERR_IO;
    }
    if (!isatty(fd) || make_raw(fd, baud) != 0) {
        set_err(err, err_len, "serial line '%s': not a tty, or it refuses raw 8N1 at the "
                "baud rate%s", path, "");
        (void)close(fd);
        return HIL_ERR_IO;
    }
    line_link(l, fd, baud);
    return HIL_OK;
}

static int64_t now_us(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + (int64_t)ts.tv_nsec / 1000;
}

int hil_serial_open(const char *path, long baud, int64_t timeout_us, hil_link_t *l, char *err,
                    size_t err_len)
{
    if (!hil_baud_supported(baud)) {
        set_err(err, err_len, "serial line '%s': baud rate not one of the termios rates "
                "(1200 .. 4000000)%s", path, "");
        return HIL_ERR_IO;
    }
    const int64_t deadline = now_us() + timeout_us;
    for (;;) {
        int rc = open_device(path, baud, l, err, err_len);
        if (rc != HIL_ERR_TIMEOUT) {
            return rc;
        }
        if (now_us() >= deadline) {
            set_err(err, err_len, "connect to unit at '%s': %s", path,
                    "no unit listening within timeout_us (no such serial device)");
            return HIL_ERR_TIMEOUT;
        }
        struct timespec pause = {0, 10000000L}; /* 10 ms between attempts */
        (void)nanosleep(&pause, NULL);
    }
}

/* A new pty pair: master into u->link, slave kept open, its name in u->slave. */
static int open_pty(long baud, hil_serial_unit_t *u)
{
    int m = posix_openpt(O_RDWR | O_NOCTTY);
    if (m < 0) {
        return -1;
    }
    const char *name = NULL;
    if (grantpt(m) != 0 || unlockpt(m) != 0 || (name = ptsname(m)) == NULL ||
        strlen(name) >= sizeof u->slave) {
        (void)close(m);
        return -1;
    }
    (void)snprintf(u->slave, sizeof u->slave, "%s", name);
    int s = open(u->slave, O_RDWR | O_NOCTTY | O_NONBLOCK);
    int fl = fcntl(m, F_GETFL);
    if (s < 0 || make_raw(s, baud) != 0 || fl < 0 || fcntl(m, F_SETFL, fl | O_NONBLOCK) != 0) {
        if (s >= 0) {
            (void)close(s);
        }
        (void)close(m);
        return -1;
    }
    u->slave_fd = s;
    line_link(&u->link, m, baud);
    return 0;
}

int hil_serial_unit_open(const char *path, long baud, hil_serial_unit_t *u, char *err,
                         size_t err_len)
{
    memset(u, 0, sizeof *u);
    u->link.fd = -1;
    u->slave_fd = -1;
    if (!hil_baud_supported(baud)) {
        set_err(err, err_len, "serial line '%s': baud rate not one of the termios rates "
                "(1200 .. 4000000)%s", path, "");
        return -1;
    }
    if (strlen(path) == 0 || strlen(path) >= sizeof u->path) {
        set_err(err, err_len, "serial line '%s': path empty or longer than %s bytes", path, "107");
        return -1;
    }
    struct stat st;
    if (lstat(path, &st) == 0 && S_ISCHR(st.st_mode)) {
        return open_device(path, baud, &u->link, err, err_len) == HIL_OK ? 0 : -1;
    }
    if (lstat(path, &st) == 0 && !S_ISLNK(st.st_mode)) {
        set_err(err, err_len, "serial line '%s': exists and is neither a character device nor "
                "a symbolic link (a pty link of an earlier unit)%s", path, "");
        return -1;
    }
    if (open_pty(baud, u) != 0) {
        set_err(err, err_len, "serial line '%s': cannot make a pseudo-terminal: %s", path,
                strerror(errno));
        return -1;
    }
    (void)unlink(path); /* the link of an earlier unit */
    if (symlink(u->slave, path) != 0) {
        set_err(err, err_len, "serial line '%s': cannot link it to the pty: %s", path,
                strerror(errno));
        hil_serial_unit_close(u);
        return -1;
    }
    (void)snprintf(u->path, sizeof u->path, "%s", path);
    return 0;
}

void hil_serial_unit_close(hil_serial_unit_t *u)
{
    if (u->path[0] != '\0') {
        char target[HIL_ADDRESS_MAX];
        ssize_t n = readlink(u->path, target, sizeof target - 1);
        if (n > 0) {
            target[n] = '\0';
            if (strcmp(target, u->slave) == 0) {
                (void)unlink(u->path); /* not a link another unit made since */
            }
        }
        u->path[0] = '\0';
    }
    if (u->slave_fd >= 0) {
        (void)close(u->slave_fd);
        u->slave_fd = -1;
    }
    hil_link_close(&u->link);
}

void hil_serial_drop_input(const hil_link_t *l)
{
    if (l->fd >= 0 && l->tty) {
        (void)tcflush(l->fd, TCIFLUSH);
    }
}
