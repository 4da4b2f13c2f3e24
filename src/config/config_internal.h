/* SPDX-License-Identifier: MIT */
/* Range checks of structs filled in code against their parameter tables:
 * the same ranges, and the same "(allowed: ...)" text, as the configuration
 * parser applies to INI keys, so that a caller of the public API who skips
 * the parser gets the errors an INI file would get. Used by every stage's
 * validate function. */
#ifndef LF_CONFIG_INTERNAL_H
#define LF_CONFIG_INTERNAL_H

#include <string.h>

#include "leapflap/common.h"
#include "leapflap/config.h"

/* The one shape of a stage's default function: zero the whole struct (list tails, fields
 * no row describes, padding), then write the table's defaults. E.g.
 *   LFI_CFG_DEFAULT_FN(lf_air_default, lf_air_def, lf_air_table) */
#define LFI_CFG_DEFAULT_FN(fn_, type_, table_)                                                     \
    void fn_(type_ *d)                                                                             \
    {                                                                                              \
        memset(d, 0, sizeof *d);                                                                   \
        lf_param_defaults(&(table_), d);                                                           \
    }

/* Check every row of @p t against the struct at @p base: doubles finite and
 * in their range, ints in theirs, booleans 0 or 1, enums one of the choices,
 * lists with a count in [0, cap] and each value in range. The first failure
 * is LF_EINVAL with a message "[section] key = value: ... (allowed: ...)". */
lf_status lfi_cfg_check_struct(const lf_param_table *t, const void *base, lf_error *err);

/* The same for one row @p p of a table describing the struct at @p base. */
lf_status lfi_cfg_check_row(const lf_param *p, const void *base, lf_error *err);

/* Check the double @p v against the range of row @p key of @p t; @p what
 * names the value in the message (NULL: "[section] key"). */
lf_status lfi_cfg_check_value(const lf_param_table *t, const char *key, double v, const char *what,
                              lf_error *err);

#endif
