/* tow_zlog.h - a compressed log read as it streams: gzip (zlib) or xz
 * (liblzma) under a FILE (glibc's fopencookie), so every log format reads
 * a compressed log as it reads a plain one. Nothing is unpacked to disk.
 *
 * Memory: the tow_zlog_t is the caller's; the decompressor allocates its
 * own state once, at tow_zlog_open (zlib about 40 KB; liblzma the
 * stream's dictionary, at most TOW_ZLOG_MEMLIMIT), and tow_zlog_close
 * frees it. A damaged stream (bad data, a truncated file) makes the FILE's
 * read fail (ferror) with why[] saying what and at which compressed byte.
 */
#ifndef TOW_ZLOG_H
#define TOW_ZLOG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include <lzma.h>
#define ZLIB_CONST /* next_in points at const input */
#include <zlib.h>

typedef enum { TOW_Z_NONE = 0, TOW_Z_GZIP, TOW_Z_XZ } tow_zkind_t;

#define TOW_ZLOG_IN (1u << 18)              /* compressed bytes buffered */
#define TOW_ZLOG_MEMLIMIT (256ull << 20)     /* liblzma's decoder memory, bytes */

typedef struct {
    tow_zkind_t kind;
    FILE *raw;              /* the compressed file (the caller's) */
    bool raw_eof, end, failed, inited;
    z_stream zs;
    lzma_stream xs;
    long long in_bytes;     /* compressed bytes consumed */
    char why[192];          /* the error, when a read failed */
    unsigned char in[TOW_ZLOG_IN];
} tow_zlog_t;

/* the compression these first bytes show (TOW_Z_NONE for none) */
tow_zkind_t tow_zlog_kind(const void *head, size_t n);
/* "gzip", "xz" */
const char *tow_zlog_name(tow_zkind_t k);
/* tow_zlog_open: a FILE giving raw's decompressed bytes. head/n: bytes
 * already read from raw (a probe's), the stream's first; then raw from
 * where it stands. NULL with why when the decompressor cannot start. */
FILE *tow_zlog_open(tow_zlog_t *z, tow_zkind_t kind, FILE *raw, const void *head, size_t n, char *why,
                    size_t whylen);
/* frees the decompressor; the FILE from tow_zlog_open must be closed first
 * (fclose) or not used again */
void tow_zlog_close(tow_zlog_t *z);

#endif
