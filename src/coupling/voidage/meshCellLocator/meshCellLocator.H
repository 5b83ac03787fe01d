/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::meshCellLocator

Description
    Finds the cell of THIS rank that holds a point, starting from a cell
    near it: the start cell, then the cells sharing a point with it, then
    (only for a point inside this rank's bounds) the mesh's octree search.

    The test is the face-plane test of convex cells: p is in cell c when
    (p - Cf) . Sf <= 0 for every face f of c (Sf pointing out of c). A point
    on a face shared by two cells could be claimed by both; the claim is
    made unique by giving the face to one side: internal faces through the
    order of the search (the first cell found keeps the point), processor
    faces to the lower rank (the owner() side of the processor patch), so
    no particle volume is counted twice in parallel.

SourceFiles
    meshCellLocator.C

\*---------------------------------------------------------------------------*/

#ifndef meshCellLocator_H
#define meshCellLocator_H

#include "fvMesh.H"
#include "boundBox.H"
#include "bitSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class meshCellLocator
{
    // Private data

        const fvMesh& mesh_;

        //- Cells sharing at least one point with each cell (not itself)
        labelListList pointNeighbours_;

        //- Faces on processor patches whose other side owns the face
        //  (the higher rank's side): a point exactly on them is not ours
        bitSet foreignFace_;

        //- Boundary faces that do not couple to another cell (walls,
        //  inlets, outlets, empty): a point near them stays in its cell
        bitSet uncoupledFace_;

        //- The face planes of each cell, outward unit normal n and offset
        //  n.Cf (inside: n.p - offset < 0), rows cellPlaneStart_[c] ..
        //  cellPlaneStart_[c+1]; flags: bit 0 uncoupled boundary face,
        //  bit 1 foreign processor face
        labelList cellPlaneStart_;
        List<vector> planeNormal_;
        scalarList planeOffset_;
        List<unsigned char> planeFlags_;

        //- Half the extent (bounding box) of each cell, componentwise the
        //  smallest over the cell and its point neighbours: the widest box
        //  centred in the cell that overlaps only the cell and its point
        //  neighbours (cellSpreadHalfWidths)
        List<vector> spreadHalfWidth_;

        //- The largest component of spreadHalfWidth_ over all ranks: how
        //  far any point's cell-sized box reaches
        scalar largestSpreadHalfWidth_;

        //- Bounds of this rank's cells
        boundBox bounds_;

        //- Bounds of the whole mesh (all ranks)
        boundBox globalBounds_;

        //- Cells with a point on a processor patch, and their bounds
        labelList processorCells_;
        List<boundBox> processorCellBounds_;


    // Private Member Functions

        //- Share of a box centred at p that celli takes, the box's half
        //  width across each face plane given by halfWidthAcross(normal)
        template<class PlaneHalfWidth>
        scalar boxShare
        (
            const label celli,
            const point& p,
            const PlaneHalfWidth& halfWidthAcross
        ) const;


public:

    // Constructors

        explicit meshCellLocator(const fvMesh& mesh);


    // Member Functions

        const fvMesh& mesh() const
        {
            return mesh_;
        }

        //- This rank's mesh bounds
        const boundBox& bounds() const
        {
            return bounds_;
        }

        //- The whole mesh's bounds
        const boundBox& globalBounds() const
        {
            return globalBounds_;
        }

        //- Append the cells with a point on a processor patch whose bounds
        //  overlap the region (the cells of this rank that a point just
        //  beyond a processor boundary can share with)
        void processorCandidates
        (
            const boundBox& region,
            DynamicList<label>& cells
        ) const;

        //- Cells sharing a point with celli
        const labelList& pointNeighbours(const label celli) const
        {
            return pointNeighbours_[celli];
        }

        //- Face-plane test with the ownership rule for processor faces
        bool contains(const label celli, const point& p) const;

        //- Signed distance from p to the nearest face plane of celli,
        //  positive inside: a sphere of radius r at p lies inside the
        //  (convex) cell when the result is >= r
        scalar insideDistance(const label celli, const point& p) const;

        //- Like insideDistance, over the faces between cells only (internal
        //  and processor faces): walls and other boundaries do not count
        scalar coupledInsideDistance(const label celli, const point& p) const;

        //- Share of a small cube of half-width hw centred at p that cell
        //  celli takes: the product over its internal and processor faces
        //  of clamp((d_f + hw)/(2 hw), 0, 1), d_f the distance of p inside
        //  face f. Continuous in p; on an orthogonal hexahedral mesh with
        //  hw below half a cell the shares of all cells sum to 1 (cloud in
        //  cell). Boundaries that couple to nothing are ignored, so a point
        //  near (or just beyond) a wall stays with the cell at the wall.
        scalar linearShare
        (
            const label celli,
            const point& p,
            const scalar hw
        ) const;

        //- As above for a box of half-widths hw (x, y, z): the half-width
        //  across face f is the box's support sum_d |n_d| hw_d
        scalar linearShare
        (
            const label celli,
            const point& p,
            const vector& hw
        ) const;

        //- Half-widths of a cell-sized box for a point in celli: half the
        //  cell's extent per direction, at most half a point neighbour's,
        //  so the box reaches no further than the neighbours. On a uniform
        //  orthogonal mesh, spreading each point over this box is cloud in
        //  cell: the shares are linear in p, and so is the first moment
        //  sum_c share_c x_c = p (away from uncoupled boundaries).
        const vector& cellSpreadHalfWidths(const label celli) const
        {
            return spreadHalfWidth_[celli];
        }

        //- The largest half-width of any cell's box, over all ranks
        scalar largestSpreadHalfWidth() const
        {
            return largestSpreadHalfWidth_;
        }

        //- Cell holding p, searched from startCell (may be -1); -1 when p is
        //  not in this rank's mesh. With useOctree false only the start cell
        //  and its point neighbours are tried.
        label find
        (
            const point& p,
            const label startCell,
            const bool useOctree = true
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
