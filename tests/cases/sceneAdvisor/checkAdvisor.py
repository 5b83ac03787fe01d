#!/usr/bin/python3
"""Checks of ccdmSceneAdvisor's numbers and verdicts (called by ./run).

usage: checkAdvisor.py WORKDIR   (WORKDIR/<case>/advisor.json, the cases of ./run)

Hand values: doc/formulation.md (sections 4, 5.1), doc/dem.md (sections 1.1,
1.4) and doc/reference-values.md (section "Scene advisor"), each with its
derivation and source there (the reference scene: d = 5 mm, rho_p = 2750,
water, kn = 1.5e6, eta = 1.1, dt = 5e-7).
Tolerance 1 % on every number: the hand values are quoted to 3-4 digits
(e.g. t_c = 24.4 us, Re_t = 2318), so 1 % is their rounding plus margin,
while a wrong formula (reduced mass m instead of m/2: t_c x 1.41; Re built
with the radius: x 0.5; Schiller-Naumann instead of Dallavalle: u_t 0.510)
is off by far more. The calm plug's verdicts (case 9) are checked against
the fidelity ladder's measured responses (doc/fidelity.md, the force-set
table of "Rerun with the cell-spread voidage").
"""
import json
import os
import sys

TOL = 0.01

# (key, hand value, source)
HAND = [
    ("densityRatio", 2.75, "doc/reference-values.md: 2750/1000"),
    ("Ar", 2.146e6, "doc/reference-values.md"),
    ("buoyantWeight", 1.124e-3, "doc/formulation.md 4"),
    ("uTerminal", 0.464, "doc/formulation.md 5.1 (Dallavalle)"),
    ("ReTerminal", 2318, "doc/formulation.md 5.1"),
    ("StTerminal", 708, "doc/reference-values.md: (Re_t/9) rho_p/rho_f"),
    ("addedMassRatio", 0.182, "doc/reference-values.md: Ca rho_f/rho_p"),
    ("tContactPair", 24.4e-6, "doc/dem.md 1.1"),
    ("tContactWall", 34.4e-6, "doc/dem.md 1.1"),
    ("stepsPerContactPair", 48.7, "doc/dem.md 1.4: 5e-7 s = t_c/49"),
    ("stepsPerContactWall", 68.9, "doc/dem.md 1.4: t_c/69"),
    ("restitutionDryPair", 0.862, "doc/dem.md 1.1"),
    ("restitutionDryWall", 0.900, "doc/dem.md 1.1"),
    ("maxStableZetaPair", 15.5, "doc/reference-values.md"),
    ("maxStableZetaWall", 21.9, "doc/reference-values.md"),
    ("dxOverD", 2.0, "doc/reference-values.md: 1 cm cells, 5 mm spheres"),
    ("cellOverParticleVolume", 7.64, "doc/reference-values.md: Vcell/Vp"),
    ("voidageJump", 0.131, "doc/reference-values.md: one particle changes eps by 0.131"),
    ("demStepsPerFluidStep", 500, "deltaT 2.5e-4 / dt 5e-7 (set by ./run)"),
    # insertion case: packed voidage assumed 0.40 -> the Di Felice equilibrium
    ("Umf", 0.0515, "doc/formulation.md 5.1: Di Felice at eps = 0.40"),
    # the equilibrium F_D(U/eps, eps) = Wb at U = 0.4 m/s, solved outside the
    # code (its Richardson-Zaki fit gives 0.944: 0.25 % away)
    ("bedVoidage", 0.942, "doc/reference-values.md: drag = Wb at 0.4 m/s"),
]

failures = []

import math

RHO, MU, RHOP, G = 1000.0, 1e-3, 2750.0, 9.81


def drag(ur, eps, d):
    """Model-B Di Felice drag (doc/fidelity.md), written again here"""
    re = RHO*d*eps*ur/MU
    cd = (0.63 + 4.8/math.sqrt(re))**2
    chi = 3.7 - 0.65*math.exp(-(1.5 - math.log10(re))**2/2)
    return math.pi/8*cd*RHO*d*d*eps**(1 - chi)*ur*ur


def stokes(v, d):
    """impact Stokes number m v/(6 pi mu r^2) of the single particle"""
    return RHOP*math.pi/6*d**3*v/(6*math.pi*MU*(d/2)**2)


def rayleigh_factor(v_mean, d, st_c=10.0):
    """<max(0, 1 - St_c/St(w))> over Rayleigh-distributed impact speeds w
    of mean v_mean, by direct numerical integration (midpoint rule, 20000
    intervals to 12 sigma: error < 1e-6), not the closed form the advisor
    uses"""
    sigma = v_mean/math.sqrt(math.pi/2)
    n, top = 20000, 12*sigma
    h = top/n
    tot = 0.0
    for k in range(n):
        w = (k + 0.5)*h
        pdf = w/sigma**2*math.exp(-w*w/(2*sigma*sigma))
        tot += pdf*max(0.0, 1 - st_c/stokes(w, d))*h
    return tot


def model_impact(q):
    """The advisor's no-state impact model (doc/fidelity.md), written again:
    release across the mean gap under Wb, drag-limited (linear drag beta =
    dF/du_r at the operating state), monolayer gap exponent 1/2"""
    d = q["d"]
    V = math.pi/6*d**3
    wb = (RHOP - RHO)*V*G
    eps, eps0, ur = q["bedVoidage"], q["packedVoidage"], q["slip"]
    h = 1e-4*ur
    beta = (drag(ur + h, eps, d) - drag(ur - h, eps, d))/(2*h)
    a = wb/(RHOP*V + 0.5*RHO*V)
    vinf = wb/beta
    tau = vinf/a
    gap = d*(((1 - eps0)/(1 - eps))**0.5 - 1)
    S = gap/(vinf*tau)
    lo, hi = 0.0, S + 1
    for _ in range(200):
        x = 0.5*(lo + hi)
        if x - 1 + math.exp(-x) < S:
            lo = x
        else:
            hi = x
    return vinf*(1 - math.exp(-lo))


def read_state(path):
    """positions, velocities and radii of a version-1 ccdmDEM state (the
    layout makeState.py writes: src/dem/src/StateIO.cpp)"""
    import struct
    b = open(path, "rb").read()
    n = struct.unpack_from("<q", b, 16)[0]
    off = 16 + 24 + 32
    x = struct.unpack_from("<%dd" % (3*n), b, off)
    v = struct.unpack_from("<%dd" % (3*n), b, off + 24*n)
    r = struct.unpack_from("<%dd" % n, b, off + 6*24*n)
    return ([x[3*i:3*i + 3] for i in range(n)], [v[3*i:3*i + 3] for i in range(n)], r)


def closing_pairs(path, band_fraction=0.1):
    """The impacts a state holds, by brute force over all pairs (not the
    advisor's grid search): the normal closing speeds of the pairs whose gap
    is below band_fraction of the diameter, and the overlapping pairs"""
    x, v, r = read_state(path)
    band = band_fraction*2*min(r)
    speeds, overlapping = [], 0
    for i in range(len(x)):
        for j in range(i + 1, len(x)):
            dx = [x[j][k] - x[i][k] for k in range(3)]
            dist = math.sqrt(sum(c*c for c in dx))
            contact = r[i] + r[j]
            if dist >= contact + band:
                continue
            if dist < contact*(1 - 1e-12):   # beyond round-off
                overlapping += 1
            w = sum((v[i][k] - v[j][k])*dx[k] for k in range(3))/dist
            if w > 0:
                speeds.append(w)
    return speeds, overlapping, band


def impacts_hand(speeds, band, n, e_dry, st_c=10.0):
    """collision-weighted speed and restitution, and the rebound impulse the
    liquid law removes per particle / Wb (doc/fidelity.md, the formulas)"""
    m = RHOP*math.pi/6*d**3
    wb = (RHOP - RHO)*math.pi/6*d**3*G
    f = [max(0.0, 1 - st_c/stokes(w, d)) for w in speeds]
    sw = sum(speeds)
    force = 2.0/n*sum(m/2*e_dry*(1 - fk)*w*w/band for w, fk in zip(speeds, f))
    return (sum(w*w for w in speeds)/sw, sum(w*fk for w, fk in zip(speeds, f))/sw,
            force/wb)


def load(work, name):
    with open(os.path.join(work, name, "advisor.json")) as f:
        return json.load(f)


def verdicts(j):
    return {v["effect"]: v for v in j["forces"] + j["numerics"]}


def expect(cond, what):
    print("  %-4s %s" % ("ok" if cond else "FAIL", what))
    if not cond:
        failures.append(what)


d = 5e-3


def main():
    work = sys.argv[1]

    print("1. liquid CCDM, 0.4 m/s: numbers against hand values (tolerance 1 %)")
    liq = load(work, "liquid")
    q = liq["quantities"]
    for key, hand, src in HAND:
        v = q.get(key)
        ok = v is not None and abs(v - hand) <= TOL*abs(hand)
        expect(ok, "%-26s %-12s hand %-10g (%s)" % (key, "%.5g" % v if v is not None else "missing", hand, src))
    lv = verdicts(liq)
    for eff in ("drag", "buoyancy", "pressureGradient", "addedMass", "MagnusLift",
                "viscousTorque", "liquidRestitution"):
        expect(lv[eff]["listed"] and lv[eff]["level"] != "WARNING",
               "%s listed, no warning (%s)" % (eff, lv[eff]["level"]))
    # buoyancy: rho_f/(rho_p - rho_f) = 1/1.75 of the buoyant weight
    expect(abs(lv["buoyancy"]["relWeight"] - 1/1.75) < 1e-3,
           "buoyancy = rho_f/(rho_p - rho_f) = 0.571 of Wb (%.4f)" % lv["buoyancy"]["relWeight"])
    # added mass at release: Ca rho_f/(rho_p + Ca rho_f) = 0.5/3.25
    expect(abs(lv["addedMass"]["relWeight"] - 0.5/3.25) < 1e-3,
           "added mass at release = 0.154 of Wb (%.4f)" % lv["addedMass"]["relWeight"])
    # the impact model without a particle state, recomputed (0.5 %: the
    # drag stiffness by another central difference, the bisections)
    v_model = model_impact(q)
    expect(abs(q["impactVelocity"] - v_model) < 5e-3*v_model,
           "impact velocity %.5g m/s vs drag-limited release across the gap %.5g m/s"
           % (q["impactVelocity"], v_model))
    f_model = rayleigh_factor(q["impactVelocity"], d)
    expect(abs(q["restitutionFactor"] - f_model) < 1e-4,
           "e_liq/e_dry %.5f vs the Rayleigh average integrated here %.5f"
           % (q["restitutionFactor"], f_model))
    # the spin of a moving bed without a state: impact velocity / d
    expect(abs(q["spin"] - q["impactVelocity"]/d) < 1e-6*q["spin"],
           "spin %.4g rad/s = impact velocity / d" % q["spin"])
    # Magnus and the rotational drag, recomputed here from doc/formulation.md
    # 5.5 (Oesterle & Bui Dinh bounded by 2 Gamma) and 5.6 (Dennis, Singh &
    # Ingham, C_R = 12.9/sqrt(Re_r) + 128.4/Re_r) with the advisor's own slip and
    # spin: an independent implementation, so 0.1 % (round-off of the JSON's
    # 8 digits and the bisections)
    import math
    rho, mu, rhop = 1000.0, 1e-3, 2750.0
    ur, om = q["slip"], q["spin"]
    rep, rer = rho*d*ur/mu, rho*d*d*om/mu
    cl = min(0.45 + (rer/rep - 0.45)*math.exp(-0.05684*rer**0.4*rep**0.3), rer/rep)
    wb = (rhop - rho)*math.pi/6*d**3*9.81
    fm = math.pi/8*rho*d*d*cl*ur*ur
    expect(abs(q["CL"] - cl) < 1e-3*cl, "C_L %.5g vs %.5g (Gamma = %.3g)" % (q["CL"], cl, q["spinParameter"]))
    expect(abs(lv["MagnusLift"]["relWeight"] - fm/wb) < 1e-3*fm/wb,
           "Magnus / Wb %.5g vs (pi/8) rho d^2 C_L u_r^2 / Wb = %.5g" % (lv["MagnusLift"]["relWeight"], fm/wb))
    cr = 12.9/math.sqrt(rer) + 128.4/rer
    torque = 0.5*rho*(d/2)**5*cr*om*om
    tau = 0.1*rhop*math.pi/6*d**3*d*d*om/torque
    expect(abs(q["spinRelaxationTime"] - tau) < 1e-3*tau,
           "spin relaxation %.5g s vs I omega/T = %.5g s" % (q["spinRelaxationTime"], tau))
    # the expanded bed (eps 0.94) is taller than the 1 m column
    expect(lv.get("column", {}).get("level") == "WARNING",
           "column: the expanded bed reaches the outlet (WARNING)")

    print("2. drag only: the warnings expected")
    dr = verdicts(load(work, "dragOnly"))
    # buoyancy 57 %, added mass 15 %, Magnus 71 % (Gamma = 0.5), entrance
    # fluid acceleration 5.9 % of Wb: all above the 5 % threshold
    for eff in ("buoyancy", "addedMass", "MagnusLift", "pressureGradient"):
        expect(dr[eff]["level"] == "WARNING" and not dr[eff]["listed"],
               "%s neglected -> WARNING: %s" % (eff, dr[eff]["message"][:70]))
    # drag is listed; the neglected liquid restitution (e changed by
    # 1 - e_liq/e_dry, ~5 % at the model's impact speed, the same state as
    # case 1) is judged against the 5 % threshold
    expect(dr["drag"]["level"] == "ok", "drag listed -> ok")
    change = 1 - q["restitutionFactor"]
    lr = dr["liquidRestitution"]
    expect(abs(lr["relDrag"] - change) < 1e-6
           and lr["level"] == ("WARNING" if change >= 0.05 else "ok"),
           "liquid restitution changes e by %.2f %% -> %s" % (100*change, lr["level"]))
    expect(dr["viscousTorque"]["level"] == "ok",
           "viscousTorque (%.2g %% < 5 %%) -> ok" % (100*dr["viscousTorque"]["relWeight"]))

    print("3. fixed bed at 0.03 m/s (< U_mf = 0.0515): listed effects that cost without benefit")
    fb = load(work, "fixedBed")
    fv = verdicts(fb)
    expect(fb["quantities"]["UinOverUmf"] < 1, "U/U_mf < 1")
    for eff in ("addedMass", "MagnusLift", "liquidRestitution", "viscousTorque"):
        expect(fv[eff]["level"] == "NOTE", "%s -> NOTE (%s)" % (eff, fv[eff]["level"]))
    expect(fv["drag"]["level"] == "ok" and fv["buoyancy"]["level"] == "ok",
           "drag and buoyancy -> ok")
    expect(fb["warnings"] == 0, "no warning (%d)" % fb["warnings"])

    print("5. -spin 5 rad/s: C_L at its bound 2 Gamma (Rubinow & Keller)")
    ls = load(work, "lowSpin")["quantities"]
    expect(ls["spin"] == 5, "spin 5 rad/s taken from -spin")
    g = d*5/(2*ls["slip"])
    expect(abs(ls["spinParameter"] - g) < 1e-6 and abs(ls["CL"] - 2*g) < 1e-6,
           "Gamma = %.4g, C_L = %.4g = 2 Gamma" % (ls["spinParameter"], ls["CL"]))

    print("6. agitated state (+-0.03, +-0.04 m/s, spin +-6 rad/s), dry collisions")
    ag = load(work, "agitated")
    aq, av = ag["quantities"], verdicts(ag)
    # exact: variance 0.03^2 in x, 0.04^2 in y, two moving directions
    rms = math.sqrt((0.03**2 + 0.04**2)/2)
    expect(abs(aq.get("velocityFluctuation", -1) - rms) < 1e-6*rms,
           "rms fluctuation %.6g m/s vs %.6g (sqrt((A^2 + B^2)/2))"
           % (aq.get("velocityFluctuation", -1), rms))
    # the impacts measured in the state: on this lattice neighbours close at
    # 2A (800 pairs along x) and 2B (780 along y); collision-weighted speed
    # sum w^2/sum w = 0.0713 m/s (sqrt(pi) rms = 0.0627 would be the
    # Maxwellian guess). Counted here by brute force from the file; 1e-6:
    # the sums of the same 1580 speeds in another order
    speeds, overlapping, band = closing_pairs(os.path.join(work, "agitated", "0", "particles", "state"))
    expect(len(speeds) == 1580 and abs(max(speeds) - 0.08) < 1e-9 and abs(min(speeds) - 0.06) < 1e-9,
           "closing pairs %d (800 at 2A = 0.06, 780 at 2B = 0.08 m/s)" % len(speeds))
    v_hand, f_hand, force_hand = impacts_hand(speeds, band, 1600, aq["restitutionDryPair"])
    st_hand = stokes(v_hand, d)
    expect(abs(aq["impactVelocity"] - v_hand) < 1e-6*v_hand,
           "impact velocity %.5g vs the pairs' sum w^2/sum w = %.5g m/s" % (aq["impactVelocity"], v_hand))
    expect(abs(aq["StImpact"] - st_hand) < 1e-4*st_hand,
           "St %.4g vs m v/(6 pi mu r^2) = %.4g" % (aq["StImpact"], st_hand))
    expect(abs(aq["restitutionFactor"] - f_hand) < 1e-6,
           "e_liq/e_dry %.5f vs collision-weighted over the pairs %.5f" % (aq["restitutionFactor"], f_hand))
    expect(abs(av["liquidRestitution"]["relWeight"] - force_hand) < 1e-6*force_hand,
           "rebound impulse removed %.4g of Wb vs %.4g" % (av["liquidRestitution"]["relWeight"], force_hand))
    expect(abs(aq["spin"] - 6) < 1e-9, "spin %.6g = the state's rms 6 rad/s" % aq["spin"])
    expect(av["liquidRestitution"]["level"] == "WARNING" and not av["liquidRestitution"]["listed"],
           "neglected liquid restitution (e lowered %.1f %%, %.1f %% of Wb) -> WARNING"
           % (100*(1 - f_hand), 100*force_hand))

    print("9. calm plug (lattice in lasting contact moving as a whole, rms 0.0141 m/s)")
    # Against the ladder (doc/fidelity.md, "Rerun with the cell-spread
    # voidage", Force sets table; the window: the lifted plug, rms 0.015
    # m/s): liquid less addedMass changed var ux 0.8 %, var uy 2.0 %;
    # dry instead of liquid restitution var ux 2.3 %, var uy 0.05 % (noise
    # floor 0.08 %). Both matter a little: neither a WARNING if neglected
    # (>= 5 %) nor a NOTE if listed (< 1 %, as the viscous torque's 0.7 %).
    pl = load(work, "plug")
    pq, pv = pl["quantities"], verdicts(pl)
    pn = verdicts(load(work, "plugNeglected"))
    rms = math.sqrt((0.02**2/2 + 0.02**2/2)/2)
    expect(abs(pq.get("velocityFluctuation", -1) - rms) < 1e-6*rms,
           "rms fluctuation %.6g vs sqrt((A^2/2 + B^2/2)/2) = %.6g m/s" % (pq.get("velocityFluctuation", -1), rms))
    # added mass: Ca rho_f V a, a = |v'| beta/(m + Ca rho_f V), |v'| =
    # sqrt(2) rms, beta = dF/du_r of the Di Felice drag written here at the
    # operating state (0.5 %: another central difference, as above)
    V = math.pi/6*d**3
    ur, eps = pq["slip"], pq["bedVoidage"]
    h = 1e-4*ur
    beta = (drag(ur + h, eps, d) - drag(ur - h, eps, d))/(2*h)
    a_hand = math.sqrt(2)*rms*beta/(RHOP*V + 0.5*RHO*V)
    am_hand = 0.5*RHO*V*a_hand/((RHOP - RHO)*V*G)
    expect(abs(pv["addedMass"]["relWeight"] - am_hand) < 5e-3*am_hand,
           "added mass %.4g of Wb vs Ca rho_f V |v'| beta/(m + Ca rho_f V) = %.4g (release: 0.154)"
           % (pv["addedMass"]["relWeight"], am_hand))
    expect(pv["addedMass"]["level"] == "ok" and pn["addedMass"]["level"] == "ok"
           and not pn["addedMass"]["listed"],
           "added mass: listed ok (no NOTE), neglected ok (no WARNING), as the ladder's 0.8-2.0 %%: %s / %s"
           % (pv["addedMass"]["level"], pn["addedMass"]["level"]))
    speeds, overlapping, band = closing_pairs(os.path.join(work, "plug", "0", "particles", "state"))
    v_hand, f_hand, force_hand = impacts_hand(speeds, band, 1600, pq["restitutionDryPair"])
    expect(abs(pq["impactVelocity"] - v_hand) < 1e-6*v_hand and max(speeds) < 2*0.02*math.sin(math.pi/40) + 1e-12,
           "impact velocity %.4g vs the %d closing pairs' %.4g m/s (<= 2A sin(pi/40) = 3.1 mm/s)"
           % (pq["impactVelocity"], len(speeds), v_hand))
    expect(abs(pv["liquidRestitution"]["relWeight"] - force_hand) < 1e-6*force_hand
           and force_hand < 0.01,
           "rebound impulse the liquid removes %.3g %% of Wb vs %.3g %% (< 1 %%)"
           % (100*pv["liquidRestitution"]["relWeight"], 100*force_hand))
    expect(pq.get("overlappingPairs") == overlapping == 3120,
           "lasting contacts %s = %d (the lattice's 3120 neighbours)" % (pq.get("overlappingPairs"), overlapping))
    expect(pv["liquidRestitution"]["level"] == "ok" and pn["liquidRestitution"]["level"] == "ok"
           and not pn["liquidRestitution"]["listed"],
           "liquid restitution: listed ok (lasting contacts: no NOTE), neglected ok (no WARNING),"
           " as the ladder's 2.3 %%: %s / %s" % (pv["liquidRestitution"]["level"], pn["liquidRestitution"]["level"]))

    print("10. dividedVolume without smoothing in cells below 2 d")
    # the cell spread spreads a particle over d + dx (doc/solver.md 5): the
    # ladder measured it 3.1 % off at dx = 2 d unsmoothed where the linear
    # spread was 78 % off (doc/fidelity.md, voidage rung); smoothing is asked
    # for below dx = d (cell) and, as before, below 2 d (linear)
    for name, dx_hand, level in (("cellD", 1.0, "ok"), ("linearD", 1.0, "WARNING"),
                                 ("cellHalfD", 0.5, "WARNING")):
        j = load(work, name)
        lv_ = verdicts(j)["voidage model"]
        expect(abs(j["quantities"]["dxOverD"] - dx_hand) < 1e-6 and lv_["level"] == level,
               "%s: dx/d %.3g -> %s (%s)" % (name, j["quantities"]["dxOverD"], lv_["level"], level))

    print("8. Hertz-Mindlin contacts (e = 1), characteristicVelocity 0.2 m/s")
    hz = load(work, "hertz")
    hq, hv = hz["quantities"], verdicts(hz)
    # Hertz's undamped impact (Johnson 1985, section 11.4; doc/dem.md 1.7):
    # t_c = C (m*^2/(R* E*^2 v))^(1/5), C = 2 (2/5) B(2/5, 1/2) (15/16)^(2/5)
    # = 2.868; glass on glass and on the wall, E* = E/(2 (1 - nu^2)).
    # Tolerance 1e-6: the DEM integrates the collision to ~1e-12 and the
    # JSON has 8 digits; a wrong m* (m instead of m/2) is off by 32 %.
    c_hertz = 2*0.4*math.gamma(0.4)*math.gamma(0.5)/math.gamma(0.9)*(15/16)**0.4
    e_star = 63e9/(2*(1 - 0.25**2))
    m = RHOP*math.pi/6*d**3

    def t_hertz(m_eff, r_eff, v):
        return c_hertz*(m_eff**2/(r_eff*e_star**2*v))**0.2

    for key, m_eff, r_eff in (("Pair", m/2, d/4), ("Wall", m, d/2)):
        t_hand = t_hertz(m_eff, r_eff, 0.2)
        expect(abs(hq["tContact" + key] - t_hand) < 1e-6*t_hand,
               "t_c %s %.6g us vs Hertz at 0.2 m/s %.6g us"
               % (key.lower(), 1e6*hq["tContact" + key], 1e6*t_hand))
        expect(abs(hq["restitutionDry" + key] - 1) < 1e-6,
               "restitution %s %.6g = the law's 1" % (key.lower(), hq["restitutionDry" + key]))
        # judged at the fastest impact, u_t > characteristicVelocity
        u_t = hq["uTerminal"]
        fast = t_hertz(m_eff, r_eff, u_t)/5e-7
        expect(abs(hq.get("stepsPerContactFastest" + key, -1) - fast) < 1e-6*fast,
               "t_c/dt %s at u_t = %.4g m/s: %.5g vs %.5g"
               % (key.lower(), u_t, hq.get("stepsPerContactFastest" + key, -1), fast))
    dem_pair = hv.get("DEM step glass-glass", {"message": ""})["message"]
    expect("fastest expected impact" in dem_pair and "raise it" in dem_pair,
           "the DEM step verdict names the fastest impact: " + dem_pair)
    lr = hv["liquidRestitution"]
    expect(lr["level"] != "WARNING" or "law hertzMindlin has no liquid damping" in lr["message"],
           "the liquid-restitution advice says the law has no liquid damping: " + lr["message"])

    print("7. ccdmFoam's start-up check (settling sphere, 2 steps)")
    try:
        log = open(os.path.join(work, "solver", "log.ccdmFoam")).read()
    except OSError:
        log = ""
    start = log.find("Scene advisor (")
    block = log[start:log.find("ms CPU", start)] if start >= 0 else ""
    expect(start >= 0 and log.find("DEM scene check") < start,
           "the advice is in log.ccdmFoam, after the DEM scene check")
    # the settling sphere: a lone particle at u_t; added mass listed (15 % of
    # Wb, ok), pressureGradient's acceleration part 0 -> NOTE (buoyancy is cheaper)
    expect("u_t 0.46" in block and "addedMass" in block,
           "the compact table (u_t 0.46.. m/s, the effect rows)")
    expect("NOTE: listed pressureGradient" in block,
           "NOTE: pressureGradient -> buoyancy (settling sphere, no fluid acceleration)")
    expect("Starting time loop" in log and log.rstrip().endswith("End"),
           "the run goes on and ends")

    try:
        nlog = open(os.path.join(work, "solverNeutral", "log.ccdmFoam")).read()
    except OSError:
        nlog = ""
    expect("the scene advisor could not judge this case" in nlog
           and "Starting time loop" in nlog and nlog.rstrip().endswith("End"),
           "neutrally buoyant sphere: the advisor's refusal is a Warning, the run ends normally")

    if failures:
        print("checkAdvisor: %d check(s) failed" % len(failures))
        sys.exit(1)
    print("checkAdvisor: all checks passed")


if __name__ == "__main__":
    main()
