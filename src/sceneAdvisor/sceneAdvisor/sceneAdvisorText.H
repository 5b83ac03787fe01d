/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
-------------------------------------------------------------------------------
Namespace
    Foam::sceneAdvisorText

Description
    How the scene advisor writes numbers: printf formats, percentages, JSON
    strings and numbers (shared by its source files).

\*---------------------------------------------------------------------------*/

#ifndef sceneAdvisorText_H
#define sceneAdvisorText_H

#include <cmath>
#include <cstdio>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sceneAdvisorText
{

//- v in the printf format f
inline std::string fmt(const double v, const char* f = "%.4g")
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), f, v);
    return buf;
}

//- r as a percentage, two significant digits below 10 %; "n/a" for r < 0
inline std::string percent(const double r)
{
    if (r < 0)
    {
        return "n/a";
    }
    return fmt(100*r, r < 0.1 ? "%.2g %%" : "%.0f %%");
}

inline std::string jsonString(const std::string& s)
{
    std::string out("\"");
    for (const char c : s)
    {
        if (c == '"' || c == '\\')
        {
            out += '\\';
        }
        out += c;
    }
    return out + "\"";
}

//- null for a value JSON has no number for (inf, nan)
inline std::string jsonNumber(const double v)
{
    if (!std::isfinite(v))
    {
        return "null";
    }
    return fmt(v, "%.8g");
}

} // End namespace sceneAdvisorText
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
