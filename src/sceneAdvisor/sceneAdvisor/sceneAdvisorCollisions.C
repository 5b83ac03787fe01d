/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "sceneAdvisor.H"
#include "sceneAdvisorText.H"
#include "mathematicalConstants.H"

using Foam::constant::mathematical::pi;
using namespace Foam::sceneAdvisorText;
namespace sn = Foam::sceneNumbers;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sceneAdvisor::estimateImpacts(operatingState& op) const
{
    // Typical impact: the normal relative speed of colliding neighbours.
    // Velocities Maxwellian with a variance theta per moving direction: the
    // collisions' normal relative speeds w are Rayleigh-distributed with
    // sigma^2 = 2 theta, their mean sqrt(pi theta). theta from the particle
    // state's fluctuations when it has any (measured), else from a model:
    // a particle released across the mean gap to its neighbour under its
    // buoyant weight, its speed limited by the drag's response (the drag
    // balances the weight on average, so a free fall overestimates it).
    const sceneInput& s = input_;
    const scalar d = s.d;
    const scalar Wb = op.Wb, uT = op.uT, eps0 = op.eps0, epsBed = op.epsBed;
    const scalar ur = op.ur, aP = op.aP;
    const bool settling = op.settling, fixedBed = op.fixedBed;
    const bool carriedOut = op.carriedOut;
    op.stateAgitated =
        s.velocityFluctuation > 1e-3*uT && s.nParticles > 1;
    const bool stateAgitated = op.stateAgitated;
    scalar vImpact = 0;
    bool distributed = false;   // a Rayleigh spread of w about vImpact
    std::string vWhy;
    op.betaOp =
        sn::dragStiffness(op.drag, max(ur, 1e-6), settling ? 1 : epsBed);
    const scalar betaOp = op.betaOp;
    if (fixedBed)
    {
        vWhy = "fixed bed: no impacts";
    }
    else if (stateAgitated && !s.approachSpeeds.empty())
    {
        // the impacts that occur: the state's closing neighbour pairs,
        // collision-weighted (for Maxwellian neighbours this is the
        // sqrt(pi theta) below; neighbours moving together close slower)
        vImpact = sn::judgeImpacts
        (
            s.approachSpeeds, s.approachBand, s.nParticles,
            0.5*s.particleMass(), 1, d, s.rhoP, s.mu, 10
        ).meanSpeed;
        op.impactsMeasured = true;
        vWhy = "measured: collision-weighted approach speed of the state's "
            + fmt(scalar(s.approachSpeeds.size()), "%.0f") + " neighbour pairs"
              " closing within " + fmt(s.approachBand, "%.2g") + " m of contact"
              " (rms fluctuation " + fmt(s.velocityFluctuation, "%.3g")
            + " m/s)";
    }
    else if (stateAgitated)
    {
        vImpact = std::sqrt(pi)*s.velocityFluctuation;
        distributed = true;
        vWhy = "sqrt(pi) x the particle state's rms fluctuation "
            + fmt(s.velocityFluctuation, "%.3g") + " m/s (mean normal"
            " relative speed of Maxwellian neighbours)";
    }
    else if (settling || carriedOut)
    {
        vImpact = uT;
        vWhy = "u_t (impact on a wall)";
    }
    else
    {
        const scalar k = (s.thickness < 2*d) ? 2 : 3;
        const scalar gap = d*(std::pow((1 - eps0)/(1 - epsBed), 1/k) - 1);
        // x = t/tau: gap/(vInf tau) = x - 1 + exp(-x), v = vInf (1 - exp(-x))
        const scalar vInf = Wb/betaOp;
        const scalar tau = vInf/aP;
        const scalar S = gap/max(vInf*tau, VSMALL);
        scalar lo = 0, hi = S + 1;
        for (int it = 0; it < 100; ++it)
        {
            const scalar x = 0.5*(lo + hi);
            (x - 1 + std::exp(-x) < S ? lo : hi) = x;
        }
        vImpact = std::min(vInf*(1 - std::exp(-0.5*(lo + hi))), uT);
        distributed = true;
        vWhy = "model: release across the mean gap " + fmt(gap, "%.2g")
            + " m, drag-limited (Wb/beta = " + fmt(vInf, "%.3g")
            + " m/s, tau = " + fmt(tau, "%.3g") + " s)";
    }

    op.vImpact = vImpact;
    op.impactsDistributed = distributed;
    op.impactWhy = vWhy;
}


void Foam::sceneAdvisor::judgeCollisions(const operatingState& op)
{
    const sceneInput& s = input_;
    const scalar d = s.d, rhoP = s.rhoP, mu = s.mu;
    const scalar vImpact = op.vImpact;
    const bool distributed = op.impactsDistributed;
    const std::string& vWhy = op.impactWhy;

    scalar StCritical = 10;
    bool liquidDamping = false;
    std::string lawWithoutLiquid;   // a contact law that has no liquid damping
    for (const auto& c : s.contacts)
    {
        if (c.law != "linear")
        {
            lawWithoutLiquid = c.law;
        }
        if (c.damping == "liquid")
        {
            liquidDamping = true;
            StCritical = c.stokesCritical;
        }
    }
    const scalar StImpact = sn::impactStokes(vImpact, d, rhoP, mu);
    // Measured impacts: what the liquid law changes at each of them, and
    // the rebound impulse it removes per unit time, a force that compares
    // with the buoyant weight like the fluid forces (the pair's dry
    // restitution, equal spheres: m_red = m/2)
    sn::measuredImpacts measured;
    if (op.impactsMeasured)
    {
        scalar eDry = 1;
        for (const auto& c : s.contacts)
        {
            if (!c.wall)
            {
                eDry = c.restitution;
                break;
            }
        }
        measured = sn::judgeImpacts
        (
            s.approachSpeeds, s.approachBand, s.nParticles,
            0.5*s.particleMass(), eDry, d, rhoP, mu, StCritical
        );
    }
    const scalar eFactor =
        op.impactsMeasured ? measured.restitutionFactor
      : distributed
      ? sn::meanLiquidRestitutionFactor(StImpact, StCritical)
      : sn::liquidRestitutionFactor(StImpact, StCritical);
    if (s.velocityFluctuation >= 0)
    {
        add("velocityFluctuation", "rms velocity fluctuation (state)",
            s.velocityFluctuation, "m/s",
            "about the mean of 2 d layers, per moving direction ("
          + fmt(s.nMovingDirections, "%.0f") + ")");
    }
    add("impactVelocity", "typical impact velocity", vImpact, "m/s", vWhy);
    add("StImpact", "impact Stokes number", StImpact, "",
        "at the typical impact; St_c = " + fmt(StCritical)
      + ": no rebound below it");
    add("restitutionFactor", "e_liquid/e_dry at the impacts", eFactor, "",
        op.impactsMeasured
      ? "1 - St_c/St at each measured impact, collision-weighted"
      : distributed
      ? "1 - St_c/St averaged over Rayleigh-distributed impact speeds"
      : "1 - St_c/St");
    const scalar relForce =
        op.impactsMeasured ? measured.forceChange/op.Wb : -1;
    // a connected plug (a lasting contact per two particles or more): the
    // liquid law also damps the lasting contacts, which the impacts' force
    // does not count, so a listed liquid restitution gets no NOTE
    const bool lastingContacts =
        s.nOverlappingPairs >= 0 && 2*s.nOverlappingPairs >= s.nParticles;
    if (op.impactsMeasured)
    {
        add("overlappingPairs", "pairs in lasting contact (state)",
            s.nOverlappingPairs, "", "overlapping neighbours");
        add("restitutionForce", "rebound impulse the liquid removes / Wb",
            relForce, "", "(2/N) sum m_red e_dry (1 - e_liq/e_dry) w^2/band"
            " over the measured impacts, per particle");
    }
    {
        const scalar change = (vImpact > 0) ? 1 - eFactor : 0;
        std::string level("ok"), message;
        const std::string size =
            "e_liquid/e_dry = " + fmt(eFactor, "%.3g") + " at St = "
          + fmt(StImpact, "%.3g") + " (v = " + fmt(vImpact, "%.2g") + " m/s)"
          + (
                op.impactsMeasured
              ? "; the impacts' rebound impulse changes by "
              + percent(relForce) + " of the buoyant weight"
              : ""
            );
        // measured impacts: judged by the force they carry, as the fluid
        // forces are; else by the change of e at the modelled impact
        const scalar judged = op.impactsMeasured ? relForce : change;
        if (op.impactsMeasured && liquidDamping && judged < opts_.noteFraction && lastingContacts)
        {
            message = "listed, impacts carry " + percent(relForce) + " of the"
                " buoyant weight, but the law also damps the "
              + fmt(scalar(s.nOverlappingPairs), "%.0f") + " lasting contacts"
                " (not estimated): " + size;
        }
        else if (!liquidDamping && judged >= opts_.warnFraction)
        {
            level = "WARNING";
            message = "neglected liquid restitution lowers e by ~"
                + percent(change) + ": " + size
              + (
                    lawWithoutLiquid.empty() ? ""
                  : "; law " + lawWithoutLiquid + " has no liquid damping"
                    " (law linear with damping liquid has)"
                );
        }
        else if (liquidDamping && judged < opts_.noteFraction)
        {
            level = "NOTE";
            message = "listed liquid restitution changes e by < "
                + percent(opts_.noteFraction) + " (cost without benefit): "
                + size;
        }
        else
        {
            message = std::string(liquidDamping ? "listed" : "not listed")
                + ", changes e by " + percent(change) + ": " + size;
        }
        forces_.push_back
            ({"liquidRestitution", liquidDamping, relForce, change, level, message});
    }
}

// ************************************************************************* //
