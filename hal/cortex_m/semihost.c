/* semihost.c - see semihost.h */
#include "semihost.h"

#include "tow_port.h" /* tow_assert_failed's declaration */

static uint32_t sh_call(uint32_t op, const void *arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void sh_puts(const char *s)
{
    (void)sh_call(0x04u, s);
}

void sh_put_u32(uint32_t v)
{
    char buf[12];
    int i = 11;
    buf[i] = '\0';
    do {
        buf[--i] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v != 0u && i > 0);
    sh_puts(&buf[i]);
}

void sh_put_hex(uint32_t v)
{
    static const char d[] = "0123456789abcdef";
    char buf[11];
    buf[0] = '0';
    buf[1] = 'x';
    for (int i = 0; i < 8; ++i) buf[2 + i] = d[(v >> (28 - 4 * i)) & 0xFu];
    buf[10] = '\0';
    sh_puts(buf);
}

void sh_exit(int code)
{
    /* ADP_Stopped_ApplicationExit with the status as subcode */
    const uint32_t block[2] = {0x20026u, (uint32_t)code};
    (void)sh_call(0x20u, block);
    for (;;) {
    }
}

static uint32_t sh_strlen(const char *s)
{
    uint32_t n = 0u;
    while (s[n] != '\0') ++n;
    return n;
}

int32_t sh_open(const char *path, const char *mode)
{
    /* SYS_OPEN: the ISO C mode as an index, "rb" 1, "wb" 5 */
    const uint32_t block[3] = {(uint32_t)path, (mode[0] == 'w') ? 5u : 1u, sh_strlen(path)};
    return (int32_t)sh_call(0x01u, block);
}

uint32_t sh_read(int32_t h, void *buf, uint32_t n)
{
    /* SYS_READ returns the number of bytes NOT read */
    const uint32_t block[3] = {(uint32_t)h, (uint32_t)buf, n};
    const uint32_t left = sh_call(0x06u, block);
    return (left <= n) ? n - left : 0u;
}

int32_t sh_write(int32_t h, const void *buf, uint32_t n)
{
    const uint32_t block[3] = {(uint32_t)h, (uint32_t)buf, n};
    return (sh_call(0x05u, block) == 0u) ? 0 : -1;
}

int32_t sh_close(int32_t h)
{
    const uint32_t block[1] = {(uint32_t)h};
    return (int32_t)sh_call(0x02u, block);
}

/* tow_port.h's hook for every target image: an internal invariant of the
 * core failed; the emulator's exit status 3 says so */
void tow_assert_failed(const char *file, int line)
{
    sh_puts("internal invariant failed at ");
    sh_puts(file);
    sh_puts(":");
    sh_put_u32((uint32_t)line);
    sh_puts("\n");
    sh_exit(3);
}
