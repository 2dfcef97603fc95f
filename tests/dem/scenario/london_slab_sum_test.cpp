// london_slab_sum: the fast sums against an O(N^2) sum over atoms generated here from the
// geometry's definition (not from FccSlab), the cut-off bound against the error it bounds, the
// Poisson-summed infinite layer against a direct lattice sum, and the infinite slabs' continuum
// limit against the midpoint-rule expansion A/(6 pi D^3) (1 - (a/2)^2/D^2 + O(D^-4)).
#include "asperity/dem/scenario/london_slab_sum.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace asperity;
using namespace asperity::dem::scenario;

namespace {

struct Atom {
    double x, y, z;
};

// FCC (001) slab of touching spheres written from the definition: conventional cubic cell of
// side a = 2 sqrt(2) r with basis (0,0,0), (a/2,a/2,0), (a/2,0,a/2), (0,a/2,a/2), rotated by
// 45 degrees about z so the nearest-neighbour rows lie along x and y. Sites are kept inside an
// n x n patch of each layer (measured from the layer's first site), depth below the face
// t = p a/2, and deleted where t < (d/2)(1 - sin(2 pi x/l) sin(2 pi y/l)).
std::vector<Atom> reference_slab(double r, int n, int layers, double depth, double period,
                                 double face_z, double direction) {
    const double a = 2.0 * std::sqrt(2.0) * r;
    const double s = a / std::sqrt(2.0);
    std::vector<Atom> atoms;
    const double k = 2.0 * std::numbers::pi / period;
    const int span = 2 * n + 4;
    for (int p = 0; p < layers; ++p) {
        const double t = p * a / 2.0;
        for (int ci = -span; ci <= span; ++ci)
            for (int cj = -span; cj <= span; ++cj)
                for (int b = 0; b < 2; ++b) {
                    // in-plane basis of this layer in cubic coordinates
                    const double cx = ci * a + (p % 2 == 0 ? b * a / 2 : (b == 0 ? a / 2 : 0.0));
                    const double cy = cj * a + (p % 2 == 0 ? b * a / 2 : (b == 0 ? 0.0 : a / 2));
                    // rotate by 45 degrees: nearest neighbours along (1,1)/sqrt2 -> x
                    const double x = (cx + cy) / std::sqrt(2.0);
                    const double y = (cy - cx) / std::sqrt(2.0);
                    const double x0 = (p % 2) * s / 2.0;
                    const double fi = (x - x0) / s, fj = (y - x0) / s;
                    if (fi < -1e-9 || fj < -1e-9 || fi > n - 1 + 1e-9 || fj > n - 1 + 1e-9)
                        continue;
                    if (t < 0.5 * depth * (1.0 - std::sin(k * x) * std::sin(k * y)))
                        continue;
                    atoms.push_back({x, y, face_z + direction * t});
                }
    }
    return atoms;
}

// Brute force z-attraction [N] of `upper` on `lower`, pairs closer than `cutoff` [Å].
double brute_force(const std::vector<Atom>& lower, const std::vector<Atom>& upper, double c,
                   double cutoff = 1e300) {
    double sum = 0.0;
    for (const auto& l : lower)
        for (const auto& u : upper) {
            const double dx = u.x - l.x, dy = u.y - l.y, dz = u.z - l.z;
            const double r2 = dx * dx + dy * dy + dz * dz;
            if (r2 < cutoff * cutoff)
                sum += 6.0 * c * dz / std::pow(r2, 4);
        }
    return sum * 1e10;
}

constexpr double radius = 1.4;
constexpr double london_c = 1.0e-18; // J Å^6; any positive value

} // namespace

TEST_CASE("the reference slab is FCC of touching spheres: 12 neighbours at 2r, rho = 4/a^3") {
    const auto atoms = reference_slab(radius, 8, 6, 0.0, 1.0, 0.0, -1.0);
    CHECK(atoms.size() == 8u * 8u * 6u);
    const Atom centre = [&] {
        for (const auto& a : atoms)
            if (std::abs(a.x - 4 * 2.8) < 1e-9 && std::abs(a.y - 4 * 2.8) < 1e-9 &&
                std::abs(a.z + 2 * 1.4 * std::sqrt(2.0)) < 1e-9)
                return a;
        return Atom{0, 0, 1e9};
    }();
    int touching = 0;
    double closest = 1e9;
    for (const auto& a : atoms) {
        const double d = std::hypot(a.x - centre.x, a.y - centre.y, a.z - centre.z);
        if (d < 1e-9)
            continue;
        closest = std::min(closest, d);
        touching += std::abs(d - 2.0 * radius) < 1e-9;
    }
    CHECK(touching == 12);
    CHECK(closest == doctest::Approx(2.0 * radius).epsilon(1e-12));
    const double a = 2.0 * std::sqrt(2.0) * radius;
    CHECK(FccLattice{radius}.number_density() == doctest::Approx(4.0 / (a * a * a)));
}

TEST_CASE("London coefficient: A = pi^2 C rho^2") {
    const double rho = 0.0644;
    const double c = london_coefficient(4e-19, rho);
    CHECK(std::numbers::pi * std::numbers::pi * c * rho * rho == doctest::Approx(4e-19));
    CHECK_THROWS_AS((void)london_coefficient(0.0, rho), InvalidParameter);
}

TEST_CASE("exact smooth layer sums equal the brute-force sum of every pair") {
    const int n = 9;
    const double gap = 4.0;
    for (const int layers : {1, 2, 5}) {
        const FccSlab slab = FccSlab::make(radius, n * 2.0 * radius, layers);
        REQUIRE(slab.sites_per_row() == n);
        const auto pair_forces = smooth_layer_pair_forces(slab, gap, london_c);
        const auto lower = reference_slab(radius, n, layers, 0.0, 1.0, 0.0, -1.0);
        const auto upper = reference_slab(radius, n, layers, 0.0, 1.0, gap, +1.0);
        const double brute = brute_force(lower, upper, london_c);
        CHECK(smooth_force_of_layers(pair_forces, layers) == doctest::Approx(brute).epsilon(1e-12));
        // the face layers alone
        const auto lower0 = reference_slab(radius, n, 1, 0.0, 1.0, 0.0, -1.0);
        const auto upper0 = reference_slab(radius, n, 1, 0.0, 1.0, gap, +1.0);
        CHECK(pair_forces.front() ==
              doctest::Approx(brute_force(lower0, upper0, london_c)).epsilon(1e-12));
    }
}

TEST_CASE("cut-off sum: brute force of the pairs inside r_c, and the bound bounds the rest") {
    const int n = 12, layers = 8;
    const double gap = 4.0;
    struct Case {
        double depth, period, cutoff;
    };
    for (const Case c : {Case{0.0, 1.0, 9.0}, Case{0.0, 1.0, 14.0}, Case{5.6, 14.0, 9.0},
                         Case{5.6, 14.0, 14.0}, Case{11.0, 11.2, 12.0}}) {
        CAPTURE(c.depth);
        CAPTURE(c.cutoff);
        const FccSlab slab = FccSlab::make(radius, n * 2.0 * radius, layers, {c.depth, c.period});
        const auto lower = reference_slab(radius, n, layers, c.depth, c.period, 0.0, -1.0);
        const auto upper = reference_slab(radius, n, layers, c.depth, c.period, gap, +1.0);
        REQUIRE(lower.size() == slab.atom_count());
        const double exact = brute_force(lower, upper, london_c);
        const SlabForce fast = cutoff_slab_force(slab, slab, gap, london_c, c.cutoff, 2);
        CHECK(fast.force ==
              doctest::Approx(brute_force(lower, upper, london_c, c.cutoff)).epsilon(1e-12));
        const double missing = exact - fast.force;
        CHECK(missing > 0.0);
        CHECK(missing <= fast.truncation_bound);
        // thread count does not change the result
        CHECK(cutoff_slab_force(slab, slab, gap, london_c, c.cutoff, 1).force == fast.force);
    }
    // a rough lower slab under a thicker smooth upper one
    const FccSlab rough = FccSlab::make(radius, n * 2.0 * radius, 6, {8.0, 16.8});
    const FccSlab smooth = FccSlab::make(radius, n * 2.0 * radius, 9);
    const auto lower = reference_slab(radius, n, 6, 8.0, 16.8, 0.0, -1.0);
    const auto upper = reference_slab(radius, n, 9, 0.0, 1.0, gap, +1.0);
    const SlabForce mixed = cutoff_slab_force(rough, smooth, gap, london_c, 10.0, 2);
    CHECK(mixed.force == doctest::Approx(brute_force(lower, upper, london_c, 10.0)).epsilon(1e-12));
    const double missing = brute_force(lower, upper, london_c) - mixed.force;
    CHECK(missing > 0.0);
    CHECK(missing <= mixed.truncation_bound);
    CHECK_THROWS_AS(
        (void)cutoff_slab_force(rough, FccSlab::make(radius, 10.0, 4), gap, london_c, 10.0),
        InvalidParameter);

    const FccSlab slab = FccSlab::make(radius, 10.0, 2);
    CHECK_THROWS_AS((void)cutoff_slab_force(slab, slab, 4.0, london_c, 0.0), InvalidParameter);
    CHECK_THROWS_AS((void)cutoff_slab_force(slab, slab, 0.0, london_c, 10.0), InvalidParameter);
    CHECK_THROWS_AS((void)cutoff_slab_force(slab, slab, 4.0, london_c, 10.0, 0), InvalidParameter);
    CHECK_THROWS_AS(
        (void)smooth_layer_pair_forces(FccSlab::make(radius, 10.0, 2, {1.0, 5.0}), 4.0, london_c),
        InvalidParameter);
}

TEST_CASE("on wide slabs the cut-off bound is within a small factor of the error it bounds") {
    // 60 x 60 sites (168 Å), exact reference from the layer sums (tested above). The bound
    // assumes laterally unbounded slabs, so it is tight only where the slabs are wide.
    const FccSlab slab = FccSlab::make(radius, 60 * 2.0 * radius, 10);
    const double gap = 4.0;
    const double exact = smooth_force_of_layers(smooth_layer_pair_forces(slab, gap, london_c), 10);
    for (const double cutoff : {10.0, 14.0}) {
        const SlabForce fast = cutoff_slab_force(slab, slab, gap, london_c, cutoff, 2);
        const double missing = exact - fast.force;
        CAPTURE(cutoff);
        CHECK(missing > 0.0);
        CHECK(missing <= fast.truncation_bound);
        CHECK(fast.truncation_bound < 1.2 * missing);
    }
}

TEST_CASE("infinite layer: the reciprocal-lattice sum equals a direct lattice sum") {
    const FccLattice lattice{radius};
    const double s = lattice.site_spacing();
    for (const double z : {1.5, 4.0, 9.0})
        for (const bool shifted : {false, true}) {
            // direct sum over |rho| < 400 Å; the tail beyond is < 2 pi sigma C z / R^6 ~ 1e-14
            // of the total
            const int m = static_cast<int>(400.0 / s);
            const double shift = shifted ? 0.5 : 0.0;
            double direct = 0.0;
            for (int i = -m; i <= m; ++i)
                for (int j = -m; j <= m; ++j) {
                    const double x = (i + shift) * s, y = (j + shift) * s;
                    direct += 6.0 * london_c * z / std::pow(x * x + y * y + z * z, 4);
                }
            CAPTURE(z);
            CAPTURE(shifted);
            CHECK(infinite_layer_force(lattice, london_c, z, shifted) ==
                  doctest::Approx(direct).epsilon(1e-10));
        }
}

TEST_CASE("continuum limit: infinite slabs -> A/(6 pi D^3)(1 - (a/2)^2/D^2), D = gap - a/2") {
    // The layer sum is the midpoint rule of int int 2 pi C rho^2 / (D + u + v)^5 du dv over
    // cells of side h = a/2; its error -(h^2/12) int int f'' = -(h^2/12) f(D) is the relative
    // deficit (h/D)^2, the next term O((h/D)^4). The lateral lattice terms are ~exp(-2 pi z/s).
    const FccLattice lattice{radius};
    const double h = lattice.layer_spacing();
    const double hamaker = 4e-19;
    const double c = london_coefficient(hamaker, lattice.number_density());
    const int layers = 300;
    for (const double gap : {20.0, 40.0}) {
        const double d = gap - h;
        const double continuum = continuum_slab_pressure(hamaker, d, layers * h);
        const double ratio = infinite_slab_pressure(lattice, c, gap, layers) / continuum;
        CAPTURE(gap);
        CHECK(std::abs(ratio - (1.0 - h * h / (d * d))) < 3.0 * std::pow(h / d, 4));
    }
    // half-spaces: A / (6 pi D^3); 1 J/Å^3 = 1e30 Pa
    CHECK(continuum_slab_pressure(hamaker, 2.0, INFINITY) ==
          doctest::Approx(hamaker / (6.0 * std::numbers::pi * 8.0) * 1e30));
    CHECK_THROWS_AS((void)continuum_slab_pressure(hamaker, 2.0, 0.0), InvalidParameter);
}

TEST_CASE("layer pair counts") {
    CHECK(layer_pair_count(0, 3) == 1);
    CHECK(layer_pair_count(2, 3) == 3);
    CHECK(layer_pair_count(4, 3) == 1);
    CHECK(layer_pair_count(5, 3) == 0);
}
