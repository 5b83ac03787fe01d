/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, built on OpenFOAM v1912.
  License: GNU General Public License v3 or later (as OpenFOAM).
\*---------------------------------------------------------------------------*/

#include "sceneAdvisor.H"
#include "sceneAdvisorText.H"
#include "OFstream.H"

#include <sstream>

using namespace Foam::sceneAdvisorText;

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sceneAdvisor::write(Ostream& os) const
{
    std::ostringstream out;
    char line[512];

    out << "Scene advisor: the numbers that decide which effects matter\n";
    std::snprintf(line, sizeof(line), "  %-50s %-12s %-6s %s\n",
        "quantity", "value", "unit", "what it means");
    out << line;
    out << "  " << std::string(110, '-') << '\n';
    for (const auto& q : quantities_)
    {
        std::snprintf(line, sizeof(line), "  %-50s %-12s %-6s %s\n",
            q.label.c_str(), fmt(q.value).c_str(), q.unit.c_str(),
            q.meaning.c_str());
        out << line;
    }

    out << "\nScene advisor: fluid forces and collisions at the operating state\n";
    std::snprintf(line, sizeof(line), "  %-18s %-10s %-9s %-9s %-8s\n",
        "effect", "listed", "/ Wb", "/ drag", "verdict");
    out << line;
    out << "  " << std::string(60, '-') << '\n';
    for (const auto& v : forces_)
    {
        std::snprintf(line, sizeof(line), "  %-18s %-10s %-9s %-9s %-8s\n",
            v.effect.c_str(), v.listed ? "listed" : "-",
            percent(v.relWeight).c_str(), percent(v.relDrag).c_str(),
            v.level.c_str());
        out << line;
    }
    out << '\n';
    for (const auto* list : {&forces_, &numerics_})
    {
        for (const auto& v : *list)
        {
            if (v.level == "ok")
            {
                out << "  ok:      " << v.effect << ": " << v.message << '\n';
            }
        }
    }
    for (const auto* list : {&forces_, &numerics_})
    {
        for (const auto& v : *list)
        {
            if (v.level != "ok")
            {
                out << "  " << v.level << ": " << v.message << '\n';
            }
        }
    }
    out << "Scene advisor: " << nWarnings() << " warning(s)\n";

    os << out.str().c_str() << endl;
}


void Foam::sceneAdvisor::writeCompact(Ostream& os) const
{
    std::ostringstream out;
    char line[512];

    // The numbers that decide, "label value unit" three to a line (the
    // ones a case lacks, e.g. a wall contact, are left out)
    const char* keys[] =
    {
        "densityRatio", "Ar", "uTerminal", "ReTerminal", "StTerminal",
        "Umf", "Uin", "UinOverUmf", "bedVoidage", "ReSlip",
        "impactVelocity", "StImpact", "restitutionFactor", "spin",
        "spinParameter", "stepsPerContactPair", "stepsPerContactWall",
        "demStepsPerFluidStep", "Courant", "deltaTOverTauP", "dxOverD"
    };
    const char* shortName[] =
    {
        "rho_p/rho_f", "Ar", "u_t", "Re_t", "St_t",
        "U_mf", "U", "U/U_mf", "eps(U)", "Re_slip",
        "v_impact", "St_impact", "e_liq/e_dry", "spin",
        "Gamma", "t_c/dt pair", "t_c/dt wall",
        "dt_f/dt", "Co", "dt_f/tau_p", "dx/d"
    };
    out << "Scene advisor (doc/fidelity.md; ccdmSceneAdvisor prints the"
        << " full table)\n";
    int col = 0;
    for (std::size_t k = 0; k < sizeof(keys)/sizeof(keys[0]); ++k)
    {
        const quantity* q = nullptr;
        for (const auto& x : quantities_)
        {
            if (x.key == keys[k])
            {
                q = &x;
            }
        }
        if (!q)
        {
            continue;
        }
        const std::string item =
            std::string(shortName[k]) + " " + fmt(q->value)
          + (q->unit.empty() ? "" : " " + q->unit);
        std::snprintf(line, sizeof(line), "%s%-26s", col ? "" : "    ",
            item.c_str());
        out << line;
        if (++col == 4)
        {
            out << '\n';
            col = 0;
        }
    }
    if (col)
    {
        out << '\n';
    }
    for (const char* key : {"Uin", "impactVelocity", "spin"})
    {
        for (const auto& q : quantities_)
        {
            if (q.key == key)
            {
                out << "    (" << q.label << ": " << q.meaning << ")\n";
            }
        }
    }

    std::snprintf(line, sizeof(line), "    %-18s %-7s %-9s %-9s %s\n",
        "effect", "listed", "/ Wb", "/ drag", "verdict");
    out << line;
    for (const auto& v : forces_)
    {
        std::snprintf(line, sizeof(line), "    %-18s %-7s %-9s %-9s %s\n",
            v.effect.c_str(), v.listed ? "yes" : "-",
            percent(v.relWeight).c_str(), percent(v.relDrag).c_str(),
            v.level.c_str());
        out << line;
    }
    for (const auto* list : {&forces_, &numerics_})
    {
        for (const auto& v : *list)
        {
            if (v.level != "ok")
            {
                out << "    " << v.level << ": " << v.message << '\n';
            }
        }
    }
    out << "Scene advisor: " << nWarnings() << " warning(s), " << nNotes()
        << " note(s), " << fmt(1e3*cpuSeconds_, "%.3g") << " ms CPU\n";

    os << out.str().c_str() << endl;
}


void Foam::sceneAdvisor::writeJson(const fileName& file) const
{
    std::ostringstream out;
    out << "{\n  \"quantities\": {\n";
    for (std::size_t i = 0; i < quantities_.size(); ++i)
    {
        out << "    " << jsonString(quantities_[i].key) << ": "
            << jsonNumber(quantities_[i].value)
            << (i + 1 < quantities_.size() ? ",\n" : "\n");
    }
    out << "  },\n";
    const char* names[2] = {"forces", "numerics"};
    const std::vector<verdict>* lists[2] = {&forces_, &numerics_};
    for (int l = 0; l < 2; ++l)
    {
        out << "  " << jsonString(names[l]) << ": [\n";
        const auto& list = *lists[l];
        for (std::size_t i = 0; i < list.size(); ++i)
        {
            const auto& v = list[i];
            out << "    {\"effect\": " << jsonString(v.effect)
                << ", \"listed\": " << (v.listed ? "true" : "false")
                << ", \"relWeight\": "
                << (v.relWeight < 0 ? "null" : jsonNumber(v.relWeight))
                << ", \"relDrag\": "
                << (v.relDrag < 0 ? "null" : jsonNumber(v.relDrag))
                << ", \"level\": " << jsonString(v.level)
                << ", \"message\": " << jsonString(v.message) << "}"
                << (i + 1 < list.size() ? ",\n" : "\n");
        }
        out << "  ],\n";
    }
    out << "  \"warnings\": " << nWarnings() << "\n}\n";

    if (Pstream::master())
    {
        OFstream os(file);
        os << out.str().c_str();
    }
}

// ************************************************************************* //
