/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
-------------------------------------------------------------------------------
Description
    demCloud: the particles also as an OpenFOAM lagrangian cloud, so that
    paraFoam, foamToVTK and reconstructPar show and handle them beside the
    fluid: <time>/lagrangian/demCloud/ (processorN/<time>/lagrangian/demCloud/
    in a decomposed run, each rank the particles it owns).

    OpenFOAM's own classes write it (a passiveParticleCloud and IOFields), so
    the format is the one its readers expect: the barycentric `coordinates`,
    the legacy `positions` (InfoSwitch writeLagrangianPositions, on in
    Debian's etc/controlDict), origProcId and origId (= the DEM's particle
    id), and the fields U, omega, d and material (the index of the
    particle's material in demProperties' `materials`, in the order written).

    This output is for viewing; the exact restart state stays in
    <time>/particles/state.

\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "passiveParticleCloud.H"
#include "IOField.H"

#include "dem/World.hpp"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::demCloud::lagrangianCloudName("demCloud");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCloud::writeLagrangian() const
{
    if (!meshPtr_)
    {
        return;     // DEM-only run without a mesh: no cells to put them in
    }

    // Collective: Cloud's constructor (tetBasePtIs) and its writeObject
    // (cloudProperties gathers the counts of all ranks) must run on every
    // rank, also on one that owns no particle
    passiveParticleCloud cloud
    (
        *meshPtr_,
        lagrangianCloudName,
        IDLList<passiveParticle>()
    );

    const dem::ParticleStore& p = particles();

    // The DEM order restricted to the owned particles: the order of the
    // cloud and of every field below
    labelList owned(nOwned_);
    label nOwned = 0;
    forAll(cellOfParticle_, i)
    {
        if (cellOfParticle_[i] >= 0)
        {
            owned[nOwned++] = i;
        }
    }
    owned.setSize(nOwned);

    for (const label i : owned)
    {
        passiveParticle* pp = new passiveParticle
        (
            *meshPtr_,
            point(p.x(0, i), p.x(1, i), p.x(2, i)),
            cellOfParticle_[i]
        );
        // the DEM's id: the one particles.csv and particles.vtp carry
        pp->origId() = label(p.id[i]);
        cloud.addParticle(pp);
    }

    IOField<vector> U(cloud.fieldIOobject("U", IOobject::NO_READ), nOwned);
    IOField<vector> omega
    (
        cloud.fieldIOobject("omega", IOobject::NO_READ),
        nOwned
    );
    IOField<scalar> d(cloud.fieldIOobject("d", IOobject::NO_READ), nOwned);
    IOField<label> material
    (
        cloud.fieldIOobject("material", IOobject::NO_READ),
        nOwned
    );

    forAll(owned, k)
    {
        const label i = owned[k];
        U[k] = vector(p.v(0, i), p.v(1, i), p.v(2, i));
        omega[k] = vector(p.omega(0, i), p.omega(1, i), p.omega(2, i));
        d[k] = 2*p.radius[i];
        material[k] = p.material[i];
    }

    // as OpenFOAM's clouds do: a rank without particles writes no field
    // files (reconstructPar and foamToVTK skip it)
    const bool valid = nOwned > 0;
    cloud.write(valid);
    U.write(valid);
    omega.write(valid);
    d.write(valid);
    material.write(valid);
}


// ************************************************************************* //
