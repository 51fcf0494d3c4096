/* semihost.h - ARM semihosting on a Cortex-M (bkpt 0xAB): text out and the
 * exit status, nothing else (no newlib stdio, so no heap behind it). */
#ifndef SEMIHOST_H
#define SEMIHOST_H

#include <stdint.h>

void sh_puts(const char *s);        /* SYS_WRITE0 */
void sh_put_u32(uint32_t v);        /* decimal */
void sh_put_hex(uint32_t v);        /* 0x%08x */
void sh_exit(int code) __attribute__((noreturn)); /* SYS_EXIT_EXTENDED: the host's exit status */

/* tow_port.h's TOW_ASSERT hook (tow_assert_failed) is defined here too:
 * the message, then exit status 3. */

/* Files on the host (the emulator's working directory), binary: mode
 * "rb" or "wb". sh_open: a handle, or -1. sh_read: bytes read (0 at the
 * end). sh_write: 0, or -1. sh_close: 0, or -1. */
int32_t sh_open(const char *path, const char *mode);
uint32_t sh_read(int32_t h, void *buf, uint32_t n);
int32_t sh_write(int32_t h, const void *buf, uint32_t n);
int32_t sh_close(int32_t h);

#endif
