/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
-------------------------------------------------------------------------------
Application
    ccdmSceneAdvisor

Description
    Builds a ccdmFoam case as the solver does at start-up (the solver's own
    createFields.H: fields, particles, force models, voidage; then its scene
    checks), runs no time step, and prints
    the numbers that decide which physical effects matter and which
    numerical settings suffice: density ratio, Archimedes number, terminal
    velocity and incipient fluidisation from the listed drag model, Reynolds
    and Stokes numbers at the inlet and terminal velocities, spin
    parameter, d/dx, DEM step against the contact laws' own contact times
    and stable steps (dem::World::contactTimes), fluid step against the
    drag relaxation time. Each fluid force (and the liquid restitution) is
    estimated relative to the drag and to the buoyant weight:

        WARNING  a neglected effect is large (>= 5 % of the buoyant weight)
        NOTE     a listed effect is < 1 % (cost without benefit)

    A case the solver refuses is refused here with the solver's message;
    the advice is on the scene the solver would run.
    Formulas and assumptions: doc/fidelity.md.

Usage
    ccdmSceneAdvisor [-case dir] [-U 0.3] [-spin 50] [-state file]
                     [-json file] [-warn 0.05] [-note 0.01] [-strict]

    -U       inlet superficial velocity [m/s] (default: the fixedValue
             patch of the start time's U with the largest area-mean |U|)
    -spin    typical particle spin [rad/s] (default: the rms spin of an
             agitated particle state, else impact velocity/d in a moving bed)
    -state   particle state file to judge (default: the solver's particles,
             <startTime>/particles/state, else its particles.insertion)
    -json    also write every number and verdict to this file
    -strict  exit status 1 if there is any WARNING

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "demCloud.H"
#include "particleFluidCoupling.H"
#include "sceneAdvisor.H"
#include "exactRestart.H"  // createFields.H of ccdmFoam uses it

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Judge a ccdmFoam case as the solver builds it (no time step): the"
        " numbers that decide which effects matter, an estimate of each"
        " force, and warnings for large neglected / negligible listed effects"
    );
    argList::noParallel();
    argList::addOption("U", "value", "inlet superficial velocity [m/s]");
    argList::addOption("spin", "value", "typical particle spin [rad/s]");
    argList::addOption("state", "file", "particle state file to read");
    argList::addOption("json", "file", "write the numbers as JSON");
    argList::addOption("warn", "fraction", "warning threshold (0.05)");
    argList::addOption("note", "fraction", "note threshold (0.01)");
    argList::addBoolOption("strict", "exit 1 if there is any warning");

    #include "setRootCase.H"

    // The options first: a bad one is refused before the case is built
    sceneAdvisor::options opts;
    args.readIfPresent("spin", opts.spin);
    args.readIfPresent("warn", opts.warnFraction);
    args.readIfPresent("note", opts.noteFraction);
    scalar Uin = -1;
    if (args.readIfPresent("U", Uin) && Uin < 0)
    {
        FatalErrorInFunction
            << "-U " << Uin << ": must be >= 0" << exit(FatalError);
    }
    fileName stateFile;
    args.readIfPresent("state", stateFile);

    #include "createTime.H"
    #include "createMesh.H"

    // The solver's start-up (applications/solvers/ccdmFoam), so that the
    // advice is on the scene ccdmFoam would run, read by the same readers
    #include "createControl.H"
    #include "createFields.H"
    coupling.checkScene(U);

    const sceneAdvisor advisor
    (
        {
            U, cloud, coupling.forces(), coupling.voidage(),
            couplingProperties, coupling.couplingInterval()
        },
        opts, Uin, stateFile
    );
    advisor.write(Info);

    fileName json;
    if (args.readIfPresent("json", json))
    {
        advisor.writeJson(json);
        Info<< "Wrote " << json << nl << endl;
    }

    Info<< "End\n" << endl;

    const int status = (args.found("strict") && advisor.nWarnings() > 0) ? 1 : 0;
    if (status)
    {
        Info<< "-strict: " << advisor.nWarnings() << " warning(s), exit status 1" << endl;
    }
    // Leave with the status here: returning from main would run argList's
    // ParRunControl destructor, which ends every run with Pstream::exit(0)
    std::exit(status);
}


// ************************************************************************* //
