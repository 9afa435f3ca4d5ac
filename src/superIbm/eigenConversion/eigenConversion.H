/*---------------------------------------------------------------------------*\
  superIbmFoam: particle-resolved DNS of superquadric particles
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later (as OpenFOAM).

Description
    Conversions between OpenFOAM's vector and Eigen::Vector3d, the one place
    the mesh side and libsuperDEM exchange coordinates.

\*---------------------------------------------------------------------------*/

#ifndef eigenConversion_H
#define eigenConversion_H

#include "vector.H"
#include <Eigen/Core>

namespace Foam
{

inline Eigen::Vector3d toEigen(const vector& v)
{
    return Eigen::Vector3d(v.x(), v.y(), v.z());
}

inline vector toFoam(const Eigen::Vector3d& v)
{
    return vector(v(0), v(1), v(2));
}

} // End namespace Foam

#endif

// ************************************************************************* //
