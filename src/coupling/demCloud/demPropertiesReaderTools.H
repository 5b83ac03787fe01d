/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
-------------------------------------------------------------------------------
Description
    The demProperties reader's shared look-ups (private to the reader's
    source files): scoped entry names, checked sub-dictionaries, unknown
    keys refused.

\*---------------------------------------------------------------------------*/

#ifndef demPropertiesReaderTools_H
#define demPropertiesReaderTools_H

#include "dictionary.H"
#include "OStringStream.H"
#include "dem/Config.hpp"

#include <string>
#include <vector>

namespace demReaderTools
{


// Message parts are std::string, written with c_str(): an OpenFOAM
// Ostream would quote a Foam::string
inline std::string scoped(const std::string& scope, const std::string& key)
{
    return scope.empty() ? key : scope + '.' + key;
}

inline std::string str(const Foam::scalar x)
{
    Foam::OStringStream os;
    os.precision(10);
    os << x;
    return os.str();
}

// A sub-dictionary that must be there
inline const Foam::dictionary& subDict
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const std::string& scope
)
{
    const Foam::entry* e = dict.findEntry(key, Foam::keyType::LITERAL);
    if (!e)
    {
        FatalIOErrorInFunction(dict)
            << "demProperties: missing entry " << scoped(scope, key).c_str()
            << " (a dictionary)" << Foam::exit(Foam::FatalIOError);
    }
    if (!e->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "demProperties: " << scoped(scope, key).c_str()
            << " must be a dictionary { ... }" << Foam::exit(Foam::FatalIOError);
    }
    return e->dict();
}

inline Foam::vector getVector
(
    const Foam::dictionary& dict,
    const Foam::word& key
)
{
    return dict.get<Foam::vector>(key, Foam::keyType::LITERAL);
}

// A typo must not silently give a default: every entry must be known
inline void checkKeys
(
    const Foam::dictionary& dict,
    const std::string& scope,
    const std::vector<const char*>& known,
    const bool warnOnly = false
)
{
    for (const Foam::entry& e : dict)
    {
        const Foam::word& key = e.keyword();
        bool found = false;
        for (const char* k : known)
        {
            found = found || key == k;
        }
        if (!found)
        {
            std::string list;
            for (const char* k : known)
            {
                if (std::string(k) != "FoamFile")
                {
                    list += std::string(list.empty() ? "" : " ") + k;
                }
            }
            if (warnOnly)
            {
                // Top level: may hold the user's $variables
                WarningInFunction
                    << "demProperties: " << scoped(scope, key).c_str()
                    << ": not a demProperties entry (ignored; the entries "
                    << "are " << list.c_str() << ")" << Foam::endl;
                continue;
            }
            FatalIOErrorInFunction(dict)
                << "demProperties: " << scoped(scope, key).c_str()
                << ": unknown entry; valid here: " << list.c_str()
                << Foam::exit(Foam::FatalIOError);
        }
    }
}

inline dem::Vec3 toDem(const Foam::vector& v)
{
    return dem::Vec3(v.x(), v.y(), v.z());
}


} // End namespace demReaderTools

#endif

// ************************************************************************* //
