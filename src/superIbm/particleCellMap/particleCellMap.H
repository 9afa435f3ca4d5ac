/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Class
    Foam::particleCellMap

Description
    Maps one superquadric particle onto the cells of an fvMesh: the cells it
    covers and the covered volume fraction eps_p of each (paper eq. 2.4).

    Works on any polyhedral cell: a cell is the union of the tetrahedra
    (cell centre, face centre, two consecutive face points) and each is
    intersected with the particle by superDEM::tetCoveredVolume on the
    shape's radial level set. Only cells whose bounding box meets the
    particle's bounding sphere are examined, so the cost is that of the
    cells near the particle, never of the whole mesh. They are found through
    the mesh's cell octree (built once) in a cube a tenth wider than asked,
    which is kept for each particle and searched again only once the
    particle has moved out of it: a particle of a bed moves a small part of
    a cell per step.

Usage
    In constant/particleProperties (optional):
    \verbatim
    volumeFraction
    {
        maxDepth    2;      // levels of tetrahedron refinement at the surface
        refineBand  1;      // refine tets closer than refineBand*size
        levelSet    radial; // radial | harmonic (Superquadric's
                            // radialDistance | harmonicLevelSet)
    }
    \endverbatim

    The tetrahedra take the level set as linear at their last level. The
    radial distance is convex, so at cell size (maxDepth 0) a sphere loses
    several per cent of its volume at D/dx = 4 and needs two levels of
    refinement; the harmonic level set's interpolation errors cancel on
    average and maxDepth 0 gives the covered volume to a few tenths of a
    per cent (testVolumeFraction), at a small part of the cost. The radial
    distance is the default, the harmonic level set with maxDepth 0 suits
    beds of moving particles mapped every step.

SourceFiles
    particleCellMap.C

\*---------------------------------------------------------------------------*/

#ifndef particleCellMap_H
#define particleCellMap_H

#include "fvMesh.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "DynamicList.H"
#include "Enum.H"

#include "superDEM/Superquadric.H"
#include "superDEM/ibm/VolumeFraction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class particleCellMap Declaration
\*---------------------------------------------------------------------------*/

class particleCellMap
{
public:

    //- The level set whose linear interpolation gives the fractions
    enum class levelSetType { radial, harmonic };

    //- Names of the level sets
    static const Enum<levelSetType> levelSetTypeNames_;


private:

    //- The cells whose bounding box meets the cube of half-width radius
    //  round centre, in ascending order (radius < 0: none searched yet)
    struct nearCells
    {
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        scalar radius = -1;
        labelList cells;
    };


    // Private Member Functions

        //- The octree's box: the mesh's, extended slightly (as meshSearch)
        static treeBoundBox searchBox(const fvMesh& mesh);


    // Private data

        //- The mesh
        const fvMesh& mesh_;

        //- Octree of the cells with their bounding boxes cached: the boxes
        //  of the cells near every particle are tested at every mapping
        //  (meshSearch's tree computes them from the points on each test)
        indexedOctree<treeDataCell> cellTree_;

        //- Tetrahedron refinement controls
        superDEM::VolumeFractionControls controls_;

        //- The level set of the fractions
        levelSetType levelSet_;

        //- Largest distance of each cell's points from its centre [m]
        scalarField cellRadius_;

        //- The covered fraction of each cell wholly inside a body, as
        //  cellFraction gives it
        scalarField fullFraction_;

        //- The cells near each particle, kept between its mappings
        mutable List<nearCells> near_;

        //- Cells in the current search (cellStamp_ == stamp_) and, for
        //  surfaceCells, the signed distances of their centres (-VGREAT or
        //  VGREAT: inside or outside, not yet computed)
        mutable labelList cellStamp_;
        mutable scalarField cellValue_;

        //- Level set values of mesh points and face centres, valid where
        //  their stamp is the current mapping's (one particle's pose)
        mutable labelList pointStamp_;
        mutable scalarField pointValue_;
        mutable labelList faceStamp_;
        mutable scalarField faceValue_;
        mutable label stamp_;


    // Private Member Functions

        //- Add the cells of octree node nodei whose bounding boxes meet box
        //  and are not yet stamped, stamping them
        void collectCells
        (
            const label nodei,
            const treeBoundBox& box,
            DynamicList<label>& cells
        ) const;

        //- Cells whose bounding box meets the cube of half-width r round
        //  X, in ascending order. Walks the octree itself: its findBox
        //  allocates and lists a hash table of a hundredth of the mesh's
        //  cells on every call.
        labelList cellsInCube(const Eigen::Vector3d& X, const scalar r) const;

        //- A superset of cellsInCube(X, r), in ascending order: particle
        //  i's kept cells, searched again (a tenth wider) if the cube has
        //  left them
        const labelList& cellsNear
        (
            const label i,
            const Eigen::Vector3d& X,
            const scalar r
        ) const;

        //- Start a new pose: the cached level set values become stale
        void nextStamp() const;

        //- min(1, sum of tetVolume(x, facei, a, b) over the cell's
        //  tetrahedra x = (centre, face centre, points a and b of an edge)
        //  over its volume): the one decomposition of a cell into
        //  tetrahedra
        template<class TetVolume>
        scalar sumOverTets(const label celli, const TetVolume& tetVolume) const;

        //- Covered fraction of one cell by the placed level set phi
        template<class LevelSet>
        scalar cellFraction(const label celli, const LevelSet& phi) const;

        //- The covered fraction of a cell that lies wholly inside a body,
        //  as cellFraction gives it (fullFraction_)
        scalar coveredCellFraction(const label celli) const;

        //- covered() for a placed level set
        template<class LevelSet>
        void coveredBy
        (
            const label i,
            const superDEM::Superquadric& shape,
            const Eigen::Vector3d& X,
            const Eigen::Matrix3d& R,
            const LevelSet& phi,
            DynamicList<label>& cells,
            DynamicList<scalar>& fractions
        ) const;


public:

    // Constructors

        //- Construct from mesh and the optional volumeFraction dictionary
        particleCellMap(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        //- Cells covered by particle i's shape at position X with
        //  rotation R (body -> world) and their covered volume fractions
        //  (0, 1], in ascending order of the cells. The index i only
        //  names the particle's kept search (cellsNear).
        void covered
        (
            const label i,
            const superDEM::Superquadric& shape,
            const Eigen::Vector3d& X,
            const Eigen::Matrix3d& R,
            DynamicList<label>& cells,
            DynamicList<scalar>& fractions
        ) const;

        //- The cells at the surface of the shape, which surfaceForcing forces
        //  (forcing { method surface; }): every cell whose centre lies inside
        //  (weight -1) and every cell whose centre lies outside next to one
        //  (face neighbour, also across processor boundaries) with the
        //  weight
        //      w_c = 1/V_c sum_f |S_f| deltaCoeff_f (-d_n/d_c)  [1/m2]
        //  over its faces f to inside neighbours n, d the signed distance of
        //  a cell centre to the surface. A source nu w_c (U_p - U) in cell
        //  c makes the viscous stencil exact for a velocity linear in the
        //  distance that vanishes (relative to U_p) on the surface: the
        //  inside neighbours hold U_p at their centres instead of the
        //  profile's value there. `margin` widens the search around the
        //  bounding sphere (at least the size of a cell near the surface).
        void surfaceCells
        (
            const label i,
            const superDEM::Superquadric& shape,
            const Eigen::Vector3d& X,
            const Eigen::Matrix3d& R,
            const scalar margin,
            DynamicList<label>& cells,
            DynamicList<scalar>& weights
        ) const;

        //- Controls in use
        const superDEM::VolumeFractionControls& controls() const
        {
            return controls_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
