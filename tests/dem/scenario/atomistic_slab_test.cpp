// atomistic_slab: the seed's claims about gold slabs (Figure 1.6: > 40 % of the force from the
// face layers, 99 % within 10 layers; Figure 1.8: about 1 % of the smooth force left at a
// roughness depth of 20 atomic diameters), checked against an independent estimate where one
// exists: laterally infinite layers pull with 2 pi sigma^2 C / z^5 each (the lattice
// corrugation and the 400 Å slabs' edges change the fractions by about 1 %).
#include "asperity/dem/scenario/atomistic_slab.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace asperity;
using namespace asperity::dem::scenario;

namespace {

// Fraction of the force of `layers` layers each, out of `total` layers each, for continuum-like
// layers: sum over (p, q) of 1/(gap + (p + q) h)^5.
double layer_sum(int layers, double gap, double h) {
    double sum = 0.0;
    for (int p = 0; p < layers; ++p)
        for (int q = 0; q < layers; ++q)
            sum += 1.0 / std::pow(gap + (p + q) * h, 5);
    return sum;
}

} // namespace

TEST_CASE("Figure 1.6: > 40 % from the face layers, 99 % within 10 layers (400 Å, 4 Å gap)") {
    const auto setup = AtomisticSlabSetup::make({});
    const int layers = 40;
    const LayerStudy study = layer_study(setup, layers);
    REQUIRE(study.force.size() == 40u);
    CHECK(study.first_pair_fraction > 0.4);
    CHECK(study.ten_layer_fraction > 0.99);
    for (std::size_t n = 1; n < study.force.size(); ++n)
        CHECK(study.force[n] > study.force[n - 1]);
    const double h = setup.lattice().layer_spacing();
    const double total = layer_sum(layers, 4.0, h);
    CHECK(study.first_pair_fraction ==
          doctest::Approx(1.0 / std::pow(4.0, 5) / total).epsilon(0.02));
    CHECK(study.ten_layer_fraction == doctest::Approx(layer_sum(10, 4.0, h) / total).epsilon(1e-3));
    // the absolute force: 400 Å square slabs carry sigma^2 A^2 ... independent of the library,
    // the infinite-layer estimate 2 pi sigma^2 C area sum 1/z^5 within the same 2 %
    const double a = 2.0 * std::sqrt(2.0) * 1.4, rho = 4.0 / (a * a * a);
    const double c = 4e-19 / (std::numbers::pi * std::numbers::pi * rho * rho);
    const double side = 143 * 2.8, sigma = 1.0 / (2.8 * 2.8);
    CHECK(study.force.back() ==
          doctest::Approx(2.0 * std::numbers::pi * sigma * sigma * c * side * side * total * 1e10)
              .epsilon(0.02));
}

TEST_CASE("continuum comparison at the 4 Å gap: D = gap - a/2, and the D that matches") {
    const auto setup = AtomisticSlabSetup::make({});
    const ContinuumComparison c = continuum_comparison(setup, 40);
    CHECK(c.continuum_gap == doctest::Approx(4.0 - std::sqrt(2.0) * 1.4));
    // the finite slabs lose a little at their edges
    CHECK(c.finite_pressure < c.infinite_pressure);
    CHECK(c.finite_pressure > 0.98 * c.infinite_pressure);
    // at (a/2)/D ~ 1 the continuum overestimates: the matching gap lies between D and the gap
    CHECK(c.continuum_pressure > c.infinite_pressure);
    CHECK(c.matching_gap > c.continuum_gap);
    CHECK(c.matching_gap < setup.gap_angstrom);
    const double t = 40 * setup.lattice().layer_spacing(), d = c.matching_gap;
    const double at_match =
        4e-19 / (6 * std::numbers::pi) *
        (1 / (d * d * d) - 2 / std::pow(d + t, 3) + 1 / std::pow(d + 2 * t, 3)) * 1e30;
    CHECK(at_match == doctest::Approx(c.infinite_pressure).epsilon(1e-9));
}

TEST_CASE("roughness lowers the force steeply; the effective Hamaker constant follows") {
    auto input = AtomisticSlabSetup{};
    input.side_angstrom = 120.0;
    input.cutoff_angstrom = 12.0;
    std::vector<RoughnessPoint> deepest;
    for (const RoughFaces faces : {RoughFaces::one, RoughFaces::both}) {
        input.rough_faces = faces;
        const auto setup = AtomisticSlabSetup::make(input);
        const std::vector<double> depths{2.8, 14.0, 28.0};
        int calls = 0;
        const auto points = roughness_study(setup, depths, 20, 2, [&](double) { ++calls; });
        REQUIRE(points.size() == 4u);
        CHECK(calls == 4);
        CHECK(points.front().ratio_to_smooth == 1.0);
        for (std::size_t k = 1; k < points.size(); ++k) {
            CHECK(points[k].ratio_to_smooth < points[k - 1].ratio_to_smooth);
            CHECK(points[k].ratio_low ==
                  doctest::Approx(points[k].sum.force / points[0].sum.force));
            CHECK(points[k].ratio_low <= points[k].ratio_to_smooth);
            CHECK(points[k].ratio_high >= points[k].ratio_to_smooth);
            CHECK(points[k].effective_hamaker ==
                  doctest::Approx(4e-19 * points[k].ratio_to_smooth));
        }
        deepest.push_back(points.back());
    }
    // a rough face on a smooth one keeps more than two rough faces peak on peak
    CHECK(deepest[0].ratio_low > deepest[1].ratio_high);
}

TEST_CASE("bad input is refused naming the parameter") {
    auto bad = [](auto change) {
        AtomisticSlabSetup s;
        change(s);
        return s;
    };
    CHECK_THROWS_WITH_AS((void)AtomisticSlabSetup::make(bad([](auto& s) { s.gap_angstrom = 0.0; })),
                         doctest::Contains("gap_angstrom"), InvalidParameter);
    CHECK_THROWS_WITH_AS(
        (void)AtomisticSlabSetup::make(bad([](auto& s) { s.side_angstrom = -1.0; })),
        doctest::Contains("side_angstrom"), InvalidParameter);
    CHECK_THROWS_WITH_AS(
        (void)AtomisticSlabSetup::make(bad([](auto& s) { s.hamaker_constant = 0.0; })),
        doctest::Contains("hamaker_constant"), InvalidParameter);
    CHECK_THROWS_WITH_AS(
        (void)AtomisticSlabSetup::make(bad([](auto& s) { s.cutoff_angstrom = 0.0; })),
        doctest::Contains("cutoff_angstrom"), InvalidParameter);
    CHECK_THROWS_WITH_AS(
        (void)AtomisticSlabSetup::make(bad([](auto& s) { s.roughness_period_diameters = 0; })),
        doctest::Contains("roughness_period"), InvalidParameter);
    const auto setup = AtomisticSlabSetup::make({});
    CHECK_THROWS_WITH_AS((void)layer_study(setup, 5), doctest::Contains("max_layers"),
                         InvalidParameter);
    CHECK_THROWS_WITH_AS((void)roughness_study(setup, {-1.0}, 5, 1, [](double) {}),
                         doctest::Contains("depth_angstrom"), InvalidParameter);
}
