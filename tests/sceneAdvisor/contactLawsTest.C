/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
-------------------------------------------------------------------------------
Description
    The contacts the scene advisor judges the DEM step with
    (sceneInput::contactsOf, sceneInput::contactsAt: what the DEM's contact
    laws report through dem::World::contactTimes) against closed forms
    written here:
    - Hertz (law hertzMindlin, restitution 1: the undamped impact), pair and
      wall: t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5) at the scene's
      characteristicVelocity v (Johnson 1985, Contact Mechanics, section
      11.4; the constant 2 (2/5) B(2/5, 1/2) (15/16)^(2/5) computed here
      from Gamma functions; doc/dem.md section 1.7), and at another impact
      speed (contactsAt);
    - linear spring-dashpot, pair and wall: t_c = pi/sqrt(kn/m* -
      (eta/(2 m*))^2) and e = exp(-pi zeta/sqrt(1 - zeta^2)), the values the
      advisor printed before it asked the laws (doc/dem.md sections 1.1,
      1.4: 24.4 / 34.4 us, 0.862 / 0.900).

\*---------------------------------------------------------------------------*/

#include "sceneInput.H"
#include "mathematicalConstants.H"

#include "dem/World.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <string>

using namespace Foam;

namespace
{

// The reference scene's particles (doc/reference-values.md, "Scene
// advisor"): 5 mm glass spheres, 2750 kg/m3, in the tutorial's 5 mm slab
constexpr double radius = 2.5e-3;
constexpr double rhoP = 2750;
constexpr double pi = constant::mathematical::pi;
// Glass (doc/dem.md section 1.7)
constexpr double youngsModulus = 63e9;
constexpr double poissonsRatio = 0.25;

double sphereMass()
{
    return rhoP*4.0/3.0*pi*radius*radius*radius;
}

// A world of the tutorial's box with two glass particles apart and the
// given contact for glass-glass and glass-wall
dem::World twoParticles
(
    const dem::ContactConfig& law,
    const double characteristicVelocity
)
{
    dem::WorldConfig cfg;
    cfg.dt = 5e-7;
    cfg.domainMin = dem::Vec3(0, 0, 0);
    cfg.domainMax = dem::Vec3(0.2, 1, 0.005);
    cfg.characteristicVelocity = characteristicVelocity;
    dem::MaterialConfig glass;
    glass.name = "glass";
    glass.density = rhoP;
    dem::MaterialConfig wall;
    wall.name = "wall";
    cfg.materials = {glass, wall};
    dem::ContactConfig pair(law), toWall(law);
    pair.materialA = 0;
    pair.materialB = 0;
    toWall.materialA = 0;
    toWall.materialB = 1;
    cfg.contacts = {pair, toWall};
    cfg.walls = dem::WorldConfig::boxWalls(cfg.domainMin, cfg.domainMax, 1);
    dem::World world(cfg);
    world.addParticle(dem::Vec3(0.05, 0.1, 0.0025), radius, 0);
    world.addParticle(dem::Vec3(0.15, 0.1, 0.0025), radius, 0);
    return world;
}

dem::ContactConfig hertzMindlin(const double restitution)
{
    dem::ContactConfig c;
    c.law = "hertzMindlin";
    c.coefficients =
    {
        {"youngsModulus", youngsModulus},
        {"poissonsRatio", poissonsRatio},
        {"restitution", restitution}
    };
    c.friction = 0.3;
    return c;
}

// Hertz's undamped impact of relative normal speed v: t_c = 2 I delta_max/v,
// I = int_0^1 dx/sqrt(1 - x^(5/2)) = (2/5) B(2/5, 1/2), delta_max =
// (15 m* v^2/(16 E* sqrt(R*)))^(2/5), i.e. C (m*^2/(R* E*^2 v))^(1/5) with
// C = 2 I (15/16)^(2/5) (Johnson 1985, section 11.4)
double hertzConstant()
{
    const double beta =
        std::tgamma(0.4)*std::tgamma(0.5)/std::tgamma(0.9);
    return 2*0.4*beta*std::pow(15.0/16.0, 0.4);
}

double hertzContactTime
(
    const double mEff, const double rEff, const double eStar, const double v
)
{
    return hertzConstant()
       *std::pow(mEff*mEff/(rEff*eStar*eStar*v), 0.2);
}

const sceneInput::contact& named
(
    const DynamicList<sceneInput::contact>& contacts,
    const std::string& name
)
{
    for (const sceneInput::contact& c : contacts)
    {
        if (c.name == name)
        {
            return c;
        }
    }
    ADD_FAILURE() << "no contact " << name;
    static const sceneInput::contact none;
    return none;
}

} // End anonymous namespace


TEST(sceneAdvisorContacts, hertzConstantIsJohnsons)
{
    // The constant written here against the rounded literature value 2.87
    // (Johnson 1985; Thornton's 2.868): half its last digit
    EXPECT_NEAR(hertzConstant(), 2.87, 0.005);
    EXPECT_NEAR(hertzConstant(), 2.868, 0.0005);
}


TEST(sceneAdvisorContacts, hertzContactTimeIsHertzsAtTheCharacteristicVelocity)
{
    // Restitution 1: the undamped impact the closed form is for. The DEM
    // integrates the law's dimensionless collision (RK4, step 1e-4 of ~3.2,
    // the end interpolated linearly; measured 8e-13 of t_c from the closed
    // form); tolerance 1e-9 relative, above that and far below any
    // modelling change (a linear formula, a wrong m*, R* or E* change t_c
    // by > 1 %)
    const double v = 0.5;   // not the default 1 m/s: the scene's speed is used
    const DynamicList<sceneInput::contact> contacts =
        sceneInput::contactsOf(twoParticles(hertzMindlin(1), v));
    ASSERT_EQ(contacts.size(), 2);

    const double m = sphereMass();
    // the same glass on both sides: 1/E* = 2 (1 - nu^2)/E
    const double eStar = youngsModulus/(2*(1 - poissonsRatio*poissonsRatio));
    const sceneInput::contact& pair = named(contacts, "glass-glass");
    const sceneInput::contact& wall = named(contacts, "glass-wall");
    const double tPair = hertzContactTime(m/2, radius/2, eStar, v);
    const double tWall = hertzContactTime(m, radius, eStar, v);
    EXPECT_EQ(pair.law, "hertzMindlin");
    EXPECT_FALSE(pair.wall);
    EXPECT_TRUE(wall.wall);
    EXPECT_NEAR(pair.tContact, tPair, 1e-9*tPair);
    EXPECT_NEAR(wall.tContact, tWall, 1e-9*tWall);
    EXPECT_DOUBLE_EQ(pair.impactSpeed, v);
    // m* as the advisor prints it: m/2 and m (round-off)
    EXPECT_NEAR(pair.mEff, m/2, 1e-12*m);
    EXPECT_NEAR(wall.mEff, m, 1e-12*m);
    // the undamped impact rebounds fully (the law's own integration, 1e-8)
    EXPECT_NEAR(pair.restitution, 1, 1e-6);

    // The same contacts at another impact speed (the advisor's fastest
    // expected impact): t_c ~ v^(-1/5)
    const double vFast = 2;
    const DynamicList<sceneInput::contact> fast =
        sceneInput::contactsAt(twoParticles(hertzMindlin(1), v), vFast);
    const double tPairFast = hertzContactTime(m/2, radius/2, eStar, vFast);
    EXPECT_NEAR(named(fast, "glass-glass").tContact, tPairFast, 1e-9*tPairFast);
    EXPECT_DOUBLE_EQ(named(fast, "glass-glass").impactSpeed, vFast);
}


TEST(sceneAdvisorContacts, hertzRestitutionIsTheGivenOne)
{
    // The restitution-dependent advice reads the law's e: Hertz-Mindlin's
    // damping gives back the e it is given at every speed (doc/dem.md 1.7:
    // to 1e-8; tolerance 1e-6); damping lengthens the contact (e = 0.5: by
    // 9 %, doc/dem.md 1.7, half its last digit)
    const double v = 1;
    const DynamicList<sceneInput::contact> damped =
        sceneInput::contactsOf(twoParticles(hertzMindlin(0.5), v));
    const DynamicList<sceneInput::contact> undamped =
        sceneInput::contactsOf(twoParticles(hertzMindlin(1), v));
    EXPECT_NEAR(named(damped, "glass-glass").restitution, 0.5, 1e-6);
    const double ratio =
        named(damped, "glass-glass").tContact
       /named(undamped, "glass-glass").tContact;
    EXPECT_NEAR(ratio, 1.09, 0.005);
}


TEST(sceneAdvisorContacts, linearContactTimeStaysTheDampedOscillators)
{
    // The linear law of the reference scene (kn 1.5e6 N/m, eta 1.1 kg/s):
    // pi/sqrt(kn/m* - (eta/(2 m*))^2), the same closed form in another
    // arithmetic order (tolerance: round-off, 1e-12), and doc/dem.md's
    // rounded 24.4 / 34.4 us and 0.862 / 0.900 (half their last digit)
    dem::ContactConfig linear;
    linear.kn = 1.5e6;
    linear.dampingN = 1.1;
    linear.friction = 0.3;
    // the impact speed does not matter to the linear law
    for (const double v : {0.1, 1.0})
    {
        const DynamicList<sceneInput::contact> contacts =
            sceneInput::contactsOf(twoParticles(linear, v));
        const double m = sphereMass();
        struct expected { const char* name; double mEff, tc, e; };
        for
        (
            const expected& x
          : {expected{"glass-glass", m/2, 24.4e-6, 0.862},
             expected{"glass-wall", m, 34.4e-6, 0.900}}
        )
        {
            const sceneInput::contact& c = named(contacts, x.name);
            const double k = linear.kn, eta = linear.dampingN;
            const double tc =
                pi/std::sqrt(k/x.mEff - std::pow(eta/(2*x.mEff), 2));
            const double zeta = eta/(2*std::sqrt(x.mEff*k));
            const double e = std::exp(-pi*zeta/std::sqrt(1 - zeta*zeta));
            EXPECT_EQ(c.law, "linear");
            EXPECT_NEAR(c.tContact, tc, 1e-12*tc) << x.name;
            EXPECT_NEAR(c.restitution, e, 1e-12) << x.name;
            EXPECT_NEAR(c.tContact, x.tc, 0.05e-6) << x.name;
            EXPECT_NEAR(c.restitution, x.e, 5e-4) << x.name;
            // explicit limit 2/omega0, omega0 = sqrt(kn/m*)
            EXPECT_NEAR(c.stableStep, 2*std::sqrt(x.mEff/k), 1e-12*c.stableStep);
            EXPECT_DOUBLE_EQ(c.kn, k);
            EXPECT_DOUBLE_EQ(c.eta, eta);
        }
    }
}


// ************************************************************************* //
