// fcc_slab: the lattice constants of touching spheres (a = 2 sqrt(2) r, 12 neighbours at 2r),
// the site layout, the egg-crate roughness at its peaks and valleys, and the validation.
#include "asperity/dem/scenario/fcc_slab.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace asperity;
using namespace asperity::dem::scenario;

TEST_CASE("touching spheres: a = 2 sqrt(2) r, layers a/2 apart, rho = 4/a^3") {
    const FccLattice gold{1.4};
    CHECK(gold.lattice_constant() == doctest::Approx(3.9598).epsilon(1e-4));
    CHECK(gold.site_spacing() == doctest::Approx(2.8));
    CHECK(gold.layer_spacing() == doctest::Approx(1.9799).epsilon(1e-4));
    // one atom per s^2 per layer spacing
    CHECK(gold.number_density() == doctest::Approx(1.0 / (2.8 * 2.8 * 1.979899)).epsilon(1e-6));
}

TEST_CASE("every interior atom touches 12 neighbours at 2r and none is closer") {
    const FccSlab slab = FccSlab::make(1.4, 7 * 2.8, 5);
    REQUIRE(slab.sites_per_row() == 7);
    const double h = slab.lattice().layer_spacing();
    const int ci = 3, cj = 3, cp = 2;
    int touching = 0;
    double closest = 1e9;
    for (int p = 0; p < slab.layers(); ++p)
        for (int i = 0; i < 7; ++i)
            for (int j = 0; j < 7; ++j) {
                if (p == cp && i == ci && j == cj)
                    continue;
                const double d =
                    std::hypot(slab.lateral(i, p) - slab.lateral(ci, cp),
                               slab.lateral(j, p) - slab.lateral(cj, cp), (p - cp) * h);
                closest = std::min(closest, d);
                touching += std::abs(d - 2.8) < 1e-9;
            }
    CHECK(touching == 12);
    CHECK(closest == doctest::Approx(2.8));
    CHECK(slab.atom_count() == 7u * 7u * 5u);
}

TEST_CASE("roughness: peaks keep the face, valleys are cut to the depth") {
    // period 20 sites: a peak at x = y = lambda/4 (site 5), a valley at x = 3 lambda/4 (site 15)
    const double depth = 10.0, period = 20 * 2.8;
    const FccSlab slab = FccSlab::make(1.4, 20 * 2.8, 12, {depth, period});
    CHECK(slab.present(5, 5, 0));
    CHECK_FALSE(slab.present(15, 5, 0));
    const double h = slab.lattice().layer_spacing();
    for (int p = 0; p < slab.layers(); p += 2) // even layers sit on the sites
        CHECK(slab.present(15, 5, p) == (p * h >= depth));
    CHECK(slab.atom_count() < 20u * 20u * 12u);
    CHECK(SinusoidalRoughness{depth, period}.removed_depth(period / 4, 3 * period / 4) ==
          doctest::Approx(depth));
    CHECK(slab.with_layers(3).layers() == 3);
}

TEST_CASE("bad geometry is refused naming the parameter") {
    CHECK_THROWS_WITH_AS((void)FccSlab::make(0.0, 10.0, 1), doctest::Contains("atom_radius"),
                         InvalidParameter);
    CHECK_THROWS_WITH_AS((void)FccSlab::make(1.4, 1.0, 1), doctest::Contains("side_angstrom"),
                         InvalidParameter);
    CHECK_THROWS_WITH_AS((void)FccSlab::make(1.4, 10.0, 0), doctest::Contains("layers"),
                         InvalidParameter);
    CHECK_THROWS_WITH_AS((void)FccSlab::make(1.4, 10.0, 1, {-1.0, 5.0}),
                         doctest::Contains("roughness_depth"), InvalidParameter);
    CHECK_THROWS_WITH_AS((void)FccSlab::make(1.4, 10.0, 1, {1.0, 0.0}),
                         doctest::Contains("roughness_period"), InvalidParameter);
}
