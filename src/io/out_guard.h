/*
 * out_guard.h -- an output directory shared safely between campaigns:
 * an exclusive lock, and removal of the temporaries a killed writer left.
 *
 * Two campaigns writing the same --out directory would interleave their
 * scenario folders and manifests; the lock (flock on DIR/.skidproof.lock,
 * non-blocking) makes the second one fail at once instead. The lock is
 * held until the process (and the workers that inherited it) exit, so a
 * crashed campaign never leaves a stale lock behind.
 *
 * out_set (out_file.h) writes every output as ".NAME.tmpXXXXXX" beside its
 * final name; a writer killed before its commit leaves such a file. Only
 * the lock holder may remove them, since another live writer's
 * temporaries look the same.
 */
#ifndef SKIDPROOF_OUT_GUARD_H
#define SKIDPROOF_OUT_GUARD_H

#include <stddef.h>

#define OUT_LOCK_NAME ".skidproof.lock"

/* Take the lock of dir (which must exist). 0 ok with the descriptor in
 * *fd; 1 when another process holds it; -1 on error. Both non-zero cases
 * leave a message naming dir in err. */
int out_dir_lock(const char *dir, int *fd, char *err, size_t err_len);

/* Release a lock taken by out_dir_lock (closes fd). */
void out_dir_unlock(int fd);

/* 1 if name is an out_set temporary: "." NAME ".tmp" and six characters
 * of mkstemp's alphabet [A-Za-z0-9]. */
int out_is_temporary(const char *name);

/* Remove the out_set temporaries directly in dir (regular files only; a
 * missing dir, or a file in its place, has none). Adds the number removed
 * to *removed and sets *left to the number of other entries, so that the
 * caller can drop a folder a killed run had only just created. 0 ok, -1
 * with a message. */
int out_sweep_temporaries(const char *dir, size_t *removed, size_t *left, char *err,
                          size_t err_len);

#endif /* SKIDPROOF_OUT_GUARD_H */
