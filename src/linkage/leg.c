/* SPDX-License-Identifier: MIT */
/* The [leg] parameter table and the link mass model (hollow circular tubes
 * plus point masses). */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "config/config_internal.h"
#include "leapflap/linkage.h"
#include "linkage/linkage_internal.h"

static const char *const branch_names[] = {"open", "crossed", NULL};

#define LEG(unit, def, lo, hi, field, doc)                                                         \
    LF_R_DOUBLE("leg", unit, def, lo, hi, lf_leg_def, field, doc)
#define LEGX(unit, def, lo, hi, field, doc)                                                        \
    LF_R_DOUBLE_F("leg", unit, def, lo, hi, lf_leg_def, field, LF_PF_MIN_EXCL, doc)

/* Defaults: the paper's analytical linkage (35.0/30.08/53.06/48.15 mm);
 * 8 mm x 1 mm carbon-fibre tubes; 1.3 g of pin and bearings per joint. */
static const lf_param leg_rows[] = {
    LEGX("m", 0.035, 0.0, 10.0, ground_m,
         "ground link d, fixed pivot O2 to fixed pivot O4 (paper L1 = 35 mm)"),
    LEGX("m", 0.03008, 0.0, 10.0, crank_m,
         "crank (input) a, O2 to A (paper analytical L2 = 30.08 mm)"),
    LEGX("m", 0.05306, 0.0, 10.0, coupler_m, "coupler b, A to B (paper analytical L3 = 53.06 mm)"),
    LEGX("m", 0.04815, 0.0, 10.0, rocker_m,
         "rocker (output) c, O4 to B (paper analytical L4 = 48.15 mm)"),
    LF_R_ENUM("leg", 0, branch_names, lf_leg_def, branch,
              "assembly branch: open (Norton's minus root) or crossed"),
    LF_P_DOUBLE_F("leg", "ground_od_m", "m", 0.008, 0.0, 0.1, lf_leg_def, od_m[LF_GROUND],
                  LF_PF_MIN_EXCL, "ground link tube outer diameter"),
    LF_P_DOUBLE_F("leg", "crank_od_m", "m", 0.008, 0.0, 0.1, lf_leg_def, od_m[LF_CRANK],
                  LF_PF_MIN_EXCL, "crank tube outer diameter"),
    LF_P_DOUBLE_F("leg", "coupler_od_m", "m", 0.008, 0.0, 0.1, lf_leg_def, od_m[LF_COUPLER],
                  LF_PF_MIN_EXCL, "coupler tube outer diameter"),
    LF_P_DOUBLE_F("leg", "rocker_od_m", "m", 0.008, 0.0, 0.1, lf_leg_def, od_m[LF_ROCKER],
                  LF_PF_MIN_EXCL, "rocker tube outer diameter"),
    LF_P_DOUBLE("leg", "ground_id_m", "m", 0.006, 0.0, 0.1, lf_leg_def, id_m[LF_GROUND],
                "ground link tube inner diameter (< outer; 0 = solid rod)"),
    LF_P_DOUBLE("leg", "crank_id_m", "m", 0.006, 0.0, 0.1, lf_leg_def, id_m[LF_CRANK],
                "crank tube inner diameter (< outer)"),
    LF_P_DOUBLE("leg", "coupler_id_m", "m", 0.006, 0.0, 0.1, lf_leg_def, id_m[LF_COUPLER],
                "coupler tube inner diameter (< outer)"),
    LF_P_DOUBLE("leg", "rocker_id_m", "m", 0.006, 0.0, 0.1, lf_leg_def, id_m[LF_ROCKER],
                "rocker tube inner diameter (< outer)"),
    LEGX("kg/m^3", 1550.0, 0.0, 25000.0, density_kg_m3,
         "tube material density; default cured carbon-fibre/epoxy prepreg laminate (see "
         "docs/linkage.md)"),
    LEG("kg", 0.0013, 0.0, 1.0, joint_mass_kg,
        "point mass at each of the 4 joints (pin, bearings), half carried by each link"),
    LF_P_DOUBLE("leg", "ground_point_mass_kg", "kg", 0.0, 0.0, 10.0, lf_leg_def,
                point_mass_kg[LF_GROUND], "extra point mass on the ground link"),
    LF_P_DOUBLE("leg", "crank_point_mass_kg", "kg", 0.0, 0.0, 10.0, lf_leg_def,
                point_mass_kg[LF_CRANK], "extra point mass on the crank"),
    LF_P_DOUBLE("leg", "coupler_point_mass_kg", "kg", 0.0, 0.0, 10.0, lf_leg_def,
                point_mass_kg[LF_COUPLER], "extra point mass on the coupler"),
    LF_P_DOUBLE("leg", "rocker_point_mass_kg", "kg", 0.0, 0.0, 10.0, lf_leg_def,
                point_mass_kg[LF_ROCKER], "extra point mass on the rocker"),
    LF_P_DOUBLE("leg", "ground_point_frac", "1", 0.5, 0.0, 1.0, lf_leg_def, point_frac[LF_GROUND],
                "position of the ground link's extra mass along O2->O4 (0 at O2, 1 at O4)"),
    LF_P_DOUBLE("leg", "crank_point_frac", "1", 0.5, 0.0, 1.0, lf_leg_def, point_frac[LF_CRANK],
                "position of the crank's extra mass along O2->A"),
    LF_P_DOUBLE("leg", "coupler_point_frac", "1", 0.5, 0.0, 1.0, lf_leg_def, point_frac[LF_COUPLER],
                "position of the coupler's extra mass along A->B"),
    LF_P_DOUBLE("leg", "rocker_point_frac", "1", 0.5, 0.0, 1.0, lf_leg_def, point_frac[LF_ROCKER],
                "position of the rocker's extra mass along O4->B"),
    LEG("1", LF_GRASHOF_RTOL_DEFAULT, 0.0, 0.01, grashof_rtol,
        "change-point tolerance: s+l = p+q when abs(s+l-(p+q)) <= grashof_rtol * longest link"),
};

const lf_param_table lf_leg_table = {"leg", leg_rows, sizeof leg_rows / sizeof leg_rows[0]};

LFI_CFG_DEFAULT_FN(lf_leg_default, lf_leg_def, lf_leg_table)

void lf_leg_fourbar(const lf_leg_def *def, lf_fourbar *fb)
{
    fb->ground_m = def->ground_m;
    fb->crank_m = def->crank_m;
    fb->coupler_m = def->coupler_m;
    fb->rocker_m = def->rocker_m;
}

lf_status lf_leg_validate(const lf_leg_def *def, lf_error *err)
{
    lf_fourbar fb;
    lf_leg_fourbar(def, &fb);
    lf_status s = lf_fourbar_check(&fb, err);
    if (s != LF_OK) {
        return s;
    }
    /* every other row of the [leg] table (a struct filled in code never passed the INI
     * reader's checks), so that masses and inertias stay finite; the link lengths are
     * scale-free and checked by lf_fourbar_check above */
    for (size_t i = 0; i < lf_leg_table.nrows; i++) {
        const lf_param *p = &leg_rows[i];
        if (p->offset == offsetof(lf_leg_def, ground_m) ||
            p->offset == offsetof(lf_leg_def, crank_m) ||
            p->offset == offsetof(lf_leg_def, coupler_m) ||
            p->offset == offsetof(lf_leg_def, rocker_m)) {
            continue;
        }
        s = lfi_cfg_check_row(p, def, err);
        if (s != LF_OK) {
            return s;
        }
    }
    /* what involves two fields */
    for (int k = LF_GROUND; k <= LF_ROCKER; k++) {
        double od = def->od_m[k], id = def->id_m[k];
        if (!(id < od)) {
            return lf_error_set(err, LF_EINVAL,
                                "[leg] %s_id_m = %g m: inner diameter must be in [0, %s_od_m = %g "
                                "m)",
                                lfi_link_name(k), id, lfi_link_name(k), od);
        }
    }
    return LF_OK;
}

lf_status lf_leg_masses(const lf_leg_def *def, lf_leg_mass *out, lf_error *err)
{
    lf_status s = lf_leg_validate(def, err);
    if (s != LF_OK) {
        return s;
    }
    memset(out, 0, sizeof *out);
    lf_fourbar fb;
    lf_leg_fourbar(def, &fb);
    const double pi = LFI_LINK_PI;
    for (int k = LF_GROUND; k <= LF_ROCKER; k++) {
        double L = lf_fourbar_length(&fb, k);
        double od = def->od_m[k], id = def->id_m[k];
        double mt = def->density_kg_m3 * pi * (od * od - id * id) / 4.0 * L;
        double It = mt * (L * L / 12.0 + (od * od + id * id) / 16.0);
        /* masses along the link axis: tube at L/2, half joints at 0 and L, extra */
        double m[4] = {mt, 0.5 * def->joint_mass_kg, 0.5 * def->joint_mass_kg,
                       def->point_mass_kg[k]};
        double x[4] = {0.5 * L, 0.0, L, def->point_frac[k] * L};
        double I0[4] = {It, 0.0, 0.0, 0.0};
        double M = 0.0, Mx = 0.0;
        for (int i = 0; i < 4; i++) {
            M += m[i];
            Mx += m[i] * x[i];
        }
        double xc = M > 0.0 ? Mx / M : 0.5 * L;
        double I = 0.0;
        for (int i = 0; i < 4; i++) {
            I += I0[i] + m[i] * (x[i] - xc) * (x[i] - xc);
        }
        lf_link_mass *lm = &out->link[k];
        lm->mass_kg = M;
        lm->com_x_m = xc;
        lm->com_y_m = 0.0;
        lm->com_p_m = xc;
        lm->com_delta_rad = 0.0;
        lm->inertia_kg_m2 = I;
        lm->tube_kg = mt;
        out->total_kg += M;
        if (!isfinite(M) || !isfinite(xc) || !isfinite(I)) {
            return lf_error_set(err, LF_EINVAL,
                                "[leg] %s: mass %g kg, inertia %g kg*m^2 not finite (length %g "
                                "m, tube %g/%g m): reduce the dimensions",
                                lfi_link_name(k), M, I, L, od, id);
        }
    }
    return LF_OK;
}
