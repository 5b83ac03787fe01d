/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "meshCellLocator.H"
#include "processorPolyPatch.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::meshCellLocator::meshCellLocator(const fvMesh& mesh)
:
    mesh_(mesh),
    pointNeighbours_(mesh.nCells()),
    foreignFace_(mesh.nFaces()),
    uncoupledFace_(mesh.nFaces()),
    spreadHalfWidth_(mesh.nCells()),
    largestSpreadHalfWidth_(0),
    bounds_(mesh.points(), false),
    globalBounds_(mesh.points(), true),
    processorCells_(),
    processorCellBounds_()
{
    const labelListList& cellPoints = mesh.cellPoints();
    const labelListList& pointCells = mesh.pointCells();

    labelHashSet set;
    forAll(cellPoints, celli)
    {
        set.clear();
        for (const label pointi : cellPoints[celli])
        {
            for (const label cellj : pointCells[pointi])
            {
                if (cellj != celli)
                {
                    set.insert(cellj);
                }
            }
        }
        pointNeighbours_[celli] = set.sortedToc();
    }

    set.clear();
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (!pp.coupled())
        {
            for (label facei = pp.start(); facei < pp.start() + pp.size(); ++facei)
            {
                uncoupledFace_.set(facei);
            }
        }
        if (isA<processorPolyPatch>(pp))
        {
            for (const label pointi : pp.meshPoints())
            {
                for (const label celli : pointCells[pointi])
                {
                    set.insert(celli);
                }
            }
        }
        const processorPolyPatch* ppp = isA<processorPolyPatch>(pp);
        if (ppp && !ppp->owner())
        {
            for (label facei = pp.start(); facei < pp.start() + pp.size(); ++facei)
            {
                foreignFace_.set(facei);
            }
        }
    }

    // Face planes per cell, for the inner loops
    {
        const cellList& cells = mesh.cells();
        const vectorField& Cf = mesh.faceCentres();
        const vectorField& Sf = mesh.faceAreas();
        const labelList& own = mesh.faceOwner();
        cellPlaneStart_.setSize(mesh.nCells() + 1);
        label nPlanes = 0;
        forAll(cells, celli)
        {
            cellPlaneStart_[celli] = nPlanes;
            nPlanes += cells[celli].size();
        }
        cellPlaneStart_[mesh.nCells()] = nPlanes;
        planeNormal_.setSize(nPlanes);
        planeOffset_.setSize(nPlanes);
        planeFlags_.setSize(nPlanes);
        forAll(cells, celli)
        {
            label k = cellPlaneStart_[celli];
            for (const label facei : cells[celli])
            {
                vector nf = Sf[facei]/mag(Sf[facei]);
                if (own[facei] != celli)
                {
                    nf = -nf;
                }
                planeNormal_[k] = nf;
                planeOffset_[k] = nf & Cf[facei];
                planeFlags_[k] =
                    (uncoupledFace_.test(facei) ? 1 : 0)
                  | (foreignFace_.test(facei) ? 2 : 0);
                ++k;
            }
        }
    }

    // Cell-sized spreading boxes, limited by the neighbours' sizes
    {
        List<vector> halfExtent(mesh.nCells());
        forAll(cellPoints, celli)
        {
            halfExtent[celli] =
                0.5*boundBox(mesh.points(), cellPoints[celli], false).span();
        }
        forAll(halfExtent, celli)
        {
            vector hw(halfExtent[celli]);
            for (const label cellj : pointNeighbours_[celli])
            {
                hw = min(hw, halfExtent[cellj]);
            }
            spreadHalfWidth_[celli] = hw;
            largestSpreadHalfWidth_ = max(largestSpreadHalfWidth_, cmptMax(hw));
        }
        reduce(largestSpreadHalfWidth_, maxOp<scalar>());
    }

    processorCells_ = set.sortedToc();
    processorCellBounds_.setSize(processorCells_.size());
    forAll(processorCells_, i)
    {
        processorCellBounds_[i] =
            boundBox(mesh.points(), cellPoints[processorCells_[i]], false);
    }
}


void Foam::meshCellLocator::processorCandidates
(
    const boundBox& region,
    DynamicList<label>& cells
) const
{
    forAll(processorCells_, i)
    {
        if (processorCellBounds_[i].overlaps(region))
        {
            cells.append(processorCells_[i]);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::meshCellLocator::contains(const label celli, const point& p) const
{
    const label end = cellPlaneStart_[celli + 1];
    for (label k = cellPlaneStart_[celli]; k < end; ++k)
    {
        const scalar d = (planeNormal_[k] & p) - planeOffset_[k];
        if (d > 0 || (d == 0 && (planeFlags_[k] & 2)))
        {
            return false;
        }
    }
    return true;
}


Foam::scalar Foam::meshCellLocator::insideDistance
(
    const label celli,
    const point& p
) const
{
    scalar dMin = GREAT;
    const label end = cellPlaneStart_[celli + 1];
    for (label k = cellPlaneStart_[celli]; k < end; ++k)
    {
        dMin = min(dMin, planeOffset_[k] - (planeNormal_[k] & p));
    }
    return dMin;
}


Foam::scalar Foam::meshCellLocator::coupledInsideDistance
(
    const label celli,
    const point& p
) const
{
    scalar dMin = GREAT;
    const label end = cellPlaneStart_[celli + 1];
    for (label k = cellPlaneStart_[celli]; k < end; ++k)
    {
        if (!(planeFlags_[k] & 1))
        {
            dMin = min(dMin, planeOffset_[k] - (planeNormal_[k] & p));
        }
    }
    return dMin;
}


template<class PlaneHalfWidth>
Foam::scalar Foam::meshCellLocator::boxShare
(
    const label celli,
    const point& p,
    const PlaneHalfWidth& halfWidthAcross
) const
{
    scalar share = 1;
    const label end = cellPlaneStart_[celli + 1];
    for (label k = cellPlaneStart_[celli]; k < end; ++k)
    {
        if (planeFlags_[k] & 1)
        {
            continue;
        }
        const vector& n = planeNormal_[k];
        const scalar h = halfWidthAcross(n);
        const scalar d = planeOffset_[k] - (n & p);
        if (d <= -h)
        {
            return 0;
        }
        if (d < h)
        {
            share *= (d + h)/(2*h);
        }
    }
    return share;
}


Foam::scalar Foam::meshCellLocator::linearShare
(
    const label celli,
    const point& p,
    const scalar hw
) const
{
    return boxShare(celli, p, [hw](const vector&) { return hw; });
}


Foam::scalar Foam::meshCellLocator::linearShare
(
    const label celli,
    const point& p,
    const vector& hw
) const
{
    // the box's support across the plane
    return boxShare
    (
        celli,
        p,
        [&hw](const vector& n)
        {
            return mag(n.x())*hw.x() + mag(n.y())*hw.y() + mag(n.z())*hw.z();
        }
    );
}


Foam::label Foam::meshCellLocator::find
(
    const point& p,
    const label startCell,
    const bool useOctree
) const
{
    if (startCell >= 0)
    {
        if (contains(startCell, p))
        {
            return startCell;
        }
        for (const label celli : pointNeighbours_[startCell])
        {
            if (contains(celli, p))
            {
                return celli;
            }
        }
    }

    if (!useOctree || !bounds_.contains(p))
    {
        return -1;
    }

    // The octree's answer uses another inside test: confirm it with ours
    // (and its neighbours for a point on a face)
    const label celli = mesh_.findCell(p);
    if (celli < 0)
    {
        return -1;
    }
    if (contains(celli, p))
    {
        return celli;
    }
    for (const label cellj : pointNeighbours_[celli])
    {
        if (contains(cellj, p))
        {
            return cellj;
        }
    }
    return -1;
}


// ************************************************************************* //
