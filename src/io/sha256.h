/*
 * sha256.h -- SHA-256 of a byte string or a file, as lower-case hex.
 *
 * The campaign manifest records the hash of every scenario file so that
 * `campaign --resume` reruns a scenario whose file changed since its
 * outputs were written. The digest is GNU Nettle's (libnettle, Debian's
 * nettle-dev): a kept library rather than a local implementation.
 */
#ifndef SKIDPROOF_SHA256_H
#define SKIDPROOF_SHA256_H

#include <stddef.h>

#define SHA256_HEX_LEN 65 /* 64 hex digits and the terminating NUL */

/* Hash of len bytes at data into hex[SHA256_HEX_LEN]. */
void sha256_hex_of(const void *data, size_t len, char hex[SHA256_HEX_LEN]);

/* Hash of the bytes of the file at path as hex. 0 ok, -1 with
 * "path: cannot read: <strerror>" in err. */
int sha256_file_hex(const char *path, char hex[SHA256_HEX_LEN], char *err, size_t err_len);

#endif /* SKIDPROOF_SHA256_H */
