/* stray_malloc.c - a translation unit that allocates. Linking it into the
 * target image must fail: there is no heap (tests/target/test_selftest.sh). */
#include <stdlib.h>

int main(void)
{
    char *p = malloc(16);
    return p != NULL;
}
