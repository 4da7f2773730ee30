/* sha256.c -- see sha256.h; the digest is Nettle's. */
#include "sha256.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <nettle/sha2.h>

static void to_hex(const uint8_t digest[SHA256_DIGEST_SIZE], char hex[SHA256_HEX_LEN])
{
    static const char digits[] = "0123456789abcdef";
    for (size_t i = 0; i < SHA256_DIGEST_SIZE; i++) {
        hex[2 * i] = digits[digest[i] >> 4];
        hex[2 * i + 1] = digits[digest[i] & 0x0fu];
    }
    hex[SHA256_HEX_LEN - 1] = '\0';
}

void sha256_hex_of(const void *data, size_t len, char hex[SHA256_HEX_LEN])
{
    struct sha256_ctx c;
    uint8_t digest[SHA256_DIGEST_SIZE];
    sha256_init(&c);
    sha256_update(&c, len, (const uint8_t *)data);
    sha256_digest(&c, sizeof digest, digest);
    to_hex(digest, hex);
}

int sha256_file_hex(const char *path, char hex[SHA256_HEX_LEN], char *err, size_t err_len)
{
    FILE *fp = fopen(path, "rb");
    if (fp == NULL) {
        (void)snprintf(err, err_len, "%s: cannot read: %s", path, strerror(errno));
        return -1;
    }
    struct sha256_ctx c;
    sha256_init(&c);
    uint8_t buf[4096];
    size_t got;
    while ((got = fread(buf, 1, sizeof buf, fp)) > 0) {
        sha256_update(&c, got, buf);
    }
    int failed = ferror(fp) != 0;
    (void)fclose(fp);
    if (failed) {
        (void)snprintf(err, err_len, "%s: cannot read: read error", path);
        return -1;
    }
    uint8_t digest[SHA256_DIGEST_SIZE];
    sha256_digest(&c, sizeof digest, digest);
    to_hex(digest, hex);
    return 0;
}
