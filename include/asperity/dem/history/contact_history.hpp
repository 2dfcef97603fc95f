#pragma once
// Per-contact history (the composed model's `state`: tangential spring, peeling flag, loading
// branch, ...) for particle pairs, stored PARALLEL to the neighbour list (entry k of
// HalfPairList::partners owns states()[k]), so the force loop reads it with no lookup.
//
// Lifecycle:
//  - created: a slot is default-constructed (an empty spring) when the pair enters the list;
//    the model fills it the first time it reports the pair active;
//  - committed: the force loop evaluates the model with the old state and writes the new one
//    back into the same slot once per step (evaluate, then commit);
//  - kept: before every neighbour rebuild the Simulation detach()es the active entries, keyed
//    by the particle-id pair; after the rebuild (and any re-sort or removal in between)
//    attach() re-installs them into the new slots of the same id pairs;
//  - dropped: when the model reports the pair inactive (out of interaction range) the slot is
//    reset to the default state; a removed particle's contacts are not re-attached.
//
// Orientation: a slot's i is the row particle (HalfPairList: the smaller index). Keyed entries
// (detach, for_each_active, restore, checkpoints) have i = the smaller id, so they do not depend
// on the store's order; where the two differ the state is swapped (State::swapped(), e.g. the
// tangential displacement s (1.13), i's surface relative to j's, negated; scalar fields such as
// the peeling flag and the loading branch kept: each law documents its fields).
#include "asperity/dem/contact/swapped_state.hpp"
#include "asperity/dem/neighbour/half_pair_list.hpp"
#include "asperity/dem/particles/particle_store.hpp"

#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace asperity::dem {

template <class State>
class ContactHistory {
    static_assert(std::is_trivially_copyable_v<State>,
                  "asperity: contact history must be trivially copyable");
    static_assert(SwappableState<State>,
                  "asperity: contact history must say how it changes when i and j swap: "
                  "`State swapped() const`");

public:
    /// A pair's history keyed by the particle ids (i = the smaller id; state oriented so).
    struct KeyedEntry {
        ParticleStore::Id id_i;
        ParticleStore::Id id_j;
        State state;
    };

    /// States parallel to the list's partners; active(k) != 0 when the pair interacted at the
    /// last evaluation.
    [[nodiscard]] std::vector<State>& states() noexcept { return states_; }
    [[nodiscard]] const std::vector<State>& states() const noexcept { return states_; }
    [[nodiscard]] std::vector<std::uint8_t>& active() noexcept { return active_; }
    [[nodiscard]] const std::vector<std::uint8_t>& active() const noexcept { return active_; }

    [[nodiscard]] std::size_t active_count() const noexcept {
        return static_cast<std::size_t>(std::count(active_.begin(), active_.end(), 1));
    }

    /// Saves the active entries of `list` (indices valid in `p` now) keyed by particle ids.
    void detach(const HalfPairList& list, const ParticleStore& p) {
        kept_.clear();
        if (states_.size() != list.size())
            return; // never attached to this list
        for (std::size_t i = 0; i < list.rows(); ++i)
            for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k)
                if (active_[k])
                    kept_.push_back(keyed(p, i, list.partners[k], states_[k]));
    }

    /// Sizes the history for `list` (indices valid in `p` now) and re-installs the detached
    /// entries whose two particles still exist and are still listed. Returns how many were
    /// re-installed.
    std::size_t attach(const HalfPairList& list, const ParticleStore& p) {
        states_.assign(list.size(), State{});
        active_.assign(list.size(), 0);
        std::size_t restored = 0;
        for (const KeyedEntry& e : kept_) {
            const ParticleStore::Index i = p.index_of_unchecked(e.id_i);
            const ParticleStore::Index j = p.index_of_unchecked(e.id_j);
            if (i == ParticleStore::invalid_index || j == ParticleStore::invalid_index)
                continue;
            const ParticleStore::Index row = std::min(i, j), partner = std::max(i, j);
            if (row >= list.rows())
                continue;
            const auto begin = list.partners.begin() + list.offsets[row];
            const auto end = list.partners.begin() + list.offsets[row + 1];
            const auto at = std::lower_bound(begin, end, partner);
            if (at == end || *at != partner)
                continue;
            const auto k = static_cast<std::size_t>(at - list.partners.begin());
            states_[k] = row == i ? e.state : swapped(e.state);
            active_[k] = 1;
            ++restored;
        }
        kept_.clear();
        return restored;
    }

    /// Calls f(id_i, id_j, state) for every active pair (for checkpoints and output).
    template <class F>
    void for_each_active(const HalfPairList& list, const ParticleStore& p, F&& f) const {
        for (std::size_t i = 0; i < list.rows(); ++i)
            for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k)
                if (active_[k]) {
                    const KeyedEntry e = keyed(p, i, list.partners[k], states_[k]);
                    f(e.id_i, e.id_j, e.state);
                }
    }

    /// Entries to install at the next attach (checkpoint restart: the history of a restored
    /// run); appended to whatever detach() kept.
    void restore(const std::vector<KeyedEntry>& entries) {
        kept_.insert(kept_.end(), entries.begin(), entries.end());
    }

    [[nodiscard]] std::size_t bytes() const noexcept {
        return states_.capacity() * sizeof(State) + active_.capacity();
    }

private:
    // Slot (row, partner) as a keyed entry: i = the smaller id.
    static KeyedEntry keyed(const ParticleStore& p, std::size_t row, std::uint32_t partner,
                            const State& s) {
        const ParticleStore::Id a = p.id(static_cast<ParticleStore::Index>(row));
        const ParticleStore::Id b = p.id(partner);
        return a < b ? KeyedEntry{a, b, s} : KeyedEntry{b, a, swapped(s)};
    }
    std::vector<State> states_;
    std::vector<std::uint8_t> active_;
    std::vector<KeyedEntry> kept_;
};

} // namespace asperity::dem
