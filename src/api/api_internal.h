/* SPDX-License-Identifier: MIT */
/* Internals of the embedding API (src/api). */
#ifndef LFI_API_INTERNAL_H
#define LFI_API_INTERNAL_H

#include "leapflap/embed.h"
#include "leapflap/model.h"

/* The model a session holds (read only). */
const lf_model *lfi_api_session_model(const lf_session *s);

#endif
