/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::stopRequest

Description
    SIGTERM, SIGINT and SIGUSR1 (what schedulers send before a time limit,
    and Ctrl-C) ask the run to write its current time completely and stop.

    The handler only sets a flag; at the end of each time step the ranks
    agree on it (one reduction), so every rank writes the same time and
    stops together: OpenFOAM's own stopAtWriteNowSignal acts per rank and a
    decomposed run whose ranks get the signal in different steps would
    hang. A second signal of the same kind ends the run at once.

SourceFiles
    stopRequest.C

\*---------------------------------------------------------------------------*/

#ifndef stopRequest_H
#define stopRequest_H

namespace Foam
{

class stopRequest
{
public:

    //- Install the handlers (after argList, which installs its own)
    stopRequest();

    //- Restore the default handlers
    ~stopRequest();

    //- Whether any rank has received a signal (collective)
    bool requested() const;

    //- The signal received on this rank (0: none)
    static int signalReceived();
};

} // End namespace Foam

#endif

// ************************************************************************* //
