// Force ratios (1.22)-(1.27) against Table 1.4 of the seed, recomputed here from the formulas
// written out by hand with Table 1.3's numbers, and the adhesion-paradox size (ch. 1 §IV.C)
// against a closed-form root derived here.
#include "asperity/dem/scenario/force_ratios.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <string>

namespace scenario = asperity::dem::scenario;

namespace {

constexpr double pi = 3.14159265358979323846;
// Table 1.3.
constexpr double rho = 2200.0, eta = 1.82e-5, gamma_s = 0.10, f_r = 0.001, g = 9.81, v = 0.01;
constexpr std::array<double, 6> sizes{1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
// Table 1.4's printed exponents, row by row (grav./vis. ... adh./grav.).
constexpr std::array<std::array<int, 6>, 6> table_1_4{{{5, 3, 1, -1, -3, -5},
                                                       {3, 2, 1, 0, -1, -2},
                                                       {2, 1, 0, -1, -2, -3},
                                                       {2, 2, 2, 2, 2, 2},
                                                       {-1, 0, 1, 2, 3, 4},
                                                       {-3, -1, 1, 3, 5, 7}}};

// The ratios simplified by hand: pi R rho g / (eta v), rho R v / eta, pi R g / v^2,
// f_r gamma / (eta v), f_r gamma / (rho R v^2), f_r gamma / (pi R^2 rho g).
std::array<double, 6> by_hand(double r) {
    return {pi * r * r * rho * g / (eta * v),
            rho * r * v / eta,
            pi * r * g / (v * v),
            f_r * gamma_s / (eta * v),
            f_r * gamma_s / (rho * r * v * v),
            f_r * gamma_s / (pi * r * r * rho * g)};
}

std::array<double, 6> library(double r) {
    const auto x = scenario::force_ratios({}, r);
    return {x.gravity_viscous,  x.inertial_viscous,  x.gravity_inertial,
            x.adhesive_viscous, x.adhesive_inertial, x.adhesive_gravity};
}

} // namespace

TEST_CASE("force ratios equal the hand-simplified (1.22)-(1.27) with Table 1.3's values") {
    for (const double r : sizes) {
        const auto expected = by_hand(r), got = library(r);
        for (std::size_t k = 0; k < 6; ++k)
            CHECK(got[k] == doctest::Approx(expected[k]).epsilon(1e-12));
    }
    // A few values worked out on paper at R = 1 mm: pi 1e-3 2200 9.81 / 1.82e-7 = 3.7253e5;
    // 2200 1e-3 0.01 / 1.82e-5 = 1208.79; 1e-4 / 1.82e-7 = 549.45.
    const auto x = library(1e-3);
    CHECK(x[0] == doctest::Approx(3.72534e5).epsilon(1e-5));
    CHECK(x[1] == doctest::Approx(1208.791).epsilon(1e-6));
    CHECK(x[3] == doctest::Approx(549.4505).epsilon(1e-6));
}

TEST_CASE("Table 1.4 is 10^floor(log10 ratio) with R = the tabulated size") {
    int differ_from_nearest = 0;
    for (std::size_t col = 0; col < sizes.size(); ++col) {
        const auto x = by_hand(sizes[col]);
        const auto lib = library(sizes[col]);
        for (std::size_t row = 0; row < 6; ++row) {
            INFO("row " << row << ", size " << sizes[col]);
            CHECK(static_cast<int>(std::floor(std::log10(x[row]))) == table_1_4[row][col]);
            CHECK(static_cast<int>(std::floor(std::log10(lib[row]))) == table_1_4[row][col]);
            differ_from_nearest +=
                static_cast<int>(std::lround(std::log10(x[row]))) != table_1_4[row][col];
        }
    }
    // Rounding to the nearest power would change half of the printed entries.
    CHECK(differ_from_nearest == 18);
    // R = d/2 does not reproduce the table: adh./vis. is size independent, but adh./grav. at
    // 1 mm becomes 5.9e-3 (printed 10^-3).
    CHECK(std::floor(std::log10(by_hand(0.5e-3)[5])) == -3.0);
}

TEST_CASE("the adhesion paradox: 1.6 mm from A R*/(6 z0^2), 1.15 mm from (1.31) as printed") {
    // Two equal spheres of diameter D touch at z0: R* = D/4. Force c A D / (4 z0^2) equals
    // the weight pi D^3 rho g / 6 when D^2 = 3 c A / (2 pi rho g z0^2).
    const double a = 6.5e-20, z0 = 3e-10;
    const auto root = [&](double c) {
        return std::sqrt(3.0 * c * a / (2.0 * pi * rho * g * z0 * z0));
    };
    const scenario::AdhesionParadoxInput silica{};
    const double d6 =
        scenario::adhesion_paradox_diameter(silica, scenario::HamakerForm::derivative_of_1_30);
    const double d12 =
        scenario::adhesion_paradox_diameter(silica, scenario::HamakerForm::printed_1_31);
    CHECK(d6 == doctest::Approx(root(1.0 / 6.0)).epsilon(1e-12));
    CHECK(d12 == doctest::Approx(root(1.0 / 12.0)).epsilon(1e-12));
    CHECK(d6 / d12 == doctest::Approx(std::sqrt(2.0)).epsilon(1e-12));
    // The force balance at the root, written out.
    const double force = a * (d6 / 4.0) / (6.0 * z0 * z0);
    const double weight = pi * d6 * d6 * d6 * rho * g / 6.0;
    CHECK(force == doctest::Approx(weight).epsilon(1e-12));
    // The seed's "1.6 mm" (two digits) is the 1/6 form: 1.632 mm; (1.31) gives 1.154 mm.
    CHECK(d6 == doctest::Approx(1.6324e-3).epsilon(1e-4));
    CHECK(d12 == doctest::Approx(1.1543e-3).epsilon(1e-4));
    CHECK(std::abs(d6 - 1.6e-3) < 0.05e-3);
    CHECK(std::abs(d12 - 1.6e-3) > 0.05e-3);
}

TEST_CASE("bad inputs are refused naming the parameter") {
    using asperity::InvalidParameter;
    scenario::ForceRatioMaterial m;
    m.fluid_viscosity = -1.0;
    CHECK_THROWS_WITH_AS((void)scenario::force_ratios(m, 1e-3),
                         doctest::Contains("'fluid_viscosity' = -1"), InvalidParameter);
    CHECK_THROWS_WITH_AS((void)scenario::force_ratios({}, 0.0), doctest::Contains("'size' = 0"),
                         InvalidParameter);
    scenario::AdhesionParadoxInput in;
    in.separation = std::nan("");
    CHECK_THROWS_WITH_AS(
        (void)scenario::adhesion_paradox_diameter(in, scenario::HamakerForm::printed_1_31),
        doctest::Contains("'separation'"), InvalidParameter);
}
