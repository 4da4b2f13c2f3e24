/* SPDX-License-Identifier: MIT */
/* Range checks of structs filled in code against their parameter tables
 * (flight_params.c): the same ranges the configuration parser applies to
 * INI keys, so a caller of the public API gets the same errors. */
#ifndef LF_FL_PARAMS_H
#define LF_FL_PARAMS_H

#include "leapflap/common.h"
#include "leapflap/config.h"

/* Check every row of @p t against the struct at @p base: doubles finite and
 * in their range, ints in theirs, booleans 0 or 1, enums one of the choices,
 * lists with a count in [0, cap] and each value in range. The first failure
 * is LF_EINVAL with a message "[section] key = value: ... (allowed: ...)". */
lf_status fl_check_table(const lf_param_table *t, const void *base, lf_error *err);

/* Check the double @p v against the range of row @p key of @p t; @p what
 * names the value in the message (NULL: "[section] key"). */
lf_status fl_check_value(const lf_param_table *t, const char *key, double v, const char *what,
                         lf_error *err);

#endif
