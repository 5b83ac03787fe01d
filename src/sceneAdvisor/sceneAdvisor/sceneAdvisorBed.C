/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "sceneAdvisor.H"
#include "forceModelsByRole.H"
#include "sceneAdvisorText.H"

using namespace Foam::sceneAdvisorText;
namespace sn = Foam::sceneNumbers;
typedef Foam::fluidForce::forceRole forceRole;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::sceneAdvisor::operatingState Foam::sceneAdvisor::judgeBed
(
    forceModelsByRole& models
)
{
    const sceneInput& s = input_;
    const scalar g = mag(s.g);
    const scalar d = s.d;
    const scalar rhoF = s.rhoF, rhoP = s.rhoP, mu = s.mu;
    const scalar Wb = s.buoyantWeight();

    // ---- The scene

    add("nParticles", "particles", s.nParticles, "", s.particleSource);
    add("d", "diameter d", d, "m",
        s.dMax > s.dMin*(1 + 1e-9)
      ? "mean; range " + fmt(s.dMin) + " - " + fmt(s.dMax) + " m"
      : "monodisperse");
    add("densityRatio", "density ratio rho_p/rho_f", rhoP/rhoF, "",
        "< ~10: the fluid's inertia forces (added mass, pressure gradient)"
        " are a sizeable part of the particle's");
    const scalar Ar = sn::archimedes(g, d, rhoF, rhoP, mu);
    add("Ar", "Archimedes number Ar", Ar, "",
        "g d^3 rho_f (rho_p - rho_f)/mu^2: > 1e5 means inertial (Newton-regime) settling");
    add("buoyantWeight", "buoyant weight Wb", Wb, "N",
        "(rho_p - rho_f) V g: the force every estimate is measured against");

    // The drag: the listed drag models (else the reference one) evaluated
    // for the mean particle through the fluidForce interface
    const bool dragListed = models.isListed(forceRole::drag);
    const std::vector<const fluidForce*> dragModels =
        models.estimating(forceRole::drag);
    const sn::dragLaw drag = sn::dragOf(dragModels, d, rhoP);
    const std::string dragName =
        typeNames(dragModels) + (dragListed ? "" : " (not listed)");

    // Terminal state: a lone particle, eps = 1
    const scalar uT = sn::equilibriumSlip(drag, Wb, 1);
    const scalar ReT = rhoF*d*uT/mu;
    const scalar StT = sn::impactStokes(uT, d, rhoP, mu);
    add("uTerminal", "terminal velocity u_t", uT, "m/s",
        "drag (" + dragName + ") = buoyant weight at eps = 1 (bisection)");
    add("ReTerminal", "Re at u_t", ReT, "", "rho_f d u_t/mu");
    add("StTerminal", "impact Stokes number at u_t", StT, "",
        "(Re/9) rho_p/rho_f; St >> St_c = 10: liquid barely changes e");

    // Incipient fluidisation of the packed bed
    const scalar eps0 = s.packedVoidage;
    const scalar Umf = sn::equilibriumSuperficial(drag, Wb, eps0);
    add("packedVoidage", "packed-bed voidage eps_0", eps0, "",
        s.packedVoidageMeasured
      ? "measured from the particles (bed height "
        + fmt(s.bedHeight) + " m)"
      : "assumed (no particle state to measure it from)");
    add("Umf", "incipient fluidisation U_mf", Umf, "m/s",
        "superficial U whose drag carries Wb at eps_0 (" + dragName + ")");
    add("ReMf", "Re at U_mf", rhoF*d*Umf/mu, "", "superficial");

    // The operating state at the inlet velocity
    const scalar U = s.Uin;
    const bool settling = !(U > 0);
    const scalar epsBed =
        settling ? 1 : sn::expandedVoidage(drag, U, Wb, eps0);
    const bool fixedBed = !settling && U < Umf;
    const bool carriedOut = !settling && U >= uT;
    const scalar ur = settling ? uT : U/epsBed;
    const scalar FD =
        settling ? Wb : drag(ur, epsBed);
    const std::string stateName =
        settling ? "settling at u_t (no inlet flow)"
      : carriedOut ? "inlet above u_t: the particles are carried out"
      : fixedBed ? "fixed bed (U < U_mf)"
      : "fluidised bed";

    add("Uin", "inlet superficial velocity U", U, "m/s", s.inletSource);
    add("UinOverUmf", "U/U_mf", U/Umf, "", stateName);
    add("ReInlet", "Re at U", rhoF*d*U/mu, "", "rho_f d U/mu (superficial)");
    add("StInlet", "impact Stokes number at U", sn::impactStokes(U, d, rhoP, mu),
        "", "(Re/9) rho_p/rho_f at v = U");
    add("bedVoidage", "bed voidage at U", epsBed, "",
        settling ? "lone particle"
      : fixedBed ? "= eps_0 (not fluidised)"
      : "drag = Wb at U (Richardson-Zaki-like expansion)");
    scalar bedHeightExpanded = -1;
    if (!settling && !fixedBed && !carriedOut && s.bedHeight > 0)
    {
        bedHeightExpanded = s.bedHeight*(1 - eps0)/(1 - epsBed);
        add("bedHeightExpanded", "expanded bed height", bedHeightExpanded,
            "m", "H_0 (1 - eps_0)/(1 - eps)");
    }
    add("slip", "slip velocity |u_r|", ur, "m/s",
        settling ? "= u_t" : "interstitial U/eps (particles at rest on average)");
    add("ReSlip", "Re at the slip", rhoF*d*ur/mu, "", "rho_f d |u_r|/mu");
    add("dragOverWb", "drag / Wb", FD/Wb, "",
        "1 when the bed is fluidised or the particle settles");


    operatingState op;
    op.Wb = Wb;
    op.drag = drag;
    op.dragListed = dragListed;
    op.dragName = dragName;
    op.uT = uT;
    op.eps0 = eps0;
    op.Umf = Umf;
    op.U = U;
    op.settling = settling;
    op.fixedBed = fixedBed;
    op.carriedOut = carriedOut;
    op.epsBed = epsBed;
    op.ur = ur;
    op.FD = FD;
    op.bedHeightExpanded = bedHeightExpanded;
    return op;
}

// ************************************************************************* //
