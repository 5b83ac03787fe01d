#!/usr/bin/python3
"""The checks and the table of tests/benchmarks/soak/run.

    analyse.py BASE T HALF REF_END SIGTERM

BASE/legs.txt names each ccdmFoam run (leg, case, log, RSS samples, exit
status, wall seconds); BASE/case is the soak, BASE/ref the restart
comparison. The particles' state files are read with tests/stability/checks.py
(its own reader of the DEM's binary format, not the solver's code), the log
with its parser.
"""
import filecmp
import math
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "stability"))
import checks as C  # noqa: E402

base, T, half, refEnd, sigterm = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), \
    float(sys.argv[4]), sys.argv[5] == "1"
case, ref = os.path.join(base, "case"), os.path.join(base, "ref")
# The tutorial's settled packing (tutorials/liquidFluidisedBed/packing, the
# 1600 glass spheres of the reference paper's Table 1, doc/reference-values.md)
N_EXPECTED = 1600
# Newton's third law per step, both measures (doc/solver.md section 3): the
# exchange's ledger balance (round-off, ~1e-15 per step: tests/stability/harness.py)
# and the independent audit (checks.AUDIT_TOL, tests/cases/newtonThirdLaw).
# 1e-10 leaves five orders of magnitude for round-off and still sees one
# particle's force lost in a step (1/1600 of the exchanged impulse)
BALANCE_TOL = 1e-10
# Memory flat: the particle count and the mesh are fixed, so what may still
# vary is the contact lists (1600 x ~6 pairs x 48 B ~ 0.5 MB) and the
# allocator's pools; 5 % of the resident size (~10x that) after the warm-up
# is the most a run without a leak may grow
RSS_GROWTH_TOL = 0.05
WARMUP_S = 1.0  # simulated seconds after a leg's start not counted in its growth (shorter legs: 20 %)

results = []


def check(ok, what, detail):
    results.append((bool(ok), what, detail))


def readLegs():
    legs = []
    with open(os.path.join(base, "legs.txt")) as f:
        for line in f:
            name, d, log, rss, rc, wall = line.split()
            legs.append(dict(name=name, dir=d, log=os.path.join(d, log), rss=rss,
                             rc=int(rc), wall=float(wall)))
    return legs


_AUDIT = re.compile(r"^    momentum audit: .* audit residual (\S+)")
_FINAL_AUDIT = re.compile(r"^Momentum audit .* audit residual (\S+) of the fluid")


def parseLeg(leg):
    L = C.parseLog(leg["log"])
    # the audit line follows the ccdmFoam and momentum lines of the same step
    audit, t = [], None
    for line in L["text"].splitlines():
        m = C._LOG_CCDM_T.match(line)
        if m:
            t = C._num(m.group(1))
            continue
        m = _AUDIT.match(line)
        if m and t is not None:
            audit.append((t, C._num(m.group(1))))
    finals = [C._num(x.group(1)) for x in map(_FINAL_AUDIT.match, L["text"].splitlines()) if x]
    leg.update(L=L, audit=audit, finalAudit=finals[-1] if finals else None)
    # the last time stepped to (the log's ccdmFoam lines come every logInterval steps only)
    leg["t1"] = L["times"][-1] if L["times"] else float("nan")
    m = re.search(r"^Create mesh for time = (\S+)", L["text"], re.M)
    leg["start"] = float(m.group(1)) if m else float("nan")
    leg["samples"] = []
    if os.path.exists(leg["rss"]):
        with open(leg["rss"]) as f:
            next(f)
            for line in f:
                w, st, rss, hwm = line.strip().split(",")
                if st != "nan":
                    leg["samples"].append((float(w), float(st), int(rss) / 1024.0, int(hwm) / 1024.0))
    return leg


def worst(vals):
    """Largest value; NaN if any is not finite or there is none."""
    vals = list(vals)
    if not vals or not all(math.isfinite(v) for v in vals):
        return float("nan")
    return max(vals)


legs = [parseLeg(l) for l in readLegs()]
soakLegs = [l for l in legs if l["name"] != "ref"]
refLeg = next(l for l in legs if l["name"] == "ref")

# --- every leg ran to its end (or to its stop), cleanly
for l in legs:
    text = l["L"]["text"]
    ok = l["rc"] == 0 and re.search(r"^End\s*$", text, re.M) and "FOAM FATAL" not in text
    check(ok, f"leg {l['name']} completed",
          f"rc {l['rc']}, t = {l['start']:g} -> {l['t1']:g} s, {'End' if 'End' in text else 'no End'} ({l['log']})")

# --- the SIGTERM stop
if sigterm:
    l2, l3 = soakLegs[1], soakLegs[2]
    stopped = "Stop requested" in l2["L"]["text"]
    check(l2["rc"] == 0 and stopped and l3["start"] == l2["t1"] and l2["t1"] < T,
          "SIGTERM: the current time written, exit 0, resumed from it",
          f"rc {l2['rc']}, {'Stop requested' if stopped else 'no Stop requested'} in the log, "
          f"leg 2 ended at t = {l2['t1']:g} s, leg 3 started from t = {l3['start']:g} s")

# --- at every written time of the soak
times = C.timeDirs(case)
s0 = C.readState(os.path.join(case, times[0], "particles", "state"))
ids0 = set(s0["id"].tolist())
check(s0["n"] == N_EXPECTED and len(ids0) == N_EXPECTED, "the start is the settled packing",
      f"{s0['n']} particles, {len(ids0)} distinct ids at t = {times[0]} (expected {N_EXPECTED})")
logLines = sorted((r for l in soakLegs for r in l["L"]["ccdm"]), key=lambda r: r["t"])
auditLines = sorted((a for l in soakLegs for a in l["audit"]), key=lambda a: a[0])

rows, prev = [], -float("inf")
bad = {"count": [], "ids": [], "complete": [], "balance": [], "audit": [], "log": []}
for t in times:
    tv = float(t)
    sdir = os.path.join(case, t, "particles")
    problems = []
    if os.path.exists(os.path.join(sdir, "writeInProgress")):
        problems.append("writeInProgress")
    need = ["particles/state"] + ([] if tv == 0 else ["U", "p_rgh", "alpha", "exactRestart/U", "exactRestart/p_rgh"])
    problems += [f"no {f}" for f in need if not os.path.exists(os.path.join(case, t, f))]
    try:
        s = C.readState(os.path.join(sdir, "state"))
        n, ids = s["n"], set(s["id"].tolist())
    except (OSError, ValueError) as e:
        problems.append(str(e)); n, ids = -1, set()
    csv = os.path.join(sdir, "particles.csv")
    nCsv = None
    if os.path.exists(csv):
        with open(csv) as f:
            nCsv = sum(1 for line in f if line.strip() and not line.startswith(("#", "id", "x")))
    span = [r for r in logLines if prev < r["t"] <= tv]
    bal = worst(r["balance"] for r in span) if span else None
    aud = worst(a for ta, a in auditLines if prev < ta <= tv) if span else None
    nLog = [r["n"] for r in span]
    rss = None
    for l in soakLegs:
        if l["start"] < tv <= l["t1"] + 1e-12 or (tv == 0 and l is soakLegs[0]):
            rss = min(l["samples"], key=lambda smp: abs(smp[1] - tv))[2] if l["samples"] else None
            break
    if n != N_EXPECTED or (nCsv is not None and nCsv != N_EXPECTED):
        bad["count"].append(f"{n} (csv {nCsv}) at t = {t}")
    if ids != ids0:
        bad["ids"].append(f"t = {t}: {len(ids0 - ids)} lost, {len(ids - ids0)} new")
    if problems:
        bad["complete"].append(f"t = {t}: {', '.join(problems)}")
    if tv > 0 and (bal is None or not bal <= BALANCE_TOL):
        bad["balance"].append(f"t = {t}: {bal}")
    if tv > 0 and (aud is None or not aud <= BALANCE_TOL):
        bad["audit"].append(f"t = {t}: {aud}")
    if any(k != N_EXPECTED for k in nLog):
        bad["log"].append(f"t <= {t}: {sorted(set(nLog))}")
    rows.append((t, n, nCsv, ids == ids0, bal, aud, rss, "ok" if not problems else "INCOMPLETE"))
    prev = tv

print(f"\n{'time [s]':>9} {'particles':>9} {'csv rows':>8} {'ids ok':>6} {'balance':>10} {'audit':>10} {'RSS [MB]':>9}  folder")
for t, n, nCsv, idsOk, bal, aud, rss, comp in rows:
    f = lambda x: "-" if x is None else f"{x:.2e}"
    print(f"{t:>9} {n:>9} {('-' if nCsv is None else nCsv):>8} {('yes' if idsOk else 'NO'):>6} "
          f"{f(bal):>10} {f(aud):>10} {('-' if rss is None else f'{rss:.1f}'):>9}  {comp}")

check(times[-1] == "%.8g" % T, "the run reached the end time", f"latest time {times[-1]} (T = {T:g})")
check(not bad["count"], f"particle count {N_EXPECTED} at every write",
      f"{len(times)} times" + (f"; {bad['count'][:3]}" if bad["count"] else ""))
check(not bad["ids"], "the same ids at every write", f"{len(times)} times" + (f"; {bad['ids'][:3]}" if bad["ids"] else ""))
check(not bad["log"], f"the log's particle count {N_EXPECTED} on every line",
      f"{len(logLines)} log lines" + (f"; {bad['log'][:3]}" if bad["log"] else ""))
check(not bad["complete"], "every time folder complete",
      "state, fields, exactRestart, no writeInProgress" + (f"; {bad['complete'][:3]}" if bad["complete"] else ""))
wb = worst(r["balance"] for r in logLines)
check(not bad["balance"], f"momentum balance <= {BALANCE_TOL:g} on every log line",
      f"largest {wb:.3g} over {len(logLines)} lines" + (f"; {bad['balance'][:3]}" if bad["balance"] else ""))
wa = worst(a for _, a in auditLines)
check(not bad["audit"], f"momentum audit residual <= {BALANCE_TOL:g} on every log line",
      f"largest {wa:.3g} over {len(auditLines)} lines" + (f"; {bad['audit'][:3]}" if bad["audit"] else ""))
finals = [(l["name"], l["L"]["finalResidual"], l["finalAudit"]) for l in soakLegs]
check(all(r is not None and a is not None and r <= BALANCE_TOL and a <= BALANCE_TOL for _, r, a in finals),
      "the end-of-run momentum balance and audit of every leg", "; ".join(
          f"leg {n}: balance {r}, audit {a}" for n, r, a in finals))

# --- memory and speed per leg (each leg is its own process)
print()
for l in soakLegs:
    smp = l["samples"]
    dur = l["t1"] - l["start"]
    print(f"leg {l['name']}: t = {l['start']:g} -> {l['t1']:g} s, {l['wall']:.0f} wall s, "
          f"{l['wall'] / dur if dur > 0 else float('nan'):.1f} wall s per simulated s")
    if not smp:
        check(False, f"leg {l['name']}: memory flat", "no RSS samples")
        continue
    warm = min(WARMUP_S, 0.2 * dur)
    after = [x for x in smp if x[1] >= l["start"] + warm]
    if len(after) < 2:
        check(False, f"leg {l['name']}: memory flat", f"fewer than 2 RSS samples after the warm-up of {warm:g} s")
        continue
    g = after[-1][2] - after[0][2]
    print(f"   RSS {smp[0][2]:.1f} MB at t = {smp[0][1]:g}, {after[0][2]:.1f} MB at t = {after[0][1]:g} "
          f"(after {warm:g} s of warm-up), {after[-1][2]:.1f} MB at t = {after[-1][1]:g}; "
          f"peak (VmHWM) {smp[-1][3]:.1f} MB; {len(smp)} samples")
    check(g <= RSS_GROWTH_TOL * after[0][2], f"leg {l['name']}: memory flat",
          f"RSS growth after the warm-up {g:+.2f} MB ({100 * g / after[0][2]:+.2f} %) over "
          f"{after[-1][1] - after[0][1]:.3g} simulated s (tolerance {100 * RSS_GROWTH_TOL:g} %)")
totalWall = sum(l["wall"] for l in soakLegs)
print(f"soak: {totalWall:.0f} wall s for {T:g} simulated s: {totalWall / T:.1f} wall s per simulated s "
      f"(load average now {open('/proc/loadavg').read().split()[0]})")

# --- the restart comparison: bitwise equal at every time both wrote after T/2
common = [t for t in C.timeDirs(ref) if half < float(t) <= refEnd + 1e-12 and os.path.isdir(os.path.join(case, t))]
diffs, nFiles = [], 0
for t in common:
    files = ["particles/state", "U", "p_rgh", "alpha"]
    ex = os.path.join(case, t, "exactRestart")
    files += ["exactRestart/" + f for f in sorted(os.listdir(ex))] if os.path.isdir(ex) else []
    for f in files:
        a, b = os.path.join(case, t, f), os.path.join(ref, t, f)
        nFiles += 1
        if not (os.path.exists(a) and os.path.exists(b) and filecmp.cmp(a, b, shallow=False)):
            diffs.append(f"{t}/{f}")
check(common and not diffs, "restarted run bitwise equal to the one that did not stop at T/2",
      f"{len(common)} times in ({half:g}, {refEnd:g}] s, {nFiles} files cmp'd (ref from t = {refLeg['start']:g} s)"
      + (f"; differ: {diffs[:6]}" if diffs else ""))

print()
for ok, what, detail in results:
    print(f"soak: {'PASS' if ok else 'FAIL'}: {what}: {detail}")
nFail = sum(1 for ok, _, _ in results if not ok)
print(f"soak: {'PASS' if nFail == 0 else f'FAIL ({nFail} of {len(results)} checks)'}")
sys.exit(1 if nFail else 0)
