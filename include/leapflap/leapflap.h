/* SPDX-License-Identifier: MIT */
/** @file leapflap.h  @brief Umbrella header: includes every public header of libleapflap. */
#ifndef LEAPFLAP_LEAPFLAP_H
#define LEAPFLAP_LEAPFLAP_H
#include "leapflap/common.h"
#include "leapflap/config.h"
#include "leapflap/model.h"
#include "leapflap/repro.h"
#endif
