/* tow_ini.c - INI loader (see tow_ini.h). */
#include "tow_ini.h"

#include "tow_advisor.h" /* the input enum, for [can] */

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

typedef enum { K_FLOAT, K_BOOL, K_TEXT, K_NODE } ktype_t; /* K_TEXT: off into tow_ini_text_t;
                                                            K_NODE: a float, a whole 1 .. 255 */

typedef struct {
    const char *section, *key;
    size_t off;
    ktype_t type;
    int required;
    tow_cfg_err_t err; /* the validation error the key fails with (TOW_CFG_OK: none) */
} key_t_;

/* ---- the keys: tow_config.h's TOW_CONFIG_LIST, row for row ---- */
#define TOW_INI_TYPE_F K_FLOAT
#define TOW_INI_TYPE_B K_BOOL
#define TOW_INI_TYPE_T K_TEXT
#define TOW_INI_TYPE_N K_NODE
#define TOW_INI_OFF_F(field) offsetof(tow_config_t, field)
#define TOW_INI_OFF_B(field) offsetof(tow_config_t, field)
#define TOW_INI_OFF_N(field) offsetof(tow_config_t, field)
#define TOW_INI_OFF_T(field) offsetof(tow_ini_text_t, field)
#define TOW_INI_REQ_REQ 1
#define TOW_INI_REQ_OPT 0
static const key_t_ keys[] = {
#define TOW_X_INI_KEY(sec, key, field, type, unit, need, deflt, check, lo, hi, err, first, text, meaning) \
    {sec, key, TOW_INI_OFF_##type(field), TOW_INI_TYPE_##type, TOW_INI_REQ_##need, TOW_CFG_##err},
    TOW_CONFIG_LIST(TOW_X_INI_KEY)
#undef TOW_X_INI_KEY
};
/* one node key per input and node_id: a new input needs its row in the list */
_Static_assert((int)TOW_IN_COUNT == 7 && (int)TOW_CFG_INPUTS == (int)TOW_IN_COUNT, "a [can] node key per input");
#define NKEYS (sizeof keys / sizeof keys[0])

/* the key a validation error is reported against: the last row that fails
 * with it (TAS_RANGE: tas_max_mps, the one that names the range) */
static size_t err_row(tow_cfg_err_t e)
{
    size_t k = 0;
    for (size_t i = 0; i < NKEYS; ++i)
        if (keys[i].err == e && keys[i].type != K_TEXT) k = i;
    return k;
}

static char *trim(char *s)
{
    char *e;
    while (*s && isspace((unsigned char)*s)) ++s;
    e = s + strlen(s);
    while (e > s && isspace((unsigned char)e[-1])) *--e = '\0';
    return s;
}

/* cut a comment that starts after whitespace (or at the start) */
static void cut_comment(char *s)
{
    for (char *p = s; *p; ++p) {
        if ((*p == ';' || *p == '#') && (p == s || isspace((unsigned char)p[-1]))) {
            *p = '\0';
            return;
        }
    }
}

static int parse_float(const char *v, float *out)
{
    char *end;
    errno = 0;
    double d = strtod(v, &end);
    if (end == v || *trim(end) != '\0') return -1;
    if (errno == ERANGE || !isfinite(d) || fabs(d) > 3.0e38) return -2;
    *out = (float)d;
    return 0;
}

static int parse_bool(const char *v, bool *out)
{
    if (!strcmp(v, "true") || !strcmp(v, "yes") || !strcmp(v, "1")) {
        *out = true;
    } else if (!strcmp(v, "false") || !strcmp(v, "no") || !strcmp(v, "0")) {
        *out = false;
    } else {
        return -1;
    }
    return 0;
}

/* One line into buf (at most cap - 1 bytes, NUL-terminated, no '\n').
 * Returns 0 at end of file, 1 for a line, -1 for a line too long (the rest
 * is skipped), -2 for a NUL byte in the line. getc, not fgets: fgets cannot
 * tell a NUL byte from the end of the line. */
static int read_line(FILE *f, char *buf, size_t cap)
{
    size_t n = 0;
    int c, rc = 1, any = 0;
    while ((c = getc(f)) != EOF && c != '\n') {
        any = 1;
        if (c == '\0') rc = -2;
        if (n + 1 < cap) {
            buf[n++] = (char)c;
        } else if (rc == 1) {
            rc = -1;
        }
    }
    buf[n] = '\0';
    return (c == EOF && !any) ? 0 : rc;
}

static int parse_text(const char *v, char *out)
{
    size_t n = strlen(v);
    if (n >= TOW_INI_NAME_MAX) return -1;
    for (size_t i = 0; i < n; ++i)
        if ((unsigned char)v[i] < 0x20 || (unsigned char)v[i] > 0x7e) return -2;
    memcpy(out, v, n + 1);
    return 0;
}

static int parse_all(FILE *f, const char *name, tow_config_t *cfg, tow_ini_text_t *text, char *err,
                     size_t errlen)
{
    char line[TOW_INI_LINE_MAX + 2];
    char section[32] = "";
    int lineno = 0, set_line[NKEYS];
    int rc = 0;
    tow_config_defaults(cfg);
    for (size_t i = 0; i < NKEYS; ++i) set_line[i] = 0;
    err[0] = '\0';
    int got;
    while (rc == 0 && (got = read_line(f, line, TOW_INI_LINE_MAX + 1)) != 0) {
        ++lineno;
        if (got == -1) {
            snprintf(err, errlen, "%s:%d: line longer than %d characters", name, lineno, TOW_INI_LINE_MAX);
            rc = -1;
            break;
        }
        if (got == -2) {
            snprintf(err, errlen, "%s:%d: NUL byte in line", name, lineno);
            rc = -1;
            break;
        }
        cut_comment(line);
        char *s = trim(line);
        if (*s == '\0') continue;
        if (*s == '[') {
            char *close = strchr(s, ']');
            if (close == NULL || *trim(close + 1) != '\0') {
                snprintf(err, errlen, "%s:%d: malformed section header '%s'", name, lineno, s);
                rc = -1;
                break;
            }
            *close = '\0';
            char *sec = trim(s + 1);
            int known = 0;
            for (size_t i = 0; i < NKEYS; ++i) known |= !strcmp(keys[i].section, sec);
            if (!known || strlen(sec) >= sizeof section) {
                snprintf(err, errlen, "%s:%d: [%.31s]: unknown section (body, wire, limits, advisor, monitor, tolerance, can)", name,
                         lineno, sec);
                rc = -1;
                break;
            }
            memcpy(section, sec, strlen(sec) + 1); /* length checked above */
            continue;
        }
        char *eq = strchr(s, '=');
        if (eq == NULL) {
            snprintf(err, errlen, "%s:%d: expected 'key = value', got '%.60s'", name, lineno, s);
            rc = -1;
            break;
        }
        *eq = '\0';
        char *key = trim(s), *val = trim(eq + 1);
        if (section[0] == '\0') {
            snprintf(err, errlen, "%s:%d: %.60s: key outside any [section]", name, lineno, key);
            rc = -1;
            break;
        }
        size_t k = NKEYS;
        for (size_t i = 0; i < NKEYS; ++i)
            if (!strcmp(keys[i].section, section) && !strcmp(keys[i].key, key)) k = i;
        if (k == NKEYS) {
            snprintf(err, errlen, "%s:%d: [%s] %.60s: unknown key", name, lineno, section, key);
            rc = -1;
            break;
        }
        if (set_line[k]) {
            snprintf(err, errlen, "%s:%d: [%s] %s: given twice (first on line %d)", name, lineno, section,
                     key, set_line[k]);
            rc = -1;
            break;
        }
        if (*val == '\0') {
            snprintf(err, errlen, "%s:%d: [%s] %s: no value", name, lineno, section, key);
            rc = -1;
            break;
        }
        if (keys[k].type == K_TEXT) {
            char buf[TOW_INI_NAME_MAX];
            int pr = parse_text(val, buf);
            if (pr != 0) {
                if (pr == -1) {
                    snprintf(err, errlen, "%s:%d: [%s] %s: longer than %d characters", name, lineno,
                             section, key, TOW_INI_NAME_MAX - 1);
                } else {
                    snprintf(err, errlen, "%s:%d: [%s] %s: not printable ASCII", name, lineno, section, key);
                }
                rc = -1;
                break;
            }
            if (text != NULL) memcpy((char *)text + keys[k].off, buf, sizeof buf);
        } else if (keys[k].type == K_NODE) {
            float v;
            if (parse_float(val, &v) != 0 || !(v >= 1.0f && v <= 255.0f && v == (float)(int)v)) {
                snprintf(err, errlen, "%s:%d: [%s] %s: '%.40s' is not a node-ID (a whole number 1 .. 255)", name,
                         lineno, section, key, val);
                rc = -1;
                break;
            }
            memcpy((char *)cfg + keys[k].off, &v, sizeof v);
        } else if (keys[k].type == K_BOOL) {
            bool b;
            if (parse_bool(val, &b) != 0) {
                snprintf(err, errlen, "%s:%d: [%s] %s: '%.40s' is not true or false", name, lineno, section,
                         key, val);
                rc = -1;
                break;
            }
            memcpy((char *)cfg + keys[k].off, &b, sizeof b);
        } else {
            float v;
            int pr = parse_float(val, &v);
            if (pr != 0) {
                snprintf(err, errlen, "%s:%d: [%s] %s: '%.40s' is not a %s", name, lineno, section, key, val,
                         pr == -1 ? "number" : "finite number in float range");
                rc = -1;
                break;
            }
            memcpy((char *)cfg + keys[k].off, &v, sizeof v);
        }
        set_line[k] = lineno;
    }
    if (rc == 0 && ferror(f)) {
        snprintf(err, errlen, "%s:%d: read error", name, lineno);
        rc = -1;
    }
    for (size_t i = 0; rc == 0 && i < NKEYS; ++i) {
        if (keys[i].required && !set_line[i]) {
            snprintf(err, errlen, "%s:0: [%s] %s: missing", name, keys[i].section, keys[i].key);
            rc = -1;
        }
    }
    if (rc == 0) {
        tow_cfg_err_t e = tow_config_validate(cfg);
        if (e != TOW_CFG_OK) {
            const size_t k = err_row(e);
            snprintf(err, errlen, "%s:%d: [%s] %s: %s", name, set_line[k], keys[k].section, keys[k].key,
                     tow_config_error_text(e));
            rc = -1;
        }
    }
    return rc;
}

int tow_ini_parse(FILE *f, const char *name, tow_config_t *cfg, char *err, size_t errlen)
{
    return parse_all(f, name, cfg, NULL, err, errlen);
}

int tow_ini_load_text(const char *path, tow_config_t *cfg, tow_ini_text_t *text, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        snprintf(err, errlen, "%s:0: cannot open: %s", path, strerror(errno));
        return -1;
    }
    if (text != NULL) text->body_name[0] = '\0';
    int rc = parse_all(f, path, cfg, text, err, errlen);
    fclose(f);
    return rc;
}

int tow_ini_load(const char *path, tow_config_t *cfg, char *err, size_t errlen)
{
    return tow_ini_load_text(path, cfg, NULL, err, errlen);
}
