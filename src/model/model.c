/* SPDX-License-Identifier: MIT */
#include "leapflap/model.h"

#include <string.h>

#include "model/model_internal.h"

/* Every stage member of lf_model and its table, bound in this order. A stage adds one row:
 *   SECTION(xxx, lf_xxx_table), */
#define SECTION(member_, table_)                                                                   \
    {                                                                                              \
#member_, &(table_), offsetof(lf_model, member_), sizeof(((lf_model *)0)->member_)         \
    }
static const lfi_model_section k_sections[] = {
    SECTION(air, lf_air_table),         SECTION(wing, lf_wing_table),
    SECTION(mst, lf_mst_table),         SECTION(aerocase, lf_aero_case_table),
    SECTION(size, lf_size_table),       SECTION(leg, lf_leg_table),
    SECTION(body, lf_body_table),       SECTION(spring, lf_spring_table),
    SECTION(leap, lf_leap_table),       SECTION(flight, lf_flight_table),
    SECTION(tail, lf_tail_table),       SECTION(drive, lf_drive_table),
    SECTION(trim, lf_trim_table),       SECTION(run, lf_run_table),
    SECTION(control, lf_control_table),
};
#undef SECTION

const lfi_model_section *lfi_model_sections(size_t *n)
{
    *n = sizeof k_sections / sizeof k_sections[0];
    return k_sections;
}

/* Bind every section's table to its member of @p m. */
static lf_status bind_all(lf_model *m, lf_config *cfg, lf_error *err)
{
    lf_config_init(cfg);
    for (size_t i = 0; i < sizeof k_sections / sizeof k_sections[0]; i++) {
        lf_status s =
            lf_config_bind_only(cfg, k_sections[i].table, (char *)m + k_sections[i].offset, err);
        if (s != LF_OK) {
            return s;
        }
    }
    return LF_OK;
}

lf_status lf_model_bind(lf_model *m, lf_config *cfg, lf_error *err)
{
    return bind_all(m, cfg, err);
}

lf_status lf_model_init(lf_model *m, lf_config *cfg, lf_error *err)
{
    memset(m, 0, sizeof *m);
    lf_status s = bind_all(m, cfg, err);
    if (s == LF_OK) {
        for (int i = 0; i < cfg->nbind; i++) {
            lf_param_defaults(cfg->table[i], cfg->base[i]);
        }
    }
    return s;
}
