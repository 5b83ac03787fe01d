/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
-------------------------------------------------------------------------------
Description
    The estimates behind three of the scene advisor's verdicts, against what
    the fidelity ladder measured (doc/fidelity.md, "Rerun with the
    cell-spread voidage"):
    - added mass in a calm plug: the particles' acceleration is their
      fluctuation relaxed by the drag, not a release from rest; for the
      ladder's window (rms 0.015 m/s) the estimate lies between the NOTE and
      WARNING thresholds (1-5 % of Wb), as the measured response (added mass
      off: var ux 0.8 %, var uy 2.0 %) does, where the release estimate
      (15.4 %) warned;
    - the impacts measured in a state: for Maxwellian neighbours they give
      the Rayleigh formulas the advisor used before (sqrt(pi theta) and the
      Rayleigh-averaged restitution), and the rebound impulse removed is the
      formula of doc/fidelity.md evaluated here;
    - dividedVolume's smoothing limit: dx < 2 d with the linear or no
      spread, dx < d with the cell spread.

\*---------------------------------------------------------------------------*/

#include "sceneNumbers.H"
#include "fluidForce.H"
#include "mathematicalConstants.H"

#include <gtest/gtest.h>
#include <cmath>
#include <vector>

using namespace Foam;
namespace sn = Foam::sceneNumbers;

namespace
{

// The reference scene (doc/reference-values.md): water, 5 mm glass spheres
constexpr double rhoF = 1000;
constexpr double mu = 1e-3;
constexpr double g = 9.81;
constexpr double d = 5e-3;
constexpr double rhoP = 2750;
constexpr double Ca = 0.5;
constexpr double pi = constant::mathematical::pi;
const double V = pi/6*d*d*d;
const double m = rhoP*V;
const double Wb = (rhoP - rhoF)*V*g;

// Impact Stokes number m v/(6 pi mu r^2), written again
double stokes(const double v)
{
    return m*v/(6*pi*mu*(d/2)*(d/2));
}

sn::dragLaw diFelice(autoPtr<fluidForce>& keep)
{
    keep = fluidForce::New
    (
        "DiFeliceDrag", dictionary(), fluidProperties{rhoF, mu, vector(0, -g, 0)}
    );
    return sn::dragOf({keep.get()}, d, rhoP);
}

// Inverse of the half-normal CDF erf(x/sqrt 2) by bisection
double halfNormalQuantile(const double q)
{
    double lo = 0, hi = 40;
    for (int i = 0; i < 200; ++i)
    {
        const double x = 0.5*(lo + hi);
        (std::erf(x/std::sqrt(2.0)) < q ? lo : hi) = x;
    }
    return 0.5*(lo + hi);
}

} // End anonymous namespace


TEST(advisorVerdicts, addedMassAtReleaseIsUnchanged)
{
    // A particle released from rest deviates from its drag-limited speed by
    // the whole of it, Wb/beta: the acceleration is the release one,
    // Wb/(m + Ca rho_f V), the advisor's estimate without a state (1e-12:
    // one product and quotient)
    const double inertia = m + Ca*rhoF*V;
    const double aRelease = Wb/inertia;
    for (const double beta : {1e-3, 4.9e-3, 2e-2})
    {
        EXPECT_NEAR
        (
            sn::relaxationAcceleration(Wb/beta, beta, inertia, aRelease),
            aRelease, 1e-12*aRelease
        ) << "beta " << beta;
    }
    // a smaller deviation: dv beta/inertia, never above the release
    EXPECT_NEAR
    (
        sn::relaxationAcceleration(0.01, 5e-3, inertia, aRelease),
        0.01*5e-3/inertia, 1e-15
    );
    EXPECT_EQ(sn::relaxationAcceleration(10, 5e-3, inertia, aRelease), aRelease);
}


TEST(advisorVerdicts, addedMassInTheLaddersCalmPlugIsBetweenNoteAndWarning)
{
    // The ladder's bed window (doc/fidelity.md, "Rerun with the cell-spread
    // voidage": the lifted plug, rms 0.015 m/s) at the advisor's operating
    // state (U = 0.4 m/s, packed voidage 0.449 of the tutorial's packing).
    // Measured there: added mass off changes var ux by 0.8 % and var uy by
    // 2.0 % (Force sets table): more than the viscous torque's 0.7 % (a
    // NOTE), far less than the Magnus lift's 29 % (a WARNING if neglected).
    // The estimate must be >= 1 % (no NOTE) and < 5 % (no WARNING) of Wb;
    // the release estimate, Ca rho_f/(rho_p + Ca rho_f) = 15.4 %, warned.
    autoPtr<fluidForce> model;
    const sn::dragLaw drag(diFelice(model));
    const double U = 0.4;
    const double eps = sn::expandedVoidage(drag, U, Wb, 0.449);
    const double beta = sn::dragStiffness(drag, U/eps, eps);
    const double inertia = m + Ca*rhoF*V;
    const double dv = std::sqrt(2.0)*0.015;   // two moving directions
    const double a = sn::relaxationAcceleration(dv, beta, inertia, Wb/inertia);
    const double addedMassOverWb = Ca*rhoF*V*a/Wb;
    std::cout << "  calm plug: beta " << beta << " kg/s, a " << a
        << " m/s2, added mass " << 100*addedMassOverWb << " % of Wb (release "
        << 100*Ca*rhoF/(rhoP + Ca*rhoF) << " %)" << std::endl;
    EXPECT_GE(addedMassOverWb, 0.01);
    EXPECT_LT(addedMassOverWb, 0.05);
}


TEST(advisorVerdicts, measuredImpactsOfMaxwellianNeighboursAreRayleighs)
{
    // Neighbours with independent Maxwellian velocities (variance theta per
    // direction): the normal relative speed is normal with variance 2 theta,
    // so the closing pairs' speeds are half-normal. 20000 quantiles of it:
    // their collision-weighted mean sum w^2/sum w must be sqrt(pi theta) and
    // their collision-weighted restitution the Rayleigh average (the
    // advisor's formulas without measured impacts). Tolerance 1e-3: the
    // quantile sums err by ~1/n and the top quantile stops at 4.4 sigma
    // (the tail beyond holds ~1e-4 of sum w^2)
    for (const double rms : {0.005, 0.015, 0.0354, 0.1})
    {
        const double theta = rms*rms;
        const int n = 20000;
        std::vector<scalar> w(n);
        for (int k = 0; k < n; ++k)
        {
            w[k] = std::sqrt(2*theta)*halfNormalQuantile((k + 0.5)/n);
        }
        const sn::measuredImpacts mi =
            sn::judgeImpacts(w, 5e-4, 1600, m/2, 0.862, d, rhoP, mu, 10);
        const double vRayleigh = std::sqrt(pi*theta);
        EXPECT_EQ(mi.nApproaching, n);
        EXPECT_NEAR(mi.meanSpeed, vRayleigh, 1e-3*vRayleigh) << "rms " << rms;
        EXPECT_NEAR
        (
            mi.restitutionFactor,
            sn::meanLiquidRestitutionFactor(stokes(vRayleigh), 10), 1e-3
        ) << "rms " << rms;
    }
}


TEST(advisorVerdicts, reboundImpulseRemovedIsTheFormula)
{
    // (2/N) sum m_red e_dry (1 - f(w)) w^2/band, f = max(0, 1 - St_c/St),
    // for two impacts written out here: one above St_c (f = 1 - 10/St), one
    // below (f = 0, the whole rebound lost). 1e-12: a few products
    const double w1 = 0.06, w2 = 0.004, band = 5e-4, mRed = m/2, eDry = 0.862;
    const double f1 = 1 - 10/stokes(w1);
    ASSERT_GT(stokes(w1), 10);
    ASSERT_LT(stokes(w2), 10);
    const double expected =
        2.0/4*mRed*eDry*((1 - f1)*w1*w1 + w2*w2)/band;
    const sn::measuredImpacts mi =
        sn::judgeImpacts({w1, w2}, band, 4, mRed, eDry, d, rhoP, mu, 10);
    EXPECT_NEAR(mi.forceChange, expected, 1e-12*expected);
    EXPECT_NEAR(mi.meanSpeed, (w1*w1 + w2*w2)/(w1 + w2), 1e-15);
    EXPECT_NEAR(mi.restitutionFactor, w1*f1/(w1 + w2), 1e-15);
    // no impacts: nothing removed, e unchanged
    const sn::measuredImpacts none =
        sn::judgeImpacts({}, band, 4, mRed, eDry, d, rhoP, mu, 10);
    EXPECT_EQ(none.forceChange, 0);
    EXPECT_EQ(none.restitutionFactor, 1);
}


TEST(advisorVerdicts, dividedVolumeSmoothingLimitFollowsThePointSpread)
{
    // linear or no spread: smoothing below dx = 2 d (unchanged; the ladder
    // measured 78 % at 2 d unsmoothed with the linear spread); cell spread:
    // a particle's volume reaches over d + dx, >= 2 d from dx = d (measured
    // 3.1 % at 2 d unsmoothed: doc/fidelity.md, voidage rung)
    EXPECT_TRUE(sn::dividedVolumeNeedsSmoothing(1.99, false));
    EXPECT_FALSE(sn::dividedVolumeNeedsSmoothing(2.0, false));
    EXPECT_TRUE(sn::dividedVolumeNeedsSmoothing(0.99, true));
    EXPECT_FALSE(sn::dividedVolumeNeedsSmoothing(1.0, true));
    EXPECT_FALSE(sn::dividedVolumeNeedsSmoothing(1.5, true));
}


// ************************************************************************* //
