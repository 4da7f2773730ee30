/*
 * test_files.h -- shared helpers for the io/cli tests: scratch
 * directories, writing small files, reading them back, and running the
 * skidproof binary with its exit status and stderr captured.
 */
#ifndef SKIDPROOF_TEST_FILES_H
#define SKIDPROOF_TEST_FILES_H

#include <stddef.h>

#define TEST_PATH_MAX 4096

/* Fresh empty directory under $TMPDIR (or /tmp); path into buf. Aborts the
 * test program on failure. */
void test_make_scratch_dir(char *buf, size_t len);

/* Group fixture shared by the io tests: a fresh scratch directory in
 * test_scratch_dir before the group, removed after it. */
extern char test_scratch_dir[TEST_PATH_MAX];
int test_scratch_setup(void **state);
int test_scratch_teardown(void **state);

/* Remove dir and everything in it (best effort). */
void test_remove_tree(const char *dir);

/* Write text to dir/name; full path into path (may be NULL). 0 ok. */
int test_write_file(const char *dir, const char *name, const char *text, char *path,
                    size_t path_len);

/* Read a whole file into a heap string (caller frees); NULL on error. */
char *test_read_file(const char *path);

/* 1 if path exists. */
int test_exists(const char *path);

/* Number of directory entries other than . and .. ; -1 on error. */
int test_count_entries(const char *dir);

/* Run the skidproof binary of this test's build (<BUILD>/skidproof) with
 * args (NULL-terminated) from the repo root;
 * stdout is discarded unless out_path is set, stderr captured into a heap
 * string *err_text (may be NULL). Returns the exit status, or -1. */
int test_run_cli(const char *const *args, const char *out_path, char **err_text);

/* Path of that binary (for tests that start it themselves). */
const char *test_cli_binary(void);

/* buf = dir "/" name; fails the test if it does not fit. */
void test_join_path(char *buf, size_t len, const char *dir, const char *name);

/* The whole of dir/name (caller frees); fails the test if it cannot be read. */
char *test_read_in(const char *dir, const char *name);

/* The number after the first "key": at or after from in a JSON text; fails
 * the test if the key is not there. */
double test_json_number(const char *from, const char *key);

/* Runs the CLI with args (as test_run_cli, stdout discarded) and fails the
 * test unless it exits with status and, when want is not NULL, its stderr
 * contains want. */
void test_expect_cli(const char *const *args, int status, const char *want);

#endif /* SKIDPROOF_TEST_FILES_H */
