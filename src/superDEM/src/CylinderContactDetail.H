// Internal to libsuperDEM (not installed): the parts of the cylinder paths
// (CylinderContact.C, CylinderPlaneContact.C) that the other file or the
// tests call.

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

//- Centroid of the part of cylinder C beyond a plane (signed distance
//  dist of the centre, unit normal nw into the domain); false if that part
//  is empty. The section at axial coordinate t is a whole disc, a circular
//  segment or empty; the lowest point of the section lies
//  e(t) = r s - dist - (u.nw) t below the plane, s = |nw - (u.nw) u|
//  (CylinderPlaneContact.C; the face-contact point of a pair uses it too)
bool overlapCentroid
(
    const CylinderPose& C,
    const Eigen::Vector3d& nw,
    double dist,
    Eigen::Vector3d& centroid
);

} // End namespace detail
} // End namespace superDEM

#endif
