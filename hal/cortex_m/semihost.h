/* semihost.h - ARM semihosting on a Cortex-M (bkpt 0xAB): text out and the
 * exit status, nothing else (no newlib stdio, so no heap behind it). */
#ifndef SEMIHOST_H
#define SEMIHOST_H

#include <stdint.h>

void sh_puts(const char *s);        /* SYS_WRITE0 */
void sh_put_u32(uint32_t v);        /* decimal */
void sh_put_hex(uint32_t v);        /* 0x%08x */
void sh_exit(int code) __attribute__((noreturn)); /* SYS_EXIT_EXTENDED: the host's exit status */

#endif
