/* tow_lines.h - a text log's lines through one fixed buffer, and the
 * character classes its parsers share.
 */
#ifndef TOW_LINES_H
#define TOW_LINES_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Lines of a file through one fixed buffer (no per-line copy, no stdio
 * line calls): tow_lines_next returns the next line without its '\n' or
 * "\r\n", NUL-terminated in place, and its length; NULL at the end of the
 * file or on a read error (ferror(f) tells). A line longer than
 * TOW_LINE_MAX characters comes back empty with *too_long set (the rest
 * of it is skipped). *offset: bytes consumed so far. */
#define TOW_LINE_MAX 4094
typedef struct {
    FILE *f;
    size_t beg, end;
    long long offset;
    bool eof;
    char buf[1 << 18];
} tow_lines_t;
void tow_lines_init(tow_lines_t *r, FILE *f);
/* tow_lines_peek: up to the first n bytes not yet consumed (fewer at the
 * end of the file), read in as needed; their count in *got. For format
 * detection before the first line is taken. */
const char *tow_lines_peek(tow_lines_t *r, size_t n, size_t *got);
char *tow_lines_next(tow_lines_t *r, size_t *len, bool *too_long);
/* For binary formats. tow_lines_take: the next n bytes (n at most
 * TOW_LINES_TAKE_MAX), contiguous in the buffer, consumed; *got < n only
 * at the end of the file (or on a read error). The pointer is good until
 * the next call. tow_lines_skip: consume n bytes of any count; the bytes
 * skipped (fewer only at the end). */
#define TOW_LINES_TAKE_MAX ((1u << 18) - 1u)
const uint8_t *tow_lines_take(tow_lines_t *r, size_t n, size_t *got);
unsigned long long tow_lines_skip(tow_lines_t *r, unsigned long long n);


/* C-locale classes without the locale lookup of <ctype.h>, as one table
 * (tow_lines.c): the parsers look at every character of millions of lines */
enum { TOW_CC_HEX = 0x1F, TOW_CC_DIGIT = 0x20, TOW_CC_SPACE = 0x40, TOW_CC_NUL = 0x80 };
extern const uint8_t tow_cclass[256];
static inline bool tow_is_digit(char c)
{
    return (tow_cclass[(unsigned char)c] & TOW_CC_DIGIT) != 0u;
}
static inline bool tow_is_space(char c)
{
    return (tow_cclass[(unsigned char)c] & TOW_CC_SPACE) != 0u;
}
static inline bool tow_is_space_or_nul(char c)
{
    return (tow_cclass[(unsigned char)c] & (TOW_CC_SPACE | TOW_CC_NUL)) != 0u;
}
/* a hex digit's value + 1; 0 for any other character */
static inline unsigned tow_hex1(char c)
{
    return tow_cclass[(unsigned char)c] & TOW_CC_HEX;
}

/* ---- what the text log formats (ASC, TRC) parse ---- */

/* tow_split: line's words (runs of characters other than space and tab),
 * NUL-terminated in place, into tok[0..]; their count, or max + 1 when
 * there are more than max (tok[] then holds the first max). */
int tow_split(char *line, char **tok, int max);
/* tow_parse_fixed: a decimal "DIGITS[.DIGITS]" as an integer in units of
 * 10^-frac (frac 6: seconds to microseconds), rounded half up from the
 * digits beyond; false for anything else, or above 2^62. */
bool tow_parse_fixed(const char *s, int frac, uint64_t *out);
/* tow_parse_uint: the whole of s as an unsigned integer in base 10 or 16
 * (no sign, no prefix), at most max; false otherwise */
bool tow_parse_uint(const char *s, int base, uint32_t max, uint32_t *out);

#endif
