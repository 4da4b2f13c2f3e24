/* SPDX-License-Identifier: MIT */
#include "leapflap/model.h"

#include <string.h>

/* Bind every stage table to its member of @p m. Each stage adds one line:
 *   if (s == LF_OK) s = lf_config_bind_only(cfg, &lf_xxx_table, &m->xxx, err); */
static lf_status bind_all(lf_model *m, lf_config *cfg, lf_error *err)
{
    lf_status s = LF_OK;
    lf_config_init(cfg);
    (void)m;
    /* stage bindings */
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_air_table, &m->air, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_wing_table, &m->wing, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_mst_table, &m->mst, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_aero_case_table, &m->aerocase, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_size_table, &m->size, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_leg_table, &m->leg, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_body_table, &m->body, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_spring_table, &m->spring, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_leap_table, &m->leap, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_flight_table, &m->flight, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_tail_table, &m->tail, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_drive_table, &m->drive, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_trim_table, &m->trim, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_run_table, &m->run, err);
    if (s == LF_OK)
        s = lf_config_bind_only(cfg, &lf_control_table, &m->control, err);
    return s;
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
