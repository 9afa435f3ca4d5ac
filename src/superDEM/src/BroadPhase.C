// Oriented-bounding-box separating-axis test (see BroadPhase.H)

#include "superDEM/BroadPhase.H"

#include <cmath>

namespace superDEM
{

namespace
{

//- True if axis k separates the boxes (R = A^T B, AbsR = |R| + tiny,
//  t = A^T (cB - cA))
bool separates
(
    int k,
    const Eigen::Vector3d& a,
    const Eigen::Vector3d& b,
    const Eigen::Matrix3d& R,
    const Eigen::Matrix3d& AbsR,
    const Eigen::Vector3d& t
)
{
    if (k < 3)
    {
        const double rb = b.dot(AbsR.row(k));
        return std::abs(t[k]) > a[k] + rb;
    }
    if (k < 6)
    {
        const int j = k - 3;
        const double ra = a.dot(AbsR.col(j));
        return std::abs(t.dot(R.col(j))) > ra + b[j];
    }
    const int i = (k - 6)/3, j = (k - 6) % 3;
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
    const double ra = a[i1]*AbsR(i2, j) + a[i2]*AbsR(i1, j);
    const double rb = b[j1]*AbsR(i, j2) + b[j2]*AbsR(i, j1);
    return std::abs(t[i2]*R(i1, j) - t[i1]*R(i2, j)) > ra + rb;
}

} // anonymous namespace


int separatingAxis(const OrientedBox& A, const OrientedBox& B, int hint)
{
    const Eigen::Matrix3d R = A.axes.transpose()*B.axes;
    // The small addition keeps near-parallel edge axes (cross product ~ 0)
    // from reporting a spurious separation
    const Eigen::Matrix3d AbsR = R.cwiseAbs().array() + 1e-12;
    const Eigen::Vector3d t = A.axes.transpose()*(B.centre - A.centre);
    if (hint >= 0 && hint < 15 && separates(hint, A.halfExtents, B.halfExtents, R, AbsR, t))
    {
        return hint;
    }
    for (int k = 0; k < 15; ++k)
    {
        if (k == hint) continue;
        if (separates(k, A.halfExtents, B.halfExtents, R, AbsR, t)) return k;
    }
    return -1;
}


void BroadPhase::beginStep()
{
    last_.swap(current_);
    current_.clear();
}


bool BroadPhase::mayTouch
(
    std::uint64_t key,
    const OrientedBox& A,
    const OrientedBox& B
)
{
    int hint = -1;
    auto it = last_.find(key);
    if (it != last_.end()) hint = it->second;
    const int axis = separatingAxis(A, B, hint);
    if (axis >= 0)
    {
        if (axis == hint) ++hits_;
        current_[key] = axis;
        return false;
    }
    return true;
}

int BroadPhase::lastAxis(std::uint64_t key) const
{
    const auto it = last_.find(key);
    return it != last_.end() ? it->second : -1;
}


void BroadPhase::remember(std::uint64_t key, int hint, int axis)
{
    if (axis < 0) return;
    if (axis == hint) ++hits_;
    current_[key] = axis;
}

} // End namespace superDEM
