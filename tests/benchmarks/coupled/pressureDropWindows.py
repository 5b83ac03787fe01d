#!/usr/bin/python3
"""Bed pressure drop of a ccdmFoam case of the Table 1 scene, window by window.

    tests/benchmarks/coupled/pressureDropWindows.py CASE [window (0.1 s)] [plateau (1798 Pa)]

Reads the case's postProcessing/pInlet and pOutlet (areaAverage of p_rgh, every fluid step) and
prints, for each window and for the last half of the run, the mean pressure drop and its standard
deviation in % of the plateau (the buoyant weight per area: 1798 Pa for Table 1; goal < 10 %).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "common"))
from caseTools import inlet_pressure, mean_std  # noqa: E402

if len(sys.argv) < 2:
    sys.exit(__doc__)
case = sys.argv[1]
width = float(sys.argv[2]) if len(sys.argv) > 2 else 0.1
plateau = float(sys.argv[3]) if len(sys.argv) > 3 else 1600*(2750 - 1000)*3.141592653589793/6*5e-3**3*9.81/(0.2*0.005)
pIn, pOut = dict(inlet_pressure(case, "pInlet")), dict(inlet_pressure(case, "pOutlet"))
if not pIn:
    sys.exit("pressureDropWindows: no postProcessing/pInlet in " + case)
series = [(t, 1000*(pIn[t] - pOut.get(t, 0.0))) for t in sorted(pIn)]   # kinematic p_rgh -> Pa
t1 = series[-1][0]


def window(t0, t1):
    v = [p for t, p in series if t0 - 1e-12 <= t <= t1 + 1e-12]
    return (*mean_std(v), len(v)) if len(v) > 1 else None


print(f"{case}: bed pressure drop, plateau {plateau:.0f} Pa, {len(series)} samples to t = {t1:g} s")
k = 0
while (k + 1)*width <= t1 + 1e-9:
    w = window(k*width, (k + 1)*width)
    if w:
        print(f"  {k*width:.2f}-{(k + 1)*width:.2f} s: mean {w[0]:.0f} Pa, std {w[1]:.0f} Pa = {100*w[1]/plateau:.1f} %")
    k += 1
w = window(0.5*t1, t1)
print(f"  last half {0.5*t1:g}-{t1:g} s ({w[2]} samples): mean {w[0]:.0f} Pa, std {w[1]:.0f} Pa = "
      f"{100*w[1]/plateau:.1f} % of the plateau (goal < 10 %)")
