// Internal to libsuperDEM (not installed): paths of CylinderContact.C that
// the tests compare with the ones the library uses.

#ifndef superDEM_CylinderContactDetail_H
#define superDEM_CylinderContactDetail_H

#include "superDEM/NarrowPhase.H"

namespace superDEM
{
namespace detail
{

//- cylinderCylinder without the shortcut for a followed crossing of the
//  sides: the warm start always follows its side circle
ContactGeometry cylinderCylinderFullWarmPath
(
    const BodyPose& A,
    const BodyPose& B,
    const Eigen::Vector3d* warmNormal,
    const NarrowPhaseSettings& s = NarrowPhaseSettings()
);

//- Areas and first moments of the circular segments of a disc of radius
//  r at the relative sagittae q[k] in [0, 2], linear in k (the overlap-
//  volume centroid's Gauss points): the series for shallow segments
//  (every q[k] <= 0.1, as cylinderPlane takes it then) or the general path
void circularSegments
(
    double r,
    const double q[8],
    bool shallow,
    double area[8],
    double moment[8]
);

} // End namespace detail
} // End namespace superDEM

#endif
