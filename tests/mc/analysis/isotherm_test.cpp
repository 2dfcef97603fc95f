// The isotherm driver on a stand-in whose loading is known: a dilute one-site Lennard-Jones gas
// (epsilon = 1 K, sigma = 1 Å, T = 2 K, truncated at 3 Å) in a 20 Å periodic box. At low
// fugacity f the mean number of molecules follows the Henry line N = K_H f with K_H = V / k_B T
// (no walls), corrected here to second order by the truncated potential's second virial
// coefficient B2, computed below by quadrature: with z = f / k_B T, <N> / V = z - 2 B2 z^2.
// Then the sweep's bookkeeping: branch order, thread independence, and a killed sweep resumed
// from its journal computes only the missing points and reproduces the unbroken sweep bit for bit.
#include "asperity/mc/analysis/isotherm.hpp"
#include "asperity/mc/io/single_species_state.hpp"
#include "asperity/mc/lj_bulk.hpp"
#include "asperity/mc/move/cbmc_deletion.hpp"
#include "asperity/mc/move/cbmc_insertion.hpp"
#include "asperity/mc/move/move_set.hpp"
#include "asperity/mc/move/translation.hpp"

#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <stdexcept>

using namespace asperity;
using namespace asperity::mc;

namespace {

constexpr double temperature_K = 2.0, cutoff_A = 3.0, box_A = 20.0;
constexpr double k_B = 1.380649e-23; // J/K

SingleSpecies<NoWalls> empty_gas() {
    auto gas = lj_bulk(1, 1.0 / (box_A * box_A * box_A), cutoff_A, false);
    gas.remove_all_molecules();
    return gas;
}

using GasMoves = MoveSet<CbmcInsertion, CbmcDeletion, Translation>;
const auto gas_moves = [](const SingleSpecies<NoWalls>&) {
    const auto cache = std::make_shared<IdealGasCache>();
    return GasMoves({0.4, 0.4, 0.2}, CbmcInsertion(1, cache), CbmcDeletion(1, cache),
                    Translation{});
};

// B2 = -2 pi int_0^rc (exp(-u/T) - 1) r^2 dr [Å^3] of the truncated LJ potential (Simpson).
double second_virial_A3() {
    const int n = 20000;
    const double h = cutoff_A / n;
    double sum = 0.0;
    for (int i = 1; i <= n; ++i) { // the integrand -> -r^2 at r -> 0: finite, start at h
        const double r = i * h, s6 = std::pow(1.0 / r, 6);
        const double f = (std::exp(-4.0 * (s6 * s6 - s6) / temperature_K) - 1.0) * r * r;
        sum += f * (i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
    }
    return -2.0 * M_PI * sum * h / 3.0;
}

analysis::IsothermPlan plan_of(std::vector<double> fugacities, std::uint64_t equilibrate,
                               std::uint64_t production) {
    analysis::IsothermPlan plan;
    plan.temperature_K = temperature_K;
    plan.pressures_Pa = fugacities;
    plan.fugacities_Pa = fugacities;
    plan.equilibrate_moves = equilibrate;
    plan.production_moves = production;
    plan.seed = 5;
    return plan;
}

bool same_results(const analysis::IsothermPoint& a, const analysis::IsothermPoint& b) {
    return a.branch == b.branch && a.index == b.index && a.pressure_Pa == b.pressure_Pa &&
           a.loading_per_unit_cell == b.loading_per_unit_cell &&
           a.loading_error == b.loading_error && a.drift_z == b.drift_z &&
           a.equilibrated == b.equilibrated && a.moves == b.moves;
}

} // namespace

TEST_CASE("A dilute gas sweep follows the Henry line N = K_H f") {
    const double volume_m3 = box_A * box_A * box_A * 1e-30;
    // Mean loadings ~ 4, 8, 16, 32 molecules.
    std::vector<double> f;
    for (double n : {4.0, 8.0, 16.0, 32.0})
        f.push_back(n * k_B * temperature_K / volume_m3);
    const auto points = analysis::run_isotherm(empty_gas(), gas_moves, plan_of(f, 5000, 300000));
    REQUIRE(points.size() == 4);
    const double b2 = second_virial_A3();
    // Full LJ at T* = 2: B2 = -0.627 (2 pi / 3) sigma^3 (tabulated reduced value); the truncation
    // removes -2 pi int_rc^inf (-u / T) r^2 dr ~ -8 pi / (3 T rc^3) = -0.155 Å^3.
    CHECK(
        b2 ==
        doctest::Approx(-0.627 * 2.0 * M_PI / 3.0 + 8.0 * M_PI / (3.0 * 2.0 * 27.0)).epsilon(0.02));
    double weighted = 0.0, weights = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto& p = points[i];
        CHECK(p.branch == analysis::Branch::adsorption);
        CHECK(p.index == i);
        const double z_per_A3 = f[i] / (k_B * temperature_K) * 1e-30;
        const double expected = (z_per_A3 - 2.0 * b2 * z_per_A3 * z_per_A3) * box_A * box_A * box_A;
        CAPTURE(expected);
        CAPTURE(p.loading_per_unit_cell);
        CAPTURE(p.loading_error);
        CHECK(p.equilibrated);
        CHECK(std::abs(p.loading_per_unit_cell - expected) < 4.0 * p.loading_error);
        CHECK(p.carbon_per_unit_cell == p.loading_per_unit_cell); // one site per molecule
        const double ratio = p.loading_per_unit_cell / expected;
        const double w = 1.0 / std::pow(p.loading_error / expected, 2);
        weighted += w * ratio;
        weights += w;
    }
    // All points together: <N> / N_Henry = 1 within 3 sigma, and sigma < 0.33 %, so a 1 % error
    // of the loading (or of K_H) fails.
    const double sigma = 1.0 / std::sqrt(weights);
    CAPTURE(weighted / weights);
    MESSAGE("Henry ratio ", weighted / weights, " +- ", sigma);
    CHECK(sigma < 0.0033);
    CHECK(std::abs(weighted / weights - 1.0) < 3.0 * sigma);
}

TEST_CASE("Branches: order, shared top state, threads do not change results") {
    const std::vector<double> f{20.0, 60.0, 180.0};
    auto plan = plan_of(f, 500, 2000);
    plan.branches = analysis::Branches::both;
    const auto continued = analysis::run_isotherm(empty_gas(), gas_moves, plan);
    REQUIRE(continued.size() == 5); // top pressure not repeated
    const std::size_t order[] = {0, 1, 2, 1, 0};
    for (std::size_t i = 0; i < 5; ++i) {
        CHECK(continued[i].index == order[i]);
        CHECK(continued[i].branch ==
              (i < 3 ? analysis::Branch::adsorption : analysis::Branch::desorption));
    }
    CHECK(analysis::saturation_loading(continued) == continued[2].loading_per_unit_cell);

    plan.desorption_start = analysis::DesorptionStart::fresh;
    const auto one = analysis::run_isotherm(empty_gas(), gas_moves, plan, {nullptr, 1});
    const auto two = analysis::run_isotherm(empty_gas(), gas_moves, plan, {nullptr, 2});
    REQUIRE(one.size() == 6);
    REQUIRE(two.size() == 6);
    for (std::size_t i = 0; i < 6; ++i)
        CHECK(same_results(one[i], two[i]));
    // The fresh desorption is its own chain: same adsorption points as the continued sweep.
    for (std::size_t i = 0; i < 3; ++i)
        CHECK(same_results(one[i], continued[i]));
}

TEST_CASE("A killed sweep resumes from its journal: only the rest is computed, bit-exact") {
    const std::vector<double> f{20.0, 60.0, 180.0};
    auto plan = plan_of(f, 1000, 3000);
    plan.branches = analysis::Branches::both;
    const auto unbroken = analysis::run_isotherm(empty_gas(), gas_moves, plan);
    REQUIRE(unbroken.size() == 5);

    const auto dir = std::filesystem::temp_directory_path() / "asperity_isotherm_test_journal";
    std::filesystem::remove_all(dir);
    const auto identity = analysis::isotherm_identity(empty_gas(), plan, {});
    const std::uint64_t per_point = plan.equilibrate_moves + plan.production_moves;
    {
        analysis::IsothermJournal journal(dir, identity);
        std::uint64_t done = 0;
        // "Kill" the sweep half-way through its third point.
        const auto killer = [&](std::uint64_t moves) {
            done += moves;
            if (done > 2 * per_point + per_point / 2)
                throw std::runtime_error("killed");
        };
        CHECK_THROWS_AS(
            (void)analysis::run_isotherm(empty_gas(), gas_moves, plan, {&journal, 1}, killer),
            std::runtime_error);
        CHECK(journal.points().size() == 2);
    }
    analysis::IsothermJournal journal(dir, identity); // reopened, as a new process would
    CHECK(journal.points().size() == 2);
    CHECK(analysis::pending_points(plan, &journal) == 3);
    std::uint64_t computed = 0;
    const auto resumed = analysis::run_isotherm(empty_gas(), gas_moves, plan, {&journal, 1},
                                                [&](std::uint64_t m) { computed += m; });
    CHECK(computed == 3 * per_point); // the two finished points were not recomputed
    REQUIRE(resumed.size() == 5);
    for (std::size_t i = 0; i < 5; ++i) {
        CAPTURE(i);
        CHECK(same_results(resumed[i], unbroken[i]));
    }
    CHECK(journal.points().size() == 5);

    // A point limit stops a sweep cleanly after that many points; the next call goes on.
    std::filesystem::remove_all(dir);
    {
        analysis::IsothermJournal limited(dir, identity);
        const auto first = analysis::run_isotherm(empty_gas(), gas_moves, plan, {&limited, 1, 3});
        CHECK(first.size() == 3);
        const auto rest = analysis::run_isotherm(empty_gas(), gas_moves, plan, {&limited, 1});
        REQUIRE(rest.size() == 5);
        for (std::size_t i = 0; i < 5; ++i)
            CHECK(same_results(rest[i], unbroken[i]));
    }

    // A journal of another sweep is refused, naming what differs.
    auto other = plan;
    other.seed = 6;
    try {
        analysis::IsothermJournal wrong(dir, analysis::isotherm_identity(empty_gas(), other, {}));
        FAIL("a journal of another sweep was accepted");
    } catch (const FileError& e) {
        CHECK(std::string(e.what()).find("isotherm.seed") != std::string::npos);
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("Bad plans are refused by name") {
    auto plan = plan_of({10.0, 5.0}, 0, 10);
    CHECK_THROWS_WITH_AS(plan.validate(), doctest::Contains("must increase"), InvalidParameter);
    plan = plan_of({10.0, -5.0}, 0, 10);
    CHECK_THROWS_AS(plan.validate(), InvalidParameter);
    plan = plan_of({10.0}, 0, 1);
    CHECK_THROWS_WITH_AS(plan.validate(), doctest::Contains("production_moves"), InvalidParameter);
    plan = plan_of({}, 0, 10);
    CHECK_THROWS_AS(plan.validate(), InvalidParameter);
}
