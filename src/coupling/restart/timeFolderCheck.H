/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::timeFolderCheck

Description
    A time folder is complete or it is not used.

    A write time is written in pieces (the particles, then every rank's fluid
    fields, then the exact-restart copies); a run killed in between leaves a
    folder that looks like a time but is not one. So the master puts a
    marker, <case>/<time>/particles/writeInProgress, before the first file
    of a write time and removes it after every rank has written everything.
    At the start of a run from t > 0 the start time must be complete: no
    marker, the particles' state present (unless demProperties
    particles.insertion allowAtRestart asks for new particles) and the fluid
    fields the solver reads present on every rank; otherwise the run stops
    with an error naming the time, what is missing and the last complete
    time. With -lastComplete it starts from that time instead.

    Time folders without a marker that were not written by the solver (a
    packing put at its time by hand, as the tests do) count as complete
    when their files are there.

SourceFiles
    timeFolderCheck.C

\*---------------------------------------------------------------------------*/

#ifndef timeFolderCheck_H
#define timeFolderCheck_H

#include "Time.H"
#include "wordList.H"

namespace Foam
{

class timeFolderCheck
{
    // Private data

        const Time& time_;

        //- The fluid fields every rank needs to restart
        const wordList fluidFields_;

    // Private Member Functions

        fileName markerPath(const word& timeName) const;

        //- What time folder timeName lacks on this rank (empty: nothing)
        string missingHere(const word& timeName, bool particlesNeeded) const;

        //- What it lacks on any rank, as one text (empty: complete)
        string missing(const word& timeName, bool particlesNeeded) const;

public:

    //- The marker's name in <time>/particles/
    static const word markerName;

    //- The option that falls back to the last complete time
    static const word fallBackOption;

    // Constructors

        timeFolderCheck(const Time& runTime, const wordList& fluidFields);

    // Member Functions

        //- Before the first file of the current write time (master)
        void beginWrite() const;

        //- After the last: every rank has written (collective)
        void endWrite() const;

        //- The latest complete time before `before` ("" if none)
        word lastCompleteBefore(const scalar before) const;

        //- Refuse an incomplete start time (t > 0), or move the run to the
        //  last complete one if fallBack; particlesOptional: a start time
        //  without particles/state is allowed (new particles are inserted)
        void checkStart(Time& runTime, bool fallBack, bool particlesOptional)
            const;

        //- Whether demProperties particles.insertion allowAtRestart is true
        static bool insertionAllowedAtRestart(const Time& runTime);
};

} // End namespace Foam

#endif

// ************************************************************************* //
