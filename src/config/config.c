/* SPDX-License-Identifier: MIT */
/* The configuration system: parameter tables bound to structs, INI files read
 * with inih, `section.key=value` overrides, unit-converted key spellings,
 * validation with messages that name file:line, key, value and range, and the
 * dump of the effective configuration. */
#include "leapflap/config.h"
#include "config/config_internal.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

/* A configuration file is a few kilobytes of text: anything larger is
 * refused, so that a stream such as a device or an endless pipe ends. */
#define LF_CONFIG_MAX_FILE_BYTES (1L << 20)

/* Accepted spellings in other units: a key ending in `user` is read as the
 * key ending in `si`, its value multiplied by `scale`, but only where the
 * row's unit is one of `units` ("|"-separated), so that a per-radian key such
 * as a stiffness in N*m/rad is never "converted" from degrees. In messages
 * the key's unit is the row's with `si_unit` replaced by `user_unit`. Longest
 * suffixes first. */
typedef struct unit_alias {
    const char *user;
    const char *si;
    double scale;
    const char *units;
    const char *si_unit;
    const char *user_unit;
} unit_alias;

static const unit_alias k_aliases[] = {
    {"_deg_per_m", "_rad_per_m", 0.017453292519943295, "|rad/m|", "rad", "deg"},
    {"_deg_s2", "_rad_s2", 0.017453292519943295, "|rad/s^2|", "rad", "deg"},
    {"_deg_s", "_rad_s", 0.017453292519943295, "|rad/s|", "rad", "deg"},
    {"_mm2", "_m2", 1e-6, "|m^2|kg*m^2|", "m^2", "mm^2"},
    {"_deg", "_rad", 0.017453292519943295, "|rad|", "rad", "deg"},
    {"_mm", "_m", 1e-3, "|m|", "m", "mm"},
    {"_cm", "_m", 1e-2, "|m|", "m", "cm"},
    {"_g", "_kg", 1e-3, "|kg|", "kg", "g"},
};

static int unit_allowed(const unit_alias *al, const char *unit)
{
    char key[64];
    snprintf(key, sizeof key, "|%s|", unit ? unit : "");
    return strstr(al->units, key) != NULL;
}

void lf_config_init(lf_config *cfg)
{
    memset(cfg, 0, sizeof *cfg);
}

void lf_param_defaults(const lf_param_table *table, void *base)
{
    char *b = base;
    for (size_t i = 0; i < table->nrows; i++) {
        const lf_param *p = &table->rows[i];
        switch (p->type) {
        case LF_PT_DOUBLE: *(double *)(b + p->offset) = p->def; break;
        case LF_PT_INT:
        case LF_PT_BOOL:
        case LF_PT_ENUM: *(int *)(b + p->offset) = (int)p->def; break;
        case LF_PT_DLIST: *(int *)(b + p->count_offset) = 0; break;
        }
    }
}

lf_status lf_config_bind_only(lf_config *cfg, const lf_param_table *table, void *base,
                              lf_error *err)
{
    if (cfg->nbind >= LF_CONFIG_MAX_BINDINGS) {
        return lf_error_set(err, LF_EINVAL, "too many parameter tables bound (max %d)",
                            LF_CONFIG_MAX_BINDINGS);
    }
    cfg->table[cfg->nbind] = table;
    cfg->base[cfg->nbind] = base;
    cfg->nbind++;
    return LF_OK;
}

lf_status lf_config_bind(lf_config *cfg, const lf_param_table *table, void *base, lf_error *err)
{
    lf_status s = lf_config_bind_only(cfg, table, base, err);
    if (s == LF_OK) {
        lf_param_defaults(table, base);
    }
    return s;
}

static const lf_param *find_exact(const lf_config *cfg, const char *section, const char *key,
                                  void **base)
{
    for (int t = 0; t < cfg->nbind; t++) {
        const lf_param_table *tab = cfg->table[t];
        for (size_t i = 0; i < tab->nrows; i++) {
            const lf_param *p = &tab->rows[i];
            if (strcmp(p->section, section) == 0 && strcmp(p->key, key) == 0) {
                if (base) {
                    *base = cfg->base[t];
                }
                return p;
            }
        }
    }
    return NULL;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n > m && strcmp(s + n - m, suffix) == 0;
}

/* lf_config_find, also giving the unit alias the key is written in (NULL: SI). */
static const lf_param *find_impl(const lf_config *cfg, const char *section, const char *key,
                                 void **base, double *scale, const unit_alias **alias)
{
    if (scale) {
        *scale = 1.0;
    }
    if (alias) {
        *alias = NULL;
    }
    const lf_param *p = find_exact(cfg, section, key, base);
    if (p) {
        return p;
    }
    char buf[128];
    size_t n = strlen(key);
    for (size_t a = 0; a < sizeof k_aliases / sizeof k_aliases[0]; a++) {
        const unit_alias *al = &k_aliases[a];
        if (!ends_with(key, al->user)) {
            continue;
        }
        size_t stem = n - strlen(al->user);
        if (stem + strlen(al->si) + 1 > sizeof buf) {
            continue;
        }
        memcpy(buf, key, stem);
        strcpy(buf + stem, al->si);
        p = find_exact(cfg, section, buf, base);
        if (p && unit_allowed(al, p->unit)) {
            if (scale) {
                *scale = al->scale;
            }
            if (alias) {
                *alias = al;
            }
            return p;
        }
    }
    return NULL;
}

const lf_param *lf_config_find(const lf_config *cfg, const char *section, const char *key,
                               void **base, double *scale)
{
    return find_impl(cfg, section, key, base, scale, NULL);
}

static int section_known(const lf_config *cfg, const char *section)
{
    for (int t = 0; t < cfg->nbind; t++) {
        const lf_param_table *tab = cfg->table[t];
        for (size_t i = 0; i < tab->nrows; i++) {
            if (strcmp(tab->rows[i].section, section) == 0) {
                return 1;
            }
        }
    }
    return 0;
}

/* Shortest "%g" text that reads back to the same double. */
static void format_double(double v, char *buf, size_t n)
{
    for (int prec = 6; prec <= 17; prec++) {
        snprintf(buf, n, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) {
            return;
        }
    }
}

static void format_bound(double v, char *buf, size_t n)
{
    if (isinf(v)) {
        snprintf(buf, n, "%sinf", v < 0 ? "-" : "");
    } else {
        format_double(v, buf, n);
    }
}

/* "lo <= key <= hi" style text of the allowed range, in SI and, if the
 * value was given in another unit, scaled back to that unit. */
static void range_text(const lf_param *p, double scale, char *buf, size_t n)
{
    char lo[40], hi[40];
    format_bound(p->min / scale, lo, sizeof lo);
    format_bound(p->max / scale, hi, sizeof hi);
    snprintf(buf, n, "%s%s, %s%s", (p->flags & LF_PF_MIN_EXCL) ? "(" : "[", lo, hi,
             (p->flags & LF_PF_MAX_EXCL) ? ")" : "]");
}

/* The allowed range as a message shows it: "[lo, hi] unit" (integers: no
 * unit); for a key written in another unit, in that unit and then in SI,
 * e.g. "[0, 90] deg = [0, 1.5708] rad". */
static void allowed_text(const lf_param *p, const unit_alias *al, char *buf, size_t n)
{
    char si[96];
    range_text(p, 1.0, si, sizeof si);
    if (p->type == LF_PT_INT) {
        snprintf(buf, n, "%s", si);
        return;
    }
    if (!al) {
        snprintf(buf, n, "%s %s", si, p->unit);
        return;
    }
    char user[96], unit[64];
    range_text(p, al->scale, user, sizeof user);
    const char *at = strstr(p->unit, al->si_unit);
    if (at) {
        snprintf(unit, sizeof unit, "%.*s%s%s", (int)(at - p->unit), p->unit, al->user_unit,
                 at + strlen(al->si_unit));
    } else {
        snprintf(unit, sizeof unit, "%s", al->user_unit);
    }
    snprintf(buf, n, "%s %s = %s %s", user, unit, si, p->unit);
}

static int in_range(const lf_param *p, double v)
{
    if ((p->flags & LF_PF_MIN_EXCL) ? !(v > p->min) : !(v >= p->min)) {
        return 0;
    }
    if ((p->flags & LF_PF_MAX_EXCL) ? !(v < p->max) : !(v <= p->max)) {
        return 0;
    }
    return 1;
}

static const char *skip_space(const char *s)
{
    while (*s && isspace((unsigned char)*s)) {
        s++;
    }
    return s;
}

/* Outcomes of parse_number. */
enum {
    NUM_OK = 0,
    NUM_BAD = -1,       /* not a number */
    NUM_NONFINITE = -2, /* nan, inf */
    NUM_HUGE = -3,      /* decimal, but beyond the largest double */
    NUM_TINY = -4,      /* decimal, nonzero, but below the smallest normal double (2.2e-308) */
    NUM_HEX = -5        /* hexadecimal (strtod reads it; we do not) */
};

static const char *num_problem(int rc)
{
    switch (rc) {
    case NUM_NONFINITE: return "not a finite number";
    case NUM_HUGE: return "out of range: too large to represent";
    case NUM_TINY: return "out of range: nonzero but too small to represent";
    case NUM_HEX: return "not a decimal number (hexadecimal is not accepted)";
    default: return "not a number";
    }
}

/* End of the decimal number [+-]digits[.digits][(e|E)[+-]digits] at @p s
 * (at least one digit before the exponent), or NULL if there is none. */
static const char *decimal_end(const char *s)
{
    int digits = 0;
    if (*s == '+' || *s == '-') {
        s++;
    }
    for (; isdigit((unsigned char)*s); s++) {
        digits++;
    }
    if (*s == '.') {
        for (s++; isdigit((unsigned char)*s); s++) {
            digits++;
        }
    }
    if (!digits) {
        return NULL;
    }
    if (*s == 'e' || *s == 'E') {
        const char *t = s + 1;
        if (*t == '+' || *t == '-') {
            t++;
        }
        if (!isdigit((unsigned char)*t)) {
            return NULL;
        }
        while (isdigit((unsigned char)*t)) {
            t++;
        }
        s = t;
    }
    return s;
}

/* Parse one finite decimal number occupying all of [s, end) but for spaces;
 * NUM_OK or why not (num_problem). */
static int parse_number(const char *s, const char *end, double *out)
{
    char buf[128];
    size_t n = (size_t)(end - s);
    if (n >= sizeof buf) {
        return NUM_BAD;
    }
    memcpy(buf, s, n);
    buf[n] = '\0';
    const char *b = skip_space(buf);
    if (*b == '\0') {
        return NUM_BAD;
    }
    const char *d = decimal_end(b);
    if (!d || *skip_space(d) != '\0') {
        /* say why strtod's other spellings are refused */
        const char *u = b + (*b == '+' || *b == '-');
        if (u[0] == '0' && (u[1] == 'x' || u[1] == 'X')) {
            return NUM_HEX;
        }
        char *e = NULL;
        double v = strtod(b, &e);
        return (e != b && *skip_space(e) == '\0' && !isfinite(v)) ? NUM_NONFINITE : NUM_BAD;
    }
    errno = 0;
    double v = strtod(b, NULL);
    if (errno == ERANGE) {
        return fabs(v) > 1.0 ? NUM_HUGE : NUM_TINY;
    }
    if (!isfinite(v)) {
        return NUM_NONFINITE;
    }
    *out = v;
    return NUM_OK;
}

lf_status lf_parse_decimal(const char *s, double *out, const char **why)
{
    double v = 0;
    int rc = s ? parse_number(s, s + strlen(s), &v) : NUM_BAD;
    if (why) {
        *why = rc == NUM_OK ? "" : num_problem(rc);
    }
    if (rc != NUM_OK) {
        return LF_EINVAL;
    }
    *out = v;
    return LF_OK;
}

static void choices_text(const lf_param *p, char *buf, size_t n)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; p->choices && p->choices[i]; i++) {
        int w = snprintf(buf + used, n - used, "%s%s", i ? ", " : "", p->choices[i]);
        if (w < 0 || (size_t)w >= n - used) {
            break;
        }
        used += (size_t)w;
    }
}

/* Apply one value; with @p append a list value continues the list already
 * there (an INI continuation line, as the dump writes long lists). */
static lf_status apply_impl(lf_config *cfg, const char *section, const char *key, const char *value,
                            const char *where, int append, lf_error *err)
{
    void *basev = NULL;
    double scale = 1.0;
    const unit_alias *al = NULL;
    const char *w = where ? where : "config";
    const lf_param *p = find_impl(cfg, section, key, &basev, &scale, &al);
    if (!p) {
        if (!section_known(cfg, section)) {
            return lf_error_set(err, LF_ENOTFOUND,
                                "%s: unknown section [%s] (see `leapflap config dump` for the "
                                "sections and keys)",
                                w, section);
        }
        return lf_error_set(err, LF_ENOTFOUND,
                            "%s: unknown key '%s' in section [%s] (see `leapflap config dump` "
                            "for the keys of [%s])",
                            w, key, section, section);
    }
    char *base = basev;
    const char *v = skip_space(value);
    size_t vlen = strlen(v);
    while (vlen > 0 && isspace((unsigned char)v[vlen - 1])) {
        vlen--;
    }
    char range[400];
    allowed_text(p, al, range, sizeof range);
    if (vlen == 0 && p->type == LF_PT_DLIST) {
        *(int *)(base + p->count_offset) = 0; /* an empty list (as the dump writes it) */
        return LF_OK;
    }
    if (vlen == 0) {
        return lf_error_set(err, LF_EINVAL, "%s: [%s] %s has an empty value (allowed: %s)", w,
                            section, key, range);
    }
    switch (p->type) {
    case LF_PT_DOUBLE:
    case LF_PT_INT: {
        double x = 0;
        int rc = parse_number(v, v + vlen, &x);
        if (rc != NUM_OK) {
            return lf_error_set(err, LF_EINVAL, "%s: [%s] %s = %.*s: %s (allowed: %s)", w, section,
                                key, (int)vlen, v, num_problem(rc), range);
        }
        if (p->type == LF_PT_INT) {
            if (x != floor(x) || fabs(x) > 2e9) {
                return lf_error_set(err, LF_EINVAL,
                                    "%s: [%s] %s = %.*s: not an integer (allowed: %s)", w, section,
                                    key, (int)vlen, v, range);
            }
            if (!in_range(p, x)) {
                return lf_error_set(err, LF_EINVAL,
                                    "%s: [%s] %s = %.*s: out of range (allowed: %s)", w, section,
                                    key, (int)vlen, v, range);
            }
            *(int *)(base + p->offset) = (int)x;
            return LF_OK;
        }
        double si = x * scale;
        if (!in_range(p, si)) {
            return lf_error_set(err, LF_EINVAL, "%s: [%s] %s = %.*s: out of range (allowed: %s)", w,
                                section, key, (int)vlen, v, range);
        }
        *(double *)(base + p->offset) = si;
        return LF_OK;
    }
    case LF_PT_BOOL: {
        static const char *const yes[] = {"1", "on", "true", "yes"};
        static const char *const no[] = {"0", "off", "false", "no"};
        for (int i = 0; i < 4; i++) {
            if (strlen(yes[i]) == vlen && strncasecmp(v, yes[i], vlen) == 0) {
                *(int *)(base + p->offset) = 1;
                return LF_OK;
            }
            if (strlen(no[i]) == vlen && strncasecmp(v, no[i], vlen) == 0) {
                *(int *)(base + p->offset) = 0;
                return LF_OK;
            }
        }
        return lf_error_set(err, LF_EINVAL,
                            "%s: [%s] %s = %.*s: not a boolean (allowed: on/off, true/false, "
                            "yes/no, 1/0)",
                            w, section, key, (int)vlen, v);
    }
    case LF_PT_ENUM: {
        for (int i = 0; p->choices && p->choices[i]; i++) {
            if (strlen(p->choices[i]) == vlen && strncasecmp(v, p->choices[i], vlen) == 0) {
                *(int *)(base + p->offset) = i;
                return LF_OK;
            }
        }
        char ch[256];
        choices_text(p, ch, sizeof ch);
        return lf_error_set(err, LF_EINVAL, "%s: [%s] %s = %.*s: unknown choice (allowed: %s)", w,
                            section, key, (int)vlen, v, ch);
    }
    case LF_PT_DLIST: {
        double *arr = (double *)(base + p->offset);
        int count = append ? *(int *)(base + p->count_offset) : 0;
        const char *s = v, *end = v + vlen;
        while (s <= end) {
            const char *c = memchr(s, ',', (size_t)(end - s));
            const char *e = c ? c : end;
            double x = 0;
            if (!c && s == end && s > v) {
                break; /* one trailing comma: the list goes on on the next line */
            }
            if (count >= p->cap) {
                return lf_error_set(err, LF_EINVAL,
                                    "%s: [%s] %s: more than %d values (the most allowed)", w,
                                    section, key, p->cap);
            }
            int rc = parse_number(s, e, &x);
            const char *ts = s, *te = e; /* the value without spaces, for messages */
            while (ts < te && isspace((unsigned char)*ts)) {
                ts++;
            }
            while (te > ts && isspace((unsigned char)te[-1])) {
                te--;
            }
            if (rc != NUM_OK) {
                return lf_error_set(err, LF_EINVAL,
                                    "%s: [%s] %s: value %d '%.*s': %s (expected a comma-separated "
                                    "list of numbers, each in %s)",
                                    w, section, key, count + 1, (int)(te - ts), ts, num_problem(rc),
                                    range);
            }
            if (!in_range(p, x * scale)) {
                return lf_error_set(err, LF_EINVAL,
                                    "%s: [%s] %s: value %d = %.*s out of range (allowed: each "
                                    "in %s)",
                                    w, section, key, count + 1, (int)(te - ts), ts, range);
            }
            arr[count++] = x * scale;
            if (!c) {
                break;
            }
            s = c + 1;
        }
        *(int *)(base + p->count_offset) = count;
        return LF_OK;
    }
    }
    return lf_error_set(err, LF_EINVAL, "%s: [%s] %s: unsupported parameter type", w, section, key);
}

lf_status lf_config_apply(lf_config *cfg, const char *section, const char *key, const char *value,
                          const char *where, lf_error *err)
{
    return apply_impl(cfg, section, key, value, where, 0, err);
}

/* ---- INI reading --------------------------------------------------------- */

/* Why the line reader stopped before the end of the input. */
enum {
    READ_OK,
    READ_TOO_LONG,
    READ_NUL,
    READ_TOO_BIG,
    READ_ERROR,
    READ_CR,           /* a carriage return not followed by a line feed */
    READ_HEADER_TAIL,  /* text after the ']' of a section header */
    READ_EMPTY_UNKNOWN /* an unknown section without keys (with keys: the key's error) */
};

/* A parameter the input has set, to find one given twice. */
typedef struct seen_key {
    const lf_param *p;
    int line;
    char key[64]; /* as spelled on that line */
} seen_key;

typedef struct ini_ctx {
    lf_config *cfg;
    const char *name;   /* file name for messages */
    int line;           /* current line, counted by the reader */
    int stop;           /* READ_*: why the reader stopped early */
    int read_errno;     /* READ_ERROR: errno of the failed read */
    long bytes;         /* bytes read so far */
    int err_line;       /* line of the first error found by the handler */
    int continued;      /* the current line starts with white space (a continuation) */
    char last_key[160]; /* "section\nkey" of the previous key = value line */
    char section[64];   /* the current [section] as the reader saw it, its line, */
    int section_line;   /* and how many key lines the handler has had since */
    int section_keys;
    int stop_line;  /* line of the reader's error, if not the current one */
    seen_key *seen; /* the parameters set so far, each once */
    size_t nseen, capseen;
    lf_status status;
    lf_error *err;
    /* string reader state */
    const char *text;
    /* file reader state */
    FILE *fp;
} ini_ctx;

/* Length of @p v without an inline comment: ';' or '#' opening the value or
 * after white space. (inih cuts ';' comments on key lines only, never '#'.) */
static size_t value_length(const char *v)
{
    for (size_t i = 0; v[i]; i++) {
        if ((v[i] == '#' || v[i] == ';') && (i == 0 || isspace((unsigned char)v[i - 1]))) {
            return i;
        }
    }
    return strlen(v);
}

/* Record that the current line sets @p p, or fail if an earlier line of the
 * same input set it already, under this or another unit spelling. */
static lf_status note_key(ini_ctx *c, const lf_param *p, const char *section, const char *name,
                          const char *where)
{
    for (size_t k = 0; k < c->nseen; k++) {
        const seen_key *s = &c->seen[k];
        if (s->p != p) {
            continue;
        }
        if (strcmp(s->key, name) == 0) {
            return lf_error_set(c->err, LF_EINVAL,
                                "%s: [%s] %s is given twice (first on line %d); give each "
                                "key once per file",
                                where, section, name, s->line);
        }
        return lf_error_set(c->err, LF_EINVAL,
                            "%s: [%s] %s sets the same parameter as %s on line %d; give each "
                            "key once per file, in one unit",
                            where, section, name, s->key, s->line);
    }
    if (c->nseen == c->capseen) {
        size_t cap = c->capseen ? 2 * c->capseen : 32;
        seen_key *grown = realloc(c->seen, cap * sizeof *grown);
        if (!grown) {
            return lf_error_set(c->err, LF_ENOMEM, "%s: out of memory", where);
        }
        c->seen = grown;
        c->capseen = cap;
    }
    seen_key *s = &c->seen[c->nseen++];
    s->p = p;
    s->line = c->line;
    snprintf(s->key, sizeof s->key, "%s", name);
    return LF_OK;
}

static int cfg_ini_handler(void *user, const char *section, const char *name, const char *value)
{
    ini_ctx *c = user;
    c->section_keys++;
    if (c->status != LF_OK) {
        return 0; /* report the first error only */
    }
    char where[300];
    snprintf(where, sizeof where, "%s:%d", c->name, c->line);
    if (section[0] == '\0') {
        c->status = lf_error_set(c->err, LF_EINVAL,
                                 "%s: key '%s' appears before any [section] header", where, name);
        c->err_line = c->line;
        return 0;
    }
    char id[160];
    snprintf(id, sizeof id, "%s\n%s", section, name);
    int append = c->continued && strcmp(id, c->last_key) == 0;
    const lf_param *p = lf_config_find(c->cfg, section, name, NULL, NULL);
    if (append) {
        if (!p || p->type != LF_PT_DLIST) {
            c->status = lf_error_set(c->err, LF_EINVAL,
                                     "%s: indented line continues [%s] %s, which is not a list "
                                     "(only lists go on over several lines; do not indent keys)",
                                     where, section, name);
            c->err_line = c->line;
            return 0;
        }
    } else if (p) {
        lf_status s = note_key(c, p, section, name, where);
        if (s != LF_OK) {
            c->status = s;
            c->err_line = c->line;
            return 0;
        }
    }
    memcpy(c->last_key, id, sizeof id);
    char val[512];
    const char *v = value ? value : "";
    size_t vn = value_length(v);
    if (vn >= sizeof val) {
        vn = sizeof val - 1; /* cannot happen: inih's lines are shorter */
    }
    memcpy(val, v, vn);
    val[vn] = '\0';
    lf_status s = apply_impl(c->cfg, section, name, val, where, append, c->err);
    if (s != LF_OK) {
        c->status = s;
        c->err_line = c->line;
        return 0;
    }
    return 1;
}

/* At a new section header or the end of the input: the section before it
 * must be a known one, or have keys (whose lines then say it is unknown). */
static int close_section(ini_ctx *c)
{
    if (c->section_line > 0 && c->section_keys == 0 && !section_known(c->cfg, c->section)) {
        c->stop = READ_EMPTY_UNKNOWN;
        c->stop_line = c->section_line;
        return -1;
    }
    return 0;
}

/* A section header "[name]" must end there, or with a comment; it opens a
 * section for close_section. 0, or -1 with the reader stopped. */
static int check_header(ini_ctx *c, const char *str)
{
    const char *close = strchr(str, ']');
    if (!close) {
        return 0; /* inih's syntax error */
    }
    const char *t = close + 1;
    while (*t == ' ' || *t == '\t' || *t == '\r' || *t == '\n') {
        t++;
    }
    if (*t != '\0' && !((*t == ';' || *t == '#') && isspace((unsigned char)t[-1]))) {
        c->stop = READ_HEADER_TAIL;
        return -1;
    }
    if (close_section(c) != 0) {
        return -1;
    }
    const char *a = str + 1;
    while (*a == ' ' || *a == '\t') {
        a++;
    }
    size_t n = (size_t)(close - a);
    while (n > 0 && isspace((unsigned char)a[n - 1])) {
        n--;
    }
    if (n >= sizeof c->section) {
        n = sizeof c->section - 1;
    }
    memcpy(c->section, a, n);
    c->section[n] = '\0';
    c->section_line = c->line;
    c->section_keys = 0;
    return 0;
}

static char *check_line(ini_ctx *c, char *str, int num)
{
    if (!str) {
        return NULL;
    }
    c->line++;
    c->continued = str[0] == ' ' || str[0] == '\t';
    size_t n = strlen(str);
    /* CR LF ends a line as LF does; a CR alone (old Mac line endings, or a
     * stray one) would hide every key after it, so it is refused */
    const char *cr = strchr(str, '\r');
    if (cr && cr[1] != '\n' && !(cr[1] == '\0' && n + 1 >= (size_t)num)) {
        c->stop = READ_CR;
        return NULL;
    }
    if (n + 1 >= (size_t)num && str[n - 1] != '\n') {
        c->stop = READ_TOO_LONG;
        return NULL;
    }
    /* a header may be indented where inih does not take the line as a continuation
     * (no key yet in the current section) */
    const char *h = str;
    while (c->continued && c->section_keys == 0 && (*h == ' ' || *h == '\t')) {
        h++;
    }
    if (*h == '[' && check_header(c, h) != 0) {
        return NULL;
    }
    return str;
}

/* fgets, but a NUL byte, a read error or more than LF_CONFIG_MAX_FILE_BYTES
 * in all stop the reading (so that devices and endless pipes end). */
static char *file_reader(char *str, int num, void *stream)
{
    ini_ctx *c = stream;
    if (c->status != LF_OK || c->stop != READ_OK) {
        return NULL;
    }
    int n = 0;
    while (n < num - 1) {
        int ch = getc(c->fp);
        if (ch == EOF) {
            if (ferror(c->fp)) {
                c->read_errno = errno;
                c->stop = READ_ERROR;
                c->line++;
                return NULL;
            }
            break;
        }
        if (ch == '\0' || ++c->bytes > LF_CONFIG_MAX_FILE_BYTES) {
            c->stop = ch == '\0' ? READ_NUL : READ_TOO_BIG;
            c->line++;
            return NULL;
        }
        str[n++] = (char)ch;
        if (ch == '\n') {
            break;
        }
    }
    if (n == 0) {
        close_section(c);
        return NULL;
    }
    str[n] = '\0';
    return check_line(c, str, num);
}

static char *string_reader(char *str, int num, void *stream)
{
    ini_ctx *c = stream;
    if (c->status != LF_OK || c->stop != READ_OK) {
        return NULL;
    }
    if (*c->text == '\0') {
        close_section(c);
        return NULL;
    }
    const char *nl = strchr(c->text, '\n');
    size_t n = nl ? (size_t)(nl - c->text) + 1 : strlen(c->text);
    if (n > (size_t)num - 1) {
        n = (size_t)num - 1;
    }
    memcpy(str, c->text, n);
    str[n] = '\0';
    c->text += n;
    return check_line(c, str, num);
}

static lf_status run_parse(ini_ctx *c, ini_reader reader)
{
    c->status = LF_OK;
    int rc = ini_parse_stream(reader, c, cfg_ini_handler, c);
    free(c->seen);
    c->seen = NULL;
    /* inih goes on after a syntax error, and the reader stops last: report
     * whichever error came first */
    if (c->status != LF_OK && !(rc > 0 && rc < c->err_line)) {
        return c->status;
    }
    if (rc > 0) {
        return lf_error_set(c->err, LF_EINVAL,
                            "%s:%d: syntax error (expected '[section]', 'key = value' or a "
                            "comment starting with ';' or '#')",
                            c->name, rc);
    }
    switch (c->stop) {
    case READ_TOO_LONG:
        return lf_error_set(c->err, LF_EINVAL, "%s:%d: line too long (at most %d characters)",
                            c->name, c->line, 199);
    case READ_NUL:
        return lf_error_set(c->err, LF_EINVAL,
                            "%s:%d: contains a NUL byte: not a text file (a configuration file "
                            "is INI text)",
                            c->name, c->line);
    case READ_TOO_BIG:
        return lf_error_set(c->err, LF_EINVAL,
                            "%s:%d: more than %ld bytes: too large for a configuration file "
                            "(at most 1 MiB)",
                            c->name, c->line, LF_CONFIG_MAX_FILE_BYTES);
    case READ_ERROR:
        return lf_error_set(c->err, LF_EIO, "%s:%d: read error: %s", c->name, c->line,
                            strerror(c->read_errno));
    case READ_CR:
        return lf_error_set(c->err, LF_EINVAL,
                            "%s:%d: carriage return (CR) without a line feed: lines must end "
                            "in LF or CR LF (a file with CR-only line endings, as saved by old "
                            "Mac editors, is not read; convert it, e.g. tr '\\r' '\\n')",
                            c->name, c->line);
    case READ_HEADER_TAIL:
        return lf_error_set(c->err, LF_EINVAL,
                            "%s:%d: text after the ']' of a section header (a line holds one "
                            "[section], then nothing or a comment starting with ';' or '#')",
                            c->name, c->line);
    case READ_EMPTY_UNKNOWN:
        return lf_error_set(c->err, LF_ENOTFOUND,
                            "%s:%d: unknown section [%s] (see `leapflap config dump` for the "
                            "sections and keys)",
                            c->name, c->stop_line, c->section);
    default: break;
    }
    if (rc < 0) {
        return lf_error_set(c->err, LF_EIO, "%s: could not be parsed (inih error %d)", c->name, rc);
    }
    return LF_OK;
}

lf_status lf_config_load_file(lf_config *cfg, const char *path, lf_error *err)
{
    FILE *fp = fopen(path, "r");
    if (!fp) {
        return lf_error_set(err, LF_EIO, "%s: cannot open configuration file: %s", path,
                            strerror(errno));
    }
    struct stat st;
    if (fstat(fileno(fp), &st) != 0) {
        int e = errno;
        fclose(fp);
        return lf_error_set(err, LF_EIO, "%s: cannot read configuration file: %s", path,
                            strerror(e));
    }
    if (S_ISDIR(st.st_mode)) {
        fclose(fp);
        return lf_error_set(err, LF_EIO,
                            "%s: is a directory, not a configuration file (expected an INI file)",
                            path);
    }
    if (S_ISREG(st.st_mode) && st.st_size > LF_CONFIG_MAX_FILE_BYTES) {
        fclose(fp);
        return lf_error_set(err, LF_EINVAL,
                            "%s: %lld bytes: too large for a configuration file (at most %ld "
                            "bytes, 1 MiB)",
                            path, (long long)st.st_size, LF_CONFIG_MAX_FILE_BYTES);
    }
    ini_ctx c = {.cfg = cfg, .name = path, .err = err, .fp = fp};
    lf_status s = run_parse(&c, file_reader);
    fclose(fp);
    return s;
}

lf_status lf_config_load_string(lf_config *cfg, const char *text, const char *name, lf_error *err)
{
    ini_ctx c = {.cfg = cfg, .name = name ? name : "<string>", .err = err, .text = text};
    return run_parse(&c, string_reader);
}

lf_status lf_config_set(lf_config *cfg, const char *assignment, lf_error *err)
{
    const char *eq = strchr(assignment, '=');
    const char *dot = strchr(assignment, '.');
    if (!eq || !dot || dot > eq || dot == assignment || dot + 1 == eq) {
        return lf_error_set(err, LF_EINVAL,
                            "--set '%s': expected section.key=value (e.g. wing.span_m=0.45)",
                            assignment);
    }
    char section[64], key[128];
    size_t ns = (size_t)(dot - assignment), nk = (size_t)(eq - dot - 1);
    if (ns >= sizeof section || nk >= sizeof key) {
        return lf_error_set(err, LF_EINVAL, "--set '%s': section or key too long", assignment);
    }
    memcpy(section, assignment, ns);
    section[ns] = '\0';
    memcpy(key, dot + 1, nk);
    key[nk] = '\0';
    /* tolerate spaces around the key */
    char *k = key;
    while (isspace((unsigned char)*k)) {
        k++;
    }
    size_t kl = strlen(k);
    while (kl && isspace((unsigned char)k[kl - 1])) {
        k[--kl] = '\0';
    }
    return lf_config_apply(cfg, section, k, eq + 1, "--set", err);
}

lf_status lf_config_get(const lf_config *cfg, const char *section, const char *key, double *value,
                        lf_error *err)
{
    void *basev = NULL;
    double scale = 1.0;
    const lf_param *p = lf_config_find(cfg, section, key, &basev, &scale);
    if (!p) {
        return lf_error_set(err, LF_ENOTFOUND, "unknown parameter %s.%s", section, key);
    }
    const char *base = basev;
    switch (p->type) {
    case LF_PT_DOUBLE: *value = *(const double *)(base + p->offset) / scale; return LF_OK;
    case LF_PT_INT:
    case LF_PT_BOOL:
    case LF_PT_ENUM: *value = *(const int *)(base + p->offset); return LF_OK;
    case LF_PT_DLIST: break;
    }
    return lf_error_set(err, LF_EINVAL, "parameter %s.%s is a list, not a number", section, key);
}

/* The number of list elements that may be read: the stored count clamped
 * to [0, cap], so that a count the caller set beyond the array is never
 * trusted. */
static int list_count(const lf_param *p, const char *base)
{
    int count = *(const int *)(base + p->count_offset);
    if (count < 0) {
        return 0;
    }
    return count > p->cap ? p->cap : count;
}

void lf_param_format(const lf_param *p, const void *basev, char *buf, size_t n)
{
    const char *base = basev;
    if (!buf || n == 0) {
        return; /* nowhere to write, not even the terminating NUL */
    }
    switch (p->type) {
    case LF_PT_DOUBLE: format_double(*(const double *)(base + p->offset), buf, n); return;
    case LF_PT_INT: snprintf(buf, n, "%d", *(const int *)(base + p->offset)); return;
    case LF_PT_BOOL:
        snprintf(buf, n, "%s", *(const int *)(base + p->offset) ? "on" : "off");
        return;
    case LF_PT_ENUM: {
        int i = *(const int *)(base + p->offset);
        int nchoices = 0;
        while (p->choices && p->choices[nchoices]) {
            nchoices++;
        }
        snprintf(buf, n, "%s", (i >= 0 && i < nchoices) ? p->choices[i] : "?");
        return;
    }
    case LF_PT_DLIST: {
        const double *arr = (const double *)(base + p->offset);
        int count = list_count(p, base);
        size_t used = 0;
        buf[0] = '\0';
        for (int i = 0; i < count && used + 1 < n; i++) {
            char num[40];
            format_double(arr[i], num, sizeof num);
            int w = snprintf(buf + used, n - used, "%s%s", i ? ", " : "", num);
            if (w < 0) {
                break;
            }
            used += (size_t)w;
        }
        return;
    }
    }
    buf[0] = '\0';
}

/* A comment of any length as lines of at most ~90 characters, broken at
 * spaces, so that the dump always reads back (inih's lines are limited). */
static void write_comment(FILE *out, const char *text)
{
    size_t n = strlen(text);
    const size_t width = 88;
    while (n > 0) {
        size_t take = n;
        if (take > width) {
            take = width;
            while (take > 20 && text[take] != ' ') {
                take--;
            }
            if (text[take] != ' ') {
                take = width;
            }
        }
        fprintf(out, "; %.*s\n", (int)take, text);
        text += take;
        n -= take;
        while (*text == ' ') {
            text++;
            n--;
        }
    }
}

/* A list value, four numbers a line: continuation lines are indented and
 * every line but the last ends in a comma. */
static void write_list(FILE *out, const lf_param *p, const void *basev)
{
    const char *base = basev;
    const double *arr = (const double *)(base + p->offset);
    int count = list_count(p, base);
    fprintf(out, "%s =", p->key);
    for (int i = 0; i < count; i++) {
        char num[40];
        format_double(arr[i], num, sizeof num);
        if (i > 0 && i % 4 == 0) {
            fprintf(out, "\n   ");
        }
        fprintf(out, " %s%s", num, i + 1 < count ? "," : "");
    }
    fputc('\n', out);
}

lf_status lf_config_dump(const lf_config *cfg, FILE *out)
{
    /* distinct sections in order of first appearance */
    const char *sections[256];
    int nsec = 0;
    for (int t = 0; t < cfg->nbind; t++) {
        const lf_param_table *tab = cfg->table[t];
        for (size_t i = 0; i < tab->nrows; i++) {
            int seen = 0;
            for (int s = 0; s < nsec; s++) {
                seen |= strcmp(sections[s], tab->rows[i].section) == 0;
            }
            if (!seen && nsec < 256) {
                sections[nsec++] = tab->rows[i].section;
            }
        }
    }
    int bad_count = 0; /* a list count outside [0, cap]: written clamped, reported */
    fprintf(out,
            "; leapflap %s effective configuration (SI units; unit and allowed range after "
            "each key)\n",
            lf_version());
    for (int s = 0; s < nsec; s++) {
        fprintf(out, "\n[%s]\n", sections[s]);
        for (int t = 0; t < cfg->nbind; t++) {
            const lf_param_table *tab = cfg->table[t];
            for (size_t i = 0; i < tab->nrows; i++) {
                const lf_param *p = &tab->rows[i];
                if (strcmp(p->section, sections[s]) != 0) {
                    continue;
                }
                char val[1024], extra[300];
                lf_param_format(p, cfg->base[t], val, sizeof val);
                write_comment(out, p->doc);
                if (p->type == LF_PT_ENUM) {
                    char list[280];
                    choices_text(p, list, sizeof list);
                    snprintf(extra, sizeof extra, "one of: %s", list);
                    write_comment(out, extra);
                    fprintf(out, "%s = %s\n", p->key, val);
                } else if (p->type == LF_PT_BOOL) {
                    fprintf(out, "%s = %s ; on/off\n", p->key, val);
                } else if (p->type == LF_PT_DLIST) {
                    int stored = *(const int *)((const char *)cfg->base[t] + p->count_offset);
                    bad_count |= stored != list_count(p, cfg->base[t]);
                    range_text(p, 1.0, extra, sizeof extra);
                    fprintf(out, "; [%s] each in %s\n", p->unit, extra);
                    write_list(out, p, cfg->base[t]);
                } else {
                    range_text(p, 1.0, extra, sizeof extra);
                    fprintf(out, "%s = %s ; [%s] %s\n", p->key, val, p->unit, extra);
                }
            }
        }
    }
    if (ferror(out)) {
        return LF_EIO;
    }
    return bad_count ? LF_EINVAL : LF_OK;
}

/* ---- range checks of structs filled in code (config_internal.h) ---------- */

static int finite_in_range(const lf_param *p, double v)
{
    return isfinite(v) && in_range(p, v);
}

static lf_status range_error(const lf_param *p, const char *what, double v, lf_error *err)
{
    char val[40], range[128];
    format_double(v, val, sizeof val);
    allowed_text(p, NULL, range, sizeof range);
    if (what) {
        return lf_error_set(err, LF_EINVAL, "%s = %s: out of range (allowed: %s)", what, val,
                            range);
    }
    return lf_error_set(err, LF_EINVAL, "[%s] %s = %s: out of range (allowed: %s)", p->section,
                        p->key, val, range);
}

static lf_status check_struct_row(const lf_param *p, const char *b, lf_error *err)
{
    switch (p->type) {
    case LF_PT_DOUBLE: {
        double v;
        memcpy(&v, b + p->offset, sizeof v);
        return finite_in_range(p, v) ? LF_OK : range_error(p, NULL, v, err);
    }
    case LF_PT_INT: {
        int v;
        memcpy(&v, b + p->offset, sizeof v);
        if (finite_in_range(p, v)) {
            return LF_OK;
        }
        char range[128];
        allowed_text(p, NULL, range, sizeof range);
        return lf_error_set(err, LF_EINVAL, "[%s] %s = %d: out of range (allowed: %s)", p->section,
                            p->key, v, range);
    }
    case LF_PT_BOOL: {
        int v;
        memcpy(&v, b + p->offset, sizeof v);
        if (v == 0 || v == 1) {
            return LF_OK;
        }
        return lf_error_set(err, LF_EINVAL,
                            "[%s] %s = %d: not a boolean (allowed: 0 (off) or 1 (on))", p->section,
                            p->key, v);
    }
    case LF_PT_ENUM: {
        int v, n = 0;
        memcpy(&v, b + p->offset, sizeof v);
        while (p->choices && p->choices[n]) {
            n++;
        }
        if (v >= 0 && v < n) {
            return LF_OK;
        }
        char ch[256];
        size_t used = 0;
        ch[0] = '\0';
        for (int i = 0; i < n; i++) {
            int w =
                snprintf(ch + used, sizeof ch - used, "%s%s (%d)", i ? ", " : "", p->choices[i], i);
            if (w < 0 || (size_t)w >= sizeof ch - used) {
                break;
            }
            used += (size_t)w;
        }
        return lf_error_set(err, LF_EINVAL, "[%s] %s = %d: unknown choice (allowed: %s)",
                            p->section, p->key, v, ch);
    }
    case LF_PT_DLIST: {
        int cnt;
        memcpy(&cnt, b + p->count_offset, sizeof cnt);
        if (cnt < 0 || cnt > p->cap) {
            return lf_error_set(err, LF_EINVAL, "[%s] %s has %d values (allowed: 0 to %d)",
                                p->section, p->key, cnt, p->cap);
        }
        for (int i = 0; i < cnt; i++) {
            double v;
            memcpy(&v, b + p->offset + (size_t)i * sizeof v, sizeof v);
            if (!finite_in_range(p, v)) {
                char what[128];
                snprintf(what, sizeof what, "[%s] %s[%d]", p->section, p->key, i);
                return range_error(p, what, v, err);
            }
        }
        return LF_OK;
    }
    }
    return lf_error_set(err, LF_EINVAL, "[%s] %s: unknown parameter type %d", p->section, p->key,
                        (int)p->type);
}

lf_status lfi_cfg_check_row(const lf_param *p, const void *base, lf_error *err)
{
    return check_struct_row(p, base, err);
}

lf_status lfi_cfg_check_struct(const lf_param_table *t, const void *base, lf_error *err)
{
    for (size_t i = 0; i < t->nrows; i++) {
        lf_status s = check_struct_row(&t->rows[i], base, err);
        if (s != LF_OK) {
            return s;
        }
    }
    return LF_OK;
}

lf_status lfi_cfg_check_value(const lf_param_table *t, const char *key, double v, const char *what,
                              lf_error *err)
{
    for (size_t i = 0; i < t->nrows; i++) {
        const lf_param *p = &t->rows[i];
        if (strcmp(p->key, key) == 0) {
            return finite_in_range(p, v) ? LF_OK : range_error(p, what, v, err);
        }
    }
    return lf_error_set(err, LF_EINVAL, "[%s] has no key %s", t->name, key);
}
