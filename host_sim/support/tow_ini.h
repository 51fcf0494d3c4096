/* tow_ini.h - the INI configuration file (docs/configuration.md) into a tow_config_t.
 *
 * Format: [section] headers; "key = value" lines; ';' or '#' start a
 * comment (a whole line, or after the value); blank lines ignored; SI
 * units. Every key not optional in TOW_CONFIG_LIST is required; optional keys have the defaults
 * of tow_config_defaults. Errors are refused, never guessed: unknown
 * section or key, a key given twice, a value that is not a finite number
 * (or not true/false for a flag), a line over TOW_INI_LINE_MAX, a key
 * outside any section, a missing key, and every tow_config_validate error,
 * reported against the key and line that set the value.
 * Fixed buffers only (one line buffer on the stack), no allocation.
 */
#ifndef TOW_INI_H
#define TOW_INI_H

#include <stdio.h>

#include "tow_port.h"

#include "tow_config.h"

#define TOW_INI_LINE_MAX 256

/* What the file says beyond the core's configuration (text the core has
 * no use for): [body] name, for cards and displays (docs/configuration.md). */
#define TOW_INI_NAME_MAX 64
typedef struct {
    char body_name[TOW_INI_NAME_MAX]; /* "" when not given; printable ASCII */
} tow_ini_text_t;

/* tow_ini_load / tow_ini_parse
 * Fill *cfg from the file at path (or the open stream f, named name in
 * messages). Return 0, or -1 with "NAME:LINE: [section] key: what" in
 * err (NUL-terminated, at most errlen bytes; LINE is 0 for a missing key). */
TOW_CHECKRETURN int tow_ini_load(const char *path, tow_config_t *cfg, char *err, size_t errlen);
TOW_CHECKRETURN int tow_ini_parse(FILE *f, const char *name, tow_config_t *cfg, char *err, size_t errlen);

/* tow_ini_load_text: tow_ini_load, and the text keys into *text (which
 * may be NULL). [body] name: printable ASCII, at most TOW_INI_NAME_MAX - 1
 * characters, else an error like any other key's. */
TOW_CHECKRETURN int tow_ini_load_text(const char *path, tow_config_t *cfg, tow_ini_text_t *text,
                                      char *err, size_t errlen);

#endif
