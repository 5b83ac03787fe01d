/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "sceneInput.H"
#include "demCloud.H"
#include "fluidForceList.H"
#include "voidageModel.H"
#include "volFields.H"
#include "Time.H"
#include "OSspecific.H"
#include "fixedValueFvPatchFields.H"

#include "dem/World.hpp"

#include <vector>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sceneInput::sceneInput
(
    const sources& from,
    const scalar UinGiven,
    const fileName& stateFile
)
{
    const fvMesh& mesh = from.U.mesh();
    const Time& runTime = mesh.time();

    // The fluid as the force models have it
    const fluidProperties& fluid = from.forces.fluid();
    rhoF = fluid.rho;
    mu = fluid.mu;
    nu = fluid.nu();
    g = fluid.g;
    if (mag(g) < VSMALL)
    {
        FatalErrorInFunction
            << "gravity " << g << " is zero; the advisor judges"
            << " forces against the buoyant weight" << exit(FatalError);
    }

    measureMesh(mesh);

    forces = &from.forces;
    voidageModel = from.voidage.type();
    minVoidage = from.voidage.minVoidage();
    {
        // The voidage model accepted this dictionary: no smoothing entry
        // is no smoothing
        const dictionary& v = from.couplingDict.subDict("voidage");
        smoothingModel =
            v.isDict("smoothing")
          ? v.subDict("smoothing").get<word>("model")
          : word("none");
        // dividedVolume's default spread is the cell's (doc/solver.md 5)
        pointSpread =
            v.subOrEmptyDict("dividedVolumeCoeffs")
            .lookupOrDefault<word>("pointSpread", "cell");
    }
    couplingInterval = from.couplingInterval;
    deltaT = runTime.deltaTValue();

    // The DEM as the solver configured it
    const dem::WorldConfig& cfg = from.cloud.world().config();
    dtDem = from.cloud.dt();

    if (stateFile.empty())
    {
        // The cloud's particles: the start time's state (where demCloud
        // reads it) or the particles it inserted
        const fileName state
        (
            runTime.globalPath()/runTime.timeName()/"particles"/"state"
        );
        const bool fromState = isFile(state);
        readParticles(from.cloud.particles(), cfg, fromState);
        particleSource =
            fromState ? string(state) : string("demProperties particles.insertion");
    }
    else
    {
        if (!isFile(stateFile))
        {
            FatalErrorInFunction
                << "particle state file " << stateFile << " not found"
                << exit(FatalError);
        }
        // The DEM's own reader, into a world of the solver's configuration
        dem::World world(cfg);
        try
        {
            world.readState(std::string(stateFile));
        }
        catch (const std::exception& err)
        {
            FatalErrorInFunction
                << "Cannot read the particles from " << stateFile << ": "
                << err.what() << exit(FatalError);
        }
        readParticles(world.particles(), cfg, true);
        particleSource = stateFile;
        contacts = contactsOf(world);
        contactProbe_ = smallestParticlesOf(world, cfg.characteristicVelocity);
    }
    if (stateFile.empty())
    {
        contacts = contactsOf(from.cloud.world());
        contactProbe_ =
            smallestParticlesOf(from.cloud.world(), cfg.characteristicVelocity);
    }
    characteristicVelocity = cfg.characteristicVelocity;

    if (UinGiven >= 0)
    {
        Uin = UinGiven;
        inletSource = "option -U";
    }
    else
    {
        readInlet(from.U);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sceneInput::particleVolume() const
{
    particleKinematics mean;
    mean.d = d;
    return mean.volume();
}


Foam::scalar Foam::sceneInput::particleMass() const
{
    return rhoP*particleVolume();
}


Foam::scalar Foam::sceneInput::buoyantWeight() const
{
    return (rhoP - rhoF)*particleVolume()*mag(g);
}


void Foam::sceneInput::readParticles
(
    const dem::ParticleStore& p,
    const dem::WorldConfig& cfg,
    const bool fromState
)
{
    const label n = p.size();
    if (n == 0)
    {
        FatalErrorInFunction
            << "no particles to judge" << exit(FatalError);
    }
    const std::size_t n1 = std::size_t(n);
    auto position = [&p](const std::size_t i)
    {
        return vector(p.x(0, i), p.x(1, i), p.x(2, i));
    };
    auto velocity = [&p](const std::size_t i)
    {
        return vector(p.v(0, i), p.v(1, i), p.v(2, i));
    };

    nParticles = n;
    const vector up(-g/mag(g));
    scalar sumD = 0, sumV = 0, sumM = 0, sumH = 0, bottom = GREAT;
    dMin = GREAT;
    dMax = 0;
    particleKinematics sphere;
    for (std::size_t i = 0; i < n1; ++i)
    {
        sphere.d = 2*p.radius[i];
        sumD += sphere.d;
        sumV += sphere.volume();
        sumM += p.mass[i];
        dMin = min(dMin, sphere.d);
        dMax = max(dMax, sphere.d);
        const scalar h = up & position(i);
        sumH += h;
        bottom = min(bottom, h - p.radius[i]);
    }
    d = sumD/n;
    rhoP = sumM/sumV;

    // The material of the first particle names the particle-particle contact
    particleMaterial = cfg.materials[p.material[0]].name;

    if (!fromState)
    {
        // Inserted, not settled yet: the packed bed's height at the assumed
        // voidage; no agitation to measure
        bedHeight = sumV/(max(crossSection, VSMALL)*(1 - packedVoidage));
        return;
    }

    // The bed as a uniform layer: its centres fill [bottom + r, top - r]
    // evenly, so the equivalent height is twice the mean centre height
    bedHeight = 2*(sumH/n - bottom);
    if (bedHeight > 0 && crossSection > 0)
    {
        packedVoidage = 1 - sumV/(crossSection*bedHeight);
        packedVoidageMeasured = true;
    }

    // Velocity fluctuations about the local mean: the particles binned by
    // height in layers 2 d thick, so that a bed's mean expansion or
    // settling profile is not counted as agitation
    const scalar top = bottom + bedHeight;
    const label nBins = max(1, label((top - bottom)/(2*d)) + 1);
    std::vector<vector> binSum(nBins, Zero);
    std::vector<label> binN(nBins, 0), bin(n1, 0);
    for (std::size_t i = 0; i < n1; ++i)
    {
        const scalar h = up & position(i);
        bin[i] = min(nBins - 1, max(label(0), label((h - bottom)/(2*d))));
        binSum[bin[i]] += velocity(i);
        ++binN[bin[i]];
    }
    vector var(Zero);
    scalar sumW2 = 0;
    for (std::size_t i = 0; i < n1; ++i)
    {
        const vector dv = velocity(i) - binSum[bin[i]]/binN[bin[i]];
        var += cmptMultiply(dv, dv);
        sumW2 += sqr(p.omega(0, i)) + sqr(p.omega(1, i)) + sqr(p.omega(2, i));
    }
    var /= scalar(n);
    // a direction counts as moving if it holds > 1 % of the largest variance
    // (a monolayer's out-of-plane velocity is ~0)
    nMovingDirections = 0;
    scalar sumVar = 0;
    for (direction c = 0; c < vector::nComponents; ++c)
    {
        if (var[c] > 0.01*cmptMax(var) && var[c] > 0)
        {
            ++nMovingDirections;
            sumVar += var[c];
        }
    }
    velocityFluctuation =
        nMovingDirections > 0 ? std::sqrt(sumVar/nMovingDirections) : 0;
    spinRms = std::sqrt(sumW2/n);

    measureImpacts(p);
}


void Foam::sceneInput::readInlet(const volVectorField& U)
{
    // The fixedValue patches' area-mean velocities (= |U| of a uniform inlet)
    Uin = 0;
    inletSource = "none (no fixedValue patch in U)";
    forAll(U.boundaryField(), patchi)
    {
        const fvPatchVectorField& pf = U.boundaryField()[patchi];
        if (!isA<fixedValueFvPatchVectorField>(pf))
        {
            continue;
        }
        const scalarField& magSf = pf.patch().magSf();
        const scalar area = gSum(magSf);
        if (area < VSMALL)
        {
            continue;
        }
        const scalar Up = mag(gSum(pf*magSf))/area;
        if (Up > Uin)
        {
            Uin = Up;
            inletSource = "U patch " + pf.patch().name() + " (area mean)";
        }
    }
}


void Foam::sceneInput::measureMesh(const fvMesh& mesh)
{
    const Vector<label>& solved = mesh.solutionD();
    nSolvedDirections = 0;
    for (direction c = 0; c < vector::nComponents; ++c)
    {
        nSolvedDirections += (solved[c] == 1);
    }

    const vector gHat(g/mag(g));
    const pointField& pts = mesh.points();
    scalar sumDx = 0, sumDxFlow = 0;
    dxMin = GREAT;
    dxMax = 0;
    forAll(mesh.cells(), celli)
    {
        boundBox bb(pts, mesh.cellPoints()[celli], false);
        const vector span(bb.span());
        // geometric mean of the extents in the solved directions: the
        // in-plane size of a 2-D mesh (its one cell across the slab is not
        // a resolution)
        scalar prod = 1;
        label n = 0;
        for (direction c = 0; c < vector::nComponents; ++c)
        {
            if (solved[c] == 1)
            {
                prod *= span[c];
                ++n;
            }
        }
        const scalar h = n > 0 ? std::pow(prod, 1.0/n) : cbrt(mesh.V()[celli]);
        sumDx += h;
        dxMin = min(dxMin, h);
        dxMax = max(dxMax, h);
        sumDxFlow += mag(cmptMultiply(span, gHat));
    }
    nCells = returnReduce(mesh.nCells(), sumOp<label>());
    reduce(sumDx, sumOp<scalar>());
    reduce(sumDxFlow, sumOp<scalar>());
    reduce(dxMin, minOp<scalar>());
    reduce(dxMax, maxOp<scalar>());
    dx = sumDx/max(nCells, 1);
    dxFlow = sumDxFlow/max(nCells, 1);

    const scalar V = gSum(mesh.V());
    cellVolume = V/max(nCells, 1);
    const boundBox& bounds = mesh.bounds();
    domainHeight = mag(cmptMultiply(bounds.span(), gHat));
    crossSection = V/max(domainHeight, VSMALL);
    thickness = cmptMin(bounds.span());
}


// ************************************************************************* //
