/* test_files.c -- see test_files.h. */
#include "test_files.h"

#include <dirent.h>
#include <fcntl.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

void test_make_scratch_dir(char *buf, size_t len)
{
    const char *tmp = getenv("TMPDIR");
    int n = snprintf(buf, len, "%s/skidproof-test-XXXXXX", tmp != NULL ? tmp : "/tmp");
    if (n < 0 || (size_t)n >= len || mkdtemp(buf) == NULL) {
        (void)fprintf(stderr, "cannot create scratch directory\n");
        exit(99);
    }
}

void test_remove_tree(const char *dir)
{
    DIR *d = opendir(dir);
    if (d == NULL) {
        (void)unlink(dir);
        return;
    }
    const struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) {
            continue;
        }
        char path[TEST_PATH_MAX];
        int n = snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (n < 0 || (size_t)n >= sizeof path) {
            continue;
        }
        struct stat st;
        if (lstat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
            test_remove_tree(path);
        } else {
            (void)unlink(path);
        }
    }
    (void)closedir(d);
    (void)rmdir(dir);
}

int test_write_file(const char *dir, const char *name, const char *text, char *path,
                    size_t path_len)
{
    char local[TEST_PATH_MAX];
    char *p = path != NULL ? path : local;
    size_t plen = path != NULL ? path_len : sizeof local;
    int n = snprintf(p, plen, "%s/%s", dir, name);
    if (n < 0 || (size_t)n >= plen) {
        return -1;
    }
    FILE *fp = fopen(p, "w");
    if (fp == NULL) {
        return -1;
    }
    int rc = fputs(text, fp) < 0 ? -1 : 0;
    if (fclose(fp) != 0) {
        rc = -1;
    }
    return rc;
}

char *test_read_file(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (fp == NULL) {
        return NULL;
    }
    size_t cap = 4096;
    size_t len = 0;
    char *buf = malloc(cap);
    while (buf != NULL) {
        size_t got = fread(buf + len, 1, cap - len - 1, fp);
        len += got;
        if (got == 0) {
            break;
        }
        if (cap - len < 2) {
            char *bigger = realloc(buf, cap * 2);
            if (bigger == NULL) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = bigger;
            cap *= 2;
        }
    }
    (void)fclose(fp);
    if (buf != NULL) {
        buf[len] = '\0';
    }
    return buf;
}

int test_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

int test_count_entries(const char *dir)
{
    DIR *d = opendir(dir);
    if (d == NULL) {
        return -1;
    }
    int count = 0;
    const struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) {
            count++;
        }
    }
    (void)closedir(d);
    return count;
}

/* The skidproof binary of the same build as this test: <BUILD>/skidproof
 * for a test at <BUILD>/tests/<group>/<name> (so a coverage build in
 * build/cov runs build/cov/skidproof); build/skidproof otherwise. */
const char *test_cli_binary(void)
{
    static char path[TEST_PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
    if (n > 0) {
        path[n] = '\0';
        char *tests = strstr(path, "/tests/");
        char *next = tests;
        while (next != NULL) { /* the last "/tests/" component */
            tests = next;
            next = strstr(tests + 1, "/tests/");
        }
        if (tests != NULL && (size_t)(tests - path) + sizeof "/skidproof" <= sizeof path) {
            memcpy(tests, "/skidproof", sizeof "/skidproof");
            if (access(path, X_OK) == 0) {
                return path;
            }
        }
    }
    return "build/skidproof";
}

int test_run_cli(const char *const *args, const char *out_path, char **err_text)
{
    const char *bin = test_cli_binary();
    char err_file[] = "/tmp/skidproof-cli-stderr-XXXXXX";
    int err_fd = mkstemp(err_file);
    if (err_fd < 0) {
        return -1;
    }
    pid_t pid = fork();
    if (pid < 0) {
        (void)close(err_fd);
        (void)unlink(err_file);
        return -1;
    }
    if (pid == 0) {
        int out_fd = out_path != NULL ? open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644)
                                      : open("/dev/null", O_WRONLY);
        if (out_fd < 0 || dup2(out_fd, 1) < 0 || dup2(err_fd, 2) < 0) {
            _exit(126);
        }
        char *argv[64];
        size_t n = 0;
        argv[n++] = (char *)bin;
        for (size_t i = 0; args[i] != NULL && n < 63; i++) {
            argv[n++] = (char *)args[i];
        }
        argv[n] = NULL;
        execv(bin, argv);
        _exit(127);
    }
    (void)close(err_fd);
    int status = 0;
    if (waitpid(pid, &status, 0) != pid) {
        (void)unlink(err_file);
        return -1;
    }
    if (err_text != NULL) {
        *err_text = test_read_file(err_file);
    }
    (void)unlink(err_file);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

char test_scratch_dir[TEST_PATH_MAX];

int test_scratch_setup(void **state)
{
    (void)state;
    test_make_scratch_dir(test_scratch_dir, sizeof test_scratch_dir);
    return 0;
}

int test_scratch_teardown(void **state)
{
    (void)state;
    test_remove_tree(test_scratch_dir);
    return 0;
}

void test_join_path(char *buf, size_t len, const char *dir, const char *name)
{
    int n = snprintf(buf, len, "%s/%s", dir, name);
    assert_true(n > 0 && (size_t)n < len);
}

void test_expect_cli(const char *const *args, int status, const char *want)
{
    char *err = NULL;
    int rc = test_run_cli(args, NULL, &err);
    if (rc != status || (want != NULL && (err == NULL || strstr(err, want) == NULL))) {
        fail_msg("status %d (want %d), stderr: %s (want '%s')", rc, status,
                 err != NULL ? err : "(none)", want != NULL ? want : "");
    }
    free(err);
}

char *test_read_in(const char *dir, const char *name)
{
    char path[TEST_PATH_MAX];
    test_join_path(path, sizeof path, dir, name);
    char *text = test_read_file(path);
    if (text == NULL) {
        fail_msg("%s: cannot read", path);
    }
    return text;
}

double test_json_number(const char *from, const char *key)
{
    char want[96];
    (void)snprintf(want, sizeof want, "\"%s\": ", key);
    const char *p = strstr(from, want);
    if (p == NULL) {
        fail_msg("no %s in the JSON", key);
    }
    return strtod(p + strlen(want), NULL);
}
