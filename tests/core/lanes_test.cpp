// Lane arithmetic (core/lanes.hpp): a lane rounds exactly as the scalar code it stands in for.
#include "asperity/core/lanes.hpp"

#include <doctest/doctest.h>

#include <random>

using namespace asperity;
using lanes::Real;

namespace {
struct Slot {
    std::array<double, 3> s{};
};

Real lanes_of(const std::array<double, lanes::width>& v) {
    return Real([&](auto l) { return v[l]; });
}
} // namespace

TEST_CASE("a lane's dot product and squared norm round like Eigen's") {
    // Eigen sums a 3-vector as x + (y + z); (x + y) + z differs in the last bit for about a
    // quarter of random vectors, so this fails if the order is changed.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int differs_from_left_to_right = 0;
    for (int t = 0; t < 2000; ++t) {
        std::array<Vec3, lanes::width> a, b;
        for (std::size_t l = 0; l < lanes::width; ++l) {
            a[l] = Vec3(u(rng), u(rng), u(rng));
            b[l] = Vec3(u(rng), u(rng), u(rng));
        }
        const auto pack = [](const std::array<Vec3, lanes::width>& v) {
            return lanes::Vec{Real([&](auto l) { return v[l].x(); }),
                              Real([&](auto l) { return v[l].y(); }),
                              Real([&](auto l) { return v[l].z(); })};
        };
        const lanes::Vec la = pack(a), lb = pack(b);
        const Real dot = la.dot(lb), norm = la.squaredNorm();
        const lanes::Vec cross = la.cross(lb);
        for (std::size_t l = 0; l < lanes::width; ++l) {
            REQUIRE(dot[l] == a[l].dot(b[l]));
            REQUIRE(norm[l] == a[l].squaredNorm());
            REQUIRE(lanes::at(cross, l) == a[l].cross(b[l]));
            differs_from_left_to_right +=
                (a[l].x() * b[l].x() + a[l].y() * b[l].y()) + a[l].z() * b[l].z() != dot[l];
        }
    }
    CHECK(differs_from_left_to_right > 0); // the order above matters
}

TEST_CASE("select, any and the state helpers act lane by lane") {
    std::array<double, lanes::width> x{};
    for (std::size_t l = 0; l < lanes::width; ++l)
        x[l] = double(l) - 0.5 * double(lanes::width - 1); // both signs, no zero
    const Real v = lanes_of(x);
    const lanes::Mask positive = v > 0.0;
    const Real r = lanes::select(positive, lanes::sqrt(v), Real(-1.0));
    for (std::size_t l = 0; l < lanes::width; ++l)
        CHECK(r[l] == (x[l] > 0.0 ? std::sqrt(x[l]) : -1.0));
    CHECK(lanes::any(positive));
    CHECK_FALSE(lanes::any(v > 100.0));
    CHECK(lanes::select(true, 2.0, 3.0) == 2.0);

    std::array<Slot, lanes::width> slots;
    lanes::StateRefs<Slot> refs;
    for (std::size_t l = 0; l < lanes::width; ++l) {
        slots[l].s = {x[l], 2.0 * x[l], 3.0 * x[l]};
        refs[l] = &slots[l];
    }
    const lanes::Vec loaded = lanes::load(refs, &Slot::s);
    for (std::size_t l = 0; l < lanes::width; ++l)
        CHECK(lanes::at(loaded, l) == Vec3(x[l], 2.0 * x[l], 3.0 * x[l]));
    lanes::store(refs, &Slot::s, loaded * Real(2.0));
    CHECK(slots[1].s[2] == 6.0 * x[1]);
    lanes::reset_where(positive, refs);
    for (std::size_t l = 0; l < lanes::width; ++l)
        CHECK((slots[l].s[0] == 0.0) == (x[l] > 0.0));
}
