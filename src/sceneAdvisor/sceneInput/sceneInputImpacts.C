/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "sceneInput.H"
#include "boundBox.H"

#include "dem/World.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sceneInput::measureImpacts(const dem::ParticleStore& p)
{
    const std::size_t n1 = p.size();
    auto position = [&p](const std::size_t i)
    {
        return vector(p.x(0, i), p.x(1, i), p.x(2, i));
    };
    auto velocity = [&p](const std::size_t i)
    {
        return vector(p.v(0, i), p.v(1, i), p.v(2, i));
    };

    // The impacts that occur: neighbours' velocities may be correlated (a
    // plug moving as a whole), so their approach speeds are measured, not
    // inferred from the fluctuation. Pairs within a gap of a tenth of the
    // smallest diameter, found through a grid of cells of the largest pair
    // distance (sorted keys, O(N log N))
    approachBand = 0.1*dMin;
    approachSpeeds.clear();
    nOverlappingPairs = 0;
    const scalar h = dMax + approachBand;
    const boundBox box
    (
        [&]()
        {
            boundBox b;
            for (std::size_t i = 0; i < n1; ++i) { b.add(position(i)); }
            return b;
        }()
    );
    auto cellIndex = [&](const vector& x, const direction c)
    {
        return std::int64_t((x[c] - box.min()[c])/h);
    };
    const std::int64_t nx = cellIndex(box.max(), 0) + 3;
    const std::int64_t ny = cellIndex(box.max(), 1) + 3;
    auto key = [&](const std::int64_t i, const std::int64_t j, const std::int64_t k)
    {
        return (i + 1) + nx*((j + 1) + ny*(k + 1));
    };
    std::vector<std::pair<std::int64_t, std::size_t>> keyed(n1);
    for (std::size_t i = 0; i < n1; ++i)
    {
        const vector x(position(i));
        keyed[i] = {key(cellIndex(x, 0), cellIndex(x, 1), cellIndex(x, 2)), i};
    }
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t i = 0; i < n1; ++i)
    {
        const vector xi(position(i));
        const std::int64_t ci = cellIndex(xi, 0), cj = cellIndex(xi, 1),
            ck = cellIndex(xi, 2);
        for (std::int64_t a = -1; a <= 1; ++a)
        for (std::int64_t b = -1; b <= 1; ++b)
        for (std::int64_t c = -1; c <= 1; ++c)
        {
            const std::int64_t kk = key(ci + a, cj + b, ck + c);
            auto it = std::lower_bound
            (
                keyed.begin(), keyed.end(), std::make_pair(kk, std::size_t(0))
            );
            for (; it != keyed.end() && it->first == kk; ++it)
            {
                const std::size_t j = it->second;
                if (j <= i) { continue; }
                const vector r(position(j) - xi);
                const scalar dist = mag(r);
                const scalar contact = p.radius[i] + p.radius[j];
                if (dist >= contact + approachBand || dist < VSMALL) { continue; }
                // overlapping beyond round-off (a loaded contact: ~1e-7 d)
                if (dist < contact*(1 - 1e-12)) { ++nOverlappingPairs; }
                // closing speed along the line of centres
                const scalar w = ((velocity(i) - velocity(j)) & r)/dist;
                if (w > 0) { approachSpeeds.push_back(w); }
            }
        }
    }
}

// ************************************************************************* //
