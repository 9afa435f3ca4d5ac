// DemSolver: contact history, its alignment to the lists and restart (see DemSolver.H)

#include "superDEM/DemSolver.H"
#include "DemSolverDetail.H"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace superDEM
{

using detail::centreLineNormal;

void DemSolver::HistoryList::remap(const std::vector<std::uint64_t>& newKeys)
{
    // Both key lists ascending: one merge walk
    std::vector<ContactRecord> newRecs(newKeys.size());
    std::size_t old = 0;
    for (std::size_t k = 0; k < newKeys.size(); ++k)
    {
        while (old < keys.size() && keys[old] < newKeys[k]) ++old;
        if (old < keys.size() && keys[old] == newKeys[k])
        {
            newRecs[k] = recs[old];
        }
        else
        {
            ContactRecord& r = newRecs[k];
            r.xi.setZero();
            r.normal.setZero();
            r.touching = false;
            r.stamp = 0;
        }
    }
    keys = newKeys;
    recs.swap(newRecs);
}


void DemSolver::alignHistory()
{
    // A record whose pair is not in the new list is dropped: the pair is
    // not a candidate now, so the record would be dead after this
    // evaluation anyway
    std::vector<std::uint64_t> keys;
    keys.reserve(neighbours_.pairs().size());
    for (const NeighbourSearch::Pair& pr : neighbours_.pairs())
    {
        keys.push_back(pairKey(pr.first, pr.second));
    }
    pairHistory_.remap(keys);
    keys.clear();
    for (const NeighbourSearch::Pair& pw : wallList_)
    {
        keys.push_back(wallKey(pw.first, pw.second));
    }
    wallHistory_.remap(keys);
    historyAligned_ = true;
}


std::size_t DemSolver::historySize() const
{
    std::size_t n = 0;
    for (const HistoryList* h : {&pairHistory_, &wallHistory_})
    {
        for (const ContactRecord& rec : h->recs) n += rec.stamp == evaluation_;
    }
    return n;
}


std::vector<ContactHistoryEntry> DemSolver::contactHistory() const
{
    std::vector<ContactHistoryEntry> out;
    for (const HistoryList* h : {&pairHistory_, &wallHistory_})
    {
        for (std::size_t k = 0; k < h->keys.size(); ++k)
        {
            const ContactRecord& rec = h->recs[k];
            if (rec.stamp != evaluation_) continue;   // not seen last time
            ContactHistoryEntry e;
            e.first = static_cast<std::size_t>(h->keys[k] >> 32);
            const std::uint64_t low = h->keys[k] & 0xffffffffull;
            e.wall = (low & 0x80000000ull) != 0;
            e.second = static_cast<std::size_t>(e.wall ? (low & 0x7fffffffull) : low);
            e.touching = rec.touching;
            e.spring = rec.xi;
            e.normal = rec.normal;
            // Sphere contacts do not store their normal: it is the one the
            // last evaluation used as long as the positions are those of
            // that evaluation (as after advance())
            const ParticleState& p = system_.particles();
            if (e.wall && system_.particleShape(e.first).isSphere())
            {
                e.normal = -system_.walls()[e.second].normal;
            }
            else if
            (
                !e.wall && system_.particleShape(e.first).isSphere()
             && system_.particleShape(e.second).isSphere()
            )
            {
                const Eigen::Vector3d d = p.position[e.second] - p.position[e.first];
                e.normal = centreLineNormal(d, std::sqrt(d.squaredNorm()));
            }
            out.push_back(e);
        }
    }
    // (already in this order: pairs then walls, each by key)
    std::sort
    (
        out.begin(), out.end(),
        [](const ContactHistoryEntry& a, const ContactHistoryEntry& b)
        {
            if (a.wall != b.wall) return b.wall;
            if (a.first != b.first) return a.first < b.first;
            return a.second < b.second;
        }
    );
    return out;
}


void DemSolver::restoreContacts(const std::vector<ContactHistoryEntry>& history)
{
    const std::size_t n = system_.size();
    const std::size_t nWalls = system_.walls().size();
    // Records by key (a later entry of the same key wins); the next
    // evaluation rebuilds the candidate lists and aligns them
    std::vector<std::pair<std::uint64_t, ContactRecord>> byKey;
    byKey.reserve(history.size());
    for (const ContactHistoryEntry& e : history)
    {
        if (e.first >= n || (e.wall ? e.second >= nWalls : e.second >= n))
        {
            std::ostringstream os;
            os << "DemSolver::restoreContacts: record (" << e.first << ", "
               << e.second << (e.wall ? " wall" : "") << ") out of range";
            throw std::out_of_range(os.str());
        }
        ContactRecord rec;
        rec.xi = e.spring;
        rec.normal = e.normal;
        rec.touching = e.touching;
        rec.stamp = evaluation_;
        byKey.emplace_back(e.wall ? wallKey(e.first, e.second) : pairKey(e.first, e.second), rec);
    }
    std::stable_sort
    (
        byKey.begin(), byKey.end(),
        [](const std::pair<std::uint64_t, ContactRecord>& a,
           const std::pair<std::uint64_t, ContactRecord>& b)
        {
            return a.first < b.first;
        }
    );
    pairHistory_.clear();
    wallHistory_.clear();
    for (std::size_t k = 0; k < byKey.size(); ++k)
    {
        if (k + 1 < byKey.size() && byKey[k + 1].first == byKey[k].first) continue;
        HistoryList& h = (byKey[k].first & 0x80000000ull) ? wallHistory_ : pairHistory_;
        h.keys.push_back(byKey[k].first);
        h.recs.push_back(byKey[k].second);
    }
    historyAligned_ = false;
    forcesValid_ = true;
}

} // End namespace superDEM
