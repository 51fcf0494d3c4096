/* tow_digest.c - SHA-256 of a file with nettle (see tow_digest.h). */
#include "tow_digest.h"

#include <stdint.h>
#include <stdio.h>

#include <nettle/sha2.h>

int tow_sha256_file(const char *path, char hex[TOW_SHA256_HEX])
{
    static const char digits[] = "0123456789abcdef";
    struct sha256_ctx ctx;
    uint8_t buf[1 << 16], d[SHA256_DIGEST_SIZE];
    size_t n;
    int rc = 0;
    FILE *f = fopen(path, "rb");
    hex[0] = '\0';
    if (f == NULL) return -1;
    sha256_init(&ctx);
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) sha256_update(&ctx, n, buf);
    if (ferror(f)) rc = -1;
    fclose(f);
    if (rc == 0) {
        sha256_digest(&ctx, sizeof d, d);
        for (size_t i = 0; i < sizeof d; ++i) {
            hex[2 * i] = digits[d[i] >> 4];
            hex[2 * i + 1] = digits[d[i] & 15u];
        }
        hex[2 * sizeof d] = '\0';
    }
    return rc;
}
