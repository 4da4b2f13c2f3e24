#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""DeLaurier's Modified Strip Theory in plain NumPy, written the way a
researcher would: one function per instant, vectorised over the strips of one
wing, a Python loop over time. It implements the same equations as
src/aero/strip_block.c (docs/aero.md): DeLaurier's model (dynamic_stall = off) and the
extension with a quasi-static separation curve (dynamic_stall = on,
tau1 = tau2 = 0), for a rigid, sinusoidally flapping wing in level flight.

It is the reference of bench/bench_aero.c, which calls it as
    python3 aero_numpy.py PARAMS.json OUT.csv
and compares the lift, thrust and power histories (to 1e-9 relative) and the
speed. PARAMS.json holds the flight condition, planform inputs and constants;
the planform (area-preserving elliptical strip chords) is computed here
independently of the C code.
"""
import json
import sys
import time

import numpy as np


def elliptical_strips(span, area, n):
    s = span / 2
    cr = 4 * area / (np.pi * span)
    dy = s / n
    eta = np.linspace(0.0, 1.0, n + 1)
    cum = 0.5 * (eta * np.sqrt(np.clip(1 - eta**2, 0, None)) + np.arcsin(eta))
    c = cr * s * np.diff(cum) / dy
    y = (np.arange(n) + 0.5) * dy
    return y, c, dy


def smoothstep(z):
    z = np.clip(z, 0.0, 1.0)
    return z * z * (3 - 2 * z)


def wing_loads(p, y, c, dy, t, ext):
    """Lift, thrust and input power of both wings at time t."""
    U, rho, nu = p["U"], p["rho"], p["nu"]
    om = 2 * np.pi * p["f"]
    ar = p["span"] ** 2 / (2 * np.sum(c) * dy)
    c1 = p["c1_num"] * ar / (p["c1_den"] + ar)
    c2 = p["c2_const"] + p["c2_coef"] / ar
    a0 = p["alpha0"]
    G = p["amplitude"]
    beta = p["beta0"] + G * np.cos(om * t)
    bd = -G * om * np.sin(om * t)
    bdd = -G * om**2 * np.cos(om * t)
    tha = p["theta_a"]
    thb = tha + p["mean_pitch"]
    th = thb * np.ones_like(y)  # rigid wing: theta = theta_bar, no pitch rate
    thd = np.zeros_like(y)
    thdd = np.zeros_like(y)
    hd = -y * bd
    hdd = -y * bdd
    cd, sd = np.cos(th - tha), np.sin(th - tha)

    if not ext:
        alpha = (hd * cd + 0.75 * c * thd + U * (th - thb)) / U
        alphad = (hdd * cd - hd * thd * sd + 0.75 * c * thdd + U * thd) / U
        k = c * om / (2 * U)
        F = 1 - c1 * k**2 / (k**2 + c2**2)
        Gk = -c1 * c2 / (k**2 + c2**2)
        w0 = 2 * (a0 + thb) / (2 + ar)
        ap = ar / (2 + ar) * (F * alpha + c / (2 * U) * Gk * alphad) - w0
        Vx = U * np.cos(th) - hd * sd
        V = np.sqrt(Vx**2 + (U * (ap + thb) - 0.5 * c * thd) ** 2)
        Vn = hd * cd + 0.5 * c * thd + U * np.sin(th)
        Vhat = np.sqrt(Vx**2 + Vn**2)
        q = 0.5 * rho * U * V * c * dy
        dNc = 2 * np.pi * (ap + a0 + thb) * q
        dNa = rho * np.pi * c**2 / 4 * (U * alphad - 0.25 * c * thdd) * dy
        dTs = p["eta_s"] * 2 * np.pi * (ap + thb - 0.25 * c * thd / U) ** 2 * q
        dDc = -2 * np.pi * a0 * (ap + thb) * q
        Re = np.maximum(U * c / nu, p["re_min"])
        dDf = p["cdf_coef"] / np.log10(Re) ** p["cdf_exp"] * 0.5 * rho * Vx**2 * c * dy
        ale = ap + thb - 0.75 * c * thd / U
        X = ((ale >= p["stall_min"]) & (ale <= p["stall_max"])).astype(float)
        dNs = p["cd_cf"] * 0.5 * rho * Vhat * Vn * c * dy
    else:
        ct, st = np.cos(th), np.sin(th)
        Vt = U * ct - hd * sd
        Vn3 = U * st + hd * cd + 0.75 * c * thd
        Vtd = -U * st * thd - hdd * sd - hd * cd * thd
        Vn3d = U * ct * thd + hdd * cd - hd * sd * thd + 0.75 * c * thdd
        V3 = np.hypot(Vt, Vn3)
        ag = np.arctan2(Vn3, Vt)
        agd = np.where(V3 > 0, (Vt * Vn3d - Vn3 * Vtd) / np.maximum(V3, 1e-300) ** 2, 0.0)
        adyn = np.angle(np.exp(1j * (ag - thb)))
        den = (c * om) ** 2 + (2 * c2 * U) ** 2
        F = 1 - c1 * (c * om) ** 2 / den
        KG = -2 * c1 * c2 * c * U / den
        ae = ar / (2 + ar) * (F * adyn + KG * agd + thb + a0)
        a3 = ae - a0
        T3, W3 = V3 * np.cos(a3), V3 * np.sin(a3)
        V = np.hypot(T3, W3 - 0.5 * c * thd)
        q = 0.5 * rho * V3 * V * c * dy
        dNc = 2 * np.pi * np.sin(ae) * q
        v2d = U * ct * thd + hdd * cd - hd * sd * thd + 0.5 * c * thdd
        dNa = rho * np.pi * c**2 / 4 * v2d * dy
        dTs = p["eta_s"] * 2 * np.pi * np.sin(np.arctan2(W3 - 0.25 * c * thd, T3)) ** 2 * q
        dDc = -2 * np.pi * a0 * np.sin(a3) * q
        Re = np.maximum(V3 * c / nu, p["re_min"])
        dDf = p["cdf_coef"] / np.log10(Re) ** p["cdf_exp"] * 0.5 * rho * Vt * np.abs(Vt) * c * dy
        ale = np.arctan2(W3 - 0.75 * c * thd, T3)
        w = p["stall_width"]
        X = (1 - smoothstep((ale - p["stall_max"]) / w)) * (1 - smoothstep((p["stall_min"] - ale) / w))
        Vn = U * st + hd * cd + 0.5 * c * thd
        Vhat = np.hypot(Vt, Vn)
        cd90 = p["cd_cf"] - p["cd90_drop"] * (1 - np.exp(-p["cd90_scale"] / ar))
        sn = np.abs(Vn) / Vhat
        dNs = cd90 * 0.5 * rho * Vhat * Vn / (p["deep_a"] + p["deep_b"] * sn) * c * dy

    # blend attached / separated flow, lift, thrust, power (spec 1.10-1.12)
    dNa_s = p["sep_am"] * dNa
    dMac = p["cmac"] * q * c
    dMa = -(rho * np.pi * c**3 * thd * U / 16 + rho * np.pi * c**4 * thdd / 128) * dy
    dFa = dTs - dDc - dDf
    Pa = dFa * hd * sd + (dNc + dNa) * (hd * cd + 0.25 * c * thd) + dNa * 0.25 * c * thd - (dMac + dMa) * thd
    Ps = (dNs + dNa_s) * (hd * cd + 0.5 * c * thd)
    dN = X * (dNc + dNa) + (1 - X) * (dNs + dNa_s)
    dFx = X * dFa
    P = 2 * np.sum(X * Pa + (1 - X) * Ps)
    if not ext:
        L = 2 * np.sum(np.cos(beta) * (dN * np.cos(th) + dFx * np.sin(th)))
        T = 2 * np.sum(dFx * np.cos(th) - dN * np.sin(th))
    else:  # force vector of the strip in the flapping-axis frame, projected on the wind
        phi = th - tha
        fx = -dN * np.sin(phi) + dFx * np.cos(phi)
        fz = -np.cos(beta) * (dN * np.cos(phi) + dFx * np.sin(phi))
        T = 2 * np.sum(fx * np.cos(tha) + fz * np.sin(tha))
        L = 2 * np.sum(fx * np.sin(tha) - fz * np.cos(tha))
    return L, T, P


def main():
    p = json.load(open(sys.argv[1]))
    y, c, dy = elliptical_strips(p["span"], p["area"], p["strips"])
    ts = np.arange(p["samples"]) / (p["samples"] * p["f"])
    out = {}
    rate = {}
    for ext in (0, 1):
        res = np.zeros((len(ts), 3))
        best = float("inf")
        for _ in range(p["py_repeat"]):
            t0 = time.perf_counter()
            for j, t in enumerate(ts):
                res[j] = wing_loads(p, y, c, dy, t, ext)
            best = min(best, time.perf_counter() - t0)
        out[ext] = res
        rate[ext] = len(ts) * p["strips"] / best
    with open(sys.argv[2], "w") as f:
        f.write("# strip_evals_per_s %.6g %.6g\n" % (rate[0], rate[1]))
        f.write("t_s,L_off,T_off,P_off,L_on,T_on,P_on\n")
        for j, t in enumerate(ts):
            f.write("%.17g,%s,%s\n" % (t, ",".join("%.17g" % v for v in out[0][j]),
                                       ",".join("%.17g" % v for v in out[1][j])))


if __name__ == "__main__":
    main()
