/* tow_zlog.c - see tow_zlog.h. */
#define _GNU_SOURCE
#include "tow_zlog.h"

#include <errno.h>
#include <string.h>
#include <sys/types.h>

static const unsigned char GZ_MAGIC[2] = {0x1F, 0x8B};
static const unsigned char XZ_MAGIC[6] = {0xFD, '7', 'z', 'X', 'Z', 0x00};

tow_zkind_t tow_zlog_kind(const void *head, size_t n)
{
    if (n >= sizeof GZ_MAGIC && memcmp(head, GZ_MAGIC, sizeof GZ_MAGIC) == 0) return TOW_Z_GZIP;
    if (n >= sizeof XZ_MAGIC && memcmp(head, XZ_MAGIC, sizeof XZ_MAGIC) == 0) return TOW_Z_XZ;
    return TOW_Z_NONE;
}

const char *tow_zlog_name(tow_zkind_t k)
{
    return k == TOW_Z_GZIP ? "gzip" : k == TOW_Z_XZ ? "xz" : "none";
}

/* more compressed input when the decompressor has used all it had */
static void refill(tow_zlog_t *z)
{
    size_t left = z->kind == TOW_Z_GZIP ? z->zs.avail_in : z->xs.avail_in;
    if (left > 0 || z->raw_eof) return;
    const size_t got = fread(z->in, 1, sizeof z->in, z->raw);
    if (got == 0) z->raw_eof = true;
    if (z->kind == TOW_Z_GZIP) {
        z->zs.next_in = z->in;
        z->zs.avail_in = (uInt)got;
    } else {
        z->xs.next_in = z->in;
        z->xs.avail_in = got;
    }
}

static ssize_t fail(tow_zlog_t *z, const char *what)
{
    z->failed = true;
    snprintf(z->why, sizeof z->why, "%s stream: %s (at compressed byte %lld)", tow_zlog_name(z->kind), what,
             z->in_bytes);
    errno = EIO;
    return -1;
}

static ssize_t gz_read(tow_zlog_t *z, char *buf, size_t size)
{
    const uInt want = (uInt)(size > 0x7FFFFFFFu ? 0x7FFFFFFFu : size);
    z->zs.next_out = (Bytef *)buf;
    z->zs.avail_out = want;
    while (z->zs.avail_out == want && !z->end) {
        refill(z);
        if (z->zs.avail_in == 0 && z->raw_eof) return ferror(z->raw) ? fail(z, "read error") : fail(z, "ends early (truncated file)");
        const uInt before = z->zs.avail_in;
        const int rc = inflate(&z->zs, Z_NO_FLUSH);
        z->in_bytes += before - z->zs.avail_in;
        if (rc == Z_STREAM_END) {
            /* a concatenation of members (gzip -c a b, pigz): the next one */
            refill(z);
            if (z->zs.avail_in == 0 && z->raw_eof) {
                z->end = true;
            } else if (inflateReset(&z->zs) != Z_OK) {
                return fail(z, "cannot restart");
            }
        } else if (rc != Z_OK && !(rc == Z_BUF_ERROR && z->zs.avail_in == 0)) {
            return fail(z, z->zs.msg != NULL ? z->zs.msg : "bad data");
        }
    }
    return (ssize_t)(want - z->zs.avail_out);
}

static ssize_t xz_read(tow_zlog_t *z, char *buf, size_t size)
{
    z->xs.next_out = (uint8_t *)buf;
    z->xs.avail_out = size;
    while (z->xs.avail_out == size && !z->end) {
        refill(z);
        const size_t before = z->xs.avail_in;
        const lzma_ret rc = lzma_code(&z->xs, z->raw_eof ? LZMA_FINISH : LZMA_RUN);
        z->in_bytes += (long long)(before - z->xs.avail_in);
        if (rc == LZMA_STREAM_END) {
            z->end = true;
        } else if (rc == LZMA_BUF_ERROR && z->raw_eof) {
            return fail(z, ferror(z->raw) ? "read error" : "ends early (truncated file)");
        } else if (rc == LZMA_MEMLIMIT_ERROR) {
            return fail(z, "needs more than 256 MiB to unpack");
        } else if (rc == LZMA_FORMAT_ERROR || rc == LZMA_DATA_ERROR || rc == LZMA_OPTIONS_ERROR) {
            return fail(z, rc == LZMA_DATA_ERROR ? "corrupt data" : "not a valid xz stream");
        } else if (rc != LZMA_OK && rc != LZMA_BUF_ERROR) {
            return fail(z, "decoder error");
        }
    }
    return (ssize_t)(size - z->xs.avail_out);
}

static ssize_t cookie_read(void *c, char *buf, size_t size)
{
    tow_zlog_t *z = c;
    if (z->failed) {
        errno = EIO;
        return -1;
    }
    if (size == 0 || z->end) return 0;
    return z->kind == TOW_Z_GZIP ? gz_read(z, buf, size) : xz_read(z, buf, size);
}

FILE *tow_zlog_open(tow_zlog_t *z, tow_zkind_t kind, FILE *raw, const void *head, size_t n, char *why,
                    size_t whylen)
{
    static const cookie_io_functions_t io = {cookie_read, NULL, NULL, NULL};
    FILE *f;
    memset(z, 0, offsetof(tow_zlog_t, in));
    z->kind = kind;
    z->raw = raw;
    if (n > sizeof z->in) n = sizeof z->in; /* a probe reads far less */
    memcpy(z->in, head, n);
    if (kind == TOW_Z_GZIP) {
        z->zs.next_in = z->in;
        z->zs.avail_in = (uInt)n;
        if (inflateInit2(&z->zs, 15 + 16) != Z_OK) { /* 15 + 16: a gzip wrapper */
            snprintf(why, whylen, "cannot start the gzip decompressor");
            return NULL;
        }
    } else {
        const lzma_stream init = LZMA_STREAM_INIT;
        z->xs = init;
        z->xs.next_in = z->in;
        z->xs.avail_in = n;
        if (lzma_stream_decoder(&z->xs, TOW_ZLOG_MEMLIMIT, LZMA_CONCATENATED) != LZMA_OK) {
            snprintf(why, whylen, "cannot start the xz decompressor");
            return NULL;
        }
    }
    z->inited = true;
    f = fopencookie(z, "r", io);
    if (f == NULL) {
        snprintf(why, whylen, "cannot open the decompressed stream: %s", strerror(errno));
        tow_zlog_close(z);
    }
    return f;
}

void tow_zlog_close(tow_zlog_t *z)
{
    if (!z->inited) return;
    if (z->kind == TOW_Z_GZIP) {
        (void)inflateEnd(&z->zs);
    } else {
        lzma_end(&z->xs);
    }
    z->inited = false;
}
