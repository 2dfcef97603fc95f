#pragma once
// History of particle-wall contacts for analytic walls (plane, cylinder, mesh), keyed by
// (particle id, wall index, contact key) where the key tells apart several contacts of one
// particle with one wall (e.g. the triangle id of a mesh; 0 for a plane). Keyed by id, it
// survives re-sorting.
//
// Storage: per wall, a flat array of the contacts that were active at the last committing
// step, ordered by particle index as the Simulation visits them (ascending index, parts in
// order). A step reads it with a Reader that walks forward with the particles, so a look-up
// is a sequential read instead of a hash probe into memory scattered over the heap (measured:
// docs/engine-core.md, Performance). A committing step writes the new arrays from its commits:
// what it did not commit as active (released, out of reach — a wall reports only the points
// within reach —, another triangle of a mesh, a removed particle) is gone. After the particle
// store's layout changes (re-sort, insertion, removal) the entries are re-indexed by id
// (follow()).
// Orientation: i is the particle, j the wall; fields keep the pair-history meaning.
#include "asperity/dem/particles/particle_store.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace asperity::dem {

struct WallContactKey {
    ParticleStore::Id particle;
    std::uint32_t wall; ///< position of the wall in the Simulation's wall pack
    std::uint32_t key;  ///< wall-specific contact key (0 for a plane)
    friend bool operator==(const WallContactKey&, const WallContactKey&) = default;
};

template <class State>
class WallContactHistory {
    struct Entry {
        WallContactKey key;
        ParticleStore::Index index; // the particle's index when stored (see follow())
        State state;
    };

public:
    using Index = ParticleStore::Index;

    /// Reads one wall's stored states for non-decreasing particle indices.
    class Reader {
    public:
        /// The stored state of the contact `key` of particle index `i` with this wall, or the
        /// default (empty) state for a new contact. `i` must not decrease between calls.
        [[nodiscard]] State get(Index i, std::uint32_t key) noexcept {
            while (at_ != end_ && at_->index < i)
                ++at_;
            for (const Entry* e = at_; e != end_ && e->index == i; ++e)
                if (e->key.key == key)
                    return e->state;
            return State{};
        }

        /// A reader of no contacts.
        Reader() noexcept = default;

    private:
        friend class WallContactHistory;
        Reader(const Entry* at, const Entry* end) noexcept : at_(at), end_(end) {}
        const Entry* at_ = nullptr;
        const Entry* end_ = nullptr;
    };

    /// A Reader of wall `wall`'s contacts from particle index `first` on.
    [[nodiscard]] Reader reader(std::uint32_t wall, Index first) const noexcept {
        if (wall >= walls_.size())
            return {nullptr, nullptr};
        const std::vector<Entry>& e = walls_[wall];
        const auto at = std::lower_bound(e.begin(), e.end(), first,
                                         [](const Entry& x, Index i) { return x.index < i; });
        return {e.data() + (at - e.begin()), e.data() + e.size()};
    }

    /// Records the state a committing step evaluated for the active contact `k` of particle
    /// index `i` (what is not committed is gone after the step). Within one wall, calls must
    /// come in ascending index; the stored history changes only at finish_step().
    void commit(const WallContactKey& k, Index i, const State& s) {
        if (k.wall >= next_.size())
            next_.resize(k.wall + 1);
        next_[k.wall].push_back({k, i, s});
    }
    /// Ends a committing step: the history becomes what it committed as active.
    void finish_step() {
        if (next_.size() < walls_.size())
            next_.resize(walls_.size());
        walls_.swap(next_);
        for (std::vector<Entry>& e : next_)
            e.clear(); // keeps the capacity for the next step
    }

    /// Re-indexes the entries by particle id after the store's layout changed (a no-op
    /// otherwise); the entries of removed particles are dropped.
    void follow(const ParticleStore& p) {
        if (p.layout_version() != layout_version_)
            reindex(p);
    }

    /// Replaces the history by `entries` (a checkpoint's), indexed for the store `p`.
    void restore(const std::vector<std::pair<WallContactKey, State>>& entries,
                 const ParticleStore& p) {
        for (std::vector<Entry>& e : walls_)
            e.clear();
        for (const auto& [key, state] : entries) {
            if (key.wall >= walls_.size())
                walls_.resize(key.wall + 1);
            walls_[key.wall].push_back({key, 0, state});
        }
        reindex(p);
    }

    [[nodiscard]] std::size_t size() const noexcept {
        std::size_t n = 0;
        for (const std::vector<Entry>& e : walls_)
            n += e.size();
        return n;
    }
    /// Calls f(key, state) for every stored contact.
    template <class F>
    void for_each(F&& f) const {
        for (const std::vector<Entry>& wall : walls_)
            for (const Entry& e : wall)
                f(e.key, e.state);
    }

private:
    void reindex(const ParticleStore& p) {
        for (std::vector<Entry>& wall : walls_) {
            std::erase_if(wall, [&](Entry& e) {
                e.index = p.index_of_unchecked(e.key.particle);
                return e.index == ParticleStore::invalid_index;
            });
            std::stable_sort(wall.begin(), wall.end(),
                             [](const Entry& a, const Entry& b) { return a.index < b.index; });
        }
        layout_version_ = p.layout_version();
    }

    std::vector<std::vector<Entry>> walls_; // per wall, by particle index
    std::vector<std::vector<Entry>> next_;  // what the current committing step keeps
    std::uint64_t layout_version_ = 0;
};

} // namespace asperity::dem
