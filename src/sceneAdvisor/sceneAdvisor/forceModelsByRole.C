/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "forceModelsByRole.H"
#include "messageStream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Info silenced while it lives (a reference model logs its defaults)
class quietInfo
{
    const int level_;
public:
    quietInfo() : level_(Foam::messageStream::level)
    {
        Foam::messageStream::level = 0;
    }
    ~quietInfo()
    {
        Foam::messageStream::level = level_;
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::forceModelsByRole::forceModelsByRole(const fluidForceList& listed)
:
    listed_(listed)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::word Foam::forceModelsByRole::referenceModel(const forceRole role)
{
    switch (role)
    {
        case forceRole::drag: return "DiFeliceDrag";
        case forceRole::buoyancy: return "buoyancy";
        case forceRole::pressureGradient: return "pressureGradient";
        case forceRole::addedMass: return "addedMass";
        case forceRole::lift: return "MagnusLift";
        case forceRole::torque: return "viscousTorque";
        case forceRole::other: break;
    }
    return word::null;
}


Foam::forceModelsByRole::modelSet Foam::forceModelsByRole::listed
(
    const forceRole role
) const
{
    modelSet models;
    for (label i = 0; i < listed_.size(); ++i)
    {
        if (listed_[i].role() == role)
        {
            models.push_back(&listed_[i]);
        }
    }
    return models;
}


bool Foam::forceModelsByRole::isListed(const forceRole role) const
{
    return !listed(role).empty();
}


Foam::forceModelsByRole::modelSet Foam::forceModelsByRole::estimating
(
    const forceRole role
)
{
    modelSet models(listed(role));
    if (models.empty())
    {
        const quietInfo quiet;
        references_.emplace_back
        (
            fluidForce::New
            (
                referenceModel(role), dictionary(), listed_.fluid()
            ).ptr()
        );
        models.push_back(references_.back().get());
    }
    return models;
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::forceSplit Foam::forceOf
(
    const forceModelsByRole::modelSet& models,
    const particleFluidSample& fluid,
    const particleKinematics& particle
)
{
    forceSplit f;
    for (const fluidForce* model : models)
    {
        f += model->force(fluid, particle);
    }
    return f;
}


Foam::scalar Foam::accelerationCoeff
(
    const forceModelsByRole::modelSet& models,
    const particleKinematics& particle
)
{
    scalar c = 0;
    for (const fluidForce* model : models)
    {
        c += model->fluidAccelerationCoeff(particle);
    }
    return c;
}


std::string Foam::typeNames(const forceModelsByRole::modelSet& models)
{
    std::string names;
    for (const fluidForce* model : models)
    {
        names += (names.empty() ? "" : ", ") + std::string(model->type());
    }
    return names;
}


// ************************************************************************* //
