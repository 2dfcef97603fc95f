#pragma once
// A pair's contact history seen from its other particle. The engine stores a pair in the row of
// its smaller index and keys saved history by the smaller id; when the two differ (after a
// re-sort, or in a checkpoint) the state is swapped. Each law with history says how its fields
// change (`State swapped() const`): vectors of i relative to j are negated, scalars kept.
#include <concepts>
#include <type_traits>

namespace asperity::dem {

template <class S>
concept SwappableState = std::is_empty_v<S> || requires(const S& s) {
    { s.swapped() } -> std::same_as<S>;
};

/// s with i and j exchanged; an empty state (no history) is its own swap.
template <class S>
[[nodiscard]] constexpr S swapped(const S& s) noexcept {
    static_assert(SwappableState<S>, "asperity: a contact law's state with fields must say how "
                                     "they change when i and j swap: `state swapped() const`");
    if constexpr (std::is_empty_v<S>)
        return s;
    else
        return s.swapped();
}

} // namespace asperity::dem
