/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "exactRestart.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::exactRestart::folderName("exactRestart");


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

template<class FieldType>
void writeCopiesOf(const fvMesh& mesh, const word& folder)
{
    for (const word& name : mesh.sortedNames<FieldType>())
    {
        const FieldType& field = mesh.lookupObject<FieldType>(name);
        if (field.writeOpt() != IOobject::AUTO_WRITE)
        {
            continue;
        }

        const FieldType copy
        (
            IOobject
            (
                name,
                mesh.time().timeName(),
                folder,
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            field
        );

        if
        (
           !copy.writeObject
            (
                IOstream::BINARY,
                IOstream::currentVersion,
                IOstream::UNCOMPRESSED,
                true
            )
        )
        {
            FatalErrorInFunction
                << "Cannot write the exact restart copy "
                << copy.objectPath() << " (disk full or not writable?)"
                << exit(FatalError);
        }
    }
}


template<class FieldType>
label readCopiesOf(fvMesh& mesh, const word& folder)
{
    label replaced = 0;

    for (const word& name : mesh.sortedNames<FieldType>())
    {
        const IOobject io
        (
            name,
            mesh.time().timeName(),
            folder,
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );

        if (!isFile(io.objectPath()))
        {
            continue;
        }

        FieldType& field = mesh.lookupObjectRef<FieldType>(name);
        const FieldType exact(io, mesh);

        field.primitiveFieldRef() = exact.primitiveField();

        // The patch fields as written, with their own data (a
        // fixedFluxPressure's gradient, not only its value), on the field
        auto& bf = field.boundaryFieldRef();
        forAll(bf, patchi)
        {
            bf.set(patchi, exact.boundaryField()[patchi].clone(field.ref()));
        }
        ++replaced;
    }

    return replaced;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::exactRestart::exactRestart(const fvMesh& mesh)
:
    mesh_(mesh),
    needed_
    (
        mesh.time().writeFormat() != IOstream::BINARY
     && IOstream::defaultPrecision() < unsigned(exactDigits)
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::exactRestart::readCopies(fvMesh& mesh) const
{
    if (!isDir(mesh.time().timePath()/folderName))
    {
        return 0;
    }

    label n = 0;
    n += readCopiesOf<volScalarField>(mesh, folderName);
    n += readCopiesOf<volVectorField>(mesh, folderName);
    n += readCopiesOf<surfaceScalarField>(mesh, folderName);

    Info<< "Exact restart: " << returnReduce(n, maxOp<label>())
        << " fields take their unrounded values from "
        << mesh.time().timeName()/folderName << nl << endl;

    return n;
}


void Foam::exactRestart::writeCopies() const
{
    if (!needed_)
    {
        return;
    }

    writeCopiesOf<volScalarField>(mesh_, folderName);
    writeCopiesOf<volVectorField>(mesh_, folderName);
    writeCopiesOf<surfaceScalarField>(mesh_, folderName);
}


// ************************************************************************* //
