#!/usr/bin/python3
"""The fidelity ladder: what each setting costs and what it changes.

usage: fidelityLadder.py [--quick | --full] [--out DIR] [--only LADDER ...]
                         [--U 0.4] [--spinup T] [--window T] [--list]

Runs the reference scene (tutorials/liquidFluidisedBed, from its settled
packing), the settling sphere (tutorials/settlingSphere) and a DEM-only
collision case at a ladder of settings, one setting changed per run, and
records for every run its wall time, cost per simulated second and per DEM
step (the solver's own timing split), and the error of the quantities that
matter against the ladder's reference run (the finest setting) or the
analytic value where there is one:

  bed        bed pressure drop (also against the plateau N Wb/A = 1798 Pa),
             bed height and voidage, particle velocity variance (x and y)
  settling   terminal velocity and t95 against the ODE of the same drag law
  collision  measured restitution (particle-particle, particle-wall) against
             the dashpot's analytic value, and the liquid law e_dry(1-10/St)

Ladders (one setting changed from the base run of each case):
  demStep           DEM step t_c/10 .. t_c/100 (2.5e-6 .. 2.5e-7 s; t_c = 24.4 us
                    pair, 34.4 us wall); collision case and bed
  couplingInterval  fluid steps per coupling step 1, 2, 4, 8 (DEM steps per
                    force evaluation 500 .. 4000)
  fluidStep         fluid step 1e-4 .. 1e-3 s (DEM steps per fluid step 200 .. 2000,
                    Courant number in the CSV); bed and settling sphere
  mesh              cell size d, 2d (Table 1), 4d (bed); 2d, 3d, 6d (settling)
  voidage           dividedVolume / particleCentre, with and without smoothing
  forceSet          gas CCDM, liquid CCDM, liquid less one effect each
                    (pressure-gradient -> buoyancy only, added mass, Magnus,
                    viscous torque, liquid restitution); the noise floor: the
                    reference again with a round-off perturbation
  cost              the cost of each effect per DEM step: no forces, drag only,
                    drag + buoyancy + one liquid effect, from the same state
  contactLaw        Hertz-Mindlin at the linear law's contact time: E chosen
                    per pair so that t_c at characteristicVelocity 0.1 m/s
                    and e equal the linear law's (24.4 / 34.4 us, 0.862 /
                    0.900); bed (liquid forces, dry collisions) against the
                    linear law, with its own noise floor; the collisions; the
                    DEM alone on the settled bed (CPU per particle-step).
                    In --quick only when asked for (--only contactLaw).
  lubrication       the squeeze-film force (h_co = R/10, h_r = R/1000) beside the
                    dry law, and beside the liquid restitution, against the liquid
                    CCDM's Stokes-number restitution; only when asked for
                    (--only lubrication).

Output (in --out, default build/fidelityLadder/<mode>): results.csv (one row
per run), error_vs_walltime.png (Pareto front marked), summary.md (the
tables of doc/fidelity.md), runs/<name>/ (the cases and their logs).

Modes: --quick (CI: a handful of very short runs, a few minutes on one core),
default (the whole ladder with short windows), --full (the whole ladder with
a spin-up and long windows; duration: doc/fidelity.md).
"""
import argparse
import csv
import glob
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, os.path.join(TOP, "tutorials", "python"))
from ccdmPost import bed, foam, particles, physics  # noqa: E402

BED_TUTORIAL = os.path.join(TOP, "tutorials", "liquidFluidisedBed")
SETTLING_TUTORIAL = os.path.join(TOP, "tutorials", "settlingSphere")
PACKING = os.path.join(BED_TUTORIAL, "packing", "settled", "particles")
SCENE = physics.Scene()

# Contact times of Table 1 (doc/dem.md section 1.1, doc/reference-values.md
# section "Contacts"; ccdmSceneAdvisor prints them)
TC_PAIR, TC_WALL = 24.36e-6, 34.43e-6
E_DRY_PAIR, E_DRY_WALL = 0.8617, 0.9001

TURBULENCE = """FoamFile { version 2.0; format ascii; class dictionary; location "constant"; object turbulenceProperties; }
simulationType laminar;
"""

# --------------------------------------------------------------------------
# Editing case dictionaries


def sub(path, pattern, repl, count=1, flags=re.M):
    """Regex replace in a file; fails loudly if the pattern is absent."""
    with open(path) as f:
        txt = f.read()
    new, n = re.subn(pattern, repl, txt, count=count, flags=flags)
    if n == 0:
        raise RuntimeError("%s: no match for %r" % (path, pattern))
    with open(path, "w") as f:
        f.write(new)


def set_top(path, key, value):
    """Set (or add) a top-level 'key value;' entry."""
    with open(path) as f:
        txt = f.read()
    if re.search(r"^%s\s" % re.escape(key), txt, flags=re.M):
        sub(path, r"^(%s\s+)[^;]*;" % re.escape(key), r"\g<1>%s;" % value)
    else:
        with open(path, "a") as f:
            f.write("\n%s %s;\n" % (key, value))


def set_forces(case, forces_block, damping=None):
    """Replace couplingProperties' force list (the preset #include or a forces{})."""
    p = os.path.join(case, "constant", "couplingProperties")
    with open(p) as f:
        txt = f.read()
    txt = re.sub(r'^#include\s+"[^"]*caseDicts/[^"]*"\s*$', "", txt, flags=re.M)
    txt = re.sub(r"^forces\s*\{(?:[^{}]|\{[^{}]*\})*\}\s*$", "", txt, flags=re.M)
    txt = re.sub(r"^collisionDamping\s+\w+;\s*$", "", txt, flags=re.M)
    txt += "\nforces\n{\n%s\n}\n" % forces_block
    if damping:
        txt += "collisionDamping %s;\n" % damping
    with open(p, "w") as f:
        f.write(txt)


LIQUID = {
    "DiFeliceDrag": "DiFeliceDrag { }",
    "pressureGradient": "pressureGradient { }",
    "addedMass": "addedMass { Ca 0.5; implicit true; }",
    "MagnusLift": "MagnusLift { }",
    "viscousTorque": "viscousTorque { }",
}


def liquid_less(name):
    """The liquid CCDM without one effect; without the pressure-gradient force
    the buoyancy stays (only the fluid-acceleration part goes)."""
    def edit(case):
        if name == "liquidRestitution":
            set_forces(case, "\n".join(LIQUID.values()), damping="dry")
            return
        fs = [v for k, v in LIQUID.items() if k != name]
        if name == "pressureGradient":
            fs.append("buoyancy { }")
        set_forces(case, "\n".join(fs), damping="liquid")
    return edit


def force_list(*names, damping="dry"):
    def edit(case):
        block = {"buoyancy": "buoyancy { }", **LIQUID}
        set_forces(case, "\n".join(block[n] for n in names), damping=damping)
    return edit


def preset(model):
    def edit(case):
        p = os.path.join(case, "constant", "couplingProperties")
        sub(p, r'caseDicts/(gas|liquid)CCDM"', 'caseDicts/%sCCDM"' % model)
    return edit


def dem_step(dt):
    def edit(case):
        set_top(os.path.join(case, "constant", "demProperties"), "dt", "%g" % dt)
    return edit


def fluid_step(dT):
    def edit(case):
        set_top(os.path.join(case, "system", "controlDict"), "deltaT", "%g" % dT)
    return edit


def coupling_interval(n):
    def edit(case):
        set_top(os.path.join(case, "constant", "couplingProperties"), "couplingInterval", "%d" % n)
    return edit


def voidage(model, smoothing):
    def edit(case):
        p = os.path.join(case, "constant", "couplingProperties")
        sub(p, r"(^\s*model\s+)\w+;", r"\g<1>%s;" % model)
        if model == "particleCentre":
            # the ladder measures what the centre voidage does where the solver
            # refuses it by default (particles > 0.1 of a cell): opt in
            sub(p, r"(^\s*model\s+particleCentre;)", r"\g<1>\n    allowLargeParticles true;")
        sm = "{ model diffusion; length 7.5e-3; }" if smoothing else "{ model none; }"
        sub(p, r"smoothing\s*\{[^}]*\}", "smoothing   %s" % sm)
    return edit


def mesh_cells(nx, ny, nz):
    def edit(case):
        p = os.path.join(case, "system", "blockMeshDict")
        sub(p, r"\(\s*\d+\s+\d+\s+\d+\s*\)\s*simpleGrading", "(%d %d %d) simpleGrading" % (nx, ny, nz))
    return edit


def perturb_pressure_tolerance(case):
    # a round-off perturbation of the reference: the chaotic bed's spread
    # between two runs that should agree, i.e. the noise floor of the errors
    sub(os.path.join(case, "system", "fvSolution"), r"(p_rgh\s*\{[^}]*tolerance\s+)1e-8", r"\g<1>1e-9")


def pin_bed_base(case):
    """The bed's base settings, written out so that the ladder does not move
    when the tutorial's defaults do: Table 1 (DEM step 5e-7 s, 1 cm cells),
    fluid step 2.5e-4 s (500 DEM steps), coupling every fluid step, divided
    volume with diffusion smoothing (1.5 d), the liquid CCDM preset."""
    set_top(os.path.join(case, "constant", "demProperties"), "dt", "5e-7")
    set_top(os.path.join(case, "system", "controlDict"), "deltaT", "2.5e-4")
    mesh_cells(20, 100, 1)(case)
    p = os.path.join(case, "constant", "couplingProperties")
    txt = open(p).read()
    txt = re.sub(r"^couplingInterval\s+\d+;\s*$", "", txt, flags=re.M)
    open(p, "w").write(txt)
    voidage("dividedVolume", True)(case)
    # the liquid preset itself (etc/caseDicts/liquidCCDM), no local forces
    txt = open(p).read()
    txt = re.sub(r'^#include\s+"[^"]*caseDicts/[^"]*"\s*$', "", txt, flags=re.M)
    txt = re.sub(r"^forces\s*\{(?:[^{}]|\{[^{}]*\})*\}\s*$", "", txt, flags=re.M)
    txt = re.sub(r"^collisionDamping\s+\w+;\s*$", "", txt, flags=re.M)
    txt += '\n#include "$CCDM_PROJECT_DIR/etc/caseDicts/liquidCCDM"\n'
    open(p, "w").write(txt)


def pin_settling_base(case):
    """The settling sphere's base: fluid step 5e-4 s, 3 x 15 x 3 cells (6 d),
    divided volume, drag + pressure gradient + added mass."""
    set_top(os.path.join(case, "constant", "demProperties"), "dt", "5e-7")
    set_top(os.path.join(case, "system", "controlDict"), "deltaT", "5e-4")
    mesh_cells(3, 15, 3)(case)
    p = os.path.join(case, "constant", "couplingProperties")
    sub(p, r"(^\s*model\s+)\w+;", r"\g<1>dividedVolume;")
    set_forces(case, "\n".join((LIQUID["DiFeliceDrag"], LIQUID["pressureGradient"], LIQUID["addedMass"])))


def compose(*edits):
    def edit(case):
        for e in edits:
            e(case)
    return edit


# --------------------------------------------------------------------------
# Hertz-Mindlin at the linear law's contact time (ladder contactLaw)

HERTZ_V = 0.1      # characteristicVelocity [m/s]: the collisions' impact speed
POISSON = 0.25     # glass (doc/dem.md section 1.7)
KN, ETA = 1.5e6, 1.1   # Table 1's linear law (doc/dem.md section 1.1)


def linear_contact(m_eff, kn=KN, eta=ETA):
    """Contact time and dry restitution of the linear spring-dashpot
    (doc/dem.md section 1.1)."""
    tc = math.pi/math.sqrt(kn/m_eff - (eta/(2*m_eff))**2)
    zeta = eta/(2*math.sqrt(m_eff*kn))
    return tc, math.exp(-math.pi*zeta/math.sqrt(1 - zeta*zeta))


def hertz_tau(e, h=1e-4):
    """Duration of the dimensionless Hertz collision with the Tsuji damping
    of restitution e, x'' = -x^(3/2) - sqrt(5) |beta| x^(1/4) x', x(0) = 0,
    x'(0) = 1, beta = ln e/sqrt(ln^2 e + pi^2) (doc/dem.md section 1.7):
    t_c = tau (m*/K)^(2/5) v^(-1/5), K = 4/3 E* sqrt(R*). RK4, the end
    interpolated in the last step."""
    le = math.log(e)
    b = math.sqrt(5)*abs(le/math.sqrt(le*le + math.pi**2))

    def acc(x, u):
        xp = max(x, 0.0)
        return -xp**1.5 - b*xp**0.25*u
    x, u, t = 0.0, 1.0, 0.0
    while True:
        k1x, k1u = u, acc(x, u)
        k2x, k2u = u + h/2*k1u, acc(x + h/2*k1x, u + h/2*k1u)
        k3x, k3u = u + h/2*k2u, acc(x + h/2*k2x, u + h/2*k2u)
        k4x, k4u = u + h*k3u, acc(x + h*k3x, u + h*k3u)
        xn = x + h/6*(k1x + 2*k2x + 2*k3x + k4x)
        un = u + h/6*(k1u + 2*k2u + 2*k3u + k4u)
        if xn <= 0 and t > 0:
            return t + h*x/(x - xn)
        x, u, t = xn, un, t + h


def hertz_contacts():
    """Per pair (name, Young's modulus E, restitution e, t_c): the
    Hertz-Mindlin contact whose t_c at HERTZ_V and e are the linear law's,
    for the reference spheres (m* = m/2, R* = r/2 for a pair; m, r for the
    wall; the same E and nu on both sides: E* = E/(2 (1 - nu^2)))."""
    m = SCENE.rho_p*SCENE.vp
    r = SCENE.d/2
    out = []
    for pair, m_eff, r_eff in (("glass-glass", m/2, r/2), ("glass-wall", m, r)):
        tc, e = linear_contact(m_eff)
        k = m_eff*(hertz_tau(e)/(tc*HERTZ_V**0.2))**2.5
        e_star = k/(4.0/3.0*math.sqrt(r_eff))
        out.append((pair, 2*(1 - POISSON**2)*e_star, e, tc))
    return out


def hertz_entry(E, e):
    return ("law hertzMindlin; youngsModulus %.8g; poissonsRatio %g; restitution %.8g; friction 0.3;"
            % (E, POISSON, e))


def hertz_law(case):
    """The case's contacts as Hertz-Mindlin at the linear law's t_c and e."""
    p = os.path.join(case, "constant", "demProperties")
    for pair, E, e, _ in hertz_contacts():
        sub(p, r"^(\s*%s\s*)\{[^}]*\}" % re.escape(pair), r"\g<1>{ %s }" % hertz_entry(E, e))
    set_top(p, "characteristicVelocity", "%g" % HERTZ_V)


# Squeeze-film lubrication (doc/dem.md section 1.10) beside the dry law: cut-off R/10, roughness
# R/1000 for the Table 1 spheres (R = 2.5 mm), the values of section 1.10's rebound study
LUBRICATION = "lubrication true; lubricationCutoff 2.5e-4; lubricationRoughness 2.5e-6;"


def lubrication_film(case):
    """Every contact pair of the case with the lubrication film added."""
    p = os.path.join(case, "constant", "demProperties")
    for pair in ("glass-glass", "glass-wall"):
        sub(p, r"^(\s*%s\s*)\{([^}]*)\}" % re.escape(pair), r"\g<1>{\g<2> %s }" % LUBRICATION)


def scene_check_contact_times(log):
    """The DEM scene check's t_c per contact (demCloud::checkScene)."""
    try:
        txt = open(log).read()
    except OSError:
        return {}
    return {m.group(1): float(m.group(2)) for m in
            re.finditer(r"contact (\S+) \(law \w+\): t_c = (\S+) s", txt)}


# --------------------------------------------------------------------------
# Running


def wait_for(app):
    """Another part may be relinking the application: wait up to 2 min."""
    if app not in ("ccdmFoam", "demFoam", "ccdmSceneAdvisor"):
        return
    path = os.path.join(TOP, "platforms", "bin", app)
    for _ in range(24):
        if os.access(path, os.X_OK):
            return
        time.sleep(5)


def sh(cmd, cwd, log):
    """Run a shell command in the run-time environment; (rc, wall seconds)."""
    # a library relinked under a running study (a rebuild of the tree) shows
    # as a failed dynamic link, exit 127: wait for the build and retry (10 min)
    for attempt in range(21):
        wait_for(cmd.split()[0])
        t0 = time.time()
        with open(os.path.join(cwd, log), "w") as f:
            rc = subprocess.call(["bash", "-c", ". '%s/etc/bashrc' && %s" % (TOP, cmd)],
                                 cwd=cwd, stdout=f, stderr=subprocess.STDOUT)
        wall = time.time() - t0
        if rc != 127 or attempt == 20 or not re.search(
                r"symbol lookup error|error while loading shared libraries", open(os.path.join(cwd, log)).read()):
            return rc, wall
        print("fidelityLadder: %s: the binaries are being rebuilt, waiting 30 s" % cmd.split()[0], flush=True)
        time.sleep(30)
    return rc, wall


def copy_case(src, dst):
    if os.path.exists(dst):
        shutil.rmtree(dst)
    os.makedirs(dst)
    for d in ("0.orig", "constant", "system"):
        shutil.copytree(os.path.join(src, d), os.path.join(dst, d))
    shutil.rmtree(os.path.join(dst, "constant", "polyMesh"), ignore_errors=True)
    tp = os.path.join(dst, "constant", "turbulenceProperties")
    if not os.path.exists(tp):
        with open(tp, "w") as f:
            f.write(TURBULENCE)


def timing(log):
    """The solver's timing summary (particleFluidCoupling::writeTimingSummary)."""
    out = {}
    try:
        txt = open(log).read()
    except OSError:
        return out
    m = re.search(r"simulated (\S+) s in (\d+) fluid steps, (\d+) coupling steps, (\d+) DEM steps", txt)
    if m:
        out["sim_s"], out["n_fluid"], out["n_coupling"], out["n_dem"] = (
            float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4)))
    # the split is CPU time of the rank (older solvers: wall time); CPU time
    # is the figure to compare on a shared machine (less disturbed by others)
    m = re.search(r"(?:CPU|wall) s per simulated s: total (\S+), DEM (\S+) \(of which the fluid-force hook (\S+)\)"
                  r", coupling (\S+) \(voidage (\S+), sampling (\S+), forces (\S+), sources (\S+)\), fluid (\S+)",
                  txt)
    # the largest Courant number the solver logged (at its log intervals)
    co = [float(c) for c in re.findall(r"\| .*?Courant (\S+) \|", txt)]
    if co:
        out["courant"] = max(co)
    w = re.search(r"wall clock (\S+) s per simulated s\)", txt)
    if w:
        out["clockPerSim"] = float(w.group(1))
    if m:
        keys = ("total", "dem", "hook", "coupling", "voidage", "sampling", "forces", "sources", "fluid")
        for k, v in zip(keys, m.groups()):
            out["cost_" + k] = float(v.rstrip(","))
    return out


class Ladder:
    def __init__(self, args):
        self.a = args
        self.out = os.path.abspath(args.out)
        self.runs_dir = os.path.join(self.out, "runs")
        os.makedirs(self.runs_dir, exist_ok=True)
        self.rows = []

    # ---- the fluidised bed

    def bed_start(self):
        """The particles every bed run starts from: the tutorial's settled
        packing, or (with --spinup) the state after a spin-up run at U."""
        if not os.path.isfile(os.path.join(PACKING, "state")):
            print("fidelityLadder: %s missing: making the packing (tutorials/liquidFluidisedBed/"
                  "packing/Allrun, demFoam, ~5-10 min)" % PACKING, flush=True)
            rc, _ = sh("'%s/packing/Allrun'" % BED_TUTORIAL, BED_TUTORIAL, "log.fidelityLadder.packing")
            if rc != 0:
                sys.exit("fidelityLadder: the packing failed (see %s/log.fidelityLadder.packing)" % BED_TUTORIAL)
        self.start_fields = None
        if self.a.spinup <= 0:
            return PACKING
        spin = os.path.join(self.out, "spinup_U%g_T%g" % (self.a.U, self.a.spinup))
        state = os.path.join(spin, "final", "particles")
        if os.path.isfile(os.path.join(state, "state")):
            self.start_fields = spin
            return state
        print("fidelityLadder: spin-up, liquid CCDM at U = %g m/s for %g s" % (self.a.U, self.a.spinup), flush=True)
        self.prepare_bed(spin, PACKING, lambda c: None, self.a.spinup, self.a.spinup)
        rc, wall = sh("ccdmFoam", spin, "log.ccdmFoam")
        if rc != 0:
            sys.exit("fidelityLadder: the spin-up failed (see %s/log.ccdmFoam)" % spin)
        last = max(foam.time_dirs(spin))[1]
        shutil.copytree(os.path.join(last, "particles"), state)
        print("fidelityLadder: spin-up done in %.0f s" % wall, flush=True)
        self.start_fields = spin
        return state

    def prepare_bed(self, case, start, edit, end_time, write_interval):
        copy_case(BED_TUTORIAL, case)
        cd = os.path.join(case, "system", "controlDict")
        set_top(cd, "endTime", "%g" % end_time)
        set_top(cd, "writeInterval", "%g" % write_interval)
        pin_bed_base(case)
        edit(case)
        rc, _ = sh("blockMesh", case, "log.blockMesh")
        if rc != 0:
            raise RuntimeError("blockMesh failed in %s" % case)
        shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
        u = os.path.join(case, "0", "U")
        sub(u, r"(inlet\s*\{[^}]*uniform\s*)\([^)]*\)", r"\g<1>(0 %g 0)" % self.a.U, flags=re.S)
        shutil.copytree(start, os.path.join(case, "0", "particles"))
        if getattr(self, "start_fields", None) and start != PACKING:
            self.start_fluid(case)

    def start_fluid(self, case):
        """The fluid of the spin-up's last time: copied on the same mesh,
        mapped (mapFields -consistent) on another; only U and p_rgh (the
        solver derives the rest)."""
        spin = self.start_fields
        last = max(foam.time_dirs(spin))[1]
        same = open(os.path.join(case, "system", "blockMeshDict")).read() == \
            open(os.path.join(spin, "system", "blockMeshDict")).read()
        if same:
            for fld in ("U", "p_rgh"):
                shutil.copy(os.path.join(last, fld), os.path.join(case, "0", fld))
            return
        rc, _ = sh("mapFields '%s' -sourceTime latestTime -consistent" % spin,
                   case, "log.mapFields")
        if rc != 0:
            raise RuntimeError("mapFields failed in %s" % case)
        # mapFields maps every field of the source; keep U and p_rgh as on
        # the same mesh (the solver makes the others from the particles)
        for p in glob.glob(os.path.join(case, "0", "*")):
            if os.path.isfile(p) and os.path.basename(p) not in ("U", "p_rgh"):
                os.remove(p)

    def bed_run(self, ladder, name, setting, value, edit, ref=None):
        case = os.path.join(self.runs_dir, "bed_" + name)
        row = dict(case="bed", ladder=ladder, run=name, setting=setting, value=value, reference=ref or "")
        # the cost ladder: short runs from the same state, repeated, the
        # fastest kept (the machine is shared: the minimum is the least
        # disturbed measurement)
        cost = ladder == "cost"
        window = self.a.cost_window if cost else self.a.window
        repeats = self.a.cost_repeats if cost else 1
        try:
            best = None
            for _ in range(repeats):
                self.prepare_bed(case, self.start, edit, window, window/self.a.frames)
                rc, wall = sh("ccdmFoam", case, "log.ccdmFoam")
                if rc != 0:
                    raise RuntimeError("ccdmFoam exit %d" % rc)
                t = timing(os.path.join(case, "log.ccdmFoam"))
                t["wall_s"] = wall
                if best is None or t.get("cost_total", 1e30) < best.get("cost_total", 1e30):
                    best = t
            row.update(best)
            row["repeats"] = repeats
            tcs = scene_check_contact_times(os.path.join(case, "log.ccdmFoam"))
            row["tContactPair"], row["tContactWall"] = tcs.get("glass-glass"), tcs.get("glass-wall")
            if not cost:
                row.update(self.measure_bed(case, window))
            row["status"] = "ok"
        except Exception as e:  # record it and go on with the ladder
            row["status"] = "failed: %s" % e
        self.add(row)

    def measure_bed(self, case, window):
        """Means over the second half of the window."""
        t, dp = bed.pressure_drop(case)
        half = window/2
        sel = t >= half - 1e-12
        out = {"dp_Pa": float(np.mean(dp[sel]))}
        fr = [f for f in particles.frames(case) if f.time >= half - 1e-12]
        if not fr:
            raise RuntimeError("no particle frames in the second half")
        H = [bed.bed_height(f.x[:, 1]) for f in fr]
        out["bedHeight_m"] = float(np.mean(H))
        out["bedVoidage"] = float(np.mean([bed.bed_voidage(f.x[:, 1]) for f in fr]))
        out["varUx"] = float(np.mean([np.var(f.v[:, 0]) for f in fr]))
        out["varUy"] = float(np.mean([np.var(f.v[:, 1]) for f in fr]))
        out["spinRms"] = float(np.mean([math.sqrt(np.mean(np.sum(f.omega**2, axis=1))) for f in fr]))
        out["dpPlateauErr"] = abs(out["dp_Pa"] - SCENE.plateau)/SCENE.plateau
        return out

    # ---- the settling sphere

    def settling_run(self, ladder, name, setting, value, edit, ref=None):
        case = os.path.join(self.runs_dir, "settling_" + name)
        row = dict(case="settling", ladder=ladder, run=name, setting=setting, value=value, reference=ref or "")
        try:
            copy_case(SETTLING_TUTORIAL, case)
            set_top(os.path.join(case, "system", "controlDict"), "endTime", "%g" % self.a.settle_time)
            pin_settling_base(case)
            edit(case)
            rc, _ = sh("blockMesh", case, "log.blockMesh")
            if rc != 0:
                raise RuntimeError("blockMesh failed")
            shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
            rc, wall = sh("ccdmFoam", case, "log.ccdmFoam")
            row["wall_s"] = wall
            if rc != 0:
                raise RuntimeError("ccdmFoam exit %d" % rc)
            row.update(timing(os.path.join(case, "log.ccdmFoam")))
            row.update(self.measure_settling(case))
            row["status"] = "ok"
        except Exception as e:
            row["status"] = "failed: %s" % e
        self.add(row)

    def measure_settling(self, case):
        fr = particles.frames(case)
        t = np.array([f.time for f in fr]) - fr[0].time
        u = np.array([-f.v[0, 1] for f in fr])
        cp = os.path.join(case, "constant", "couplingProperties")
        ca = 0.5 if re.search(r"^\s*addedMass\s*\{", open(cp).read(), flags=re.M) else 0.0
        tt, uu, _ = physics.settling_ode(SCENE, ca, t[-1] + 1e-3)
        ut, _ = physics.terminal_velocity(SCENE)
        u_ode_end = float(np.interp(t[-1], tt, uu))
        out = {"uEnd": float(u[-1]), "uEndODE": u_ode_end,
               "uTerminalErr": abs(u[-1] - u_ode_end)/u_ode_end}
        t95, t95o = physics.crossing_time(t, u, 0.95*ut), physics.crossing_time(tt, uu, 0.95*ut)
        if t95 is not None and t95o is not None and np.isfinite(t95) and np.isfinite(t95o):
            out["t95"], out["t95ODE"], out["t95Err"] = t95, t95o, abs(t95 - t95o)/t95o
        return out

    # ---- the DEM-only collision case

    def collision_run(self, ladder, name, setting, value, dt, v=0.1, damping="dry", law="linear"):
        case = os.path.join(self.runs_dir, "collision_" + name)
        row = dict(case="collision", ladder=ladder, run=name, setting=setting, value=value,
                   reference="analytic")
        try:
            write_collision_case(case, dt, v, damping, law)
            rc, wall = sh("demFoam", case, "log.demFoam")
            row["wall_s"] = wall
            if rc != 0:
                raise RuntimeError("demFoam exit %d" % rc)
            last = max(foam.time_dirs(case))[1]
            f = particles.read_frame(os.path.join(last, "particles", "particles.vtp"))
            e_pair = (f.v[1, 0] - f.v[0, 0])/(2*v)
            e_wall = f.v[2, 1]/v
            sim = float(os.path.basename(last))
            row.update(dict(sim_s=sim, n_dem=int(round(sim/dt)), impactVelocity=v,
                            ePair=e_pair, eWall=e_wall))
            if damping == "dry":
                ep, ew = E_DRY_PAIR, E_DRY_WALL
            else:
                # St = (Re/9) rho_p/rho_f with the normal impact speed (pair: the
                # relative speed 2v); e = e_dry (1 - 10/St)
                st = lambda vn: SCENE.rho_p*SCENE.d*vn/(9*SCENE.mu)
                ep = E_DRY_PAIR*max(0.0, 1 - 10/st(2*v))
                ew = E_DRY_WALL*max(0.0, 1 - 10/st(v))
            row.update(dict(ePairExpected=ep, eWallExpected=ew,
                            ePairErr=abs(e_pair - ep)/max(ep, 1e-3), eWallErr=abs(e_wall - ew)/max(ew, 1e-3)))
            row["status"] = "ok"
        except Exception as e:
            row["status"] = "failed: %s" % e
        self.add(row)

    # ---- the DEM alone on the settled bed: the contact law's cost

    def dem_cost_run(self, ladder, name, setting, edit, sims=(0.01, 0.04)):
        """demFoam on the settled packing (1600 spheres, ~3200 contacts, at
        rest): CPU s per particle-step from the difference of two runs of
        `sims` seconds (the process's CPU time, so start-up and reading
        cancel)."""
        import resource
        case = os.path.join(self.runs_dir, "demBed_" + name)
        row = dict(case="demBed", ladder=ladder, run=name, setting=setting, value="", reference="")
        try:
            cpu = []
            for sim in sims:
                if os.path.exists(case):
                    shutil.rmtree(case)
                os.makedirs(os.path.join(case, "0"))
                for d in ("constant", "system"):
                    shutil.copytree(os.path.join(BED_TUTORIAL, "packing", d), os.path.join(case, d))
                cd = os.path.join(case, "system", "controlDict")
                set_top(cd, "endTime", "%g" % sim)
                set_top(cd, "writeInterval", "%g" % sim)
                shutil.copytree(PACKING, os.path.join(case, "0", "particles"))
                edit(case)
                before = resource.getrusage(resource.RUSAGE_CHILDREN)
                rc, wall = sh("demFoam", case, "log.demFoam")
                after = resource.getrusage(resource.RUSAGE_CHILDREN)
                if rc != 0:
                    raise RuntimeError("demFoam exit %d" % rc)
                cpu.append((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime))
            n_dem = int(round((sims[1] - sims[0])/5e-7))
            row.update(dict(cpu_s=cpu[1] - cpu[0], wall_s=wall, sim_s=sims[1] - sims[0], n_dem=n_dem,
                            repeats=1, nsPerParticleStep=1e9*(cpu[1] - cpu[0])/(n_dem*SCENE.n)))
            tcs = scene_check_contact_times(os.path.join(case, "log.demFoam"))
            row["tContactPair"], row["tContactWall"] = tcs.get("glass-glass"), tcs.get("glass-wall")
            row["status"] = "ok"
        except Exception as e:
            row["status"] = "failed: %s" % e
        self.add(row)

    def keep_fastest_dem_cost(self):
        """Of the interleaved DEM-only repeats, the fastest of each law (the
        least disturbed on a shared machine), with the median and the
        slowest beside it (the spread the load makes)."""
        runs = [r for r in self.rows if r["case"] == "demBed" and r["status"] == "ok"]
        keep = {}
        for r in runs:
            if r["run"] not in keep or r["cpu_s"] < keep[r["run"]]["cpu_s"]:
                keep[r["run"]] = r
        for name, r in keep.items():
            ns = sorted(x["nsPerParticleStep"] for x in runs if x["run"] == name)
            r["repeats"] = len(ns)
            r["nsPerParticleStepMedian"] = ns[len(ns)//2]
            r["nsPerParticleStepMax"] = ns[-1]
        self.rows = [r for r in self.rows if r["case"] != "demBed" or r is keep.get(r["run"])]
        self.write_csv()

    def add(self, row):
        self.rows.append(row)
        cost = row.get("cost_total")
        print("fidelityLadder: %-10s %-18s %-28s %s  wall %6.1f s%s" % (
            row["case"], row["ladder"], row["run"], row["status"][:40], row.get("wall_s", float("nan")),
            ("  (%.0f wall s per simulated s)" % cost) if cost else ""), flush=True)
        self.write_csv()

    # ---- the ladders

    def plan(self):
        q = self.a.quick
        base = lambda c: None
        bed, settle, coll = [], [], []
        # bed: (ladder, name, setting, value, edit, reference run)
        bed.append(("base", "liquid", "liquid CCDM preset (base)", "", base, None))
        if not q:
            bed += [
                ("demStep", "dem2.5e-6", "DEM step t_c/10", 2.5e-6, dem_step(2.5e-6), "dem2.5e-7"),
                ("demStep", "dem1.25e-6", "DEM step t_c/20", 1.25e-6, dem_step(1.25e-6), "dem2.5e-7"),
                ("demStep", "dem2.5e-7", "DEM step t_c/100", 2.5e-7, dem_step(2.5e-7), "dem2.5e-7"),
                ("couplingInterval", "couple2", "couplingInterval 2", 2, coupling_interval(2), "liquid"),
                ("couplingInterval", "couple4", "couplingInterval 4", 4, coupling_interval(4), "liquid"),
                ("couplingInterval", "couple8", "couplingInterval 8", 8, coupling_interval(8), "liquid"),
                ("fluidStep", "dT1e-4", "fluid step 1e-4 s", 1e-4, fluid_step(1e-4), "dT1e-4"),
                ("fluidStep", "dT5e-4", "fluid step 5e-4 s", 5e-4, fluid_step(5e-4), "dT1e-4"),
                ("fluidStep", "dT1e-3", "fluid step 1e-3 s", 1e-3, fluid_step(1e-3), "dT1e-4"),
                ("mesh", "mesh1d", "cells = d (40x200)", 1.0, mesh_cells(40, 200, 1), "mesh1d"),
                ("mesh", "mesh4d", "cells = 4d (10x50)", 4.0, mesh_cells(10, 50, 1), "mesh1d"),
                ("voidage", "dividedNoSmooth", "dividedVolume, no smoothing", "", voidage("dividedVolume", False), "liquid"),
                ("voidage", "centreSmooth", "particleCentre + diffusion", "", voidage("particleCentre", True), "liquid"),
                ("voidage", "centreNoSmooth", "particleCentre, no smoothing", "", voidage("particleCentre", False), "liquid"),
                ("forceSet", "noise", "liquid, p tolerance 1e-9 (noise floor)", "", perturb_pressure_tolerance, "liquid"),
            ]
        bed += [
            ("forceSet", "gas", "gas CCDM (preset)", "", preset("gas"), "liquid"),
            ("forceSet", "noMagnusLift", "liquid less MagnusLift", "", liquid_less("MagnusLift"), "liquid"),
        ]
        if not q:
            bed += [
                ("forceSet", "noPressureGradient", "liquid less pressureGradient (buoyancy kept)", "",
                 liquid_less("pressureGradient"), "liquid"),
                ("forceSet", "noAddedMass", "liquid less addedMass", "", liquid_less("addedMass"), "liquid"),
                ("forceSet", "noViscousTorque", "liquid less viscousTorque", "", liquid_less("viscousTorque"), "liquid"),
                ("forceSet", "dryRestitution", "liquid with dry restitution", "", liquid_less("liquidRestitution"), "liquid"),
            ]
        bed += [
            ("cost", "noForces", "no fluid forces", "", force_list(), None),
            ("cost", "dragOnly", "DiFeliceDrag only", "", force_list("DiFeliceDrag"), None),
        ]
        if not q:
            bed += [
                ("cost", "dragBuoyancy", "drag + buoyancy", "", force_list("DiFeliceDrag", "buoyancy"), None),
                ("cost", "plusPressureGradient", "drag + pressureGradient", "", force_list("DiFeliceDrag", "pressureGradient"), None),
                ("cost", "plusAddedMass", "drag + buoyancy + addedMass", "", force_list("DiFeliceDrag", "buoyancy", "addedMass"), None),
                ("cost", "plusMagnus", "drag + buoyancy + MagnusLift", "", force_list("DiFeliceDrag", "buoyancy", "MagnusLift"), None),
                ("cost", "plusViscousTorque", "drag + buoyancy + viscousTorque", "", force_list("DiFeliceDrag", "buoyancy", "viscousTorque"), None),
                ("cost", "plusLiquidRestitution", "drag + buoyancy, liquid restitution", "", force_list("DiFeliceDrag", "buoyancy", damping="liquid"), None),
                # the presets themselves: the liquid CCDM against the gas CCDM
                ("cost", "gasPreset", "gas CCDM preset", "", preset("gas"), None),
                ("cost", "liquidPreset", "liquid CCDM preset", "", base, None),
            ]
        # Hertz-Mindlin at the linear law's contact time, against the linear
        # law with the same forces and dry collisions (the liquid damping is
        # the linear law's only), and the noise floor of that pair of runs
        law = not q or "contactLaw" in (self.a.only or [])
        self.law_wanted = law and (not self.a.only or "contactLaw" in self.a.only)
        dry = liquid_less("liquidRestitution")
        if law:
            bed += [
                ("contactLaw", "linearDry", "linear law, dry restitution (reference)", "", dry, "linearDry"),
                ("contactLaw", "hertzEqualTc", "Hertz-Mindlin at equal t_c (%g m/s) and e" % HERTZ_V, "",
                 compose(dry, hertz_law), "linearDry"),
                ("contactLaw", "linearDryNoise", "linear law, dry, p tolerance 1e-9 (noise floor)", "",
                 compose(dry, perturb_pressure_tolerance), "linearDry"),
            ]
        # lubrication: the film beside the dry law, and beside the liquid restitution (counts the
        # film twice), against the liquid CCDM's Stokes-number restitution (the base)
        if self.a.only and "lubrication" in self.a.only:
            bed += [
                ("lubrication", "lubricationDry", "lubrication film beside the dry law", "",
                 compose(dry, lubrication_film), "liquid"),
                ("lubrication", "lubricationAndLiquid", "lubrication film and the liquid restitution", "",
                 compose(base, lubrication_film), "liquid"),
            ]
        # settling sphere: (ladder, name, setting, value, edit)
        settle.append(("base", "settle", "drag + pressureGradient + addedMass, dT 5e-4 (base)", "", base))
        settle.append(("fluidStep", "settle_dT2e-3", "fluid step 2e-3 s", 2e-3, fluid_step(2e-3)))
        if not q:
            settle += [
                ("fluidStep", "settle_dT1e-4", "fluid step 1e-4 s", 1e-4, fluid_step(1e-4)),
                ("fluidStep", "settle_dT1e-3", "fluid step 1e-3 s", 1e-3, fluid_step(1e-3)),
                ("mesh", "settle_mesh3d", "cells = 3d (6x30x6)", 3.0, mesh_cells(6, 30, 6)),
                ("mesh", "settle_mesh2d", "cells = 2d (9x45x9)", 2.0, mesh_cells(9, 45, 9)),
                ("voidage", "settle_centre", "particleCentre", "", voidage("particleCentre", False)),
                ("forceSet", "settle_noAddedMass", "less addedMass", "", force_list("DiFeliceDrag", "pressureGradient")),
                ("forceSet", "settle_noPressureGradient", "pressureGradient -> buoyancy", "",
                 force_list("DiFeliceDrag", "buoyancy", "addedMass")),
                ("forceSet", "settle_gas", "gas CCDM (drag + buoyancy)", "", force_list("DiFeliceDrag", "buoyancy")),
            ]
        # collisions: (ladder, name, setting, value, dt, v, damping)
        dts = (2.5e-6, 5e-7) if q else (2.5e-6, 1.25e-6, 5e-7, 2.5e-7, 1e-7)
        for dt in dts:
            coll.append(("demStep", "coll_dt%g" % dt, "DEM step t_c/%.0f (pair), t_c/%.0f (wall)" % (TC_PAIR/dt, TC_WALL/dt),
                         dt, dt, 0.1, "dry"))
        for v in ((0.02, 0.1) if q else (0.01, 0.02, 0.05, 0.1, 0.3)):
            coll.append(("liquidRestitution", "coll_liquid_v%g" % v, "liquid law, impact %g m/s" % v, v, 5e-7, v, "liquid"))
        if law:
            coll.append(("contactLaw", "coll_linear_v0.1", "linear law (reference), impact 0.1 m/s", 0.1,
                         5e-7, 0.1, "dry"))
            for v in (0.02, 0.1, 0.3):
                coll.append(("contactLaw", "coll_hertz_v%g" % v, "Hertz-Mindlin at equal t_c, impact %g m/s" % v,
                             v, 5e-7, v, "dry", "hertzMindlin"))
        only = set(self.a.only or [])
        keep = lambda lad: not only or lad in only or lad == "base"
        kinds = set(self.a.cases or ["bed", "settling", "collision"])
        return ([b for b in bed if keep(b[0])] if "bed" in kinds else [],
                [s for s in settle if keep(s[0])] if "settling" in kinds else [],
                [c for c in coll if keep(c[0])] if "collision" in kinds else [])

    def load_rows(self):
        with open(os.path.join(self.out, "results.csv")) as f:
            for row in csv.DictReader(f):
                r = {}
                for k, v in row.items():
                    if v in ("", None):
                        continue
                    try:
                        r[k] = int(v) if k in ("n_fluid", "n_coupling", "n_dem", "repeats") else float(v)
                    except ValueError:
                        r[k] = v
                    if k in ("case", "ladder", "run", "setting", "reference", "status"):
                        r[k] = v
                r.setdefault("reference", "")
                r.setdefault("setting", "")
                for k in ("errMax", "errBase", "perDemStep_s", "hookPerDemStep_s", "forcesPerDemStep_s"):
                    r.pop(k, None)
                if r["run"] == "liquid":
                    r["reference"] = ""
                self.rows.append(r)

    def reanalyse(self):
        """Errors, plot and summary again from results.csv (no run)."""
        import json
        self.load_rows()
        for r in self.rows:
            # what the logs hold that an older CSV may lack (e.g. courant)
            log = os.path.join(self.runs_dir, "%s_%s" % (r["case"], r["run"]), "log.ccdmFoam")
            if r["case"] in ("bed", "settling") and os.path.isfile(log):
                for k, v in timing(log).items():
                    r.setdefault(k, v)
        for attr, name in (("advisor", "advisor.json"), ("advisor_settling", "advisor_settling.json"),
                           ("advisor_spin", "advisor_measuredSpin.json")):
            js = os.path.join(self.out, name)
            if os.path.exists(js):
                with open(js) as f:
                    setattr(self, attr, json.load(f))
        self.run_advisors(only_missing=True)
        self.errors()
        self.write_csv()
        self.plot()
        self.summary(float("nan"))

    def run(self):
        if self.a.reanalyse:
            return self.reanalyse()
        bed_plan, settle_plan, coll_plan = self.plan()
        if self.a.list:
            for p in bed_plan:
                print("bed       %-18s %s" % (p[0], p[2]))
            for p in settle_plan:
                print("settling  %-18s %s" % (p[0], p[2]))
            for p in coll_plan:
                print("collision %-18s %s" % (p[0], p[2]))
            return
        t0 = time.time()
        if self.a.resume and os.path.exists(os.path.join(self.out, "results.csv")):
            # keep the finished runs of an earlier invocation, run the rest
            self.load_rows()
            self.rows = [r for r in self.rows if r.get("status") == "ok"]
            done = set(r["run"] for r in self.rows)
            coll_plan = [p for p in coll_plan if p[1] not in done]
            settle_plan = [p for p in settle_plan if p[1] not in done]
            # (bed runs kept only make sense with the same --U, --spinup, --window)
            bed_plan = [p for p in bed_plan if p[1] not in done]
            print("fidelityLadder: resuming: %d runs kept, %d to run"
                  % (len(self.rows), len(coll_plan) + len(settle_plan) + len(bed_plan)), flush=True)
        for c in coll_plan:
            self.collision_run(*c)
        if self.law_wanted and "collision" in set(self.a.cases or ["collision"]) \
                and not any(r["case"] == "demBed" for r in self.rows):
            # interleaved, so that both laws see the same machine load
            for _ in range(self.a.cost_repeats):
                self.dem_cost_run("contactLaw", "linear", "DEM only, linear law", lambda c: None)
                self.dem_cost_run("contactLaw", "hertz", "DEM only, Hertz-Mindlin at equal t_c", hertz_law)
            self.keep_fastest_dem_cost()
        for s in settle_plan:
            self.settling_run(*s, ref="settle_ODE")
        if bed_plan:
            self.start = self.bed_start()
            for b in bed_plan:
                self.bed_run(*b)
        self.run_advisors()
        self.errors()
        self.write_csv()
        self.plot()
        self.summary(time.time() - t0)

    def run_advisors(self, only_missing=False):
        """The advisor on the base bed (its start state), on the base bed
        with the spin measured in it (-spin), and on the settling sphere."""
        bed_case = os.path.join(self.runs_dir, "bed_liquid")
        settle_case = os.path.join(self.runs_dir, "settling_settle")
        if os.path.isdir(bed_case) and not (only_missing and getattr(self, "advisor", None)):
            self.advisor = self.run_advisor(bed_case, "advisor.json")
        spin = next((r.get("spinRms") for r in self.rows if r.get("run") == "liquid"), None)
        if os.path.isdir(bed_case) and isinstance(spin, float) and \
                not (only_missing and getattr(self, "advisor_spin", None)):
            self.advisor_spin = self.run_advisor(bed_case, "advisor_measuredSpin.json", "-spin %g" % spin)
        if os.path.isdir(settle_case) and not (only_missing and getattr(self, "advisor_settling", None)):
            self.advisor_settling = self.run_advisor(settle_case, "advisor_settling.json")

    def run_advisor(self, case, name="advisor.json", options=""):
        """ccdmSceneAdvisor on a case (its start state), as JSON."""
        js = os.path.join(self.out, name)
        rc, _ = sh("ccdmSceneAdvisor %s -json '%s'" % (options, js), case, "log.ccdmSceneAdvisor")
        if rc != 0 or not os.path.exists(js):
            print("fidelityLadder: ccdmSceneAdvisor failed (see %s/log.ccdmSceneAdvisor)" % case)
            return None
        import json
        with open(js) as f:
            return json.load(f)

    BUDGETS = (0.01, 0.02, 0.05, 0.10, 0.20)

    def recommendations(self):
        """Per case and numerical ladder, the cheapest setting (by the
        solver's wall s per simulated s, else the wall time) whose largest
        error is within each budget. Bed: errors against the ladder's
        reference run, the base included (the reference itself: 0)."""
        lines = ["", "Cheapest setting within each error budget (largest relative error of the measured "
                 "quantities; '-': none measured within it; bed errors below the noise floor are not resolved):", "",
                 "| case | ladder | " + " | ".join("<= %g %%" % (100*b) for b in self.BUDGETS) + " |",
                 "|---|---|" + "---|"*len(self.BUDGETS)]
        def cost(r):
            # the collisions' wall time is start-up: their cost is the DEM steps
            if r["case"] == "collision" and r.get("n_dem") and r.get("sim_s"):
                return r["n_dem"]/r["sim_s"]
            return r.get("cost_total") or r.get("wallPerSim") or r.get("wall_s") or 1e30
        label = lambda r: "base" if r["ladder"] == "base" else r["setting"]
        byname = {r["run"]: r for r in self.rows}
        for case in ("bed", "settling", "collision"):
            for lad in ("demStep", "couplingInterval", "fluidStep", "mesh", "voidage"):
                members = [r for r in self.rows if r["case"] == case and r["ladder"] == lad and r["status"] == "ok"]
                if not members:
                    continue
                cand = []
                if case == "bed":
                    ref = byname.get(members[0]["reference"])
                    base = byname.get("liquid")
                    for r in members + ([base] if base and base not in members else []):
                        e = 0.0 if r is ref else self.bed_err(r, ref)
                        if e is not None:
                            cand.append((r, e))
                else:
                    base = byname.get("settle") if case == "settling" else None
                    for r in members + ([base] if base else []):
                        if "errMax" in r:
                            cand.append((r, r["errMax"]))
                cells = []
                for b in self.BUDGETS:
                    ok = [r for r, e in cand if e <= b]
                    cells.append(label(min(ok, key=cost)) if ok else "-")
                lines.append("| %s | %s | %s |" % (case, lad, " | ".join(cells)))
        lines += ["", "base: bed = liquid preset, DEM step 5e-7 s, fluid step 2.5e-4 s, couplingInterval 1, "
                  "dx = 2d, dividedVolume + diffusion; settling = drag + pressureGradient + addedMass, "
                  "fluid step 5e-4 s, dx = 6d, dividedVolume."]
        return lines

    def advisor_table(self):
        """The advisor's estimate of each effect beside the measured response
        to switching it off alone (relative change of each quantity against
        the base run): the bed (noise floor: the base rerun with a round-off
        perturbation) and the settling sphere (deterministic)."""
        adv = getattr(self, "advisor", None)
        lines = []
        byname = {r["run"]: r for r in self.rows}
        fmt = lambda r, k: ("%.3g" % r[k]) if isinstance(r.get(k), float) else "-"
        pct = lambda x: ("%.3g %%" % (100*x)) if isinstance(x, (int, float)) and x == x else "-"

        def size(a, eff):
            if not a:
                return None
            e = {v["effect"]: v for v in a["forces"]}.get(eff, {})
            return e.get("relWeight") if eff != "liquidRestitution" else e.get("relDrag")

        if adv:
            spin = getattr(self, "advisor_spin", None)
            noise = byname.get("noise", {})
            pairs = [("pressureGradient", "noPressureGradient"), ("addedMass", "noAddedMass"),
                     ("MagnusLift", "noMagnusLift"), ("viscousTorque", "noViscousTorque"),
                     ("liquidRestitution", "dryRestitution")]
            lines += ["", "Bed: advisor estimates (ccdmSceneAdvisor on the start state; with its assumed spin "
                      "|u_r|/d and with the rms spin measured in the base run) against the measured sensitivity "
                      "(relative change of each quantity when the effect alone is switched off; noise floor: "
                      "the base rerun with a round-off perturbation):", "",
                      "| effect | advisor: / Wb (assumed spin) | / Wb (measured spin) | verdict if neglected | "
                      "measured: dp | bed height | var ux | var uy |", "|---|---|---|---|---|---|---|---|"]
            for eff, run in pairs:
                r = byname.get(run, {})
                a, b = size(adv, eff), size(spin, eff)
                lines.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
                    eff, pct(a), pct(b), "WARNING" if a is not None and a >= 0.05 else "ok",
                    fmt(r, "dp_PaErr"), fmt(r, "bedHeight_mErr"), fmt(r, "varUxErr"), fmt(r, "varUyErr")))
            lines.append("| (noise floor) | | | | %s | %s | %s | %s |" % (
                fmt(noise, "dp_PaErr"), fmt(noise, "bedHeight_mErr"), fmt(noise, "varUxErr"), fmt(noise, "varUyErr")))
            q = adv.get("quantities", {})
            meas = byname.get("liquid", {}).get("spinRms")
            if isinstance(meas, float):
                lines += ["", "Spin: the advisor assumes |u_r|/d = %.3g rad/s; measured rms spin in the base run: "
                          "%.3g rad/s." % (q.get("spin", float("nan")), meas)]
        sadv = getattr(self, "advisor_settling", None)
        base = byname.get("settle")
        if sadv and base and base.get("status") == "ok":
            lines += ["", "Settling sphere: advisor estimates against the measured change of the base run "
                      "(drag + pressureGradient + addedMass) when one effect is changed:", "",
                      "| change | advisor: effect / Wb | measured: u at end | t95 |", "|---|---|---|---|"]
            rel = lambda r, k: (abs(r[k] - base[k])/abs(base[k])) if isinstance(r.get(k), float) and \
                isinstance(base.get(k), float) and base[k] else None
            for label, eff, run in (("addedMass off", "addedMass", "settle_noAddedMass"),
                                    ("pressureGradient -> buoyancy", "pressureGradient", "settle_noPressureGradient"),
                                    ("particleCentre voidage", None, "settle_centre")):
                r = byname.get(run, {})
                lines.append("| %s | %s | %s | %s |" % (label, pct(size(sadv, eff)) if eff else "NOTE: same (cheaper)",
                                                         pct(rel(r, "uEnd")), pct(rel(r, "t95"))))
        return lines

    # ---- errors against the ladder's reference

    BED_QUANTITIES = ("dp_Pa", "bedHeight_m", "varUx", "varUy")

    def bed_err(self, r, ref):
        """Largest relative difference of the bed quantities of r from ref."""
        if not ref or ref.get("status") != "ok" or r.get("status") != "ok":
            return None
        e = [abs(r[k] - ref[k])/abs(ref[k]) for k in self.BED_QUANTITIES
             if isinstance(r.get(k), float) and isinstance(ref.get(k), float) and ref[k]]
        return max(e) if e else None

    def errors(self):
        byname = {r["run"]: r for r in self.rows}
        # the base against each ladder's finest run: its own error
        base = byname.get("liquid")
        if base and base.get("status") == "ok":
            refs = sorted(set(r["reference"] for r in self.rows
                              if r["case"] == "bed" and r.get("reference") not in ("", "liquid", None)))
            es = [self.bed_err(base, byname.get(x)) for x in refs]
            es = [e for e in es if e is not None]
            if es:
                base["errBase"] = max(es)
                base["reference"] = "+".join(refs)
        for r in self.rows:
            if r["case"] != "bed" or not r.get("reference") or r.get("status") != "ok":
                continue
            ref = byname.get(r["reference"])
            if not ref or ref.get("status") != "ok":
                continue
            for k in ("dp_Pa", "bedHeight_m", "varUx", "varUy"):
                r[k + "Err"] = abs(r[k] - ref[k])/abs(ref[k]) if ref[k] else float("nan")
        for r in self.rows:
            errs = [r[k] for k in ("dp_PaErr", "bedHeight_mErr", "varUxErr", "varUyErr",
                                   "uTerminalErr", "t95Err", "ePairErr", "eWallErr") if k in r]
            errs = [e for e in errs if e is not None and np.isfinite(e)]
            if r.get("errBase") is not None:
                errs = [r["errBase"]]
            # the reference itself has error 0 by definition: leave it blank
            if errs and not (r["case"] == "bed" and r["run"] == r.get("reference")):
                r["errMax"] = max(errs)
            if r.get("wall_s") and r.get("sim_s"):
                r["wallPerSim"] = r["wall_s"]/r["sim_s"]
            if r.get("n_dem") and r.get("cost_total") and r.get("sim_s"):
                r["perDemStep_s"] = r["cost_total"]*r["sim_s"]/r["n_dem"]
                r["hookPerDemStep_s"] = r.get("cost_hook", 0)*r["sim_s"]/r["n_dem"]
                r["forcesPerDemStep_s"] = (r.get("cost_hook", 0) + r.get("cost_forces", 0)
                                           + r.get("cost_sampling", 0))*r["sim_s"]/r["n_dem"]

    COLUMNS = ["case", "ladder", "run", "setting", "value", "reference", "status", "repeats", "wall_s", "sim_s",
               "wallPerSim", "n_fluid", "n_coupling", "n_dem", "perDemStep_s", "hookPerDemStep_s",
               "forcesPerDemStep_s", "cost_total", "cost_dem", "cost_hook", "cost_coupling", "cost_voidage",
               "cost_sampling", "cost_forces", "cost_sources", "cost_fluid", "clockPerSim", "courant",
               "dp_Pa", "dp_PaErr", "dpPlateauErr", "bedHeight_m", "bedHeight_mErr", "bedVoidage",
               "varUx", "varUxErr", "varUy", "varUyErr", "spinRms",
               "uEnd", "uEndODE", "uTerminalErr", "t95", "t95ODE", "t95Err",
               "impactVelocity", "ePair", "ePairExpected", "ePairErr", "eWall", "eWallExpected", "eWallErr",
               "tContactPair", "tContactWall", "cpu_s", "nsPerParticleStep", "nsPerParticleStepMedian",
               "nsPerParticleStepMax", "errMax"]

    def write_csv(self):
        p = os.path.join(self.out, "results.csv")
        with open(p, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=self.COLUMNS, extrasaction="ignore")
            w.writeheader()
            for r in self.rows:
                w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()})

    def plot(self):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 3, figsize=(16, 5))
        for ax, case, title in zip(axes, ("bed", "settling", "collision"),
                                   ("fluidised bed (vs the ladder's finest run)",
                                    "settling sphere (vs the ODE)", "collisions (vs analytic e)")):
            pts = [(r["wall_s"], r["errMax"], r) for r in self.rows
                   if r["case"] == case and r.get("status") == "ok" and "errMax" in r and r.get("wall_s")]
            if not pts:
                ax.set_title(title + ": no runs")
                continue
            ladders = sorted(set(p[2]["ladder"] for p in pts))
            for i, lad in enumerate(ladders):
                xs = [p[0] for p in pts if p[2]["ladder"] == lad]
                ys = [max(p[1], 1e-5) for p in pts if p[2]["ladder"] == lad]
                ax.scatter(xs, ys, label=lad, s=30, marker="os^vD<>ph"[i % 9])
            for p in pts:
                ax.annotate(p[2]["run"], (p[0], max(p[1], 1e-5)), fontsize=6, alpha=0.7,
                            xytext=(3, 3), textcoords="offset points")
            # the front of the numerical settings only: a force set is a
            # choice of model (its "error" is its effect), plotted for scale
            front = pareto([(p[0], max(p[1], 1e-5)) for p in pts
                            if p[2]["ladder"] not in ("forceSet", "liquidRestitution")])
            ax.step([f[0] for f in front], [f[1] for f in front], where="post", color="k",
                    lw=1.2, label="Pareto front (numerical settings)")
            ax.scatter([f[0] for f in front], [f[1] for f in front], facecolors="none",
                       edgecolors="k", s=90)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("wall time [s]")
            ax.set_ylabel("largest relative error of the measured quantities")
            ax.set_title(title, fontsize=10)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
        fig.suptitle("ccdmFoam fidelity ladder (%s mode)" % self.a.mode)
        fig.tight_layout()
        fig.savefig(os.path.join(self.out, "error_vs_walltime.png"), dpi=120)

    def summary(self, seconds):
        lines = ["# Fidelity ladder, %s mode: %d runs%s" % (
            self.a.mode, len(self.rows), (" in %.0f s" % seconds) if seconds == seconds else ""), ""]
        lines.append("| case | ladder | run | setting | wall s | wall s/sim s | s per DEM step | error (max) | "
                     "dp Pa | H m | var ux | var uy | u_t err | t95 err | e pair | e wall |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        g = lambda r, k, f="%.3g": (f % r[k]) if isinstance(r.get(k), (int, float)) and r.get(k) == r.get(k) else ""
        for r in self.rows:
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                r["case"], r["ladder"], r["run"], r["setting"] + ("" if r["status"] == "ok" else " (%s)" % r["status"]),
                g(r, "wall_s", "%.1f"), g(r, "wallPerSim", "%.0f"), g(r, "perDemStep_s"),
                g(r, "errMax"), g(r, "dp_Pa", "%.0f"), g(r, "bedHeight_m"), g(r, "varUx"), g(r, "varUy"),
                g(r, "uTerminalErr"), g(r, "t95Err"), g(r, "ePair", "%.4f"), g(r, "eWall", "%.4f")))
        cost = [r for r in self.rows if r["case"] == "bed" and r.get("perDemStep_s")]
        ref = next((r for r in cost if r["run"] == "dragOnly"), None)
        if ref:
            lines += ["", "Cost per DEM step (CPU s), from the solver's timing split, relative to drag only:", "",
                      "| run | setting | total per DEM step | fluid-force hook + sampling + forces per DEM step | total / drag only |",
                      "|---|---|---|---|---|"]
            for r in cost:
                lines.append("| %s | %s | %.3g | %.3g | %.3f |" % (
                    r["run"], r["setting"], r["perDemStep_s"], r["forcesPerDemStep_s"],
                    r["perDemStep_s"]/ref["perDemStep_s"]))
        lines += self.recommendations()
        lines += self.advisor_table()
        text = "\n".join(lines) + "\n"
        with open(os.path.join(self.out, "summary.md"), "w") as f:
            f.write(text)
        print(text)
        failed = [r["run"] for r in self.rows if r["status"] != "ok"]
        print("fidelityLadder: %d runs, %d failed%s; results in %s (results.csv, error_vs_walltime.png, summary.md)"
              % (len(self.rows), len(failed), (" (%s)" % ", ".join(failed)) if failed else "", self.out))


def pareto(points):
    """The points no other point beats in both wall time and error, by time."""
    front = []
    for x, y in sorted(points):
        if not front or y < front[-1][1]:
            front.append((x, y))
    return front


# --------------------------------------------------------------------------
# The DEM-only collision case: three spheres in a box without gravity; a
# pair closing head-on at 2v and one sphere moving at v onto the bottom
# wall. After the contacts the velocities are constant, so the final state
# gives the restitution directly.

COLLISION_DEM = """FoamFile {{ version 2.0; format ascii; class dictionary; location "constant"; object demProperties; }}
dt              {dt:g};
neighbourSkin   1e-3;
materials {{ glass {{ density 2750; }} wall {{ }} }}
contacts
{{
    glass-glass {{ kn 1.5e6; dampingN 1.1; friction 0.3; damping {damping}; }}
    glass-wall  {{ kn 1.5e6; dampingN 1.1; friction 0.3; damping {damping}; }}
}}
walls {{ box {{ type domainBox; material wall; }} }}
domain {{ min (0 0 0); max (0.1 0.1 0.02); }}
"""

COLLISION_CONTROL = """FoamFile {{ version 2.0; format ascii; class dictionary; location "system"; object controlDict; }}
application demFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime {endTime:g};
deltaT {deltaT:g}; writeControl timeStep; writeInterval {nsteps:d};
purgeWrite 0; writeFormat ascii; writePrecision 10; timeFormat general; timePrecision 10;
runTimeModifiable false;
"""


def write_state(path, x, v, d, rho, material=0, n_materials=2, n_walls=6):
    """A dem::World state file, version 1 (src/dem/src/StateIO.cpp)."""
    n = len(x)
    r = np.full(n, d/2)
    m = rho*math.pi/6*d**3*np.ones(n)
    inertia = 0.1*m*d*d
    z3 = np.zeros((n, 3))
    with open(path, "wb") as f:
        f.write(b"ccdmDEM\n")
        f.write(struct.pack("<II", 1, 0x01020304))
        f.write(struct.pack("<qqqdqqq", n, n_materials, n_walls, 0.0, 0, 0, n))
        for a in (np.asarray(x, float), np.asarray(v, float), z3, z3, z3, np.asarray(x, float)):
            f.write(np.ascontiguousarray(a, dtype="<f8").tobytes())
        for a in (r, m, inertia, np.zeros(n)):
            f.write(a.astype("<f8").tobytes())
        f.write(np.full(n, material, dtype="<i4").tobytes())
        f.write(np.arange(n, dtype="<i8").tobytes())
        f.write(struct.pack("<qq", 0, 0))
        f.write(b"ccdmDEM\n")


def write_collision_case(case, dt, v, damping, law="linear"):
    if os.path.exists(case):
        shutil.rmtree(case)
    for d in ("constant", "system", "0/particles"):
        os.makedirs(os.path.join(case, d))
    with open(os.path.join(case, "constant", "demProperties"), "w") as f:
        f.write(COLLISION_DEM.format(dt=dt, damping=damping))
    if law == "hertzMindlin":
        hertz_law(case)
    shutil.copy(os.path.join(BED_TUTORIAL, "constant", "transportProperties"), os.path.join(case, "constant"))
    with open(os.path.join(case, "constant", "g"), "w") as f:
        f.write('FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; location "constant"; object g; }\n'
                "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 0);\n")
    d, gap = SCENE.d, 2e-4
    # long enough for the slowest approach (the wall sphere at v) and the
    # contact: 2 gap/v, at least 10 ms, in whole 0.1 ms chunks
    deltaT = 1e-4
    end = deltaT*math.ceil(max(0.01, 2*gap/v)/deltaT)
    with open(os.path.join(case, "system", "controlDict"), "w") as f:
        f.write(COLLISION_CONTROL.format(deltaT=deltaT, nsteps=int(round(end/deltaT)), endTime=end))
    x = [(0.03, 0.05, 0.01), (0.03 + d + gap, 0.05, 0.01), (0.07, d/2 + gap, 0.01)]
    u = [(v, 0, 0), (-v, 0, 0), (0, -v, 0)]
    write_state(os.path.join(case, "0", "particles", "state"), x, u, d, SCENE.rho_p)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="CI: a handful of very short runs")
    ap.add_argument("--full", action="store_true", help="spin-up and long windows")
    ap.add_argument("--out", help="output folder (default build/fidelityLadder/<mode>)")
    ap.add_argument("--only", nargs="*", help="ladders to run (base always runs)")
    ap.add_argument("--cases", nargs="*", choices=("bed", "settling", "collision"),
                    help="case kinds to run (default all)")
    ap.add_argument("--U", type=float, default=0.4, help="bed inlet velocity [m/s] (0.4: Table 1 scene)")
    ap.add_argument("--spinup", type=float, help="bed spin-up before the window [s]")
    ap.add_argument("--window", type=float, help="bed measuring run [s]")
    ap.add_argument("--frames", type=int, default=10, help="particle frames per window")
    ap.add_argument("--settle-time", type=float, help="settling-sphere run [s]")
    ap.add_argument("--cost-window", type=float, help="cost ladder run [s] (0.02; quick 0.01)")
    ap.add_argument("--cost-repeats", type=int, help="cost ladder repeats (3; quick 1)")
    ap.add_argument("--list", action="store_true", help="print the runs and stop")
    ap.add_argument("--resume", action="store_true",
                    help="keep the finished runs of --out's results.csv, run the others")
    ap.add_argument("--reanalyse", action="store_true",
                    help="errors, plot and summary again from --out's results.csv")
    a = ap.parse_args()
    a.mode = "quick" if a.quick else ("full" if a.full else "standard")
    defaults = {"quick": (0.0, 0.01, 0.1), "standard": (0.3, 0.1, 0.5), "full": (1.0, 1.0, 0.5)}[a.mode]
    a.spinup = defaults[0] if a.spinup is None else a.spinup
    a.window = defaults[1] if a.window is None else a.window
    a.settle_time = defaults[2] if a.settle_time is None else a.settle_time
    a.cost_window = (0.01 if not a.full else 0.02) if a.cost_window is None else a.cost_window
    a.cost_repeats = (1 if a.quick else 3) if a.cost_repeats is None else a.cost_repeats
    if a.quick:
        a.frames = min(a.frames, 4)
    a.out = a.out or os.path.join(TOP, "build", "fidelityLadder", a.mode)
    Ladder(a).run()


if __name__ == "__main__":
    main()
