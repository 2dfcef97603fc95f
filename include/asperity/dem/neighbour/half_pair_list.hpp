#pragma once
// The list every neighbour structure produces: a half list (each interacting pair once) in
// compressed-row (CSR) layout. Row i holds the partners j of particle i in ascending index
// order; a pair is stored in the row of the particle with the SMALLER INDEX, so every partner
// lies ahead of its row in memory (the force loop's window of partners is half as wide as with
// the row of the smaller id, which is faster for large beds: benchmarks/RESULTS.md). A re-sort
// can swap a pair's orientation; its history is then swapped with it (ContactHistory).
// Contact history is stored parallel to `partners`.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace asperity::dem {

struct HalfPairList {
    /// Row i is partners[offsets[i], offsets[i + 1]); offsets.size() == rows + 1.
    std::vector<std::uint32_t> offsets{0};
    /// Partner indices (owned or, later, ghost particles), ascending within each row.
    std::vector<std::uint32_t> partners;

    [[nodiscard]] std::size_t rows() const noexcept { return offsets.size() - 1; }
    [[nodiscard]] std::size_t size() const noexcept { return partners.size(); }
    [[nodiscard]] std::span<const std::uint32_t> row(std::size_t i) const noexcept {
        return {partners.data() + offsets[i], partners.data() + offsets[i + 1]};
    }
    [[nodiscard]] std::size_t bytes() const noexcept {
        return (offsets.capacity() + partners.capacity()) * sizeof(std::uint32_t);
    }
};

} // namespace asperity::dem
