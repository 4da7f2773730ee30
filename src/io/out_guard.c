/* out_guard.c -- see out_guard.h. */
#include "out_guard.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "out_file.h"

int out_dir_lock(const char *dir, int *fd, char *err, size_t err_len)
{
    char path[OUT_PATH_MAX];
    if (out_path_join(path, sizeof path, dir, OUT_LOCK_NAME) != 0) {
        (void)snprintf(err, err_len, "%s: path too long", dir);
        return -1;
    }
    int lock_fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (lock_fd < 0) {
        (void)snprintf(err, err_len, "%s: cannot create lock file: %s", path, strerror(errno));
        return -1;
    }
    if (flock(lock_fd, LOCK_EX | LOCK_NB) != 0) {
        int busy = errno == EWOULDBLOCK;
        if (busy) {
            (void)snprintf(err, err_len,
                           "%s: output directory in use by another campaign (lock %s held)",
                           dir, path);
        } else {
            (void)snprintf(err, err_len, "%s: cannot lock: %s", path, strerror(errno));
        }
        (void)close(lock_fd);
        return busy ? 1 : -1;
    }
    *fd = lock_fd;
    return 0;
}

void out_dir_unlock(int fd)
{
    if (fd >= 0) {
        (void)close(fd);
    }
}

int out_is_temporary(const char *name)
{
    static const char alphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    size_t len = strlen(name);
    /* shortest: ".x.tmpXXXXXX" */
    if (len < 12 || name[0] != '.' || strncmp(name + len - 10, ".tmp", 4) != 0) {
        return 0;
    }
    return strspn(name + len - 6, alphabet) == 6;
}

int out_sweep_temporaries(const char *dir, size_t *removed, size_t *left, char *err,
                          size_t err_len)
{
    *left = 0;
    DIR *d = opendir(dir);
    if (d == NULL) {
        if (errno == ENOENT || errno == ENOTDIR) {
            return 0; /* no folder (or a file in its place): nothing to sweep */
        }
        (void)snprintf(err, err_len, "%s: cannot open: %s", dir, strerror(errno));
        return -1;
    }
    int rc = 0;
    const struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) {
            continue;
        }
        char path[OUT_PATH_MAX];
        struct stat st;
        if (!out_is_temporary(e->d_name) || out_path_join(path, sizeof path, dir, e->d_name) != 0
            || lstat(path, &st) != 0 || !S_ISREG(st.st_mode)) {
            (*left)++;
            continue;
        }
        if (unlink(path) != 0 && errno != ENOENT) {
            (void)snprintf(err, err_len, "%s: cannot remove stale temporary: %s", path,
                           strerror(errno));
            rc = -1;
            break;
        }
        (*removed)++;
    }
    (void)closedir(d);
    return rc;
}
