/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::exactIOdictionary

Description
    An IOdictionary written with 17 significant digits whatever the case's
    writePrecision: for state that a restart reads back (the momentum
    ledger's running sums), which must come back unrounded for the restarted
    run to continue bitwise (exactRestart.H does the same for the fields).

\*---------------------------------------------------------------------------*/

#ifndef exactIOdictionary_H
#define exactIOdictionary_H

#include "IOdictionary.H"

namespace Foam
{

class exactIOdictionary
:
    public IOdictionary
{
public:

    using IOdictionary::IOdictionary;

    virtual bool writeData(Ostream& os) const
    {
        // IEEE doubles round-trip with 17 digits
        const auto previous = os.precision(17);
        const bool ok = IOdictionary::writeData(os);
        os.precision(previous);
        return ok;
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
