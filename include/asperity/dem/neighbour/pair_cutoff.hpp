#pragma once
// What a neighbour structure needs to know about the contact model: the distance below which a
// pair can interact, R_i + R_j + range(type_i, type_j), where range is the model's
// interaction_range (0 for Hertz, the JKR breaking gap, the Hamaker or capillary reach, ...).
//
// The Simulation fills range(a, b) with Contact::interaction_range(params(a, b), R_max), the
// range at the largest effective radius present. This bounds the range of every pair as long as
// a law's range does not decrease with R* (true for JKR's alpha_f ~ R*^(1/3), Hamaker cut-offs,
// capillary rupture distances); the contact model itself decides which listed pairs interact.
#include "asperity/core/type_pair_table.hpp"

#include <algorithm>
#include <cstdint>

namespace asperity::dem {

class PairCutoff {
public:
    /// range: per type pair [m], >= 0; max_radius: largest particle radius present [m].
    PairCutoff(TypePairTable<double> range, double max_radius)
        : range_(std::move(range)), max_radius_(max_radius) {
        for (std::size_t a = 0; a < range_.type_count(); ++a)
            for (std::size_t b = 0; b < range_.type_count(); ++b)
                max_range_ = std::max(max_range_, range_(a, b));
    }
    /// A model without surface forces (range 0) for `types` particle types.
    static PairCutoff contact_only(std::size_t types, double max_radius) {
        TypePairTable<double> t(types);
        for (std::size_t a = 0; a < types; ++a)
            for (std::size_t b = a; b < types; ++b)
                t.set(a, b, 0.0);
        return {std::move(t), max_radius};
    }

    /// Largest surface gap [m] at which a pair of these types interacts.
    [[nodiscard]] double range(std::uint32_t a, std::uint32_t b) const noexcept {
        return range_(a, b);
    }
    /// Centre distance [m] below which the pair interacts.
    [[nodiscard]] double distance(double r_i, double r_j, std::uint32_t a,
                                  std::uint32_t b) const noexcept {
        return r_i + r_j + range_(a, b);
    }
    /// Row a of the range table (entry b is range(a, b)), for hot loops.
    [[nodiscard]] const double* range_row(std::uint32_t a) const noexcept { return &range_(a, 0); }
    [[nodiscard]] double max_range() const noexcept { return max_range_; }
    [[nodiscard]] double max_radius() const noexcept { return max_radius_; }
    [[nodiscard]] std::size_t type_count() const noexcept { return range_.type_count(); }

private:
    TypePairTable<double> range_;
    double max_radius_ = 0.0;
    double max_range_ = 0.0;
};

} // namespace asperity::dem
