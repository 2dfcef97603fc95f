#pragma once
// One finished point of an adsorption isotherm (chapter 6 §IV.B, Figs 6.7-6.11): the reservoir
// state, the branch it belongs to, the loading per slit unit cell (34.104 x 39.380 Å of wall,
// Fig 6.1) in molecules and in carbon atoms (united-atom sites, Fig 6.11) with its block error,
// and the verdict of the equilibration test (analysis/equilibration_test.hpp). Also its exact
// form as numbers, the record of the isotherm journal (analysis/isotherm_journal.hpp).
#include "asperity/core/error.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace asperity::mc::analysis {

/// Adsorption: pressures increasing; desorption: decreasing from a filled state (Fig 6.10).
enum class Branch { adsorption, desorption };

[[nodiscard]] constexpr std::string_view branch_name(Branch b) noexcept {
    return b == Branch::adsorption ? "adsorption" : "desorption";
}

struct IsothermPoint {
    Branch branch = Branch::adsorption;
    std::size_t index = 0;              ///< position in the isotherm's (increasing) pressure list
    double pressure_Pa = 0.0;           ///< reservoir pressure [Pa]
    double fugacity_Pa = 0.0;           ///< reservoir fugacity [Pa] (the sampled state)
    double loading_per_unit_cell = 0.0; ///< mean molecules per slit unit cell
    double loading_error = 0.0;         ///< its standard error (statistical inefficiency included)
    double carbon_per_unit_cell = 0.0;  ///< mean carbon atoms (united-atom sites) per unit cell
    double drift_z = 0.0;               ///< the equilibration test's z (equilibration_test.hpp)
    bool equilibrated = false;          ///< z <= z_max
    double moves_per_second = 0.0;      ///< production moves per second of wall time
    std::uint64_t moves = 0;            ///< production moves averaged

    static constexpr std::size_t field_count = 11;

    /// The point as numbers, exactly (moves < 2^53).
    [[nodiscard]] std::array<double, field_count> numbers() const {
        return {branch == Branch::adsorption ? 0.0 : 1.0,
                static_cast<double>(index),
                pressure_Pa,
                fugacity_Pa,
                loading_per_unit_cell,
                loading_error,
                carbon_per_unit_cell,
                drift_z,
                equilibrated ? 1.0 : 0.0,
                moves_per_second,
                static_cast<double>(moves)};
    }
    /// The inverse of numbers(); throws InvalidParameter naming the first impossible field.
    [[nodiscard]] static IsothermPoint from_numbers(std::span<const double> v) {
        if (v.size() != field_count)
            throw InvalidParameter("isotherm point fields", static_cast<double>(v.size()),
                                   "exactly 11");
        const auto flag = [&](std::size_t i, const char* name) {
            if (v[i] != 0.0 && v[i] != 1.0)
                throw InvalidParameter(name, v[i], "0 or 1");
            return v[i] == 1.0;
        };
        const auto whole = [&](std::size_t i, const char* name) {
            if (!(v[i] >= 0.0 && v[i] < 9.0e15 && v[i] == std::floor(v[i])))
                throw InvalidParameter(name, v[i], "a whole number >= 0");
            return v[i];
        };
        for (std::size_t i : {2, 3})
            if (!(std::isfinite(v[i]) && v[i] > 0.0))
                throw InvalidParameter(i == 2 ? "pressure_Pa" : "fugacity_Pa", v[i], "(0, inf)");
        for (std::size_t i : {4, 5, 6, 9})
            if (!(std::isfinite(v[i]) && v[i] >= 0.0))
                throw InvalidParameter("loading, error or speed of a point", v[i], "[0, inf)");
        IsothermPoint p;
        p.branch = flag(0, "branch") ? Branch::desorption : Branch::adsorption;
        p.index = static_cast<std::size_t>(whole(1, "index"));
        p.pressure_Pa = v[2];
        p.fugacity_Pa = v[3];
        p.loading_per_unit_cell = v[4];
        p.loading_error = v[5];
        p.carbon_per_unit_cell = v[6];
        p.drift_z = v[7];
        p.equilibrated = flag(8, "equilibrated");
        p.moves_per_second = v[9];
        p.moves = static_cast<std::uint64_t>(whole(10, "moves"));
        return p;
    }
};

/// The saturation loading of an isotherm: the loading of its highest-pressure point (the
/// adsorption branch's last point, which is the desorption branch's start). 0 when empty.
[[nodiscard]] inline double saturation_loading(std::span<const IsothermPoint> points) {
    const IsothermPoint* top = nullptr;
    for (const IsothermPoint& p : points)
        if (!top || p.pressure_Pa > top->pressure_Pa ||
            (p.pressure_Pa == top->pressure_Pa && p.branch == Branch::adsorption))
            top = &p;
    return top ? top->loading_per_unit_cell : 0.0;
}

/// 100 x loading / saturation_loading (0 when the saturation loading is 0).
[[nodiscard]] inline double percent_of_saturation(const IsothermPoint& point,
                                                  std::span<const IsothermPoint> isotherm) {
    const double saturation = saturation_loading(isotherm);
    return saturation > 0.0 ? 100.0 * point.loading_per_unit_cell / saturation : 0.0;
}

} // namespace asperity::mc::analysis
