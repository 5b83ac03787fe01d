/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
-------------------------------------------------------------------------------
Class
    Foam::forceModelsByRole

Description
    The force models the scene advisor's estimates use, by what each model
    is (fluidForce::role()): those the case lists, or, for a neglected
    effect, the reference model at its defaults (e.g. DiFeliceDrag for the
    drag), built here and owned. Also the sums over a set of models that
    the estimates need (force, fluid-acceleration coefficient, names).

SourceFiles
    forceModelsByRole.C

\*---------------------------------------------------------------------------*/

#ifndef forceModelsByRole_H
#define forceModelsByRole_H

#include "fluidForceList.H"

#include <memory>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class forceModelsByRole
{
    const fluidForceList& listed_;
    std::vector<std::unique_ptr<fluidForce>> references_;

public:

    typedef fluidForce::forceRole forceRole;
    typedef std::vector<const fluidForce*> modelSet;

    explicit forceModelsByRole(const fluidForceList& listed);

    //- The listed models of this role (maybe none)
    modelSet listed(const forceRole role) const;

    bool isListed(const forceRole role) const;

    //- The listed models of this role, else the reference model at its
    //  defaults
    modelSet estimating(const forceRole role);

    //- The model a neglected effect is estimated with ("" for other)
    static word referenceModel(const forceRole role);
};


//- The summed forces of these models on one particle
forceSplit forceOf
(
    const forceModelsByRole::modelSet& models,
    const particleFluidSample& fluid,
    const particleKinematics& particle
);

//- Their summed fluid-acceleration coefficients d(Su)/d(DUf/Dt) [kg]
scalar accelerationCoeff
(
    const forceModelsByRole::modelSet& models,
    const particleKinematics& particle
);

//- The type names of these models, "a, b"
std::string typeNames(const forceModelsByRole::modelSet& models);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
