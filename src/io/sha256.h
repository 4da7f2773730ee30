/*
 * sha256.h -- SHA-256 (FIPS 180-4) of a byte stream or a file.
 *
 * The campaign manifest records the hash of every scenario file so that
 * `campaign --resume` reruns a scenario whose file changed since its
 * outputs were written. A small local implementation, because the project
 * links no crypto library and this is a content fingerprint, not a
 * security boundary.
 */
#ifndef SKIDPROOF_SHA256_H
#define SKIDPROOF_SHA256_H

#include <stddef.h>
#include <stdint.h>

#define SHA256_DIGEST_LEN 32
#define SHA256_HEX_LEN 65 /* 64 hex digits and the terminating NUL */

typedef struct sha256 {
    uint32_t h[8];
    uint64_t total_len; /* bytes hashed so far */
    uint8_t block[64];
    size_t used;        /* bytes waiting in block */
} sha256_t;

void sha256_init(sha256_t *c);
void sha256_update(sha256_t *c, const void *data, size_t len);
void sha256_final(sha256_t *c, uint8_t digest[SHA256_DIGEST_LEN]);

/* Lower-case hex of a digest into hex[SHA256_HEX_LEN]. */
void sha256_hex(const uint8_t digest[SHA256_DIGEST_LEN], char hex[SHA256_HEX_LEN]);

/* Hash of the bytes of the file at path as hex. 0 ok, -1 with
 * "path: cannot read: <strerror>" in err. */
int sha256_file_hex(const char *path, char hex[SHA256_HEX_LEN], char *err, size_t err_len);

#endif /* SKIDPROOF_SHA256_H */
