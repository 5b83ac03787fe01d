/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "sceneNumbers.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <cmath>

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::sceneNumbers::dragLaw Foam::sceneNumbers::dragOf
(
    const std::vector<const fluidForce*>& models,
    const scalar d,
    const scalar rhoP
)
{
    particleKinematics particle;
    particle.d = d;
    particle.rhoP = rhoP;
    return [models, particle](const scalar ur, const scalar eps)
    {
        // The slip along x: the models are isotropic in it
        particleFluidSample fluid;
        fluid.Uf = vector(ur, 0, 0);
        fluid.alpha = eps;
        scalar F = 0;
        for (const fluidForce* model : models)
        {
            F += model->force(fluid, particle).total(fluid.Uf, particle.Up).x();
        }
        return F;
    };
}


Foam::scalar Foam::sceneNumbers::equilibriumSlip
(
    const dragLaw& drag, const scalar W, const scalar eps
)
{
    // A drag grows monotonically with the slip (Di Felice's: C_D0 Re^2 does,
    // and chi varies by < 0.7): bisection in log(ur) over 1e-9 .. 1e3 m/s
    scalar lo = std::log(1e-9), hi = std::log(1e3);
    for (int i = 0; i < 200; ++i)
    {
        const scalar mid = 0.5*(lo + hi);
        if (drag(std::exp(mid), eps) > W)
        {
            hi = mid;
        }
        else
        {
            lo = mid;
        }
    }
    return std::exp(0.5*(lo + hi));
}


Foam::scalar Foam::sceneNumbers::equilibriumSuperficial
(
    const dragLaw& drag, const scalar Wb, const scalar eps
)
{
    return eps*equilibriumSlip(drag, Wb, eps);
}


Foam::scalar Foam::sceneNumbers::expandedVoidage
(
    const dragLaw& drag,
    const scalar U, const scalar Wb, const scalar epsPacked
)
{
    if (U <= equilibriumSuperficial(drag, Wb, epsPacked))
    {
        return epsPacked;
    }
    if (U >= equilibriumSuperficial(drag, Wb, 1))
    {
        return 1;
    }
    // U(eps) increases with eps (Richardson-Zaki, U = u_i eps^n)
    scalar lo = epsPacked, hi = 1;
    for (int i = 0; i < 100; ++i)
    {
        const scalar mid = 0.5*(lo + hi);
        if (equilibriumSuperficial(drag, Wb, mid) > U)
        {
            hi = mid;
        }
        else
        {
            lo = mid;
        }
    }
    return 0.5*(lo + hi);
}


Foam::scalar Foam::sceneNumbers::dragStiffness
(
    const dragLaw& drag, const scalar ur, const scalar eps
)
{
    const scalar h = 1e-4*ur + 1e-12;
    return
        (drag(ur + h, eps) - drag(std::max(ur - h, scalar(0)), eps))
       /(ur + h - std::max(ur - h, scalar(0)));
}


Foam::scalar Foam::sceneNumbers::archimedes
(
    const scalar g, const scalar d, const scalar rhoF, const scalar rhoP,
    const scalar mu
)
{
    return g*d*d*d*rhoF*(rhoP - rhoF)/(mu*mu);
}


Foam::scalar Foam::sceneNumbers::dampingRatio
(
    const scalar kn, const scalar eta, const scalar mEff
)
{
    return eta/(2*std::sqrt(mEff*kn));
}


Foam::scalar Foam::sceneNumbers::contactTime
(
    const scalar kn, const scalar eta, const scalar mEff
)
{
    const scalar zeta = dampingRatio(kn, eta, mEff);
    if (zeta >= 1)
    {
        return GREAT;
    }
    return pi/(std::sqrt(kn/mEff)*std::sqrt(1 - zeta*zeta));
}


Foam::scalar Foam::sceneNumbers::dryRestitution(const scalar zeta)
{
    if (zeta >= 1)
    {
        return 0;
    }
    return std::exp(-pi*zeta/std::sqrt(1 - zeta*zeta));
}


Foam::scalar Foam::sceneNumbers::maxStableDampingRatio(const scalar w0dt)
{
    if (w0dt >= 2)
    {
        return 0;
    }
    // w0 dt (z + sqrt(z^2 - 1)) = 2  =>  z = (q + 1/q)/2, q = 2/(w0 dt)
    const scalar q = 2/w0dt;
    return 0.5*(q + 1/q);
}


Foam::scalar Foam::sceneNumbers::impactStokes
(
    const scalar v, const scalar d, const scalar rhoP, const scalar mu
)
{
    // m v/(6 pi mu r^2) with m = rho_p pi d^3/6, r = d/2
    return rhoP*d*v/(9*mu);
}


Foam::scalar Foam::sceneNumbers::liquidRestitutionFactor
(
    const scalar St, const scalar StCritical
)
{
    if (St <= StCritical)
    {
        return 0;
    }
    return 1 - StCritical/St;
}


Foam::scalar Foam::sceneNumbers::meanLiquidRestitutionFactor
(
    const scalar StMean, const scalar StCritical
)
{
    if (!(StMean > 0))
    {
        return 0;
    }
    // Rayleigh density w/sigma^2 exp(-w^2/(2 sigma^2)), mean sigma sqrt(pi/2);
    // u = w_c/sigma, w_c the speed of St_c
    const double c = std::sqrt(0.5*M_PI);
    const double u = StCritical/StMean*c;
    return std::exp(-0.5*u*u) - u*c*std::erfc(u/std::sqrt(2.0));
}


Foam::scalar Foam::sceneNumbers::relaxationAcceleration
(
    const scalar dv, const scalar beta, const scalar inertia,
    const scalar aRelease
)
{
    return std::min(aRelease, std::abs(dv)*beta/inertia);
}


Foam::sceneNumbers::measuredImpacts Foam::sceneNumbers::judgeImpacts
(
    const std::vector<scalar>& approachSpeeds,
    const scalar band,
    const label nParticles,
    const scalar mRed,
    const scalar eDry,
    const scalar d, const scalar rhoP, const scalar mu,
    const scalar StCritical
)
{
    measuredImpacts m;
    scalar sumW = 0, sumW2 = 0, sumWf = 0, sumImpulseRate = 0;
    for (const scalar w : approachSpeeds)
    {
        const scalar f =
            liquidRestitutionFactor(impactStokes(w, d, rhoP, mu), StCritical);
        sumW += w;
        sumW2 += w*w;
        sumWf += w*f;
        sumImpulseRate += mRed*eDry*(1 - f)*w*w/band;
    }
    m.nApproaching = label(approachSpeeds.size());
    if (sumW > 0)
    {
        m.meanSpeed = sumW2/sumW;
        m.restitutionFactor = sumWf/sumW;
    }
    m.forceChange = nParticles > 0 ? 2*sumImpulseRate/nParticles : 0;
    return m;
}


bool Foam::sceneNumbers::dividedVolumeNeedsSmoothing
(
    const scalar dxOverD, const bool cellSpread
)
{
    return dxOverD < (cellSpread ? 1 : 2);
}


// ************************************************************************* //
