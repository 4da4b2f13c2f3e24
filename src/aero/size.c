/* SPDX-License-Identifier: MIT */
/* The paper's weight determination (section 5, eq. 11): the weight a wing of
 * area S carries at speed V with lift coefficient C_L, W = 1/2 C_L rho V^2 S,
 * and its inverse, the speed needed for a weight. */
#include <float.h>
#include <math.h>

#include "leapflap/aero.h"

static lf_status check_pos(lf_error *err, const char *name, double v, const char *unit)
{
    if (!(v > 0) || !isfinite(v)) {
        return lf_error_set(err, LF_EINVAL, "%s = %g %s must be > 0 (and finite)", name, v, unit);
    }
    return LF_OK;
}

lf_status lf_size_weight(double lift_coefficient, double density_kg_m3, double speed_m_s,
                         double area_m2, double *weight_N, lf_error *err)
{
    lf_status s;
    if ((s = check_pos(err, "size.lift_coefficient", lift_coefficient, "")) != LF_OK ||
        (s = check_pos(err, "air.density_kg_m3", density_kg_m3, "kg/m^3")) != LF_OK ||
        (s = check_pos(err, "wing area", area_m2, "m^2")) != LF_OK) {
        return s;
    }
    if (!(speed_m_s >= 0) || !isfinite(speed_m_s)) {
        return lf_error_set(err, LF_EINVAL, "flight.speed_m_s = %g m/s must be >= 0", speed_m_s);
    }
    double W = 0.5 * lift_coefficient * density_kg_m3 * speed_m_s * speed_m_s * area_m2;
    if (!isfinite(W)) {
        return lf_error_set(err, LF_EINVAL,
                            "weight for size.lift_coefficient = %g, air.density_kg_m3 = %g kg/m^3, "
                            "flight.speed_m_s = %g m/s, wing area = %g m^2 is beyond the double "
                            "range (1/2 C_L rho V^2 S must be at most %g N)",
                            lift_coefficient, density_kg_m3, speed_m_s, area_m2, DBL_MAX);
    }
    *weight_N = W;
    return LF_OK;
}

lf_status lf_size_speed(double lift_coefficient, double density_kg_m3, double weight_N,
                        double area_m2, double *speed_m_s, lf_error *err)
{
    lf_status s;
    if ((s = check_pos(err, "size.lift_coefficient", lift_coefficient, "")) != LF_OK ||
        (s = check_pos(err, "air.density_kg_m3", density_kg_m3, "kg/m^3")) != LF_OK ||
        (s = check_pos(err, "wing area", area_m2, "m^2")) != LF_OK ||
        (s = check_pos(err, "size.weight_N", weight_N, "N")) != LF_OK) {
        return s;
    }
    double V = sqrt(2 * weight_N / (lift_coefficient * density_kg_m3 * area_m2));
    if (!isfinite(V) || !(V > 0)) {
        return lf_error_set(err, LF_EINVAL,
                            "speed for size.lift_coefficient = %g, air.density_kg_m3 = %g kg/m^3, "
                            "size.weight_N = %g N, wing area = %g m^2 is %g m/s: C_L rho S and "
                            "2 W / (C_L rho S) must be positive finite doubles (in [%g, %g])",
                            lift_coefficient, density_kg_m3, weight_N, area_m2, V, DBL_MIN,
                            DBL_MAX);
    }
    *speed_m_s = V;
    return LF_OK;
}
