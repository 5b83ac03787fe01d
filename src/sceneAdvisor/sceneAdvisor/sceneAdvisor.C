/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "sceneAdvisor.H"
#include "forceModelsByRole.H"
#include "sceneAdvisorText.H"
#include "fluidForceList.H"

using namespace Foam::sceneAdvisorText;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sceneAdvisor::sceneAdvisor
(
    const sceneInput::sources& from,
    const options& opts,
    const scalar Uin,
    const fileName& stateFile
)
:
    clock0_(std::clock()),
    input_(from, Uin, stateFile),
    opts_(opts)
{
    compute();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sceneAdvisor::add
(
    const std::string& key, const std::string& label, const scalar v,
    const std::string& unit, const std::string& meaning
)
{
    quantities_.push_back({key, label, v, unit, meaning});
}


void Foam::sceneAdvisor::judgeForce
(
    const std::string& effect, const bool listed, const scalar F,
    const scalar Wb, const scalar FD, const std::string& what
)
{
    const scalar rW = F/Wb;
    const scalar rD = FD > VSMALL ? F/FD : -1;
    std::string level("ok");
    std::string message;
    const std::string sizes =
        percent(rW) + " of the buoyant weight, " + percent(rD) + " of the drag";
    if (!listed && rW >= opts_.warnFraction)
    {
        level = "WARNING";
        message = "neglected " + effect + " is ~" + percent(rW)
            + " of the buoyant weight (" + percent(rD) + " of the drag): "
            + what;
    }
    else if
    (
        listed
     && rW < opts_.noteFraction
     && (rD < 0 || rD < opts_.noteFraction)
    )
    {
        level = "NOTE";
        message = "listed " + effect + " is < " + percent(opts_.noteFraction)
            + " (" + sizes + "): cost without benefit; " + what;
    }
    else
    {
        message = std::string(listed ? "listed" : "not listed") + ", "
            + sizes + "; " + what;
    }
    forces_.push_back({effect, listed, rW, rD, level, message});
}


void Foam::sceneAdvisor::judgeSetting
(
    const std::string& effect, const std::string& level,
    const std::string& message
)
{
    numerics_.push_back({effect, true, -1, -1, level, message});
}



void Foam::sceneAdvisor::compute()
{
    const sceneInput& s = input_;
    // rho_p is the particles' mass over their volume: equal to rho_f within
    // its round-off (1e-9, far above it) is neutrally buoyant
    if (!(s.rhoP > s.rhoF*(1 + 1e-9)))
    {
        FatalErrorInFunction
            << "particle density " << s.rhoP << " <= fluid density " << s.rhoF
            << ": the advisor's states (settling, fluidisation) assume heavy"
            << " particles" << exit(FatalError);
    }

    forceModelsByRole models(*s.forces);
    operatingState op = judgeBed(models);
    judgeFluidForces(op, models);
    judgeCollisions(op);
    judgeNumerics(op);

    cpuSeconds_ = scalar(std::clock() - clock0_)/CLOCKS_PER_SEC;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::sceneAdvisor::nWarnings() const
{
    label n = 0;
    for (const auto* list : {&forces_, &numerics_})
    {
        for (const auto& v : *list)
        {
            n += (v.level == "WARNING");
        }
    }
    return n;
}


Foam::label Foam::sceneAdvisor::nNotes() const
{
    label n = 0;
    for (const auto* list : {&forces_, &numerics_})
    {
        for (const auto& v : *list)
        {
            n += (v.level == "NOTE");
        }
    }
    return n;
}


// ************************************************************************* //
