/* test_slcan.c - the SLCAN adapter's codec (hal/tow_slcan.h) against the
 * protocol's own lines (Lawicel CAN232/CANUSB: the lines written out here by
 * hand from its grammar), every malformed form refused and counted, a
 * 200,000-frame round trip through the encoder and the decoder, and random
 * lines that never give a frame the grammar does not hold.
 * The real peers (python-can's slcan bus; Linux's slcan) are in
 * tests/host/test_slcan.sh. */
#include "tcheck.h"

#include <string.h>

#include "tow_slcan.h"

/* feed a whole line (its CR included) and return the last event */
static tow_slcan_event_t feed(tow_slcan_t *s, const char *line)
{
    tow_slcan_event_t e = TOW_SLCAN_NONE;
    for (const char *p = line; *p; ++p) {
        e = tow_slcan_take(s, (uint8_t)*p);
        if (p[1] != '\0') assert_int_equal(e, TOW_SLCAN_NONE);
    }
    return e;
}

static void check_reply(const tow_slcan_t *s, const char *want)
{
    if (s->reply_len != strlen(want) || memcmp(s->reply, want, s->reply_len) != 0) {
        print_error("reply '%.*s' (%u bytes), want '%s'\n", (int)s->reply_len, s->reply, (unsigned)s->reply_len, want);
        fail();
    }
}

static void open_500k(tow_slcan_t *s)
{
    tow_slcan_init(s);
    assert_int_equal(feed(s, "S6\r"), TOW_SLCAN_BITRATE);
    assert_int_equal(s->bitrate_bps, 500000u);
    check_reply(s, "\r");
    assert_int_equal(feed(s, "O\r"), TOW_SLCAN_OPEN);
    check_reply(s, "\r");
}

static void test_commands(void **state)
{
    (void)state;
    tow_slcan_t s;
    tow_slcan_init(&s);
    static const uint32_t rate[9] = {10000, 20000, 50000, 100000, 125000, 250000, 500000, 800000, 1000000};
    for (int n = 0; n <= 8; ++n) {
        char l[4] = {'S', (char)('0' + n), '\r', 0};
        assert_int_equal(feed(&s, l), TOW_SLCAN_BITRATE);
        assert_int_equal(s.bitrate_bps, rate[n]);
        assert_int_equal(tow_slcan_bitrate(n), rate[n]);
    }
    assert_int_equal(tow_slcan_bitrate(9), 0);
    assert_int_equal(feed(&s, "S9\r"), TOW_SLCAN_MALFORMED), check_reply(&s, "\a");
    assert_int_equal(s.bitrate_bps, 1000000u); /* kept */
    assert_int_equal(feed(&s, "V\r"), TOW_SLCAN_QUERY), check_reply(&s, "V0101\r");
    assert_int_equal(feed(&s, "N\r"), TOW_SLCAN_QUERY), check_reply(&s, "NTOW1\r");
    s.status_flags = 0x08;
    assert_int_equal(feed(&s, "F\r"), TOW_SLCAN_QUERY), check_reply(&s, "F08\r");
    assert_int_equal(feed(&s, "Z0\r"), TOW_SLCAN_QUERY), check_reply(&s, "\r");
    assert_int_equal(feed(&s, "Z1\r"), TOW_SLCAN_REFUSED), check_reply(&s, "\a"); /* no time stamps */
    /* the state: C while closed, a frame while closed, O twice, S while open, L is listen only */
    assert_int_equal(feed(&s, "C\r"), TOW_SLCAN_REFUSED), check_reply(&s, "\a");
    assert_int_equal(feed(&s, "t1230\r"), TOW_SLCAN_REFUSED), check_reply(&s, "\a");
    assert_int_equal(feed(&s, "O\r"), TOW_SLCAN_OPEN), check_reply(&s, "\r");
    assert_true(s.open && !s.listen_only);
    assert_int_equal(feed(&s, "O\r"), TOW_SLCAN_REFUSED);
    assert_int_equal(feed(&s, "S6\r"), TOW_SLCAN_REFUSED);
    assert_int_equal(s.bitrate_bps, 1000000u);
    assert_int_equal(feed(&s, "C\r"), TOW_SLCAN_CLOSE), check_reply(&s, "\r");
    assert_int_equal(feed(&s, "L\r"), TOW_SLCAN_OPEN);
    assert_true(s.open && s.listen_only);
    assert_int_equal(feed(&s, "t1230\r"), TOW_SLCAN_REFUSED); /* listen only: nothing sent */
    assert_int_equal(s.stats.refused, 6);
    /* an LF after a CR is ignored (CR LF hosts); anywhere else it is a byte of the line */
    assert_int_equal(feed(&s, "\nC\r"), TOW_SLCAN_CLOSE);
    assert_int_equal(feed(&s, "C\n\r"), TOW_SLCAN_MALFORMED);
    assert_int_equal(s.stats.malformed, 2);
}

static void test_frames(void **state)
{
    (void)state;
    tow_slcan_t s;
    open_500k(&s);
    /* a standard data frame, 11-bit id, lower-case hex taken */
    assert_int_equal(feed(&s, "t13C80A020000421800ff\r"), TOW_SLCAN_FRAME);
    check_reply(&s, "z\r");
    const uint8_t d1[8] = {0x0A, 0x02, 0x00, 0x00, 0x42, 0x18, 0x00, 0xFF};
    assert_int_equal(s.frame.id, 0x13C);
    assert_int_equal(s.frame.dlc, 8);
    assert_int_equal(s.frame.flags, 0);
    assert_memory_equal(s.frame.data, d1, 8);
    /* extended, remote, and both; DLC 0 */
    assert_int_equal(feed(&s, "T1FFFFFFF3ABCDEF\r"), TOW_SLCAN_FRAME), check_reply(&s, "Z\r");
    assert_int_equal(s.frame.id, 0x1FFFFFFFu);
    assert_int_equal(s.frame.flags, TOW_SLCAN_EXT);
    assert_int_equal(s.frame.data[2], 0xEF);
    assert_int_equal(feed(&s, "r7FF5\r"), TOW_SLCAN_FRAME), check_reply(&s, "z\r");
    assert_true(s.frame.id == 0x7FF && s.frame.dlc == 5 && s.frame.flags == TOW_SLCAN_RTR);
    assert_int_equal(feed(&s, "R000000008\r"), TOW_SLCAN_FRAME), check_reply(&s, "Z\r");
    assert_true(s.frame.flags == (TOW_SLCAN_EXT | TOW_SLCAN_RTR) && s.frame.dlc == 8);
    assert_int_equal(feed(&s, "t0000\r"), TOW_SLCAN_FRAME);
    assert_int_equal(s.frame.dlc, 0);
    assert_int_equal(s.stats.frames, 5);
    /* the encoder gives the same lines (upper-case hex) */
    char out[TOW_SLCAN_OUT_MAX];
    tow_slcan_frame_t f = {0x13C, 8, 0, {0x0A, 0x02, 0x00, 0x00, 0x42, 0x18, 0x00, 0xFF}};
    int n = tow_slcan_encode(&f, out);
    assert_int_equal(n, 22);
    assert_memory_equal(out, "t13C80A020000421800FF\r", 22);
    f = (tow_slcan_frame_t){0x1FFFFFFFu, 3, TOW_SLCAN_EXT, {0xAB, 0xCD, 0xEF}};
    n = tow_slcan_encode(&f, out);
    assert_int_equal(n, 17);
    assert_memory_equal(out, "T1FFFFFFF3ABCDEF\r", 17);
    f = (tow_slcan_frame_t){0x7FF, 5, TOW_SLCAN_RTR, {1, 2, 3}};
    assert_int_equal(tow_slcan_encode(&f, out), 6);
    assert_memory_equal(out, "r7FF5\r", 6);
    /* frames no line can carry: nothing written */
    memset(out, 'x', sizeof out);
    f = (tow_slcan_frame_t){0x800, 0, 0, {0}};
    assert_int_equal(tow_slcan_encode(&f, out), 0);
    f = (tow_slcan_frame_t){0x20000000u, 0, TOW_SLCAN_EXT, {0}};
    assert_int_equal(tow_slcan_encode(&f, out), 0);
    f = (tow_slcan_frame_t){1, 9, 0, {0}};
    assert_int_equal(tow_slcan_encode(&f, out), 0);
    f = (tow_slcan_frame_t){1, 1, 0x04, {0}};
    assert_int_equal(tow_slcan_encode(&f, out), 0);
    assert_int_equal(out[0], 'x');
}

/* every malformed line: BEL, counted, and the last good frame left as it was */
static void test_malformed(void **state)
{
    (void)state;
    static const char *const bad[] = {
        "\r",                          /* empty */
        "t12\r",                       /* too short for an id */
        "t1238\r",                     /* DLC 8, no data */
        "t1230AA\r",                   /* one byte too many */
        "t12311\r",                    /* half a byte */
        "t1239\r",                     /* DLC 9 */
        "t80000\r",                    /* id 0x800 for 11 bits */
        "T200000000\r",                /* id 0x20000000 for 29 bits */
        "t12G0\r",                     /* not hex in the id */
        "t1231G0\r",                   /* not hex in the data */
        "t123X\r",                     /* a DLC that is no digit */
        "r1232AA\r",                   /* a remote frame with data */
        "t1231\x01" "0\r",             /* a control byte */
        "t1231\xc3" "0\r",             /* a byte above 0x7E */
        "t12310012\r",                 /* a time stamp (Z1 is not on) */
        "X\r", "OO\r", "S\r", "S10\r", "Z2\r", "s0314\r", "M00000000\r", /* no command of ours */
    };
    tow_slcan_t s;
    open_500k(&s);
    assert_int_equal(feed(&s, "t1231AA\r"), TOW_SLCAN_FRAME);
    const size_t nb = sizeof bad / sizeof bad[0];
    for (size_t i = 0; i < nb; ++i) {
        const tow_slcan_event_t e = feed(&s, bad[i]);
        if (e != TOW_SLCAN_MALFORMED) {
            print_error("line %zu: event %d, want MALFORMED\n", i, (int)e);
            fail();
        }
        check_reply(&s, "\a");
    }
    assert_int_equal(s.stats.malformed, nb);
    assert_int_equal(s.stats.frames, 1);
    assert_true(s.frame.id == 0x123 && s.frame.dlc == 1 && s.frame.data[0] == 0xAA);
    /* a line over TOW_SLCAN_LINE_MAX: dropped whole to its CR, the next line whole again */
    for (int i = 0; i < 1000; ++i) assert_int_equal(tow_slcan_take(&s, 'A'), TOW_SLCAN_NONE);
    assert_int_equal(tow_slcan_take(&s, '\r'), TOW_SLCAN_OVERFLOW);
    check_reply(&s, "\a");
    char longest[] = "T1FFFFFFF80011223344556677\r"; /* 26 bytes and CR: fits */
    assert_int_equal(feed(&s, longest), TOW_SLCAN_FRAME);
    assert_int_equal(s.frame.data[7], 0x77);
    assert_int_equal(s.stats.overflows, 1);
    assert_int_equal(s.stats.lines, 2 + 1 + nb + 1 + 1);
}

/* every frame kind, random ids, lengths and data: encode, decode, the same frame */
static void test_round_trip(void **state)
{
    (void)state;
    tow_slcan_t s;
    open_500k(&s);
    unsigned long long rng = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < 200000; ++i) {
        tow_slcan_frame_t f;
        memset(&f, 0, sizeof f);
        f.flags = (uint8_t)(tc_xorshift(&rng) & 3u);
        f.id = tc_xorshift(&rng) & ((f.flags & TOW_SLCAN_EXT) ? 0x1FFFFFFFu : 0x7FFu);
        f.dlc = (uint8_t)(tc_xorshift(&rng) % 9u);
        for (int k = 0; !(f.flags & TOW_SLCAN_RTR) && k < f.dlc; ++k) f.data[k] = (uint8_t)tc_xorshift(&rng);
        char out[TOW_SLCAN_OUT_MAX + 1];
        const int n = tow_slcan_encode(&f, out);
        assert_true(n > 0 && n <= TOW_SLCAN_OUT_MAX);
        out[n] = '\0';
        assert_int_equal(feed(&s, out), TOW_SLCAN_FRAME);
        assert_memory_equal(&s.frame, &f, sizeof f);
    }
    assert_int_equal(s.stats.frames, 200000);
}

/* random lines near the grammar (a frame kind, then 0-26 characters, mostly
 * hex digits, some any byte; now and then a command or an LF): every frame
 * the decoder gives re-encodes to the very line it came from, less case */
static void test_random_lines(void **state)
{
    (void)state;
    static const char hex[] = "0123456789abcdefABCDEF", kinds[] = "tTrRSOCLVNFZ\n";
    tow_slcan_t s;
    open_500k(&s);
    unsigned long long rng = 12345;
    unsigned frames = 0;
    for (int i = 0; i < 300000; ++i) {
        char line[40];
        size_t len = 0;
        uint32_t r = tc_xorshift(&rng);
        if (r & 1u) { /* a good frame's line, one character of it changed half the time */
            tow_slcan_frame_t f = {tc_xorshift(&rng) & 0x7FFu, (uint8_t)(r % 9u), (uint8_t)((r >> 4) & 3u), {0}};
            if (f.flags & TOW_SLCAN_EXT) f.id = tc_xorshift(&rng) & 0x1FFFFFFFu;
            len = (size_t)tow_slcan_encode(&f, line);
            const uint32_t at = tc_xorshift(&rng) % (uint32_t)len;
            if (r & 2u) line[at] = (r & 4u) ? hex[(r >> 8) % (sizeof hex - 1)] : (char)(r >> 16);
            if (line[len - 1] != '\r') line[len++] = '\r';
        } else { /* a frame kind or a command, then 0-26 characters */
            line[len++] = r % 5u ? "tTrR"[(r >> 4) % 4u] : kinds[(r >> 8) % (sizeof kinds - 1)];
            const uint32_t n = tc_xorshift(&rng) % 27u;
            for (uint32_t k = 0; k < n; ++k) {
                r = tc_xorshift(&rng);
                line[len++] = r % 40u ? hex[(r >> 8) % (sizeof hex - 1)] : (char)(r >> 16);
            }
            line[len++] = '\r';
        }
        for (size_t k = 0; k + 1 < len; ++k) /* one line: a CR only at its end */
            if (line[k] == '\r') line[k] = 'x';
        tow_slcan_event_t e = TOW_SLCAN_NONE;
        for (size_t k = 0; k < len; ++k) e = tow_slcan_take(&s, (uint8_t)line[k]);
        if (e == TOW_SLCAN_FRAME) {
            char out[TOW_SLCAN_OUT_MAX];
            const int m = tow_slcan_encode(&s.frame, out);
            size_t st = 0; /* the line as taken: after any LF that began it */
            while (st < len && line[st] == '\n') ++st;
            assert_int_equal((size_t)m, len - st);
            for (int k = 0; k < m; ++k) {
                const char a = line[st + (size_t)k], b = out[k];
                assert_true(a == b || (a >= 'a' && a <= 'f' && a - 'a' + 'A' == b));
            }
            ++frames;
        }
        if (s.open && s.listen_only) (void)feed(&s, "C\r"); /* an L or a C among them: open again */
        if (!s.open) (void)feed(&s, "O\r");
    }
    print_message("%u frames among 300000 random lines\n", frames);
    assert_true(frames > 1000);
    assert_int_equal(s.stats.frames, frames);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_commands),  cmocka_unit_test(test_frames),      cmocka_unit_test(test_malformed),
        cmocka_unit_test(test_round_trip), cmocka_unit_test(test_random_lines),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
