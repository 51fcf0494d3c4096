/* tow_json.h - the JSON the programs write by hand (a fixed shape each:
 * no library is needed to print one): a string, escaped, and a number or
 * null. */
#ifndef TOW_JSON_H
#define TOW_JSON_H

#include <stdio.h>

/* s as a JSON string: quote and backslash escaped, control bytes as \u00XX */
void tow_json_str(FILE *f, const char *s);
/* v with fmt ("%.9g", "%.6f") when finite, else null */
void tow_json_num(FILE *f, const char *fmt, double v);

#endif
