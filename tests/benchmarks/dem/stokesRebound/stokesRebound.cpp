// The Stokes-number rebound study (doc/dem.md section 1.10): e/e_dry of one sphere hitting a
// plane wall head-on in a liquid, against the impact Stokes number St = m v0/(6 pi mu R^2),
// St = 1 ... 1e4 (the viscosity varied at a fixed impact speed), for the two liquid models of
// the DEM and both together:
//   liquid       law linear, damping liquid (e = e_dry max(0, 1 - St_c/St), doc/dem.md 1.3)
//   lubrication  law linear, dry dashpot, plus the squeeze film (doc/dem.md 1.10)
//   both         damping liquid and the squeeze film
// and the film's own prediction (the approach and the way out each take 6 pi mu R^2 (1 + ln(h_co/h_r))
// of the momentum, the contact returns e_c with its dashpot plus the film's 6 pi mu R^2/h_r:
// test_lubrication.cpp, ReboundFollowsTheFilmsIntegral). The sphere and the law are Table 1's
// (d = 5 mm, rho = 2750 kg/m3, kn = 1.5e6 N/m, eta = 1.1 kg/s, dt = 5e-7 s), no gravity, so
// that the impact speed is the given one; e_dry is the measured rebound of the dry contact.
//
//   stokesRebound [out.csv]      prints the table; writes it as CSV too if a path is given
// plotStokesRebound.py draws doc/figures/stokesRebound.png from the CSV (run.sh does both).
#include "dem/World.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double radius = 2.5e-3, density = 2750, kn = 1.5e6, eta = 1.1, dt = 5e-7;
constexpr double cutoff = 0.1 * radius, roughness = 1e-3 * radius;  // h_co = R/10, h_r = R/1000
constexpr double impactSpeed = 0.5;                                   // v0 [m/s]

enum class Model { dry, liquid, lubrication, both };

dem::WorldConfig sceneConfig(Model model, double mu) {
    dem::WorldConfig c;
    c.dt = dt;
    c.gravity = dem::Vec3::Zero();
    c.domainMin = dem::Vec3(-0.02, 0, -0.02);
    c.domainMax = dem::Vec3(0.02, 0.04, 0.02);
    c.materials = {{"glass", density}, {"wall", 0}};
    dem::ContactConfig cc;
    cc.kn = kn;
    cc.dampingN = eta;
    cc.friction = 0.3;
    cc.fluidViscosity = mu;
    cc.damping = (model == Model::liquid || model == Model::both) ? "liquid" : "dry";
    cc.lubrication = model == Model::lubrication || model == Model::both;
    if (cc.lubrication) cc.coefficients = {{"lubricationCutoff", cutoff}, {"lubricationRoughness", roughness}};
    cc.materialA = 0;
    cc.materialB = 0;
    c.contacts.push_back(cc);
    cc.materialB = 1;
    c.contacts.push_back(cc);
    c.walls.push_back({"floor", dem::Vec3::Zero(), dem::Vec3::UnitY(), 1});
    return c;
}

// The rebound v/v0: the speed away from the wall once out of the film (h > h_co; the speed is
// constant from there), 0 if the sphere comes to rest (speed < 1e-4 v0 for 1000 steps in a row:
// in the film, or stuck in the critically damped contact of the liquid law).
double rebound(Model model, double mu) {
    dem::World w(sceneConfig(model, mu));
    w.addParticle(dem::Vec3(0, radius + 1.2 * cutoff, 0), radius, 0, dem::Vec3(0, -impactSpeed, 0));
    const auto& p = w.particles();
    bool touched = false;
    long still = 0;
    for (long s = 0; s < 20000000; ++s) {
        w.step();
        const double h = p.x(1, 0) - radius, v = p.v(1, 0);
        touched = touched || h < 0;
        if (touched && h > cutoff && v > 0) return v / impactSpeed;
        still = std::abs(v) < 1e-4 * impactSpeed ? still + 1 : 0;
        if (still >= 1000) return 0.0;
    }
    std::fprintf(stderr, "stokesRebound: no end after 2e7 steps (mu = %g)\n", mu);
    return NAN;
}

// e of the linear spring-dashpot ended at zero overlap (doc/dem.md 1.1)
double restitutionOfDashpot(double damping, double m) {
    const double zeta = damping / (2 * std::sqrt(m * kn));
    return zeta >= 1 ? 0.0 : std::exp(-pi * zeta / std::sqrt(1 - zeta * zeta));
}

}  // namespace

int main(int argc, char** argv) {
    const double m = density * 4.0 / 3.0 * pi * radius * radius * radius;
    const double eDry = rebound(Model::dry, 1e-3);
    const double L = std::log(cutoff / roughness);
    std::FILE* csv = argc > 1 ? std::fopen(argv[1], "w") : nullptr;
    if (argc > 1 && !csv) {
        std::fprintf(stderr, "stokesRebound: cannot write %s\n", argv[1]);
        return 1;
    }
    std::printf("# sphere d = %g m, rho = %g, kn = %g, eta = %g, dt = %g, v0 = %g m/s, h_co = %g m, h_r = %g m\n",
                2 * radius, density, kn, eta, dt, impactSpeed, cutoff, roughness);
    std::printf("# e_dry (measured, dry contact) = %.6f; St = m v0/(6 pi mu R^2), mu varied\n", eDry);
    const char* header = "St,mu,liquid,lubrication,both,lubricationPredicted,legendreFit";
    std::printf("%8s %10s %9s %12s %9s %10s %9s   (e/e_dry)\n", "St", "mu [Pa s]", "liquid", "lubrication",
                "both", "predicted", "exp(-35/St)");
    if (csv) std::fprintf(csv, "# e_dry = %.6f, v0 = %g, h_co = %g, h_r = %g\n%s\n", eDry, impactSpeed, cutoff,
                          roughness, header);
    std::vector<double> stokes;
    for (int k = 0; k <= 24; ++k) stokes.push_back(std::pow(10.0, k / 6.0));  // 1 ... 1e4, 6 a decade
    for (const double st : stokes) {
        const double k6 = 6 * pi * radius * radius;
        const double mu = m * impactSpeed / (k6 * st);
        const double liquid = rebound(Model::liquid, mu) / eDry;
        const double lub = rebound(Model::lubrication, mu) / eDry;
        const double both = rebound(Model::both, mu) / eDry;
        const double s = (1 + L) / st;
        const double eContact = restitutionOfDashpot(eta + k6 * mu / roughness, m);
        const double predicted = std::max(0.0, eContact * (1 - s) - s) / eDry;
        const double fit = std::exp(-35 / st);
        std::printf("%8.3g %10.4g %9.4f %12.4f %9.4f %10.4f %9.4f\n", st, mu, liquid, lub, both, predicted, fit);
        if (csv) std::fprintf(csv, "%.6g,%.6g,%.6f,%.6f,%.6f,%.6f,%.6f\n", st, mu, liquid, lub, both, predicted, fit);
    }
    if (csv) std::fclose(csv);
    return 0;
}
