/* test_candump.c - the candump line parser: known lines give the values
 * they spell, and on 2 million mutated lines (valid lines of every kind
 * with characters replaced, inserted, deleted and the line cut short) the
 * table-driven parser gives what the previous one (tests/unit/ref_candump.c)
 * gave: kind, time stamp, frame, and the same reason for every refusal. */
#include "tcheck.h"

#include <stdlib.h>
#include <string.h>

#include "ref_candump.h"
#include "tow_candump.h"

static unsigned long long rng = 0x9E3779B97F4A7C15ULL;
static uint32_t xr(void)
{
    return tc_xorshift(&rng);
}

static void test_values(void **state)
{
    (void)state;
    uint64_t t = 0;
    tow_can_frame_t f;
    char why[128];
    assert_int_equal(tow_candump_parse("(1700000123.045678) can0 708#0A02000142F00000", &t, &f, why,
                                           sizeof why),
                     TOW_CD_FRAME);
    assert_true(t == 1700000123045678ULL);
    assert_int_equal(f.id, 0x708);
    assert_int_equal(f.dlc, 8);
    const uint8_t want[8] = {0x0A, 0x02, 0x00, 0x01, 0x42, 0xF0, 0x00, 0x00};
    assert_memory_equal(f.data, want, 8);
    /* short data: the rest zero; dots between bytes; a trailing direction mark */
    assert_int_equal(tow_candump_parse("(0000000001.000001)  vcan0  7ff#ab.CD R", &t, &f, why, sizeof why),
                     TOW_CD_FRAME);
    assert_true(t == 1000001ULL);
    assert_int_equal(f.id, 0x7FF);
    assert_int_equal(f.dlc, 2);
    const uint8_t want2[8] = {0xAB, 0xCD, 0, 0, 0, 0, 0, 0};
    assert_memory_equal(f.data, want2, 8);
    assert_int_equal(tow_candump_parse("(1.000000) can0 12345678#R", &t, &f, why, sizeof why), TOW_CD_OTHER);
    assert_int_equal(tow_candump_parse("(1.000000) can0 123##1001122", &t, &f, why, sizeof why), TOW_CD_OTHER);
    assert_int_equal(tow_candump_parse("(1.000000) can0 800#00", &t, &f, why, sizeof why), TOW_CD_BAD);
    assert_string_equal(why, "11-bit identifier above 7FF");
    assert_int_equal(tow_candump_parse("(1.00000) can0 100#00", &t, &f, why, sizeof why), TOW_CD_BAD);
    assert_string_equal(why, "time stamp needs 6 digits of microseconds and ')'");
    assert_int_equal(tow_candump_parse("(18446744073709551616.000000) can0 100#00", &t, &f, why, sizeof why),
                     TOW_CD_BAD);
    assert_string_equal(why, "time stamp is not 'seconds.microseconds'");
    assert_int_equal(tow_candump_parse("(1.000000) can0 10g#00", &t, &f, why, sizeof why), TOW_CD_BAD);
    assert_string_equal(why, "identifier is not hexadecimal");
    assert_int_equal(tow_candump_parse("(1.000000) can0 100#001122334455667788", &t, &f, why, sizeof why),
                     TOW_CD_BAD);
    assert_string_equal(why, "more than 8 data bytes");
}

/* both parsers on one line; 1 when they differ */
static int same(const char *line)
{
    uint64_t ta = 0xDEADBEEFULL, tb = 0xDEADBEEFULL;
    tow_can_frame_t fa, fb;
    char wa[128] = "", wb[128] = "";
    memset(&fa, 0x5A, sizeof fa);
    memset(&fb, 0x5A, sizeof fb);
    tow_cd_t ka = tow_candump_parse(line, &ta, &fa, wa, sizeof wa);
    tow_cd_t kb = ref_parse_candump(line, &tb, &fb, wb, sizeof wb);
    int differ = ka != kb || ta != tb || strcmp(wa, wb) != 0 ||
                 (ka == TOW_CD_FRAME && (fa.id != fb.id || fa.dlc != fb.dlc || memcmp(fa.data, fb.data, 8) != 0));
    if (differ) print_error("'%s': kind %d / %d, why '%s' / '%s'\n", line, (int)ka, (int)kb, wa, wb);
    return differ;
}

static void test_against_reference(void **state)
{
    (void)state;
    static const char *const seeds[] = {
        "(1700000000.000000) can0 13C#0A02000042200000",
        "(1700000123.999999) vcan0 708#0A020001.42.F0.00.00",
        "(0.000000) can0 7FF#",
        "(4000000000.000000) can0 001#00 T",
        "(4000000001.000000) can0 001#00",
        "(1.000001)  can0\t 12345678#DEADBEEF",
        "(1.000001) can0 1234567#00",
        "(1.000001) can0 123##5001122334455667788990011223344",
        "(1.000001) can0 123#R",
        "(1.000001) can0 123#r8 ",
        "(1.000001) averyveryverylongname 123#00",
        "(99999999999999999999.000000) can0 100#00",
        "(1844674407370955161.000000) can0 100#00",
        "(18446744073709551615.000000) can0 100#00",
        "(1.000001) can0 100#0011223344556677 R\r",
    };
    static const char alphabet[] = "0123456789abcdefABCDEFRrT#.() \t\r\nxg\x7f\xff\x80";
    const int nseeds = (int)(sizeof seeds / sizeof seeds[0]);
    long n = 0;
    int bad = 0;
    for (int s = 0; s < nseeds; ++s) bad += same(seeds[s]), ++n;
    for (long i = 0; i < 2000000 && bad < 5; ++i, ++n) {
        char line[160];
        strcpy(line, seeds[xr() % (uint32_t)nseeds]);
        const int edits = 1 + (int)(xr() % 3u);
        for (int e = 0; e < edits; ++e) {
            size_t len = strlen(line);
            size_t at = len ? xr() % len : 0;
            char c = alphabet[xr() % (sizeof alphabet - 1)];
            switch (xr() % 4u) {
            case 0: /* replace */
                if (len) line[at] = c;
                break;
            case 1: /* insert */
                if (len + 2 < sizeof line) {
                    memmove(line + at + 1, line + at, len - at + 1);
                    line[at] = c;
                }
                break;
            case 2: /* delete */
                if (len) memmove(line + at, line + at + 1, len - at);
                break;
            default: /* cut short */
                line[at] = '\0';
                break;
            }
        }
        bad += same(line);
    }
    printf("candump parser: %ld lines, %d differ from the reference parser\n", n, bad);
    assert_int_equal(bad, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_values), cmocka_unit_test(test_against_reference)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
