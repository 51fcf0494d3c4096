/* tow_digest.h - the SHA-256 of a file (Debian's nettle), as the crews'
 * cards and the summaries name a configuration: the same digest
 * `sha256sum FILE` prints.
 */
#ifndef TOW_DIGEST_H
#define TOW_DIGEST_H

#define TOW_SHA256_HEX 65 /* 64 hex digits and the NUL */

/* tow_sha256_file: the digest of the file at path as lower-case hex into
 * hex (TOW_SHA256_HEX bytes). 0, or -1 (errno set, hex "") when the file
 * cannot be read. Reads in 64 KiB blocks: fixed memory. */
int tow_sha256_file(const char *path, char hex[TOW_SHA256_HEX]);

#endif
