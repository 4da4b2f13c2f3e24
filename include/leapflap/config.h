/* SPDX-License-Identifier: MIT */
/**
 * @file config.h
 * @brief Parameter tables: one description per parameter drives defaults,
 *        validation, INI keys, `--set` overrides and the configuration dump.
 *
 * Each stage describes the fields of its definition struct in a table of
 * ::lf_param rows (section, SI key, type, unit, default, range, doc, offset
 * into the struct). A ::lf_config binds several tables to struct instances;
 * INI files and `section.key=value` assignments are then applied to it.
 *
 * Keys are stored in SI units ("span_m", "amplitude_rad"). Where people think
 * in other units the parser also accepts converted spellings, converted once
 * at the boundary: `_deg` for `_rad`, `_mm` for `_m`, `_deg_per_m` for
 * `_rad_per_m`, `_deg_s` for `_rad_s`, `_g` for `_kg`.
 *
 * Ownership and thread safety: an lf_config owns nothing (it points at the
 * caller's structs and the static tables; nothing to free); lf_config_find returns
 * a pointer into a static table. Functions that change a configuration or its bound
 * structs (bind, load, set, apply, lf_param_defaults) need that configuration to
 * themselves; the readers (find, get, dump, dump_buf, lf_param_format,
 * lf_parse_decimal) are thread-safe on a configuration no thread is changing.
 * Only lf_config_dump_buf allocates: its text is the caller's (lf_free).
 */
#ifndef LEAPFLAP_CONFIG_H
#define LEAPFLAP_CONFIG_H

#include <stdio.h>

#include "leapflap/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Type of a parameter's field in its struct. */
typedef enum lf_ptype {
    LF_PT_DOUBLE, /**< double */
    LF_PT_INT,    /**< int */
    LF_PT_BOOL,   /**< int holding 0/1; accepts on/off, true/false, yes/no, 1/0 */
    LF_PT_ENUM,   /**< int holding an index into lf_param::choices */
    LF_PT_DLIST   /**< double[cap] at offset, its count (int) at count_offset */
} lf_ptype;

/** Flags of a parameter row. */
enum {
    LF_PF_MIN_EXCL = 1u << 0, /**< value must be strictly greater than min */
    LF_PF_MAX_EXCL = 1u << 1  /**< value must be strictly less than max */
};

/** One parameter: everything the configuration system knows about it. */
typedef struct lf_param {
    const char *section;        /**< INI section, e.g. "wing" */
    const char *key;            /**< key in SI units, e.g. "span_m" */
    lf_ptype type;              /**< field type */
    const char *unit;           /**< SI unit text ("m", "rad", "1", "N*m/rad") */
    double def;                 /**< default (enum: index; dlist: unused) */
    double min;                 /**< smallest allowed value (per element for dlist) */
    double max;                 /**< largest allowed value */
    size_t offset;              /**< offsetof(struct, field) */
    size_t count_offset;        /**< dlist only: offsetof of the int count */
    int cap;                    /**< dlist only: capacity of the array */
    const char *const *choices; /**< enum only: NULL-terminated names */
    unsigned flags;             /**< LF_PF_* */
    const char *doc;            /**< one-line description, with source where relevant */
} lf_param;

/** A named table of parameters describing one struct type. */
typedef struct lf_param_table {
    const char *name;     /**< e.g. "wing" */
    const lf_param *rows; /**< the rows */
    size_t nrows;         /**< number of rows */
} lf_param_table;

/** Maximum number of tables bound in one configuration. */
#define LF_CONFIG_MAX_BINDINGS 24

/** A set of tables bound to struct instances. */
typedef struct lf_config {
    int nbind;
    const lf_param_table *table[LF_CONFIG_MAX_BINDINGS];
    void *base[LF_CONFIG_MAX_BINDINGS];
} lf_config;

/** Start an empty configuration. */
LF_API void lf_config_init(lf_config *cfg);

/** Bind @p table to the struct at @p base and write the table's defaults into it. */
LF_API lf_status lf_config_bind(lf_config *cfg, const lf_param_table *table, void *base,
                                lf_error *err);

/** Bind @p table to the struct at @p base, leaving its values as they are. */
LF_API lf_status lf_config_bind_only(lf_config *cfg, const lf_param_table *table, void *base,
                                     lf_error *err);

/** Write the defaults of @p table into the struct at @p base (no binding needed). */
LF_API void lf_param_defaults(const lf_param_table *table, void *base);

/**
 * Load an INI file. Unknown sections or keys, malformed values (numbers are
 * decimal only), NaN or inf, out-of-range values (including numbers too large
 * or too small to represent) and a parameter set twice in the file (under any
 * unit spelling) are errors naming "file:line", the key, the value and the
 * allowed range. Inline comments start with ';' or '#' after white space. A
 * directory, a file with a NUL byte, or more than 1 MiB (a stream is read up
 * to that, then refused) is an error too. Nothing is applied partially on
 * error only in the sense that the struct may hold the values read before the
 * bad line: callers treat any error as fatal for the run. Loading several
 * files one after the other overrides earlier values with later ones.
 */
LF_API lf_status lf_config_load_file(lf_config *cfg, const char *path, lf_error *err);

/** Load INI text held in memory; @p name is used in messages in place of a file name. */
LF_API lf_status lf_config_load_string(lf_config *cfg, const char *text, const char *name,
                                       lf_error *err);

/** Apply one assignment "section.key=value" (the CLI's --set). */
LF_API lf_status lf_config_set(lf_config *cfg, const char *assignment, lf_error *err);

/**
 * Read @p s as a configuration value reads a number: a finite decimal filling all of
 * it (white space around allowed; hexadecimal, nan and inf refused). LF_OK and *out, or
 * LF_EINVAL and *why, a static phrase such as "not a number" or "out of range: too large
 * to represent". For options that stand beside keys.
 */
LF_API lf_status lf_parse_decimal(const char *s, double *out, const char **why);

/**
 * Apply one value to section/key. @p where prefixes messages (e.g. "paper.ini:12"
 * or "--set"). Accepts the converted unit spellings listed in the file comment.
 */
LF_API lf_status lf_config_apply(lf_config *cfg, const char *section, const char *key,
                                 const char *value, const char *where, lf_error *err);

/** Look up a parameter row by section and key (SI or converted spelling). */
LF_API const lf_param *lf_config_find(const lf_config *cfg, const char *section, const char *key,
                                      void **base, double *scale);

/** Read a numeric parameter's current value (enum/bool/int as double). */
LF_API lf_status lf_config_get(const lf_config *cfg, const char *section, const char *key,
                               double *value, lf_error *err);

/**
 * Print the effective configuration as INI, SI units, unit and range beside each key.
 * A list whose stored count lies outside [0, cap] is written clamped to that range and
 * the call returns LF_EINVAL (LF_EIO if writing failed); otherwise LF_OK.
 */
LF_API lf_status lf_config_dump(const lf_config *cfg, FILE *out);

/** ::lf_config_dump into memory: the same bytes, NUL-terminated, in *text (the caller's,
 *  freed with ::lf_free; NULL on error) and their count in *len (@p len may be NULL).
 *  The statuses of ::lf_config_dump, or LF_ENOMEM; @p err says which. Thread-safe on
 *  distinct or unmodified configurations. */
LF_API lf_status lf_config_dump_buf(const lf_config *cfg, char **text, size_t *len, lf_error *err);

/**
 * Format the value of one row into @p buf (as it would appear in INI), truncated to
 * @p n - 1 characters and NUL-terminated. With @p buf NULL or @p n 0 nothing is written.
 * A list's count is clamped to [0, cap].
 */
LF_API void lf_param_format(const lf_param *p, const void *base, char *buf, size_t n);

/* Helpers for writing tables. LF_R_<T>: a row whose key is the field's name, taken from
 * it (#field), so that the two cannot drift apart; the usual form. LF_P_<T>: the same
 * with an explicit key, for a field whose name is not its key (od_m[LF_GROUND] under
 * "ground_od_m"). An LF_P_ row whose key is its field's name becomes an LF_R_ row by
 * deleting the key argument: LF_P_INT("wing", "strips", 12, ...) -> LF_R_INT("wing",
 * 12, ...). */
#define LF_R_DOUBLE(sec, unit, def, lo, hi, type_, field, doc)                                     \
    LF_P_DOUBLE(sec, #field, unit, def, lo, hi, type_, field, doc)
#define LF_R_DOUBLE_F(sec, unit, def, lo, hi, type_, field, flags, doc)                            \
    LF_P_DOUBLE_F(sec, #field, unit, def, lo, hi, type_, field, flags, doc)
#define LF_R_INT(sec, def, lo, hi, type_, field, doc)                                              \
    LF_P_INT(sec, #field, def, lo, hi, type_, field, doc)
#define LF_R_BOOL(sec, def, type_, field, doc) LF_P_BOOL(sec, #field, def, type_, field, doc)
#define LF_R_ENUM(sec, def, choices_, type_, field, doc)                                           \
    LF_P_ENUM(sec, #field, def, choices_, type_, field, doc)
#define LF_R_DLIST(sec, unit, lo, hi, type_, field, countfield, cap_, doc)                         \
    LF_P_DLIST(sec, #field, unit, lo, hi, type_, field, countfield, cap_, doc)
#define LF_P_DOUBLE(sec, key, unit, def, lo, hi, type_, field, doc)                                \
    {                                                                                              \
        (sec), (key), LF_PT_DOUBLE, (unit), (def), (lo), (hi), offsetof(type_, field), 0, 0, NULL, \
            0u, (doc)                                                                              \
    }
#define LF_P_DOUBLE_F(sec, key, unit, def, lo, hi, type_, field, flags, doc)                       \
    {                                                                                              \
        (sec), (key), LF_PT_DOUBLE, (unit), (def), (lo), (hi), offsetof(type_, field), 0, 0, NULL, \
            (flags), (doc)                                                                         \
    }
#define LF_P_INT(sec, key, def, lo, hi, type_, field, doc)                                         \
    {                                                                                              \
        (sec), (key), LF_PT_INT, "1", (def), (lo), (hi), offsetof(type_, field), 0, 0, NULL, 0u,   \
            (doc)                                                                                  \
    }
#define LF_P_BOOL(sec, key, def, type_, field, doc)                                                \
    {                                                                                              \
        (sec), (key), LF_PT_BOOL, "bool", (def), 0, 1, offsetof(type_, field), 0, 0, NULL, 0u,     \
            (doc)                                                                                  \
    }
#define LF_P_ENUM(sec, key, def, choices_, type_, field, doc)                                      \
    {                                                                                              \
        (sec), (key), LF_PT_ENUM, "choice", (def), 0, 0, offsetof(type_, field), 0, 0, (choices_), \
            0u, (doc)                                                                              \
    }
#define LF_P_DLIST(sec, key, unit, lo, hi, type_, field, countfield, cap_, doc)                    \
    {                                                                                              \
        (sec), (key), LF_PT_DLIST, (unit), 0, (lo), (hi), offsetof(type_, field),                  \
            offsetof(type_, countfield), (cap_), NULL, 0u, (doc)                                   \
    }

#ifdef __cplusplus
}
#endif
#endif
