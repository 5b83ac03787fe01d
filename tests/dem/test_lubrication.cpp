// Squeeze-film lubrication (doc/dem.md section 1.10): F = -6 pi mu R*^2 v_n/max(h, h_r) n for
// gaps h < h_co, beside the linear law. Checked against the formula (force at a few gaps, the
// pair's equal and opposite forces), against its exact integral (the impulse of an approach:
// with dh = v_n dt, m* dv_n = -6 pi mu R*^2 dh/h whatever the speed history, so the momentum
// change from gap h0 to h1 > h_r is 6 pi mu R*^2 ln(h0/h1)), against the rebound that integral
// predicts, and against the stability limit of its dashpot.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using namespace demtest;
using dem::Vec3;

namespace {

// The film of the tests: h_co = R/10, h_r = R/1000 (doc/dem.md 1.10's example)
constexpr double radius = Table1::radius;
constexpr double cutoff = 0.1 * radius;
constexpr double roughness = 1e-3 * radius;

// Materials glass (particles) and wall; glass-glass and glass-wall with Table 1's linear law,
// lubrication in liquid of viscosity mu; one plane wall y = 0 (normal +y) if wall; no gravity.
dem::WorldConfig filmConfig(double mu, bool wall = true, bool lubrication = true, double dt = Table1::dt) {
    dem::WorldConfig c = table1Config(Vec3(-0.02, 0, -0.02), Vec3(0.02, 0.04, 0.02));
    c.gravity = Vec3::Zero();
    c.dt = dt;
    for (auto& cc : c.contacts) {
        cc.fluidViscosity = mu;
        cc.lubrication = lubrication;
        if (lubrication) cc.coefficients = {{"lubricationCutoff", cutoff}, {"lubricationRoughness", roughness}};
    }
    if (wall) c.walls.push_back({"floor", Vec3::Zero(), Vec3::UnitY(), 1});
    return c;
}

// The formula, written out here (not the library's): force on i along n
double squeezeForce(double mu, double rEff, double h, double vn) {
    if (!(h < cutoff)) return 0.0;
    return -6.0 * pi * mu * rEff * rEff * vn / std::max(h, roughness);
}

// A sphere of radius `radius` dropped head-on onto the wall from gap 1.2 h_co at speed v0 (no
// gravity): its speed where the gap first reaches h_r, and how it ends: the speed away from the
// wall once out of the film (then constant), or stuck in the film (speed < 1e-3 v0, not touching).
struct FilmImpact {
    double speedAtRoughness = std::numeric_limits<double>::quiet_NaN();
    double rebound = 0;  // v/v0 leaving the film; 0 if stuck
    bool stuck = false;
    double gapAtRest = 0;
};
FilmImpact dropOnWall(dem::World& w, double v0) {
    w.addParticle(Vec3(0, radius + 1.2 * cutoff, 0), radius, 0, Vec3(0, -v0, 0));
    auto& p = w.particles();
    FilmImpact im;
    double hPrev = p.x(1, 0) - radius, vPrev = p.v(1, 0);
    bool touched = false;
    for (long s = 0; s < 4000000; ++s) {
        w.step();
        const double h = p.x(1, 0) - radius, v = p.v(1, 0);
        if (std::isnan(im.speedAtRoughness) && h <= roughness)  // interpolated in h
            im.speedAtRoughness = -(vPrev + (v - vPrev) * (roughness - hPrev) / (h - hPrev));
        touched = touched || h < 0;
        if (touched && h > cutoff && v > 0) {
            im.rebound = v / v0;
            return im;
        }
        if (h > 0 && std::abs(v) < 1e-3 * v0) {  // at rest in the film, before or after contact
            im.stuck = true;
            im.gapAtRest = h;
            return im;
        }
        hPrev = h;
        vPrev = v;
    }
    ADD_FAILURE() << "impact at v0 = " << v0 << " did not end in 4e6 steps";
    return im;
}

}  // namespace

// (a) The force on a sphere near the wall at a few gaps (saturated below h_r, zero beyond h_co),
// after one step: F at the new gap h1 with the velocity predicted at that time,
// v_p = v0 + dt F0/m (F0 the force at the initial gap, vPred of the kernels). Tolerance 1e-13
// relative: the same few operations in another order (a few ulps).
TEST(Lubrication, WallForceMatchesSqueezeFormula) {
    const double mu = 1e-3, v0 = 0.1, dt = 1e-10;
    for (const double gap : {0.3 * roughness, 0.999 * roughness, 2 * roughness, 0.3 * cutoff, 0.99 * cutoff,
                             1.01 * cutoff, 2 * cutoff}) {
        dem::World w(filmConfig(mu, true, true, dt));
        w.addParticle(Vec3(0.001, radius + gap, 0), radius, 0, Vec3(0, -v0, 0));
        w.step();
        const auto& p = w.particles();
        const double m = p.mass[0];
        const double f0 = squeezeForce(mu, radius, gap, -v0);
        const double vp = -v0 + dt * f0 / m;
        const double h1 = p.x(1, 0) - radius;
        const double expected = squeezeForce(mu, radius, h1, vp);
        EXPECT_NEAR(p.force(1, 0), expected, 1e-13 * std::abs(expected)) << "gap " << gap;
        EXPECT_EQ(p.force(0, 0), 0.0);
        EXPECT_EQ(p.force(2, 0), 0.0);
        if (gap > cutoff) {
            EXPECT_EQ(p.force(1, 0), 0.0) << "beyond the cut-off, gap " << gap;
        } else {
            EXPECT_GT(p.force(1, 0), 0.0) << "approaching: pushed away, gap " << gap;
        }
    }
    // saturation: below h_r the force is that at h_r (same velocity), bounded at contact
    EXPECT_EQ(squeezeForce(mu, radius, 0.3 * roughness, -v0), squeezeForce(mu, radius, roughness, -v0));
}

// (c) Newton's third law for a pair of unequal spheres closing in obliquely: F_j = -F_i exactly
// (the kernel adds +f to i and -f to j, both starting from zero without gravity), along the line
// of centres, with R* = r_i r_j/(r_i + r_j). Tolerances: the direction to 1e-13 (round-off of a
// normalised vector), the magnitude 1e-12 relative (the predicted velocity and the gap from the
// stepped state, in another order of operations).
TEST(Lubrication, PairForcesAreEqualAndOpposite) {
    const double mu = 2e-3, dt = 1e-10, ri = radius, rj = 0.6 * radius, gap = 0.2 * cutoff;
    dem::World w(filmConfig(mu, false, true, dt));
    const Vec3 dir = Vec3(0.3, 1.0, -0.5).normalized();
    const Vec3 xi(0.001, 0.01, 0.002), xj = xi - (ri + rj + gap) * dir;
    const Vec3 vi(-0.05, -0.2, 0.07), vj(0.02, 0.1, -0.04);
    w.addParticle(xi, ri, 0, vi);
    w.addParticle(xj, rj, 0, vj);
    w.step();
    const auto& p = w.particles();
    for (int d = 0; d < 3; ++d) EXPECT_EQ(p.force(d, 1), -p.force(d, 0)) << "component " << d;
    const double rEff = ri * rj / (ri + rj), mEff = p.mass[0] * p.mass[1] / (p.mass[0] + p.mass[1]);
    const double f0 = squeezeForce(mu, rEff, gap, (vi - vj).dot(dir));
    // predicted relative velocity at the force time: v + dt F0/m per body
    const Vec3 vpRel = (vi - vj) + dt * f0 * dir / mEff;
    const Vec3 d1 = p.x.col(0) - p.x.col(1);
    const Vec3 n1 = d1.normalized();
    const double expected = squeezeForce(mu, rEff, d1.norm() - ri - rj, vpRel.dot(n1));
    const Vec3 f = p.force.col(0);
    EXPECT_NEAR(f.dot(n1), expected, 1e-12 * std::abs(expected));
    EXPECT_LT((f - f.dot(n1) * n1).norm(), 1e-13 * f.norm()) << "not along the line of centres";
    EXPECT_GT(f.dot(n1), 0.0) << "closing in: pushed apart";
}

// (b) The impulse of the approach from h0 to h1 (h_r < h1 < h0 < h_co) is 6 pi mu R^2 ln(h0/h1),
// for a sphere at nearly constant speed (St = 1e4) and for one slowed by a fifth (St = 20).
// Velocities at h0 and h1 are interpolated linearly in h between steps. Tolerance 1e-4 relative:
// velocity Verlet's quadrature of the force ~ 1/h errs by O((v dt/h1)^2), here v dt/h1 = 0.008,
// and the interpolation in h by less (measured 2e-6 to 5e-6).
TEST(Lubrication, ApproachImpulseIsLogOfGapRatio) {
    const double h0 = 0.5 * cutoff, h1 = 5 * roughness;
    for (const double st : {1e4, 20.0}) {
        const double v0 = 0.2, m = Table1::mass();
        const double mu = m * v0 / (6 * pi * radius * radius * st);
        const double k = 6 * pi * mu * radius * radius;
        dem::World w(filmConfig(mu, true, true));
        w.addParticle(Vec3(0, radius + 1.2 * cutoff, 0), radius, 0, Vec3(0, -v0, 0));
        const auto& p = w.particles();
        double hPrev = p.x(1, 0) - radius, vPrev = p.v(1, 0), vAt0 = NAN, vAt1 = NAN;
        for (int s = 0; s < 1000000 && std::isnan(vAt1) && p.v(1, 0) < 0; ++s) {  // (until h1 or stopped)
            w.step();
            const double h = p.x(1, 0) - radius, v = p.v(1, 0);
            auto at = [&](double hx) { return vPrev + (v - vPrev) * (hx - hPrev) / (h - hPrev); };
            if (std::isnan(vAt0) && h <= h0) vAt0 = at(h0);
            if (std::isnan(vAt1) && h <= h1) vAt1 = at(h1);
            hPrev = h;
            vPrev = v;
        }
        const double impulse = p.mass[0] * (vAt1 - vAt0);
        const double expected = k * std::log(h0 / h1);
        EXPECT_NEAR(impulse, expected, 1e-4 * expected) << "St = " << st;
    }
}

// The list reaches h_co beyond the skin: two spheres closing in from a gap just beyond the skin
// (not listed by the skin alone) and reaching the film before any rebuild get the whole
// impulse 6 pi mu R*^2 ln(h0/h1) (tolerance as above; measured 3e-6), not a part of it.
TEST(Lubrication, NeighbourListReachesTheCutoff) {
    const double mu = 0.015, skin = 1e-3;
    dem::WorldConfig c = filmConfig(mu, false, true);
    c.neighbourSkin = skin;
    dem::World w(c);
    // each sphere moves (gapStart - h1)/2 < skin/2 until the gap is h1: no rebuild before
    const double gapStart = skin + 0.5 * cutoff, v = 0.5;
    w.addParticle(Vec3(0, 0.02, 0), radius, 0, Vec3(0, -v, 0));
    w.addParticle(Vec3(0, 0.02 - 2 * radius - gapStart, 0), radius, 0, Vec3(0, v, 0));
    const auto& p = w.particles();
    auto gapOf = [&] { return p.x(1, 0) - p.x(1, 1) - 2 * radius; };
    const double h0 = 0.95 * cutoff, h1 = 0.6 * cutoff;
    double hPrev = gapOf(), uPrev = p.v(1, 0) - p.v(1, 1), uAt0 = NAN, uAt1 = NAN;
    w.step();  // (the first build)
    const long builds = w.diagnostics().neighbourListBuilds;
    while (std::isnan(uAt1) && uPrev < 0) {  // (until h1, or stopped short of it)
        w.step();
        const double h = gapOf(), u = p.v(1, 0) - p.v(1, 1);
        auto at = [&](double hx) { return uPrev + (u - uPrev) * (hx - hPrev) / (h - hPrev); };
        if (std::isnan(uAt0) && h <= h0) uAt0 = at(h0);
        if (std::isnan(uAt1) && h <= h1) uAt1 = at(h1);
        hPrev = h;
        uPrev = u;
    }
    // the gap closed from beyond the skin to h1 on the first build's list: no rebuild helped
    EXPECT_EQ(w.diagnostics().neighbourListBuilds, builds);
    const double rEff = 0.5 * radius, mEff = 0.5 * p.mass[0];
    const double expected = 6 * pi * mu * rEff * rEff * std::log(h0 / h1);
    EXPECT_NEAR(mEff * (uAt1 - uAt0), expected, 1e-4 * expected);
}

// (d) A free sphere hitting the wall: with k = 6 pi mu R^2, St = m v0/k, L = ln(h_co/h_r), the
// film takes k L/m from the speed down to h_r (v/v0 = 1 - L/St there), k/m more from h_r to
// contact (the saturated force), the contact (spring, its dashpot eta plus the film's k/h_r)
// returns e_c of it, e_c = exp(-pi zeta/sqrt(1 - zeta^2)) with zeta = (eta + k/h_r)/(2 sqrt(m kn)),
// and the way out takes k (1 + L)/m again:
//   e/e_dry = (e_c (1 - s) - s)/e_dry,   s = (1 + L)/St,  no rebound below St_0 = (1 + L)(1 + 1/e_c).
// Exact for the model (no gravity), up to the step: at Table 1's dt the step moves 0.03..0.6 h_r
// near h_r, where the force has a kink. Tolerances: the speed at h_r 3e-4 of v0, e/e_dry 1e-3;
// measured at most 7e-5 and 2e-4, falling to 5e-6 and 1.3e-5 at dt/5 (second order).
TEST(Lubrication, ReboundFollowsTheFilmsIntegral) {
    const double mu = 0.015, m = Table1::mass();
    const double k = 6 * pi * mu * radius * radius, L = std::log(cutoff / roughness);
    const double eDry = restitutionOf(zetaOf(Table1::eta, Table1::kn, m));
    const double eContact = restitutionOf(zetaOf(Table1::eta + k / roughness, Table1::kn, m));
    const double stNoRebound = (1 + L) * (1 + 1 / eContact);
    double previous = 1.0;
    for (const double st : {300.0, 100.0, 40.0, 20.0, 14.0}) {
        dem::World w(filmConfig(mu));
        const double v0 = st * k / m;
        const FilmImpact im = dropOnWall(w, v0);
        EXPECT_NEAR(im.speedAtRoughness / v0, 1 - L / st, 3e-4) << "St = " << st;
        const double s = (1 + L) / st;
        const double expected = (eContact * (1 - s) - s) / eDry;
        ASSERT_FALSE(im.stuck) << "St = " << st << " > St_0 = " << stNoRebound;
        EXPECT_NEAR(im.rebound / eDry, expected, 1e-3) << "St = " << st;
        EXPECT_LT(im.rebound / eDry, previous) << "e/e_dry must drop with St, St = " << st;
        previous = im.rebound / eDry;
    }
    for (const double st : {0.9 * stNoRebound, 0.5 * stNoRebound, 2.0}) {
        dem::World w(filmConfig(mu));
        const FilmImpact im = dropOnWall(w, st * k / m);
        EXPECT_TRUE(im.stuck) << "St = " << st << " < St_0 = " << stNoRebound << ": rebound " << im.rebound;
        EXPECT_LT(im.gapAtRest, cutoff);
    }
}

// The stable step reported is the smaller of the law's 2/omega0 and the film's m*/c,
// c = 6 pi mu R*^2/h_r, and that limit is real: a sphere in the saturated film (h < h_r, no
// contact) with a small speed loses it at dt = 0.9 m/c and gains it at 1.1 m/c (the growth of
// velocity Verlet with the predicted velocity: |lambda| = 0.87 and 1.13 per step; starting from
// rest in the film, the growing mode has 1.25 % of the speed, hence 80 steps).
TEST(Lubrication, StableStepIsTheFilmsDashpotLimit) {
    const double mu = 1.0, m = Table1::mass();
    const double c = 6 * pi * mu * radius * radius / roughness, limit = m / c;
    {
        dem::World w(filmConfig(mu, true, true, 0.5 * limit));
        w.addParticle(Vec3(0, 0.01, 0), radius, 0);
        double wallStep = NAN, spring = 2 * std::sqrt(m / Table1::kn);
        for (const auto& r : w.contactTimes())
            if (r.isWall) wallStep = r.stableStep;
        ASSERT_LT(limit, spring);  // (the film decides here)
        EXPECT_NEAR(wallStep, limit, 1e-12 * limit);
    }
    for (const double factor : {0.9, 1.1}) {
        dem::World w(filmConfig(mu, true, true, factor * limit));
        const double v0 = 1e-6;
        w.addParticle(Vec3(0, radius + 0.5 * roughness, 0), radius, 0, Vec3(0, -v0, 0));
        w.run(80);
        const double v = std::abs(w.particles().v(1, 0));
        if (factor < 1)
            EXPECT_LT(v, 0.01 * v0) << "dt = " << factor << " m/c";
        else
            EXPECT_GT(v, 100 * v0) << "dt = " << factor << " m/c";
    }
}

// Entries: missing, misspelt or out of range, each naming the entry.
TEST(Lubrication, ConfigErrorsNameTheEntry) {
    auto error = [](auto edit) -> std::string {
        dem::WorldConfig c = filmConfig(1e-3);
        edit(c.contacts[1]);
        try {
            dem::World w(c);
        } catch (const dem::ConfigError& e) {
            return e.what();
        }
        return "no error";
    };
    EXPECT_EQ(error([](dem::ContactConfig& cc) { cc.coefficients.erase("lubricationCutoff"); }),
              "contacts.glass-wall.lubricationCutoff: missing (law linear)");
    EXPECT_EQ(error([](dem::ContactConfig& cc) { cc.coefficients["lubricationRoughness"] = 0; }),
              "contacts.glass-wall.lubricationRoughness = 0: must be > 0");
    EXPECT_EQ(error([](dem::ContactConfig& cc) { cc.coefficients["lubricationCutoff"] = roughness; }),
              "contacts.glass-wall.lubricationCutoff = 2.5e-06: must be finite and > lubricationRoughness = 2.5e-06");
    EXPECT_EQ(error([](dem::ContactConfig& cc) { cc.fluidViscosity = 0; }),
              "contacts.glass-wall.fluidViscosity = 0: must be > 0 for lubrication");
    const std::string misspelt = error([](dem::ContactConfig& cc) { cc.coefficients["lubricationCutof"] = 1e-4; });
    EXPECT_EQ(misspelt.rfind("contacts.glass-wall.lubricationCutof = 0.0001: not a coefficient of law linear", 0), 0u)
        << misspelt;
    const std::string off = error([](dem::ContactConfig& cc) { cc.lubrication = false; });
    EXPECT_NE(off.find("; lubrication needs `lubrication true`"), std::string::npos) << off;
}
