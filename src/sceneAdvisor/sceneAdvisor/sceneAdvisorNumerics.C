/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "sceneAdvisor.H"
#include "sceneAdvisorText.H"
#include "fluidForceList.H"
#include "dem/StepAdvice.hpp"

using namespace Foam::sceneAdvisorText;
namespace sn = Foam::sceneNumbers;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sceneAdvisor::judgeDemStep(const operatingState& op)
{
    const sceneInput& s = input_;
    // ---- Numerics: DEM step against contact time, from the contact laws
    // (dem::World::contactTimes: each law's own t_c, restitution and
    // stable step; a law whose t_c depends on the impact speed is evaluated
    // at characteristicVelocity)

    // The fastest normal impact the scene expects: a wall impact at u_t or
    // the typical impact, whichever is faster
    const scalar vFastest = max(op.uT, op.vImpact);
    const DynamicList<sceneInput::contact> atFastest =
        vFastest > s.characteristicVelocity
      ? s.contactsAt(vFastest)
      : DynamicList<sceneInput::contact>();

    add("dtDem", "DEM step", s.dtDem, "s", "demProperties dt");
    forAll(s.contacts, ci)
    {
        const sceneInput::contact& c = s.contacts[ci];
        const bool linear = (c.law == "linear");
        const scalar tc = c.tContact;
        const scalar steps = tc/s.dtDem;
        const std::string key(c.wall ? "Wall" : "Pair");
        const bool named =
            c.name.size() > 6 && c.name.substr(c.name.size() - 6) == "(wall)";
        const std::string what
        (
            c.name + (named ? "" : (c.wall ? " (wall)" : " (pair)"))
        );
        if (linear)
        {
            const scalar zeta = sn::dampingRatio(c.kn, c.eta, c.mEff);
            add("tContact" + key, "contact time t_c, " + what, tc, "s",
                "pi/(w0 sqrt(1 - zeta^2)), m_eff = " + fmt(c.mEff) + " kg");
            add("stepsPerContact" + key, "t_c/dt, " + what, steps, "",
                "accuracy: >= 20 (t_c/50 is the usual rule)");
            add("restitutionDry" + key, "dry restitution, " + what,
                c.restitution, "", "zeta = " + fmt(zeta, "%.3g"));
            // the law's stable step is 2/w0
            add("maxStableZeta" + key, "largest stable damping ratio, " + what,
                sn::maxStableDampingRatio(2*s.dtDem/c.stableStep), "",
                "explicit step; the liquid law's e -> 0 needs zeta >~ 1");
        }
        else
        {
            add("tContact" + key, "contact time t_c, " + what, tc, "s",
                "law " + c.law + " at the impact speed "
              + fmt(c.impactSpeed, "%.3g") + " m/s (characteristicVelocity),"
                " m_eff = " + fmt(c.mEff) + " kg");
            add("stepsPerContact" + key, "t_c/dt, " + what, steps, "",
                "accuracy: >= 20 (t_c/50 is the usual rule)");
            add("restitutionDry" + key, "dry restitution, " + what,
                c.restitution, "", "law " + c.law);
            add("stableStep" + key, "largest stable DEM step, " + what,
                c.stableStep, "s",
                "law " + c.law + ": explicit limit 2/omega at the impact's"
                " stiffness");
        }

        // The contact at the fastest impact, where the law's t_c depends on
        // the impact speed and it is faster than characteristicVelocity
        const sceneInput::contact* fast = nullptr;
        for (const sceneInput::contact& f : atFastest)
        {
            if (f.name == c.name && f.tContact < tc*(1 - 1e-9))
            {
                fast = &f;
            }
        }
        const scalar tcJudged = fast ? fast->tContact : tc;
        const scalar stepsJudged = tcJudged/s.dtDem;
        const scalar stableJudged = fast ? fast->stableStep : c.stableStep;
        const std::string at =
            fast
          ? " at the fastest expected impact, " + fmt(vFastest, "%.3g")
          + " m/s; characteristicVelocity " + fmt(s.characteristicVelocity, "%.3g")
          + " m/s is slower: raise it"
          : std::string();
        if (fast)
        {
            add("stepsPerContactFastest" + key, "t_c/dt at the fastest impact, "
              + what, stepsJudged, "", "law " + c.law + " at "
              + fmt(vFastest, "%.3g") + " m/s (max of u_t and the typical impact)");
        }

        if (s.dtDem >= stableJudged)
        {
            judgeSetting("DEM step " + c.name, "WARNING",
                "dt = " + fmt(s.dtDem) + " s is unstable for " + c.name
              + " (at or above the law's stable step "
              + fmt(stableJudged, "%.3g") + " s" + at + ")");
        }
        else if (stepsJudged < dem::stepAdvice::warnBelow)
        {
            judgeSetting("DEM step " + c.name, "WARNING",
                "t_c/dt = " + fmt(stepsJudged, "%.3g") + " < "
              + fmt(dem::stepAdvice::warnBelow, "%g") + " for " + c.name + at
              + ": the contact is under-resolved (restitution error)");
        }
        else if (stepsJudged > dem::stepAdvice::noteAbove)
        {
            judgeSetting("DEM step " + c.name, "NOTE",
                "t_c/dt = " + fmt(stepsJudged, "%.3g") + " > "
              + fmt(dem::stepAdvice::noteAbove, "%g") + " for " + c.name + at
              + ": finer than accuracy needs (cost without benefit)");
        }
        else
        {
            // what the law costs against the linear one at equal t_c: the
            // fidelity ladder's measurement (doc/fidelity.md, contactLaw)
            const std::string cost =
                c.law == "hertzMindlin"
              ? "; ~5 % more DEM time than law linear at equal t_c (measured,"
                " doc/fidelity.md)"
              : "";
            judgeSetting("DEM step " + c.name, "ok",
                "t_c/dt = " + fmt(stepsJudged, "%.3g") + " for " + c.name
              + " (t_c = " + fmt(1e6*tcJudged, "%.3g") + " us" + at
              + (linear ? "" : ", law " + c.law) + ")" + cost);
        }
    }
}


void Foam::sceneAdvisor::judgeNumerics(const operatingState& op)
{
    judgeDemStep(op);

    const sceneInput& s = input_;
    const scalar d = s.d;
    const scalar V = s.particleVolume();
    const scalar m = s.particleMass();
    particleKinematics particle;    // the mean particle at rest
    particle.d = d;
    particle.rhoP = s.rhoP;
    const scalar uT = op.uT, U = op.U, epsBed = op.epsBed, eps0 = op.eps0;
    const scalar vImpact = op.vImpact, betaOp = op.betaOp;
    const scalar bedHeightExpanded = op.bedHeightExpanded;
    const bool settling = op.settling, carriedOut = op.carriedOut;

    // Coupling interval and fluid step
    const scalar nSub = s.deltaT/s.dtDem;
    add("deltaT", "fluid step", s.deltaT, "s", "controlDict deltaT");
    add("demStepsPerFluidStep", "DEM steps per fluid step", nSub, "",
        "the coupling interval");
    add("couplingInterval", "fluid steps per coupling step", s.couplingInterval,
        "", "couplingProperties couplingInterval: forces re-sampled every "
      + fmt(s.couplingInterval*nSub, "%.6g") + " DEM steps");
    const scalar uFluid = settling ? 0 : U/epsBed;
    const scalar uParticle = settling ? uT : vImpact;
    const scalar Co = uFluid*s.deltaT/s.dx;
    const scalar CoP = uParticle*s.deltaT/s.dx;
    add("Courant", "Courant number (fluid)", Co, "", "(U/eps) deltaT/dx");
    add("CourantParticle", "particle Courant number", CoP, "",
        "typical particle speed deltaT/dx");
    if (max(Co, CoP) > 1)
    {
        judgeSetting("fluid step", "WARNING",
            "Courant number " + fmt(max(Co, CoP), "%.3g")
          + " > 1: the fluid step is too long for the flow or the particles");
    }

    // the particle's inertia in the DEM: its mass and the listed models'
    // implicit extra mass
    const scalar mEff = m + s.forces->extraMass(particle);
    const scalar tauP = mEff/betaOp;
    add("dragRelaxationTime", "drag relaxation time tau_p", tauP, "s",
        "m_eff/(dF/du_r) at the operating state");
    add("deltaTOverTauP", "fluid step / tau_p", s.deltaT/tauP, "",
        "the drag is frozen over a fluid step: << 1 for accuracy");
    if (s.deltaT > 0.2*tauP)
    {
        judgeSetting("fluid step", "WARNING",
            "deltaT/tau_p = " + fmt(s.deltaT/tauP, "%.3g")
          + " > 0.2: the particle relaxes to the fluid within a few fluid"
            " steps; shorten deltaT");
    }
    else
    {
        judgeSetting("fluid step",
            max(Co, CoP) > 1 ? "WARNING" : "ok",
            "deltaT/tau_p = " + fmt(s.deltaT/tauP, "%.3g") + ", Courant "
          + fmt(max(Co, CoP), "%.3g"));
    }

    // The column against the bed
    if (carriedOut)
    {
        judgeSetting("column", "WARNING",
            "U = " + fmt(U) + " m/s >= u_t = " + fmt(uT, "%.3g")
          + " m/s: the particles are carried out of the column");
    }
    else if (bedHeightExpanded > s.domainHeight)
    {
        judgeSetting("column", "WARNING",
            "the expanded bed (" + fmt(bedHeightExpanded, "%.3g")
          + " m at eps = " + fmt(epsBed, "%.3g") + ") is taller than the"
            " domain (" + fmt(s.domainHeight, "%.3g") + " m): particles"
            " reach the outlet");
    }

    // Mesh against particle size
    const scalar dxOverD = s.dx/d;
    const scalar VcellOverVp = s.cellVolume/V;
    add("dxOverD", "cell size / d", dxOverD, "",
        "particleCentre needs >= 3-4; dividedVolume works down to ~1");
    add("dOverDx", "d/dx", 1/dxOverD, "", "");
    add("cellOverParticleVolume", "cell volume / particle volume", VcellOverVp, "",
        "one particle changes a cell's voidage by the inverse");
    add("voidageJump", "voidage step of one particle", 1/VcellOverVp, "",
        "particleCentre: the jump of eps when a centre crosses a face");
    add("particlesPerCellPacked", "particles per cell (packed)",
        (1 - eps0)*VcellOverVp, "", "at eps_0");

    if (s.voidageModel == "particleCentre")
    {
        if (dxOverD < 3)
        {
            judgeSetting("voidage model", "WARNING",
                "particleCentre with dx/d = " + fmt(dxOverD, "%.3g")
              + " < 3: each centre moves eps by " + fmt(1/VcellOverVp, "%.2g")
              + "; use dividedVolume");
        }
        else if (dxOverD < 4)
        {
            judgeSetting("voidage model", "NOTE",
                "particleCentre with dx/d = " + fmt(dxOverD, "%.3g")
              + ": marginal (3-4 d); dividedVolume is safer");
        }
        else
        {
            judgeSetting("voidage model", "ok",
                "particleCentre with dx/d = " + fmt(dxOverD, "%.3g"));
        }
    }
    else if (s.voidageModel == "dividedVolume")
    {
        const bool cellSpread = (s.pointSpread == "cell");
        if
        (
            sn::dividedVolumeNeedsSmoothing(dxOverD, cellSpread)
         && s.smoothingModel == "none"
        )
        {
            judgeSetting("voidage model", "WARNING",
                "dividedVolume with dx/d = " + fmt(dxOverD, "%.3g")
              + (cellSpread ? " < 1 (pointSpread cell)" : " < 2 (pointSpread "
              + s.pointSpread + ")")
              + " and no smoothing: add smoothing { model diffusion;"
                " length " + fmt(1.5*d, "%.2g") + "; }");
        }
        else if (dxOverD >= 4)
        {
            judgeSetting("voidage model", "NOTE",
                "dividedVolume with dx/d = " + fmt(dxOverD, "%.3g")
              + ": particleCentre may do as well here (cheaper) if the solver "
                "accepts it (its face-crossing speed limit, doc/stability.md "
                "section 6)");
        }
        else
        {
            judgeSetting("voidage model", "ok",
                "dividedVolume with dx/d = " + fmt(dxOverD, "%.3g")
              + (s.smoothingModel != "none" ? ", smoothed" : "")
              + (
                    s.smoothingModel == "none" && dxOverD < 2 && cellSpread
                  ? " (pointSpread cell spreads a particle over d + dx >= 2 d:"
                    " no smoothing needed, doc/fidelity.md)"
                  : ""
                ));
        }
    }
    else if (!s.voidageModel.empty())
    {
        judgeSetting("voidage model", "ok",
            s.voidageModel + ": not judged by the advisor");
    }
    if (s.minVoidage > 0 && s.minVoidage > eps0)
    {
        judgeSetting("minVoidage", "WARNING",
            "minVoidage " + fmt(s.minVoidage) + " > packed voidage "
          + fmt(eps0, "%.3g") + ": the bound lowers the fixed bed's drag");
    }
}

// ************************************************************************* //
