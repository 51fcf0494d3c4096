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
_Static_assert((int)TOW_IN_COUNT == 11 && (int)TOW_CFG_INPUTS == (int)TOW_IN_COUNT, "a [can] node key per input");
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

/* ---- the file, line by line ----
 * Each step below returns 0, or -1 with its message in p->msg (the caller
 * puts "NAME:LINE: " before it: one error exit). */
typedef struct {
    tow_config_t *cfg;
    tow_ini_text_t *text;  /* may be NULL */
    char section[32];      /* the [section] in force; "" before the first */
    int set_line[NKEYS];   /* the line that set each key; 0: not set */
    char msg[TOW_INI_LINE_MAX + 128]; /* room for a whole line quoted */
} parser_t;

/* a [section] header line s (its '[' at s[0]) */
static int section_line(parser_t *p, char *s)
{
    char *close = strchr(s, ']');
    if (close == NULL || *trim(close + 1) != '\0') {
        snprintf(p->msg, sizeof p->msg, "malformed section header '%s'", s);
        return -1;
    }
    *close = '\0';
    char *sec = trim(s + 1);
    int known = 0;
    for (size_t i = 0; i < NKEYS; ++i) known |= !strcmp(keys[i].section, sec);
    if (!known || strlen(sec) >= sizeof p->section) {
        int n = snprintf(p->msg, sizeof p->msg, "[%.31s]: unknown section (", sec);
        for (size_t i = 0; i < NKEYS; ++i) { /* the list's sections, each once, in its order */
            size_t first = 0;
            while (strcmp(keys[first].section, keys[i].section) != 0) ++first;
            if (first == i)
                n += snprintf(p->msg + n, sizeof p->msg - (size_t)n, "%s%s", i ? ", " : "", keys[i].section);
        }
        snprintf(p->msg + n, sizeof p->msg - (size_t)n, ")");
        return -1;
    }
    memcpy(p->section, sec, strlen(sec) + 1); /* length checked above */
    return 0;
}

/* the value val of key k, by its type, into the configuration or the text */
static int key_value(parser_t *p, size_t k, const char *val)
{
    const char *sec = keys[k].section, *key = keys[k].key;
    if (keys[k].type == K_TEXT) {
        char buf[TOW_INI_NAME_MAX];
        int pr = parse_text(val, buf);
        if (pr == -1) {
            snprintf(p->msg, sizeof p->msg, "[%s] %s: longer than %d characters", sec, key, TOW_INI_NAME_MAX - 1);
        } else if (pr != 0) {
            snprintf(p->msg, sizeof p->msg, "[%s] %s: not printable ASCII", sec, key);
        } else if (p->text != NULL) {
            memcpy((char *)p->text + keys[k].off, buf, sizeof buf);
        }
        return pr == 0 ? 0 : -1;
    }
    if (keys[k].type == K_BOOL) {
        bool b;
        if (parse_bool(val, &b) != 0) {
            snprintf(p->msg, sizeof p->msg, "[%s] %s: '%.40s' is not true or false", sec, key, val);
            return -1;
        }
        memcpy((char *)p->cfg + keys[k].off, &b, sizeof b);
        return 0;
    }
    float v;
    int pr = parse_float(val, &v);
    if (keys[k].type == K_NODE && (pr != 0 || !(v >= 1.0f && v <= 255.0f && v == (float)(int)v))) {
        snprintf(p->msg, sizeof p->msg, "[%s] %s: '%.40s' is not a node-ID (a whole number 1 .. 255)", sec, key, val);
        return -1;
    }
    if (pr != 0) {
        snprintf(p->msg, sizeof p->msg, "[%s] %s: '%.40s' is not a %s", sec, key, val,
                 pr == -1 ? "number" : "finite number in float range");
        return -1;
    }
    memcpy((char *)p->cfg + keys[k].off, &v, sizeof v);
    return 0;
}

/* a "key = value" line s at line number lineno */
static int key_line(parser_t *p, char *s, int lineno)
{
    char *eq = strchr(s, '=');
    if (eq == NULL) {
        snprintf(p->msg, sizeof p->msg, "expected 'key = value', got '%.60s'", s);
        return -1;
    }
    *eq = '\0';
    char *key = trim(s), *val = trim(eq + 1);
    if (p->section[0] == '\0') {
        snprintf(p->msg, sizeof p->msg, "%.60s: key outside any [section]", key);
        return -1;
    }
    size_t k = NKEYS;
    for (size_t i = 0; i < NKEYS; ++i)
        if (!strcmp(keys[i].section, p->section) && !strcmp(keys[i].key, key)) k = i;
    if (k == NKEYS) {
        snprintf(p->msg, sizeof p->msg, "[%s] %.60s: unknown key", p->section, key);
        return -1;
    }
    if (p->set_line[k]) {
        snprintf(p->msg, sizeof p->msg, "[%s] %s: given twice (first on line %d)", p->section, key, p->set_line[k]);
        return -1;
    }
    if (*val == '\0') {
        snprintf(p->msg, sizeof p->msg, "[%s] %s: no value", p->section, key);
        return -1;
    }
    if (key_value(p, k, val) != 0) return -1;
    p->set_line[k] = lineno;
    return 0;
}

/* after the last line: every required key given, then the whole
 * configuration valid; *lineno: the line to report against */
static int finish(parser_t *p, int *lineno)
{
    for (size_t i = 0; i < NKEYS; ++i) {
        if (keys[i].required && !p->set_line[i]) {
            snprintf(p->msg, sizeof p->msg, "[%s] %s: missing", keys[i].section, keys[i].key);
            *lineno = 0;
            return -1;
        }
    }
    tow_cfg_err_t e = tow_config_validate(p->cfg);
    if (e == TOW_CFG_OK) return 0;
    const size_t k = err_row(e);
    snprintf(p->msg, sizeof p->msg, "[%s] %s: %s", keys[k].section, keys[k].key, tow_config_error_text(e));
    *lineno = p->set_line[k];
    return -1;
}

static int parse_all(FILE *f, const char *name, tow_config_t *cfg, tow_ini_text_t *text, char *err,
                     size_t errlen)
{
    static parser_t zero;
    parser_t p = zero;
    char line[TOW_INI_LINE_MAX + 2];
    int lineno = 0, rc = 0, got;
    p.cfg = cfg;
    p.text = text;
    tow_config_defaults(cfg);
    err[0] = '\0';
    while (rc == 0 && (got = read_line(f, line, TOW_INI_LINE_MAX + 1)) != 0) {
        ++lineno;
        if (got == -1) {
            snprintf(p.msg, sizeof p.msg, "line longer than %d characters", TOW_INI_LINE_MAX);
            rc = -1;
        } else if (got == -2) {
            snprintf(p.msg, sizeof p.msg, "NUL byte in line");
            rc = -1;
        } else {
            cut_comment(line);
            char *s = trim(line);
            if (*s != '\0') rc = (*s == '[') ? section_line(&p, s) : key_line(&p, s, lineno);
        }
    }
    if (rc == 0 && ferror(f)) {
        snprintf(p.msg, sizeof p.msg, "read error");
        rc = -1;
    }
    if (rc == 0) rc = finish(&p, &lineno);
    if (rc != 0) snprintf(err, errlen, "%s:%d: %s", name, lineno, p.msg);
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
