/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "stopRequest.H"
#include "Pstream.H"
#include "messageStream.H"

#include <csignal>

namespace
{

volatile std::sig_atomic_t received = 0;

const int stopSignals[] = {SIGTERM, SIGINT, SIGUSR1};

extern "C" void onStopSignal(int signum)
{
    received = signum;
    // a second one ends the run at once
    std::signal(signum, SIG_DFL);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::stopRequest::stopRequest()
{
    for (const int s : stopSignals)
    {
        std::signal(s, onStopSignal);
    }
}


Foam::stopRequest::~stopRequest()
{
    for (const int s : stopSignals)
    {
        std::signal(s, SIG_DFL);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::stopRequest::requested() const
{
    label any = (received != 0) ? 1 : 0;
    reduce(any, maxOp<label>());
    if (any)
    {
        Info<< "Stop requested (signal "
            << returnReduce(label(received), maxOp<label>())
            << "): writing this time and stopping" << nl << endl;
    }
    return any;
}


int Foam::stopRequest::signalReceived()
{
    return received;
}


// ************************************************************************* //
