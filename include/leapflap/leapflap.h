/* SPDX-License-Identifier: MIT */
/** @file leapflap.h  @brief Umbrella header: includes every public header of libleapflap
 *  (ctest -R symbol_policy checks that none is missing). */
#ifndef LEAPFLAP_LEAPFLAP_H
#define LEAPFLAP_LEAPFLAP_H
#include "leapflap/aero.h"
#include "leapflap/common.h"
#include "leapflap/config.h"
#include "leapflap/embed.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "leapflap/linkage.h"
#include "leapflap/model.h"
#include "leapflap/optim.h"
#include "leapflap/repro.h"
#include "leapflap/sweep.h"
#include "leapflap/validate.h"
#include "leapflap/version.h"
#endif
