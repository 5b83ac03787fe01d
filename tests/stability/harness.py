#!/usr/bin/python3
"""Case building and running for the stability suite (tests/stability/*/run).

makeCase(dest, **params) copies tests/stability/template/ to dest and fills
its @...@ placeholders (DEFAULTS lists every parameter, with the reference
scene's values: Table 1 glass spheres in water), writes the blockMeshDict
(optionally with a central inlet jet) and either an `insertion` entry or an
exact initial particle state (positions and velocities: checks.writeState).
runApp() runs blockMesh and the application in the run-time environment
(etc/bashrc) with a timeout. checkCoupledRun() / checkDemRun() apply every
property check of checks.py to a finished run.

Python: /usr/bin/python3 (Debian's numpy).
"""
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

import checks as C

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.path.abspath(os.path.join(HERE, "..", ".."))
BUILD = os.environ.get("CCDM_BUILD_DIR", os.path.join(PROJECT, "build"))
WORK = os.environ.get("STABILITY_WORK", os.path.join(BUILD, "stability"))
TEMPLATE = os.path.join(HERE, "template")
PACKING = os.path.join(PROJECT, "tutorials", "liquidFluidisedBed", "packing", "settled",
                       "particles", "state")

# The suite's two lengths (tests/stability/Allrun [--full]):
#   quick  (default; ./Alltest's 'stability' group) every case and every
#          method variant, each run shortened to what still shows its failure
#          mode (blow-ups here appear within the first 0.01-0.03 s), a few
#          minutes on one core in all;
#   full   the lengths the cases were designed with, the Co ~ 1 reference run
#          and the long run of the tutorial bed itself (~25 min more).
# A case's run script picks its lengths with quick(quickValue, fullValue).
MODE = os.environ.get("STABILITY_MODE", "quick")
if MODE not in ("quick", "full"):
    raise SystemExit(f"harness: STABILITY_MODE must be quick or full, not '{MODE}'")
FULL = MODE == "full"


def quick(quickValue, fullValue):
    """quickValue in the quick (CI) mode, fullValue with --full."""
    return fullValue if FULL else quickValue


# what template/system/fvSolution says (checks.checkPressure)
PRESSURE = dict(tolerance=1e-8, relTol=0.01, maxIter=500)

# The exchanged-momentum balance: the coupling pays the implicit drag's
# deferred part back through its ledger, so the balance is exact up to
# round-off (doc/architecture.md, particleFluidCoupling.H: ~1e-15 per step).
# 1e-9 leaves six orders of magnitude for accumulation over 1e4 steps and
# still sees any real leak (a lost force of one particle in 1e5 steps).
MOMENTUM_TOL = 1e-9

G = 9.81
RHO_F, MU_F = 1000.0, 1e-3

DEFAULTS = dict(
    application="ccdmFoam",
    # box W x H x T, cells nx x ny x nz (nz = 1: quasi-2D, empty front/back)
    W=0.04, H=0.12, T=0.005, nx=4, ny=12, nz=1,
    jet=0.0,            # > 0: only the central jet*W of the base is the inlet
    Uin=0.0,            # superficial inlet velocity [m/s] (0: closed base)
    deltaT=2.5e-4, endTime=0.1, writeInterval=0.025,
    nu=1e-6, rhoF=RHO_F, gravity="(0 -9.81 0)",
    # DEM (Table 1)
    demDt=5e-7, density=2750.0, kn=1.5e6, knWall=None, dampingN=1.1, friction=0.3,
    damping="dry",
    # particles: insertion (number > 0) or a state (state=(x, v) arrays)
    number=0, diameter=5e-3, insMin=None, insMax=None, seed=1, state=None,
    # coupling
    voidage="dividedVolume", minVoidage=0.3, smoothing="model none;",
    forces='#include "$CCDM_PROJECT_DIR/etc/caseDicts/liquidCCDM"',
    logInterval=10,
    functions="",       # system/controlDict functions (e.g. PRESSURE_DROP_FUNCTIONS)
    couplingExtra="",   # more couplingProperties entries (couplingInterval, collisionDamping, ...)
    contacts=None,      # demProperties text replacing the contacts { } block (e.g. another law)
)


# area-averaged p_rgh on the inlet and the outlet at every fluid step
# (postProcessing/pInlet, pOutlet): the bed's pressure drop
PRESSURE_DROP_FUNCTIONS = """functions
{
    pInlet
    {
        type            surfaceFieldValue;
        libs            ("libfieldFunctionObjects.so");
        writeControl    timeStep;
        writeInterval   1;
        log             false;
        writeFields     false;
        regionType      patch;
        name            inlet;
        operation       areaAverage;
        fields          (p_rgh);
    }
    pOutlet
    {
        $pInlet;
        name            outlet;
    }
}"""


# the largest |U| of every fluid step (postProcessing/fluidSpeed): a
# particleCentre face crossing makes a one-step spike of the fluid speed that
# the written time folders (every 40 steps) mostly miss
FLUID_SPEED_FUNCTIONS = """functions
{
    fluidSpeed
    {
        type            fieldMinMax;
        libs            ("libfieldFunctionObjects.so");
        writeControl    timeStep;
        writeInterval   1;
        log             false;
        mode            magnitude;
        location        false;
        fields          (U);
    }
}"""


def readFluidSpeed(case):
    """(t, max |U|) of every fluid step from FLUID_SPEED_FUNCTIONS' output."""
    import glob as _g
    ts, vs = [], []
    for f in sorted(_g.glob(os.path.join(case, "postProcessing", "fluidSpeed", "*", "*.dat"))):
        with open(f) as fh:
            for line in fh:
                if line.startswith("#") or not line.strip():
                    continue
                a = line.split()
                ts.append(float(a[0]))
                vs.append(C._num(a[2]))
    return np.array(ts), np.array(vs)


def readPatchAverage(case, name):
    """(t, value) arrays of a surfaceFieldValue function object's output."""
    import glob as _g
    ts, vs = [], []
    for f in sorted(_g.glob(os.path.join(case, "postProcessing", name, "*", "*.dat"))):
        with open(f) as fh:
            for line in fh:
                if line.startswith("#") or not line.strip():
                    continue
                a = line.split()
                ts.append(float(a[0]))
                vs.append(float(a[1]))
    return np.array(ts), np.array(vs)


def vec(v):
    return "(" + " ".join(f"{x:.10g}" for x in v) + ")"


def blockMeshDict(p):
    W, H, T, nx, ny, nz = p["W"], p["H"], p["T"], p["nx"], p["ny"], p["nz"]
    fb = "empty" if nz == 1 else "wall"
    if p["jet"] > 0:
        # three blocks across the width: bottomWall | inlet (jet) | bottomWall
        nj = max(1, int(round(nx * p["jet"])))
        ns = (nx - nj) // 2
        if ns < 1 or 2 * ns + nj != nx:
            raise ValueError("jet: nx must split into side + jet + side cells")
        xs = [0, ns * W / nx, (ns + nj) * W / nx, W]
        ncs = [ns, nj, ns]
    else:
        xs, ncs = [0, W], [nx]
    verts, blocks = [], []
    nb = len(ncs)
    for z in (0, T):
        for y in (0, H):
            for x in xs:
                verts.append((x, y, z))
    nX = len(xs)

    def v(i, j, k):          # i along x (0..nb), j = y (0/1), k = z (0/1)
        return k * 2 * nX + j * nX + i

    for b in range(nb):
        blocks.append(f"    hex ({v(b,0,0)} {v(b+1,0,0)} {v(b+1,1,0)} {v(b,1,0)} "
                      f"{v(b,0,1)} {v(b+1,0,1)} {v(b+1,1,1)} {v(b,1,1)}) "
                      f"({ncs[b]} {ny} {nz}) simpleGrading (1 1 1)")

    def bottom(b):
        return f"({v(b,0,0)} {v(b+1,0,0)} {v(b+1,0,1)} {v(b,0,1)})"

    def top(b):
        return f"({v(b,1,0)} {v(b,1,1)} {v(b+1,1,1)} {v(b+1,1,0)})"

    def fb_(b):
        return (f"({v(b,0,0)} {v(b,1,0)} {v(b+1,1,0)} {v(b+1,0,0)}) "
                f"({v(b,0,1)} {v(b+1,0,1)} {v(b+1,1,1)} {v(b,1,1)})")

    inletFaces = [bottom(b) for b in range(nb)] if nb == 1 else [bottom(1)]
    wallFaces = [] if nb == 1 else [bottom(0), bottom(2)]
    sides = (f"({v(0,0,0)} {v(0,0,1)} {v(0,1,1)} {v(0,1,0)}) "
             f"({v(nb,0,0)} {v(nb,1,0)} {v(nb,1,1)} {v(nb,0,1)})")
    txt = """FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
// written by tests/stability/harness.py
convertToMeters 1;
vertices
(
""" + "\n".join(f"    {vec(x)}" for x in verts) + """
);
blocks
(
""" + "\n".join(blocks) + f"""
);
boundary
(
    inlet {{ type patch; faces ({' '.join(inletFaces)}); }}
    outlet {{ type patch; faces ({' '.join(top(b) for b in range(nb))}); }}
    walls {{ type wall; faces ({sides}); }}
""" + (f"    bottomWall {{ type wall; faces ({' '.join(wallFaces)}); }}\n" if wallFaces else "") + f"""    frontAndBack {{ type {fb}; faces ({' '.join(fb_(b) for b in range(nb))}); }}
);
"""
    return txt


def makeCase(dest, **kw):
    """A case folder from the template; returns the parameter dict used."""
    p = dict(DEFAULTS)
    for k, v in kw.items():
        if k not in p:
            raise KeyError(f"makeCase: unknown parameter {k}")
        p[k] = v
    if p["knWall"] is None:
        p["knWall"] = p["kn"]
    if p["insMin"] is None:
        p["insMin"] = (0, 0, 0)
    if p["insMax"] is None:
        p["insMax"] = (p["W"], p["H"], p["T"])
    if os.path.exists(dest):
        shutil.rmtree(dest)
    shutil.copytree(TEMPLATE, dest)
    if p["state"] is not None:
        particles = "// particles: the exact initial state in 0/particles/state"
    else:
        particles = f"""particles
{{
    insertion
    {{
        number      {p['number']};
        diameter    {p['diameter']:.10g};
        material    glass;
        min         {vec(p['insMin'])};
        max         {vec(p['insMax'])};
        seed        {p['seed']};
    }}
}}"""
    subs = {
        "APPLICATION": p["application"], "ENDTIME": f"{p['endTime']:.10g}",
        "DELTAT": f"{p['deltaT']:.10g}", "WRITEINTERVAL": f"{p['writeInterval']:.10g}",
        "NU": f"{p['nu']:.10g}", "RHOF": f"{p['rhoF']:.10g}", "GRAVITY": p["gravity"],
        "DEMDT": f"{p['demDt']:.10g}", "DENSITY": f"{p['density']:.10g}",
        "KN": f"{p['kn']:.10g}", "KNWALL": f"{p['knWall']:.10g}",
        "DAMPINGN": f"{p['dampingN']:.10g}", "FRICTION": f"{p['friction']:.10g}",
        "DAMPING": p["damping"], "PARTICLES": particles,
        "VOIDAGE": p["voidage"], "MINVOIDAGE": f"{p['minVoidage']:.10g}",
        "SMOOTHING": p["smoothing"], "FORCES": p["forces"],
        "LOGINTERVAL": str(p["logInterval"]), "COUPLINGEXTRA": p["couplingExtra"],
        "FUNCTIONS": p["functions"],
        "UIN": f"{p['Uin']:.10g}",
        "FRONTBACK": "empty" if p["nz"] == 1 else "noSlip",
    }
    for root, _, files in os.walk(dest):
        for f in files:
            path = os.path.join(root, f)
            with open(path) as fh:
                text = fh.read()
            new = re.sub(r"@([A-Z]+)@", lambda m: subs[m.group(1)], text)
            if new != text:
                with open(path, "w") as fh:
                    fh.write(new)
    if p["contacts"] is not None:
        path = os.path.join(dest, "constant", "demProperties")
        with open(path) as fh:
            text = fh.read()
        text, n = re.subn(r"\ncontacts\n\{.*?\n\}\n", "\n" + p["contacts"].strip() + "\n",
                          text, count=1, flags=re.S)
        if n != 1:
            raise RuntimeError("makeCase: no contacts block in the template's demProperties")
        with open(path, "w") as fh:
            fh.write(text)
    # front/back walls in 3D: p_rgh and alpha need a gradient BC, not noSlip
    if p["nz"] > 1:
        for f in ("p_rgh", "alpha"):
            path = os.path.join(dest, "0.orig", f)
            with open(path) as fh:
                text = fh.read()
            text = text.replace("type            noSlip;",
                                "type            zeroGradient;" if f == "alpha"
                                else "type            fixedFluxPressure;\n        value           uniform 0;")
            with open(path, "w") as fh:
                fh.write(text)
    with open(os.path.join(dest, "system", "blockMeshDict"), "w") as fh:
        fh.write(blockMeshDict(p))
    shutil.copytree(os.path.join(dest, "0.orig"), os.path.join(dest, "0"))
    if p["state"] is not None:
        x, v = p["state"][0], p["state"][1]
        C.writeState(os.path.join(dest, "0", "particles", "state"), x, v,
                     0.5 * p["diameter"], p["density"], nMaterials=2)  # glass, wall
    return p


def runApp(case, app=None, timeout=300, args="", logName=None, mesh=True):
    """blockMesh (if mesh) and the application in the run-time environment;
    returns the exit status (124: killed by the timeout)."""
    app = app or "ccdmFoam"
    log = logName or f"log.{app}"
    # STABILITY_LD_PREPEND: a folder of privately built libraries tried
    # before platforms/lib (to check a proposed fix without touching src/)
    pre = os.environ.get("STABILITY_LD_PREPEND")
    cmd = (f". '{PROJECT}/etc/bashrc' && cd '{case}' && "
           + (f"export LD_LIBRARY_PATH='{pre}':$LD_LIBRARY_PATH && " if pre else "")
           + ""
           + ("blockMesh > log.blockMesh 2>&1 && " if mesh else "")
           + f"timeout {timeout} {app} {args} > {log} 2>&1")
    rc = subprocess.call(["bash", "-c", cmd])
    return rc


def foamDictionarySet(case, dictPath, entry, value):
    cmd = (f". '{PROJECT}/etc/bashrc' && foamDictionary '{os.path.join(case, dictPath)}' "
           f"-entry '{entry}' -set '{value}' > /dev/null")
    return subprocess.call(["bash", "-c", cmd])


# --------------------------------------------------------------------------
# Physics of the bounds
# --------------------------------------------------------------------------

def volume(d):
    return math.pi * d**3 / 6


def terminalVelocity(d, rhoP, rhoF=RHO_F, mu=MU_F, g=G):
    """Single-sphere terminal speed in clear fluid with the drag law the
    solver uses (DiFeliceDrag at alpha = 1: Dallavalle C_D0), by bisection on
    (pi/8) C_D0 rho_f d^2 u^2 = |rho_p - rho_f| V g."""
    W = abs(rhoP - rhoF) * volume(d) * g
    lo, hi = 0.0, 10.0
    for _ in range(200):
        u = 0.5 * (lo + hi)
        Re = rhoF * d * u / mu
        cd = (0.63 + 4.8 / math.sqrt(max(Re, 1e-30)))**2
        F = math.pi / 8 * cd * rhoF * d * d * u * u
        lo, hi = (u, hi) if F < W else (lo, u)
    return 0.5 * (lo + hi)


def hertzContactTime(E, nu, rEff, mEff, v, Ewall=None, nuWall=None):
    """Undamped Hertz impact duration 2.868 (m*^2/(R* E*^2 v))^(1/5) (Johnson 1985,
    doc/dem.md section 1.7); E* = 1/((1-nu^2)/E + (1-nu_w^2)/E_w), the second body
    the same material unless given."""
    Ew, nuw = (E, nu) if Ewall is None else (Ewall, nuWall)
    Estar = 1.0 / ((1 - nu**2) / E + (1 - nuw**2) / Ew)
    return 2.868 * (mEff**2 / (rEff * Estar**2 * v))**0.2


def contactTime(kn, eta, mEff):
    w2 = kn / mEff - (eta / (2 * mEff))**2
    return math.pi / math.sqrt(w2) if w2 > 0 else float("inf")


def cutPacking(xMax, yMax=None, d=5e-3):
    """Particles of the tutorial's settled reference packing (1600 spheres,
    0.2 m wide, settled with demFoam) whose spheres lie entirely in
    0 < x < xMax (and y < yMax): a settled bed for a narrower box. Returns
    positions (n, 3), or None when the packing does not exist."""
    if not os.path.exists(PACKING):
        return None
    s = C.readState(PACKING)
    x, r = s["x"], s["radius"]
    # at the packing's own wall (x = 0.2 m) the spheres touch it with
    # overlaps of ~1e-8 m: keep them (1e-6 m); a cut inside the bed is strict
    # (a sphere overlapping the new wall would be shot off by its spring)
    tol = 1e-6 if xMax >= 0.2 - 1e-12 else 0.0
    keep = x[:, 0] + r <= xMax + tol
    if yMax is not None:
        keep &= x[:, 1] + r <= yMax
    return x[keep].copy()


# --------------------------------------------------------------------------
# The standard property checks of one finished run
# --------------------------------------------------------------------------

def fluidSpeedMax(case):
    m = 0.0
    for t in C.timeDirs(case):
        p = os.path.join(case, t, "U")
        if os.path.exists(p):
            U = C.readField(p)
            if U.size:
                m = max(m, float(np.max(np.linalg.norm(U.reshape(-1, 3), axis=1))))
    return m


def checkCoupledRun(R, case, p, rc, nParticles, keBound, keWhat, vpMax=None, vfMax=None,
                    app="ccdmFoam", timeMin=None):
    """Every property check of a ccdmFoam run. keBound(t, state) gives the
    bound on the particles' + fluid's kinetic energy at t (keWhat says what
    it is); vpMax / vfMax: stated bounds on the particle / fluid speed."""
    log = os.path.join(case, f"log.{app}")
    C.checkCompleted(R, log, rc, p["endTime"])
    C.checkFinite(R, case, log)
    L = C.parseLog(log)
    cellV = p["W"] * p["H"] * p["T"] / (p["nx"] * p["ny"] * p["nz"])
    series = []
    boundAt = {}
    for t, s in C.states(case):
        keT, keR = C.particleKE(s)
        keF = C.fluidKE(case, t, p["rhoF"], cellV) if os.path.exists(os.path.join(case, t, "U")) else 0
        series.append((float(t), keT + keR + keF))
        boundAt[float(t)] = keBound(float(t), s)
    R.check(len(series) >= 2, "particles written during the run",
            f"{len(series)} particle states (at least the initial and one later)")
    C.checkKineticEnergy(R, series, lambda t: boundAt[t], keWhat)
    if hasattr(keBound, "noteRatio"):
        keBound.noteRatio()
    if vpMax is not None:
        vp = max([r["maxSpeed"] for r in L["ccdm"]] + [0.0])
        for _, s in C.states(case):
            vp = max(vp, float(np.max(np.linalg.norm(s["v"], axis=1))) if s["n"] else 0.0)
        R.check(vp <= vpMax[0], "particle speed bounded",
                f"max {vp:.4g} m/s <= {vpMax[0]:.4g} m/s ({vpMax[1]})")
        R.note("vp max", vp)
    if vfMax is not None:
        vf = fluidSpeedMax(case)
        where = "the written times"
        tS, vS = readFluidSpeed(case)
        if len(tS):
            # recorded at every step (FLUID_SPEED_FUNCTIONS): all steps must be there
            nSteps = int(round(p["endTime"] / p["deltaT"]))
            R.check(len(tS) == nSteps, "fluid speed recorded", f"{len(tS)} of {nSteps} fluid steps")
            vf = max(vf, float(np.max(vS)) if np.all(np.isfinite(vS)) else float("inf"))
            where = f"every fluid step (worst at t = {tS[int(np.argmax(vS))]:g} s)"
        R.check(vf <= vfMax[0], "fluid speed bounded",
                f"max |U| {vf:.4g} m/s at {where} <= {vfMax[0]:.4g} m/s ({vfMax[1]})")
        R.note("|U| max", vf)
    if L["ccdm"]:
        R.note("Co max", max(r["Co"] for r in L["ccdm"]))
    C.checkVoidage(R, case, p["minVoidage"], log)
    C.checkInside(R, case, (0, 0, 0), (p["W"], p["H"], p["T"]))
    C.checkCount(R, case, nParticles, log)
    C.checkMomentum(R, log, MOMENTUM_TOL)
    C.checkPressure(R, log, **PRESSURE)


def checkDemRun(R, case, p, rc, nParticles, keBound, keWhat, box=None, maxOverlap=0.01):
    """Every property check of a demFoam run (no fluid)."""
    log = os.path.join(case, "log.demFoam")
    C.checkCompleted(R, log, rc, p["endTime"])
    C.checkFinite(R, case, log)
    series, boundAt = [], {}
    for t, s in C.states(case):
        keT, keR = C.particleKE(s)
        series.append((float(t), keT + keR))
        boundAt[float(t)] = keBound(float(t), s)
    R.check(len(series) >= 2, "particles written during the run",
            f"{len(series)} particle states (at least the initial and one later)")
    C.checkKineticEnergy(R, series, lambda t: boundAt[t], keWhat)
    L = C.parseLog(log)
    ov = max([r["overlap"] for r in L["dem"]] + [0.0])
    R.check(ov <= maxOverlap, "contact overlaps small",
            f"largest overlap {ov:.3g} d at the written times (bound {maxOverlap:g} d: "
            f"a stiff enough contact)")
    R.note("overlap max/d", ov)
    C.checkInside(R, case, *(box or ((0, 0, 0), (p["W"], p["H"], p["T"]))))
    C.checkCount(R, case, nParticles, log)


# The energy budget of a closed box (closed base and walls, the top open at
# p_rgh = 0, everything at rest at t = 0). Model B (doc/formulation.md 2.1)
# with P = rho_f p_rgh, taking U . (fluid momentum) with continuity
# d(alpha)/dt + div(alpha U) = 0, and v_i . (particle i's equation):
#
#   d/dt (KE_particles + KE_fluid) = sum_i (m_i - rho_f V_i) g.v_i     buoyant weight
#                                  + int P div(U) dV                    model B's pressure work
#                                  - (drag, viscous, contact dissipation) - dE_el/dt
#
# The pressure term is -int U.grad(P) dV = -surface int P U.n + int P div(U) dV;
# the surface term is zero (U = 0 on the walls and the closed base, P = 0 on
# the outlet). Model A's -alpha grad(P) on the fluid and -V grad(P) on the
# particles would make it int P div(alpha U + (1 - alpha) U_p) dV = 0 (the
# mixture is divergence-free); model B's unweighted -grad(P) leaves
# int P div(U) dV = -int (P/alpha) D(alpha)/Dt dV, not zero where the voidage
# changes. So KE(t) <= E_el(0) + W_b(t) + W_p(t) with
#   W_b = sum_i (m_i - rho_f V_i) g.(x_i - x0_i)       (from the particle states)
#   W_p = int_0^t int rho_f p_rgh div(phi) dV dt'      (PRESSURE_WORK_FUNCTIONS: the
#        fields of every fluid step, div(phi) the discrete div(U); rectangle rule
#        over the steps, as the implicit Euler step applies them)
# Not in the budget: the added mass stores 1/2 C_a rho_f V |u_r|^2 outside KE
# (the bound only gets looser), Magnus lift is normal to u_r, the kinetic
# energy advected through the outlet (no net volume flux in a closed box), and
# the power of pressureGradient's exchanged part, rho_f V DU_f/Dt . u_r (not
# sign-definite, not measured: an energy source there would fail the check).
# No fitted factor: the former allowance (2 x W_b) was set from a run that
# reached 1.6 W_b. Measured (doc/stability.md 2): W_p = 0.21-0.31 W_b with the
# cell-spread voidage, and KE <= 0.69 (W_b + W_p); with pointSpread none the
# voidage jumps and KE reaches 33 W_b, all of it fed by W_p (KE <= 0.05 (W_b + W_p)).
PRESSURE_WORK_FUNCTIONS = """functions
{
    divPhi
    {
        type            div;
        libs            ("libfieldFunctionObjects.so");
        field           phi;
        executeControl  timeStep;
        writeControl    none;
    }
    pressureWork
    {
        type            volFieldValue;
        libs            ("libfieldFunctionObjects.so");
        writeControl    timeStep;
        writeInterval   1;
        log             false;
        writeFields     false;
        regionType      all;
        operation       weightedVolIntegrate;
        weightField     p_rgh;
        fields          (div(phi));
    }
}"""


def pressureWork(case, rhoF=RHO_F):
    """(t, W_p(t)) at the end of every fluid step: model B's pressure work
    int_0^t int rho_f p_rgh div(phi) dV dt' [J] from PRESSURE_WORK_FUNCTIONS'
    output (p_rgh is kinematic, m2/s2)."""
    t, rate = readPatchAverage(case, "pressureWork")
    steps = np.diff(np.concatenate([[0.0], t]))
    return t, np.cumsum(rhoF * rate * steps)


def closedBoxEnergyBound(R, case, p, slack=0.0, g=(0, -G, 0)):
    """The bound KE <= slack + W_b(t) + W_p(t) of a closed box (see above),
    as (bound(t, state), what); checks first that W_p was recorded at every
    fluid step (the case needs functions=PRESSURE_WORK_FUNCTIONS).
    slack [J]: the energy stored at t = 0 (E_el(0)) or round-off."""
    gv = np.asarray(g, float)
    tW, Wp = pressureWork(case, p["rhoF"])
    nSteps = int(round(p["endTime"] / p["deltaT"]))
    R.check(len(tW) == nSteps and bool(np.all(np.isfinite(Wp))), "pressure work recorded",
            f"{len(tW)} of {nSteps} fluid steps (postProcessing/pressureWork)")

    def buoyantWork(s):
        V = 4.0 / 3.0 * math.pi * s["radius"]**3
        return float(np.sum((s["mass"] - p["rhoF"] * V) * ((s["x"] - s["x0"]) @ gv)))

    def WpAt(t):
        if t <= 0:
            return 0.0
        k = np.flatnonzero(np.abs(tW - t) <= 0.5 * p["deltaT"]) if len(tW) else []
        return float(Wp[k[0]]) if len(k) else float("nan")   # not recorded: the check fails

    last = {}

    def bound(t, s):
        Wb, wp = buoyantWork(s), WpAt(t)
        last.update(Wb=Wb, Wp=wp)
        return slack + Wb + wp

    def noteRatio():
        if last.get("Wb", 0) > 0:
            R.note("W_p/W_b", last["Wp"] / last["Wb"])

    bound.noteRatio = noteRatio
    what = (f"{slack:.3g} J + W_b + W_p (buoyant-weight work released, sum (m - rho_f V) g.(x - x0), "
            f"plus model B's pressure work int rho_f p_rgh div(U) dV dt; closed box, at rest at t = 0)")
    return bound, what


def gravityEnergyBound(g=(0, -G, 0), slack=0.0):
    """DEM only (no fluid): KE <= the work of gravity since the start,
    sum_i m_i g.(x_i - x0_i), plus the initial kinetic energy (slack)."""
    gv = np.asarray(g, float)

    def bound(t, s):
        return max(float(np.sum(s["mass"] * ((s["x"] - s["x0"]) @ gv))), 0.0) + slack
    return bound


def work(suite, variant):
    d = os.path.join(WORK, suite, variant)
    os.makedirs(os.path.dirname(d), exist_ok=True)
    return d


# Exit status of a case none of whose variants matches STABILITY_ONLY:
# non-zero on its own, and tests/stability/Allrun fails when no case ran
# any variant (a filter that matches nothing must not pass)
NOTHING_SELECTED = 3
_offered = []   # every variant name a case offered to selected()


def summaryExit(suite, codes):
    if not codes:
        pat = os.environ.get("STABILITY_ONLY")
        why = (f"STABILITY_ONLY='{pat}' matches none of its {len(_offered)} variants"
               if pat else "no variant ran")
        print(f"{suite}: FAILED: {why}: nothing was checked (variants: {', '.join(_offered)})")
        sys.exit(NOTHING_SELECTED if pat else 1)
    bad = sum(1 for c in codes if c)
    print(f"{suite}: {len(codes) - bad} of {len(codes)} variants passed")
    sys.exit(1 if bad else 0)


def selected(name):
    """STABILITY_ONLY=regex runs only the matching variants (debugging)."""
    _offered.append(name)
    pat = os.environ.get("STABILITY_ONLY")
    return not pat or re.search(pat, name) is not None


def elasticEnergy(s, kn, knWall, boxMin, boxMax):
    """Normal-spring energy stored in the contacts of a state [J]:
    sum over overlapping pairs of 1/2 kn delta^2 and over sphere-wall
    overlaps of the domain box of 1/2 knWall delta^2 (the linear spring of
    the DEM; tangential springs are not counted: a state written by
    checks.writeState carries no tangential history)."""
    x, r = s["x"], s["radius"]
    e = 0.0
    for i in range(len(x) - 1):
        dist = np.linalg.norm(x[i + 1:] - x[i], axis=1)
        delta = r[i + 1:] + r[i] - dist
        e += 0.5 * kn * float(np.sum(np.square(delta[delta > 0])))
    lo = np.asarray(boxMin) - (x - r[:, None])
    hi = (x + r[:, None]) - np.asarray(boxMax)
    for dd in (lo, hi):
        e += 0.5 * knWall * float(np.sum(np.square(dd[dd > 0])))
    return e
