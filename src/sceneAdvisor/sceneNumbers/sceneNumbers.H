/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
-------------------------------------------------------------------------------
Namespace
    Foam::sceneNumbers

Description
    The numbers of a particle-fluid scene that the scene advisor
    (ccdmSceneAdvisor, sceneAdvisor) judges a case with: the equilibria of
    a drag law (terminal velocity, incipient fluidisation, expanded-bed
    voidage, all by bisection), the linear spring-dashpot contact time, the
    impact Stokes number and the liquid restitution. Functions of scalars,
    SI units; the formulas are listed in doc/fidelity.md.

    The drag law is not written here: dragOf() evaluates the case's own
    drag models (src/fluidForces, fluidForce::forceRole::drag) through the
    fluidForce interface, so the equilibria are those of the drag that runs.

SourceFiles
    sceneNumbers.C

\*---------------------------------------------------------------------------*/

#ifndef sceneNumbers_H
#define sceneNumbers_H

#include "scalar.H"
#include "fluidForce.H"

#include <functional>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sceneNumbers
{

//- A drag law of one particle: the drag [N] along the slip at slip speed
//  ur [m/s] (fluid past the particle at rest) and voidage eps
typedef std::function<scalar(scalar ur, scalar eps)> dragLaw;

//- The drag law of these force models (their summed force along the slip)
//  on a particle of diameter d and density rhoP at rest in a fluid moving at
//  ur, the voidage eps sampled at the particle
dragLaw dragOf
(
    const std::vector<const fluidForce*>& models,
    const scalar d,
    const scalar rhoP
);

//- Slip at which the drag at voidage eps equals the force W (bisection in
//  log ur over 1e-9 .. 1e3 m/s; the drag must grow with the slip)
scalar equilibriumSlip(const dragLaw& drag, const scalar W, const scalar eps);

//- Superficial velocity U = eps*ur of a bed at voidage eps whose drag
//  carries the buoyant weight Wb of each particle
scalar equilibriumSuperficial
(
    const dragLaw& drag, const scalar Wb, const scalar eps
);

//- Voidage of the expanded bed at superficial velocity U, searched in
//  [epsPacked, 1): returns epsPacked if U is below incipient fluidisation
//  and 1 if U is at or above the terminal velocity
scalar expandedVoidage
(
    const dragLaw& drag,
    const scalar U, const scalar Wb, const scalar epsPacked
);

//- Linearised drag coefficient dF/d(ur) [kg/s] (central difference)
scalar dragStiffness(const dragLaw& drag, const scalar ur, const scalar eps);

//- Archimedes number g d^3 rho_f (rho_p - rho_f)/mu^2
scalar archimedes
(
    const scalar g, const scalar d, const scalar rhoF, const scalar rhoP,
    const scalar mu
);

//- Duration of a linear spring-dashpot contact [s]:
//  pi/(w0 sqrt(1 - zeta^2)), w0 = sqrt(kn/mEff), zeta = eta/(2 sqrt(mEff kn));
//  returns GREAT for an overdamped contact (zeta >= 1)
scalar contactTime(const scalar kn, const scalar eta, const scalar mEff);

//- Damping ratio eta/(2 sqrt(mEff kn))
scalar dampingRatio(const scalar kn, const scalar eta, const scalar mEff);

//- Dry restitution exp(-pi zeta/sqrt(1 - zeta^2)) (0 when overdamped)
scalar dryRestitution(const scalar zeta);

//- Largest damping ratio a step dt keeps stable (explicit integration:
//  w0 dt (zeta + sqrt(zeta^2 - 1)) < 2; for zeta < 1 the bound is w0 dt < 2)
scalar maxStableDampingRatio(const scalar w0dt);

//- Impact Stokes number m v/(6 pi mu r^2) = (Re/9) rho_p/rho_f
scalar impactStokes
(
    const scalar v, const scalar d, const scalar rhoP, const scalar mu
);

//- Liquid restitution factor e_liq/e_dry = max(0, 1 - St_c/St)
scalar liquidRestitutionFactor(const scalar St, const scalar StCritical);

//- The same averaged over collisions whose normal impact speeds are
//  Rayleigh-distributed (Maxwellian velocities) with mean speed giving the
//  Stokes number StMean: with u = (St_c/StMean) sqrt(pi/2),
//  <max(0, 1 - St_c/St)> = exp(-u^2/2) - u sqrt(pi/2) erfc(u/sqrt 2)
scalar meanLiquidRestitutionFactor
(
    const scalar StMean, const scalar StCritical
);

//- Acceleration of a particle whose velocity is dv off the velocity the
//  drag relaxes it to: dv beta/inertia (beta = dF_D/du_r, inertia = m plus
//  the added mass), at most aRelease, a particle's from rest (for which dv
//  is the whole drag-limited speed Wb/beta, so aRelease = Wb/inertia)
scalar relaxationAcceleration
(
    const scalar dv, const scalar beta, const scalar inertia,
    const scalar aRelease
);

//- The impacts measured in a particle state and what the liquid
//  restitution changes at them
struct measuredImpacts
{
    label nApproaching = 0;       // pairs closing within the gap band
    scalar meanSpeed = 0;         // collision-weighted: sum w^2/sum w
    scalar restitutionFactor = 1; // collision-weighted <e_liq/e_dry>
    scalar forceChange = 0;       // rebound impulse removed per particle per s [N]
};

//- Judge the measured normal approach speeds w of the neighbour pairs whose
//  gap is within `band` of contact: collision-weighted means (a pair closes
//  at a rate ~ w, so weight w: for Maxwellian neighbours sum w^2/sum w =
//  sqrt(pi theta), the Rayleigh mean), and the rebound impulse the liquid
//  law removes, per particle and unit time: (2/N) sum mRed eDry (1 - f(w)) w
//  w/band (each impact loses mRed (e_dry - e_liq) w; a pair within the band
//  closing at w impacts at a rate ~ w/band; each impact acts on 2 of the N
//  particles); f(w) = max(0, 1 - St_c/St(w))
measuredImpacts judgeImpacts
(
    const std::vector<scalar>& approachSpeeds,
    const scalar band,
    const label nParticles,
    const scalar mRed,
    const scalar eDry,
    const scalar d, const scalar rhoP, const scalar mu,
    const scalar StCritical
);

//- Does dividedVolume at this cell size need smoothing? A particle's volume
//  must be spread over >= 2 d (the linear spread's measured limit, dx >= 2 d
//  unsmoothed: doc/fidelity.md); the cell spread (cellSpread) spreads each
//  point over its cell, so a particle over d + dx: enough from dx = d
bool dividedVolumeNeedsSmoothing(const scalar dxOverD, const bool cellSpread);

} // End namespace sceneNumbers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
