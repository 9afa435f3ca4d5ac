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

} // End namespace detail
} // End namespace superDEM

#endif
