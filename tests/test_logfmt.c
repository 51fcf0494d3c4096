/* test_logfmt.c - the CSV writer's number formatting (tow_fmt_g7,
 * tow_fmt_f3) against printf, byte for byte: random float bit patterns
 * over every exponent, the values an advisory holds, decimal ties and
 * rounding carries, and the special values. */
#include "tcheck.h"

#include <string.h>

#include "tow_log.h"

static unsigned long long rng = 88172645463325252ULL;
static uint32_t xr(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (uint32_t)rng;
}

/* one value through a formatter and through printf's format */
static int check(int (*fmt)(char *, double), const char *pf, double v)
{
    char a[64], b[64];
    int n = fmt(a, v);
    a[n] = '\0';
    snprintf(b, sizeof b, pf, v);
    if (strcmp(a, b) != 0) {
        print_error("%s of %.17g: got '%s', printf '%s'\n", pf, v, a, b);
        return 1;
    }
    return 0;
}

static int check_g7(double v)
{
    return check(tow_fmt_g7, "%.7g", v);
}

static int check_f3(double v)
{
    return check(tow_fmt_f3, "%.3f", v);
}

static void test_g7(void **state)
{
    (void)state;
    int bad = 0;
    long n = 0;
    /* random finite floats, every exponent */
    for (long i = 0; i < 3000000 && bad < 5; ++i, ++n) {
        uint32_t u = xr();
        float f;
        memcpy(&f, &u, sizeof f);
        if (!isfinite(f)) continue;
        bad += check_g7((double)f);
    }
    /* the advisory's own ranges: lengths, speeds, margins, periods */
    for (long i = 0; i < 2000000 && bad < 5; ++i, ++n) {
        float f = (float)((double)xr() / 4294967296.0 * pow(10.0, (double)(xr() % 9) - 3.0));
        bad += check_g7((double)f) + check_g7(-(double)f);
    }
    /* ties and carries in the 7th digit, integers, powers of ten */
    const double special[] = {0.0, -0.0, 1234567.5, 1234568.5, 9999999.5, 9999999.0, 99999995.0, 0.5, 1e-5,
                              1e-4, 9.9999995e-5, 1e6, 1e7, 1e15, 1e-15, 3.4028235e38, 1.4e-45, 1.1754944e-38,
                              NAN, INFINITY, -INFINITY, 100.0, 0.1, 0.2, 0.3, 69.7, 31.8};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; ++i, ++n) bad += check_g7(special[i]);
    for (int k = -45; k <= 38 && bad < 5; ++k)
        for (int m = 1; m < 100; ++m, ++n) bad += check_g7((double)(float)(m * pow(10.0, k)));
    printf("%%.7g: %ld values, %d differ from printf\n", n, bad);
    assert_int_equal(bad, 0);
}

static void test_f3(void **state)
{
    (void)state;
    int bad = 0;
    long n = 0;
    for (long ms = 0; ms < 3000000 && bad < 5; ms += 1 + (long)(xr() % 7), ++n) bad += check_f3(ms / 1000.0);
    for (long i = 0; i < 1000000 && bad < 5; ++i, ++n) bad += check_f3((double)xr() / 4294967296.0 * 2e6);
    const double special[] = {0.0, 0.0005, 0.0015, 0.0125, 1e6, 1e7, 1e12, 12345678.9, NAN, INFINITY, -0.5};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; ++i, ++n) bad += check_f3(special[i]);
    printf("%%.3f: %ld values, %d differ from printf\n", n, bad);
    assert_int_equal(bad, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_g7), cmocka_unit_test(test_f3)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
