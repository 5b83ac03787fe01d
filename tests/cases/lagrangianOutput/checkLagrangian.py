#!/usr/bin/python3
"""Compare the particles as OpenFOAM's tools see them with <time>/particles/particles.csv.

    checkLagrangian.py cloud CASE TIME      the lagrangian cloud CASE/TIME/lagrangian/demCloud
                                            (as written, or as reconstructPar made it)
    checkLagrangian.py vtk CASE TIME VTP    the cloud as foamToVTK -ascii converted it
    checkLagrangian.py ranks CASE TIME [oneEmpty]
                                            the processorN clouds hold N together; every rank
                                            owns some (or, with oneEmpty, some rank owns none)

The reference is the CSV the DEM writes itself (demCloud::writeCsv, independent of the
lagrangian writer and of OpenFOAM's readers); particles are matched by id (origId), so
each id must appear exactly once. Prints one line per check; exits 1 if any failed.
"""
import glob
import os
import re
import sys

CLOUD = "demCloud"

# Tolerances, relative to the value compared:
# - particles.csv is written with 9 significant digits (os.precision(9)): half a unit
#   of the 9th digit is at most 5e-9 of the value.
CSV_REL = 5e-9
# - the lagrangian files are doubles written with writePrecision 17 (exact); the
#   positions come back from barycentric coordinates in a tet of a 5 mm cell, so their
#   round-off is ~1e-18 m: an absolute 1e-15 m covers it with margin and is 1e9 times
#   below the 1 um shift the deliberate fault uses.
FOAM_ABS = 1e-15
# - foamToVTK -ascii writes Float32 (2^-24 = 6e-8 relative) printed with 6 significant
#   digits (at most 5e-6 relative): 5e-6 + 6e-8 + the CSV's 5e-9, rounded up.
VTK_REL = 5.1e-6
VTK_ABS = 1e-12

failures = []


def check(ok, message):
    print(("ok: " if ok else "FAIL: ") + message)
    if not ok:
        failures.append(message)


def read_csv(case, time):
    path = os.path.join(case, time, "particles", "particles.csv")
    rows = {}
    with open(path) as f:
        names = f.readline().strip().split(",")
        for line in f:
            v = dict(zip(names, line.strip().split(",")))
            rows[int(v["id"])] = dict(
                x=[float(v[k]) for k in ("x", "y", "z")],
                U=[float(v[k]) for k in ("vx", "vy", "vz")],
                d=float(v["d"]))
    return rows


def foam_tokens(path):
    """The tokens of an ascii OpenFOAM list file after its FoamFile header."""
    text = open(path).read()
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    text = re.sub(r"FoamFile\s*\{[^}]*\}", " ", text, count=1)
    return re.findall(r"[(){}]|[^\s(){}]+", text)


def read_foam_list(path):
    """An ascii IOField or positions file: a list of floats or of float tuples;
    `N{v}` (a uniform list) is expanded. positions' trailing cell label is dropped."""
    tok = foam_tokens(path)
    if not tok:
        return []
    n = int(tok[0])
    if tok[1] == "{":
        item = tok[2]
        if item == "(":
            j = tok.index(")", 2)
            item = [float(t) for t in tok[3:j]]
        else:
            item = float(item)
        return [item]*n
    assert tok[1] == "(", path
    out, i = [], 2
    while tok[i] != ")":
        if tok[i] == "(":
            j = tok.index(")", i)
            out.append([float(t) for t in tok[i + 1:j]])
            i = j + 1
            if tok[i] not in ("(", ")") and os.path.basename(path) == "positions":
                i += 1  # the cell label after each legacy position
        else:
            out.append(float(tok[i]))
            i += 1
    check(len(out) == n, f"{path}: {len(out)} entries as its header count {n} says")
    return out


def worst(a, b, rel, abs_):
    """Largest |a-b| over the allowed |b|*rel + abs_, over components (> 1 fails)."""
    a = a if isinstance(a, list) else [a]
    b = b if isinstance(b, list) else [b]
    return max(abs(x - y)/(abs(y)*rel + abs_) for x, y in zip(a, b))


def compare(where, ids, fields, ref, rel, abs_):
    n = len(ref)
    check(len(ids) == n, f"{where}: {len(ids)} particles, particles.csv has {n}")
    missing = sorted(set(ref) - set(ids))
    twice = sorted({i for i in ids if ids.count(i) > 1})
    check(not missing and not twice,
          f"{where}: every id once (missing {missing[:5]}, repeated {twice[:5]})")
    for name, values in fields.items():
        check(len(values) == len(ids), f"{where}: {name} has one value per particle")
        ratios = [(worst(v, ref[i][name], rel, abs_), i) for i, v in zip(ids, values) if i in ref]
        r, i = max(ratios) if ratios else (0.0, -1)
        check(r <= 1, f"{where}: {name} equals particles.csv's within {rel:g} relative "
                      f"+ {abs_:g} (worst: id {i}, {r:.3g} of the tolerance)")


def read_cloud(case, time):
    d = os.path.join(case, time, "lagrangian", CLOUD)
    ids = [int(v) for v in read_foam_list(os.path.join(d, "origId"))]
    fields = dict(x=read_foam_list(os.path.join(d, "positions")),
                  U=read_foam_list(os.path.join(d, "U")),
                  d=read_foam_list(os.path.join(d, "d")))
    return ids, fields


def read_vtp_ascii(path):
    text = open(path).read()
    m = re.search(r"NumberOfPoints='(\d+)'", text)
    n = int(m.group(1))
    arrays = {}
    for m in re.finditer(r"<DataArray [^>]*Name='(\w+)'([^>]*)>(.*?)</DataArray>", text, re.S):
        nc = re.search(r"NumberOfComponents='(\d+)'", m.group(2))
        nc = int(nc.group(1)) if nc else 1
        v = [float(t) for t in m.group(3).split()]
        arrays[m.group(1)] = [v[k*nc:(k + 1)*nc] if nc > 1 else v[k] for k in range(len(v)//nc)]
    return n, arrays


def main():
    mode, case, time = sys.argv[1:4]
    ref = read_csv(case, time)
    if mode == "cloud":
        ids, fields = read_cloud(case, time)
        compare(f"{case}/{time}/lagrangian/{CLOUD}", ids, fields, ref, CSV_REL, FOAM_ABS)
    elif mode == "vtk":
        n, a = read_vtp_ascii(sys.argv[4])
        ids = [int(v) for v in a.get("origId", [])]
        check(n == len(ids), f"{sys.argv[4]}: NumberOfPoints {n} = entries of origId")
        compare(sys.argv[4], ids, dict(x=a.get("Points", []), U=a.get("U", []), d=a.get("d", [])),
                ref, VTK_REL + CSV_REL, VTK_ABS)
    elif mode == "ranks":
        counts = []
        for proc in sorted(glob.glob(os.path.join(case, "processor*"))):
            f = os.path.join(proc, time, "lagrangian", CLOUD, "origId")
            counts.append(len(read_foam_list(f)) if os.path.isfile(f) else 0)
        if len(sys.argv) > 4 and sys.argv[4] == "oneEmpty":
            check(len(counts) >= 2 and min(counts) == 0,
                  f"{case}: a rank owns no particle at {time} (per rank {counts}) and "
                  f"writes no cloud files")
        else:
            check(len(counts) >= 2 and min(counts) > 0,
                  f"{case}: every rank owns particles at {time} (per rank {counts}), so the "
                  f"reconstruction joins clouds")
        check(sum(counts) == len(ref), f"{case}: the ranks' clouds hold {sum(counts)} "
                                       f"particles, particles.csv {len(ref)}")
    else:
        sys.exit(f"checkLagrangian.py: unknown mode {mode}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
