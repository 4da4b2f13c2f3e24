/* SPDX-License-Identifier: MIT */
/* The sections of lf_model: which parameter table describes which member. One row per
 * stage member, in src/model/model.c; binding, defaults and the table-coverage test
 * (tests/test_config.c) all read this list. */
#ifndef LF_MODEL_INTERNAL_H
#define LF_MODEL_INTERNAL_H

#include <stddef.h>

#include "leapflap/model.h"

typedef struct lfi_model_section {
    const char *member;          /* the member's name in lf_model, e.g. "wing" */
    const lf_param_table *table; /* its parameter table */
    size_t offset;               /* offsetof(lf_model, member) */
    size_t size;                 /* sizeof the member's definition struct */
} lfi_model_section;

/* The section table and, in *n, its number of rows. */
const lfi_model_section *lfi_model_sections(size_t *n);

#endif
