/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "sceneInput.H"
#include "particleKinematics.H"

#include "dem/World.hpp"

#include <vector>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::shared_ptr<const dem::World> Foam::sceneInput::smallestParticlesOf
(
    const dem::World& world,
    const double v
)
{
    dem::WorldConfig cfg(world.config());
    cfg.characteristicVelocity = v;
    const dem::ParticleStore& p = world.particles();
    std::vector<double> smallest(cfg.materials.size(), -1);
    for (Eigen::Index i = 0; i < p.size(); ++i)
    {
        double& r = smallest[std::size_t(p.material[i])];
        if (r < 0 || p.radius[i] < r)
        {
            r = p.radius[i];
        }
    }
    auto probe = std::make_shared<dem::World>(cfg);
    const dem::Vec3 centre(0.5*(cfg.domainMin + cfg.domainMax));
    for (std::size_t mat = 0; mat < smallest.size(); ++mat)
    {
        if (smallest[mat] > 0)
        {
            probe->addParticle(centre, smallest[mat], int(mat));
        }
    }
    return probe;
}


Foam::DynamicList<Foam::sceneInput::contact> Foam::sceneInput::contactsOf
(
    const dem::World& world
)
{
    const dem::WorldConfig& cfg = world.config();

    // The configuration of a reported contact: pairs by "a-b" as given,
    // walls by particle-wall in either order (the report puts the particle
    // material first and marks a wall material with a density " (wall)")
    auto configOf = [&cfg](const dem::ContactTimeReport& r)
        -> const dem::ContactConfig*
    {
        const std::string suffix(" (wall)");
        std::string name(r.pairName);
        if
        (
            r.isWall && name.size() > suffix.size()
         && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0
        )
        {
            name.erase(name.size() - suffix.size());
        }
        for (const dem::ContactConfig& cc : cfg.contacts)
        {
            const std::string a = cfg.materials[cc.materialA].name;
            const std::string b = cfg.materials[cc.materialB].name;
            if (a + "-" + b == name || (r.isWall && b + "-" + a == name))
            {
                return &cc;
            }
        }
        return nullptr;
    };

    DynamicList<contact> list;
    for (const dem::ContactTimeReport& r : world.contactTimes())
    {
        // NaN: no particles of one of the materials (NaN is not > 0)
        const dem::ContactConfig* cc = configOf(r);
        if (!cc || !(r.tContact > 0))
        {
            continue;
        }
        contact k;
        k.name = r.pairName;
        k.wall = r.isWall;
        k.law = r.law;
        k.tContact = r.tContact;
        k.restitution = r.restitutionDry;
        k.stableStep = r.stableStep;
        k.impactSpeed = r.impactSpeed;
        k.radius = r.radius;
        if (k.law == "linear")
        {
            k.kn = cc->kn;
            k.eta = cc->dampingN;
        }
        k.friction = cc->friction;
        k.damping = cc->damping;
        k.stokesCritical = cc->stokesCritical;

        // The effective mass of the spheres the law was evaluated for: a
        // wall's is the particle's (its material named first; material names
        // hold no '-')
        particleKinematics sphere;
        sphere.d = 2*r.radius;
        auto massOf = [&](const int mat)
        {
            return cfg.materials[mat].density*sphere.volume();
        };
        if (k.wall)
        {
            const std::string particleName(r.pairName.substr(0, r.pairName.find('-')));
            k.mEff = massOf
            (
                cfg.materials[cc->materialA].name == particleName
              ? cc->materialA : cc->materialB
            );
        }
        else
        {
            const scalar ma = massOf(cc->materialA), mb = massOf(cc->materialB);
            k.mEff = ma*mb/(ma + mb);
        }
        list.append(k);
    }
    return list;
}


Foam::DynamicList<Foam::sceneInput::contact> Foam::sceneInput::contactsAt
(
    const dem::World& world,
    const scalar impactSpeed
)
{
    return contactsOf(*smallestParticlesOf(world, impactSpeed));
}


Foam::DynamicList<Foam::sceneInput::contact> Foam::sceneInput::contactsAt
(
    const scalar impactSpeed
) const
{
    return contactsAt(*contactProbe_, impactSpeed);
}


// ************************************************************************* //
