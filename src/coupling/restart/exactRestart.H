/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::exactRestart

Description
    Bitwise restarts whatever the user's writeFormat and writePrecision.

    The particles' state is binary and exact, but the fluid fields are
    written as the user asked: ascii with 6 or 8 digits rounds them, and a
    bed restarted from rounded fields leaves the uninterrupted run's
    trajectory within a few steps (chaos). So at every write time the fields
    the solver writes (every registered volume and surface field with
    AUTO_WRITE) are also written in binary, unrounded, to
    <time>/exactRestart/ (processorN/<time>/exactRestart/ in parallel); at
    the start the fields just read from <time>/ take the values of these
    copies where they exist. Nothing is written where the user's own files
    are already exact (writeFormat binary, or ascii with writePrecision 17
    or more, which round-trips a double).

SourceFiles
    exactRestart.C

\*---------------------------------------------------------------------------*/

#ifndef exactRestart_H
#define exactRestart_H

#include "fvMesh.H"

namespace Foam
{

class exactRestart
{
    // Private data

        const fvMesh& mesh_;

        //- The user's write settings round the fields
        const bool needed_;

public:

    //- The folder of the copies inside a time folder
    static const word folderName;

    //- Significant digits that round-trip any double (IEEE binary64)
    static constexpr int exactDigits = 17;

    // Constructors

        explicit exactRestart(const fvMesh& mesh);

    // Member Functions

        //- Whether copies are written (the user's files are not exact)
        bool needed() const
        {
            return needed_;
        }

        //- Replace the values of the fields read from the start time by
        //  those of its exact copies; returns the number of fields replaced
        label readCopies(fvMesh& mesh) const;

        //- Write the exact copies of the current time (call at write times,
        //  after runTime.write())
        void writeCopies() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
