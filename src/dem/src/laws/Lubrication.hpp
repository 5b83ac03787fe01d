// Lubrication of a material pair in a liquid (doc/dem.md section 1.10), beside any contact law:
// the normal squeeze-film force of two spheres (or a sphere and a plane) closing in a viscous
// liquid, Brenner (1961) / Cox & Brenner (1967) to leading order in the gap h:
//   F = -6 pi mu R*^2 v_n / max(h, h_r) n   for h < h_co (zero beyond the cut-off h_co),
// R* = r_i r_j/(r_i + r_j) (a wall: r_i), v_n = (v_i - v_j).n (< 0 approaching), force on i
// (on j: -F). Below the roughness length h_r, and through the contact (h <= 0), the force keeps
// its value at h_r: bounded and continuous in h. It acts on pairs that do not touch yet, so
// the neighbour list reaches h_co further (World.cpp, listReach).
#pragma once

#include "LawCommon.hpp"

#include <limits>

namespace dem::detail {

struct Lubrication {
    bool on = false;
    double viscosityFactor = 0;  // 6 pi mu [Pa s]
    double cutoff = 0;           // h_co [m]
    double roughness = 0;        // h_r [m]

    // ContactConfig::lubrication; coefficients lubricationCutoff h_co [m] > h_r and
    // lubricationRoughness h_r [m] > 0 (both required), the viscosity ContactConfig::fluidViscosity > 0
    static Lubrication make(const ContactConfig& c, LawCoefficients& k) {
        Lubrication l;
        if (!c.lubrication) return l;  // (its coefficients, if given, are refused by finish())
        const std::string& base = k.base();
        l.on = true;
        if (!(c.fluidViscosity > 0) || !std::isfinite(c.fluidViscosity))
            failEntry(base + "fluidViscosity", c.fluidViscosity, "must be > 0 for lubrication");
        l.roughness = k.get("lubricationRoughness");
        l.cutoff = k.get("lubricationCutoff");
        if (!(l.roughness > 0) || !std::isfinite(l.roughness))
            failEntry(base + "lubricationRoughness", l.roughness, "must be > 0");
        if (!(l.cutoff > l.roughness) || !std::isfinite(l.cutoff))
            failEntry(base + "lubricationCutoff", l.cutoff,
                      "must be finite and > lubricationRoughness = " + formatNumber(l.roughness));
        l.viscosityFactor = 6.0 * pi * c.fluidViscosity;
        return l;
    }

    // The force on i along n (the kernels' formula, LubricationForces.cpp): gap h, normal velocity vn
    double force(double rEff, double h, double vn) const {
        const double f = -viscosityFactor * rEff * rEff * vn / std::max(h, roughness);
        return h < cutoff ? f : 0.0;
    }

    // The largest dashpot, c = 6 pi mu R*^2/h_r (at h <= h_r), on the inertia m*: the explicit
    // limit of velocity Verlet with the predicted velocity the kernels use (doc/dem.md 1.10) is
    // c dt/m* < 1
    double dashpot(double rEff) const { return viscosityFactor * rEff * rEff / roughness; }
    double stableStep(const CheckedContact& c) const {
        return on ? c.mEff / dashpot(c.rEff) : std::numeric_limits<double>::infinity();
    }
};

}  // namespace dem::detail
