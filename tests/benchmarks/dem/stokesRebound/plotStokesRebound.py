#!/usr/bin/python3
"""Plots the Stokes-number rebound study (stokesRebound's CSV) to doc/figures/stokesRebound.png.

    plotStokesRebound.py results.csv [out.png]

e/e_dry against St = m v0/(6 pi mu R^2) (log axis) for the DEM's liquid models, the film's own
prediction, and Legendre et al.'s fit to experiments e/e_dry = exp(-35/St) (doc/dem.md 1.10).
Gondret et al. (2002)'s measured points are not drawn: we found no citable table of them.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    src = sys.argv[1]
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "../../../../doc/figures/stokesRebound.png")
    with open(src) as f:
        meta = f.readline().lstrip("# ").strip()
        rows = list(csv.DictReader(f))
    col = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    st = col["St"]
    fine = np.logspace(0, 4, 400)

    fig, ax = plt.subplots(figsize=(7.5, 5))
    ax.plot(fine, np.exp(-35 / fine), "k-", lw=2, label="Legendre et al. fit to experiments, exp(-35/St)")
    ax.plot(st, col["liquid"], "o-", color="tab:blue", ms=5,
            label="DEM: damping liquid (e = e_dry (1 - 10/St))")
    ax.plot(st, col["lubrication"], "s-", color="tab:orange", ms=5,
            label="DEM: lubrication beside the dry law")
    ax.plot(st, col["both"], "^-", color="tab:green", ms=5, label="DEM: both")
    ax.plot(st, col["lubricationPredicted"], ":", color="tab:red", lw=1.5,
            label="film's integral (prediction for lubrication)")
    ax.set_xscale("log")
    ax.set_xlim(1, 1e4)
    ax.set_ylim(-0.02, 1.05)
    ax.set_xlabel("impact Stokes number St = m v / (6 pi mu R^2)")
    ax.set_ylabel("e / e_dry")
    ax.set_title("Sphere-wall rebound in a liquid (d = 5 mm, v = 0.5 m/s, mu varied)\n"
                 "lubrication: h_co = R/10, h_r = R/1000", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="upper left", fontsize=8.5)
    fig.text(0.99, 0.01, meta, ha="right", va="bottom", fontsize=6, color="0.4")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", os.path.normpath(out))


if __name__ == "__main__":
    main()
