/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
-------------------------------------------------------------------------------
Class
    Foam::sceneInput

Description
    What the scene advisor needs to know about a case, taken from the
    objects the solver builds at start-up, so that the advice is on the
    scene that runs (nothing is read here with defaults of its own):

    - the fluid (rho, mu, g): the fluidProperties of the solver's
      fluidForceList;
    - the DEM: its step from the demCloud's dem::WorldConfig
      (constant/demProperties read by demPropertiesReader, collisionDamping
      applied), its contacts as the DEM's contact laws report them
      (dem::World::contactTimes: contact time, restitution, stable step);
    - the particles: the demCloud's (its start-time state, read by
      dem::World::readState, or its insertion), or a state file given
      (-state, read by dem::World::readState into a world of the same
      configuration): count, diameters, densities, the packed bed's height
      and voidage, the velocity fluctuations and spin;
    - the forces: the solver's fluidForceList (each model says what it is,
      fluidForce::role());
    - the voidage: the solver's voidageModel (model, bound; smoothing from
      the `voidage` dictionary it accepted); the coupling interval;
    - the inlet velocity: the fixedValue patch of the field U with the
      largest area-mean |U|, unless given;
    - the mesh: cell sizes in the solved directions, cell volumes, the bed
      cross-section normal to g; the time's deltaT.

SourceFiles
    sceneInput.C
    sceneInputContacts.C

\*---------------------------------------------------------------------------*/

#ifndef sceneInput_H
#define sceneInput_H

#include "fvMesh.H"
#include "dictionary.H"
#include "volFieldsFwd.H"
#include "DynamicList.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace dem
{
    struct ParticleStore;
    struct WorldConfig;
    class World;
}

namespace Foam
{

class demCloud;
class fluidForceList;
class voidageModel;

class sceneInput
{
public:

    //- The solver's objects the scene is taken from (not owned; they must
    //  outlive the sceneInput)
    struct sources
    {
        const volVectorField& U;            //!< mesh, time, inlet
        const demCloud& cloud;              //!< DEM configuration, particles
        const fluidForceList& forces;       //!< forces, fluid properties
        const voidageModel& voidage;
        const dictionary& couplingDict;     //!< constant/couplingProperties
        const label couplingInterval;       //!< fluid steps per coupling step
    };

    //- One contact of the scene (a particle-particle pair of materials or
    //  a particle material against a wall material) as its contact law
    //  reports it (dem::World::contactTimes: the law's contact time,
    //  restitution and stable step, for the smallest particles of the
    //  materials, at the impact speed characteristicVelocity where the law
    //  depends on it), with what the advisor's other verdicts read
    struct contact
    {
        word name;            // e.g. glass-wall
        bool wall = false;    // one side has no density
        word law;             // linear | hertzMindlin | ...
        scalar tContact = 0;  // contact time [s]
        scalar restitution = 0;   // dry restitution
        scalar stableStep = 0;    // explicit stability limit of the DEM step [s]
        scalar impactSpeed = 0;   // normal impact speed of the report [m/s]
        scalar radius = 0;        // particle radius the report is for [m]
        scalar mEff = 0;          // effective mass of the pair [kg]
        scalar kn = 0;            // law linear: spring [N/m] (else 0)
        scalar eta = 0;           // law linear: dampingN [kg/s] (else 0)
        scalar friction = 0;
        word damping;         // dry | liquid (after collisionDamping)
        scalar stokesCritical = 10;
    };

    //- The contacts of a DEM world, as its laws report them (pairs of
    //  materials without particles are left out: nothing to judge)
    static DynamicList<contact> contactsOf(const dem::World& world);

    //- The same contacts with the laws evaluated at another normal impact
    //  speed [m/s] (a law whose contact time depends on it, e.g. Hertz's):
    //  a world of the same configuration at that characteristicVelocity,
    //  holding one of the smallest particles of each material of this one
    static DynamicList<contact> contactsAt
    (
        const dem::World& world,
        const scalar impactSpeed
    );

    //- contactsAt the scene's particles (the world the contacts were
    //  taken from)
    DynamicList<contact> contactsAt(const scalar impactSpeed) const;

    // Fluid
    scalar rhoF = 0;
    scalar nu = 0;
    scalar mu = 0;
    vector g = Zero;

    // Particles
    label nParticles = 0;
    scalar d = 0;             // mean diameter
    scalar dMin = 0;
    scalar dMax = 0;
    scalar rhoP = 0;
    word particleMaterial;
    string particleSource;    // where they were read from
    scalar packedVoidage = 0.4;
    bool packedVoidageMeasured = false;
    scalar bedHeight = 0;     // packed bed, from the particles (0 unknown)
    // From a particle state: the rms velocity fluctuation per moving
    // direction about the local (height-binned) mean, the number of
    // directions the particles move in, and the rms spin (-1: unknown)
    scalar velocityFluctuation = -1;
    label nMovingDirections = 0;
    scalar spinRms = -1;
    // From a particle state: the impacts that occur, i.e. the normal
    // approach speeds of the neighbour pairs whose gap is below
    // approachBand (a tenth of the smallest diameter), and the pairs in
    // lasting contact (overlapping); -1: no state
    std::vector<scalar> approachSpeeds;
    scalar approachBand = 0;
    label nOverlappingPairs = -1;
    // How dividedVolume shares its points (dividedVolumeCoeffs.pointSpread)
    word pointSpread;

    // DEM
    scalar dtDem = 0;
    DynamicList<contact> contacts;
    scalar characteristicVelocity = 1;   // the impact speed of contacts [m/s]
    label couplingInterval = 1;   // fluid steps per coupling step

    // Coupling: the solver's force models (each says what it is)
    const fluidForceList* forces = nullptr;
    word voidageModel;
    scalar minVoidage = 0;
    word smoothingModel;

    // Fluid numerics and inlet
    scalar deltaT = 0;
    scalar Uin = 0;
    string inletSource;

    // Mesh
    label nCells = 0;
    scalar dx = 0;            // mean cell size in the solved directions
    scalar dxMin = 0;
    scalar dxMax = 0;
    scalar dxFlow = 0;        // mean cell size along g
    scalar cellVolume = 0;    // mean
    scalar crossSection = 0;  // bed area normal to g
    scalar domainHeight = 0;  // extent along g
    scalar thickness = 0;     // smallest domain extent
    label nSolvedDirections = 3;


    //- Take the scene from the solver's objects. UinGiven >= 0: the inlet
    //  velocity, else from the field U. stateFile: a particle state to judge
    //  instead of the cloud's particles ("" none). FatalError on a scene the
    //  advisor cannot judge (no particles, zero gravity).
    sceneInput
    (
        const sources& from,
        const scalar UinGiven = -1,
        const fileName& stateFile = fileName()
    );

    //- Volume, mass and buoyant weight of the mean particle
    scalar particleVolume() const;
    scalar particleMass() const;
    scalar buoyantWeight() const;

private:

    //- The scene's contacts at another impact speed (contactsAt): one of
    //  the smallest particles of each material in a world of the solver's
    //  configuration
    std::shared_ptr<const dem::World> contactProbe_;

    //- A world of this one's configuration at the impact speed v
    //  (characteristicVelocity) holding one of the smallest particles of
    //  each material (what contactTimes reads)
    static std::shared_ptr<const dem::World> smallestParticlesOf
    (
        const dem::World& world,
        const double v
    );

    void readParticles
    (
        const dem::ParticleStore& p,
        const dem::WorldConfig& cfg,
        const bool fromState
    );
    //- From a state: the closing speeds of near neighbour pairs and the
    //  overlapping pairs (sceneInputImpacts.C)
    void measureImpacts(const dem::ParticleStore& p);
    void readInlet(const volVectorField& U);
    void measureMesh(const fvMesh& mesh);
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
