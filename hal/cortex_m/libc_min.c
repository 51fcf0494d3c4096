/* libc_min.c - the two libc functions the compiler itself emits calls to
 * (struct copies, copy and clear loops). Built with
 * -fno-tree-loop-distribute-patterns so these loops stay loops. */
#include <stddef.h>

void *memcpy(void *dst, const void *src, size_t n)
{
    unsigned char *d = dst;
    const unsigned char *s = src;
    while (n--) *d++ = *s++;
    return dst;
}

void *memset(void *dst, int c, size_t n)
{
    unsigned char *d = dst;
    while (n--) *d++ = (unsigned char)c;
    return dst;
}
