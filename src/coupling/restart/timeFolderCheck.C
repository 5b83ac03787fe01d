/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "timeFolderCheck.H"
#include "OSspecific.H"
#include "OFstream.H"
#include "Pstream.H"
#include "IOdictionary.H"
#include "dem/StateFile.hpp"
#include "demPropertiesReader.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::timeFolderCheck::markerName("writeInProgress");
const Foam::word Foam::timeFolderCheck::fallBackOption("lastComplete");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::timeFolderCheck::markerPath(const word& timeName) const
{
    return time_.globalPath()/timeName/"particles"/markerName;
}


Foam::string Foam::timeFolderCheck::missingHere
(
    const word& timeName,
    const bool particlesNeeded
) const
{
    string what;
    auto add = [&what](const string& item)
    {
        what += (what.empty() ? "" : ", ") + item;
    };

    if (Pstream::master())
    {
        const fileName particles = time_.globalPath()/timeName/"particles";
        if (isFile(particles/markerName))
        {
            add("a finished write (" + particles/markerName + " is there)");
        }
        const fileName state = particles/"state";
        if (particlesNeeded && !isFile(state))
        {
            add("the particles' state " + state);
        }
        else if (isFile(state) && !dem::stateFileIsComplete(state))
        {
            add("a whole particles' state (" + state + " is cut short)");
        }
    }

    for (const word& field : fluidFields_)
    {
        const fileName f = time_.path()/timeName/field;
        if (!isFile(f) && !isFile(f + ".gz"))
        {
            add("the field " + f);
        }
    }

    return what;
}


Foam::string Foam::timeFolderCheck::missing
(
    const word& timeName,
    const bool particlesNeeded
) const
{
    List<string> perRank(Pstream::nProcs());
    perRank[Pstream::myProcNo()] = missingHere(timeName, particlesNeeded);
    Pstream::gatherList(perRank);
    Pstream::scatterList(perRank);

    string all;
    for (const string& s : perRank)
    {
        if (!s.empty())
        {
            all += (all.empty() ? "" : "; ") + s;
        }
    }
    return all;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::timeFolderCheck::timeFolderCheck
(
    const Time& runTime,
    const wordList& fluidFields
)
:
    time_(runTime),
    fluidFields_(fluidFields)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::timeFolderCheck::beginWrite() const
{
    if (Pstream::master())
    {
        const fileName marker = markerPath(time_.timeName());
        mkDir(marker.path());
        OFstream os(marker);
        os  << "ccdmFoam is writing time " << time_.timeName()
            << "; a restart does not use this time while this file exists"
            << nl;
        if (!os.good())
        {
            FatalErrorInFunction
                << "Cannot write " << marker << " (disk full or not writable?)"
                << exit(FatalError);
        }
    }
}


void Foam::timeFolderCheck::endWrite() const
{
    // every rank has finished its files when the reduction returns
    label done = 1;
    reduce(done, sumOp<label>());

    if (Pstream::master())
    {
        rm(markerPath(time_.timeName()));
    }
}


Foam::word Foam::timeFolderCheck::lastCompleteBefore(const scalar before) const
{
    const instantList times = Time::findTimes(time_.path(), time_.constant());

    for (label i = times.size() - 1; i >= 0; --i)
    {
        if (times[i].value() < before - SMALL && times[i].value() > 0)
        {
            if (missing(times[i].name(), true).empty())
            {
                return times[i].name();
            }
        }
    }
    return word::null;
}


bool Foam::timeFolderCheck::insertionAllowedAtRestart(const Time& runTime)
{
    const IOdictionary demProperties
    (
        IOobject
        (
            "demProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    // the reader's own rule (one reader per input)
    return demPropertiesReader::insertionAllowedAtRestart(demProperties);
}


void Foam::timeFolderCheck::checkStart
(
    Time& runTime,
    const bool fallBack,
    const bool particlesOptional
) const
{
    if (!(runTime.value() > 0))
    {
        return;
    }

    const word start = runTime.timeName();
    const string lacks = missing(start, !particlesOptional);
    if (lacks.empty())
    {
        return;
    }

    const word last = lastCompleteBefore(runTime.value());

    if (fallBack && !last.empty())
    {
        Warning
            << "The start time " << start << " is incomplete (it lacks "
            << lacks.c_str() << "): -" << fallBackOption
            << " given, starting from the last complete time " << last
            << nl << endl;
        runTime.setTime(instant(readScalar(IStringStream(last)()), last), 0);
        return;
    }

    FatalErrorInFunction
        << "Cannot start from time " << start << ": it is incomplete, it lacks "
        << lacks.c_str() << nl << "    The last complete time is "
        << (last.empty() ? word("none") : last)
        << (last.empty() ? std::string() : "; start from it with -"
            + fallBackOption + " (or remove the time folder " + start + ")")
            .c_str()
        << nl << "    (a run killed while writing leaves such a folder; new "
        << "particles at t > 0 only with demProperties particles.insertion "
        << "allowAtRestart true)" << exit(FatalError);
}


// ************************************************************************* //
