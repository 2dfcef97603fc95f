// Peng-Robinson fugacity coefficients against an independent calculation: the molar volume is
// found by bisection on P(T, v) (no cubic formula), and ln phi by quadrature of the residual
// Helmholtz energy, ln phi = Z - 1 - ln Z + int_0^rho (Z(rho') - 1) / rho' drho', which holds
// for liquid and vapour roots alike. Which root is stable is decided independently from the
// residual Gibbs energy of each bracketed root.
#include "asperity/thermo/peng_robinson.hpp"

#include <doctest/doctest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <vector>

using namespace asperity::thermo;

namespace {

double ln_phi_by_quadrature(const PengRobinson& pr, double t, double v) {
    const double rt = gas_constant * t;
    const auto z_minus_one_over_rho = [&](double rho) {
        if (rho == 0.0) // limit: second virial coefficient b - a / (R T)
            return pr.covolume() - pr.attraction(t) / rt;
        return (pr.pressure_Pa(t, 1.0 / rho) / (rho * rt) - 1.0) / rho;
    };
    const double integral = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
        z_minus_one_over_rho, 0.0, 1.0 / v, 15, 1e-14);
    const double z = pr.pressure_Pa(t, v) * v / rt;
    return z - 1.0 - std::log(z) + integral;
}

// All molar volumes with P(T, v) = p, bracketed on a fine log grid and bisected.
std::vector<double> volumes_by_bisection(const PengRobinson& pr, double t, double p) {
    std::vector<double> found;
    const double b = pr.covolume();
    const double v_max = 1e3 * gas_constant * t / p;
    const auto g = [&](double v) { return pr.pressure_Pa(t, v) - p; };
    double lo = b * (1.0 + 1e-9);
    for (int i = 1; i <= 20000; ++i) {
        const double hi = b * (1.0 + 1e-9) * std::pow(v_max / b, i / 20000.0);
        if ((g(lo) > 0.0) != (g(hi) > 0.0)) {
            double a = lo, c = hi;
            for (int k = 0; k < 200; ++k) {
                const double m = 0.5 * (a + c);
                ((g(m) > 0.0) == (g(a) > 0.0) ? a : c) = m;
            }
            found.push_back(0.5 * (a + c));
        }
        lo = hi;
    }
    return found;
}

double independent_ln_phi(const PengRobinson& pr, double t, double p) {
    double best = 1e300;
    for (double v : volumes_by_bisection(pr, t, p))
        best = std::min(best, ln_phi_by_quadrature(pr, t, v));
    return best;
}

} // namespace

TEST_CASE("Peng-Robinson fugacity coefficient of pentane and pentadecane, 1e-6 relative") {
    struct Case {
        const char* species;
        double t, p;
        Phase phase;
    };
    // Vapour and liquid states of both species, and a supercritical one.
    const Case cases[] = {
        {"pentane", 300.0, 1.0e4, Phase::vapor},
        {"pentane", 300.0, 2.0e5, Phase::liquid},
        {"pentane", 420.0, 1.0e6, Phase::vapor},
        {"pentane", 500.0, 5.0e6, Phase::supercritical},
        {"pentadecane", 300.0, 1.0e4, Phase::liquid},
        {"pentadecane", 650.0, 1.0e5, Phase::vapor},
        {"pentadecane", 700.0, 2.0e6, Phase::liquid},
    };
    for (const auto& c : cases) {
        CAPTURE(c.species);
        CAPTURE(c.t);
        CAPTURE(c.p);
        const PengRobinson pr(c.species);
        const auto s = pr.state(c.t, c.p);
        const double reference = std::exp(independent_ln_phi(pr, c.t, c.p));
        CHECK(s.fugacity_coefficient == doctest::Approx(reference).epsilon(1e-6));
        CHECK(s.fugacity_Pa == doctest::Approx(reference * c.p).epsilon(1e-6));
        CHECK(s.phase == c.phase);
    }
}

TEST_CASE("Saturation pressure: equal fugacity of liquid and vapour, and the phase switches") {
    for (const char* name : {"ethane", "pentane", "pentadecane"}) {
        const PengRobinson pr(name);
        const double t = 0.7 * pr.species().critical_temperature_K;
        const double p_sat = pr.saturation_pressure_Pa(t);
        const auto vols = volumes_by_bisection(pr, t, p_sat);
        REQUIRE(vols.size() == 3);
        CHECK(ln_phi_by_quadrature(pr, t, vols.front()) ==
              doctest::Approx(ln_phi_by_quadrature(pr, t, vols.back())).epsilon(1e-8));
        CHECK(pr.state(t, 0.99 * p_sat).phase == Phase::vapor);
        CHECK(pr.state(t, 1.01 * p_sat).phase == Phase::liquid);
    }
    // Pitzer's definition of omega: log10(Psat / Pc) = -1 - omega at T = 0.7 Tc; PR is fitted to
    // reproduce it closely (within a few % of Psat for these alkanes).
    const PengRobinson pentane("pentane");
    const double tc = pentane.species().critical_temperature_K;
    const double reduced =
        pentane.saturation_pressure_Pa(0.7 * tc) / pentane.species().critical_pressure_Pa;
    CHECK(-std::log10(reduced) - 1.0 == doctest::Approx(0.251).epsilon(0.05));
}

TEST_CASE("Saturation pressure close to the critical point: equal fugacities, rising to Pc") {
    // Within a few kelvin of Tc the cubic's lone root can sit where it has no local extrema; the
    // saturation search must still find the three-root pressure of equal fugacity, not Pc.
    for (const char* name : {"ethane", "pentane", "pentadecane"}) {
        const PengRobinson pr(name);
        const double tc = pr.species().critical_temperature_K;
        const double pc = pr.species().critical_pressure_Pa;
        double previous = 0.0;
        for (double reduced : {0.99, 0.993, 0.995, 0.997, 0.998}) {
            const double t = reduced * tc;
            const double p_sat = pr.saturation_pressure_Pa(t);
            CAPTURE(name);
            CAPTURE(reduced);
            CHECK(p_sat > previous);
            CHECK(p_sat < pc);
            previous = p_sat;
            const auto vols = volumes_by_bisection(pr, t, p_sat);
            REQUIRE(vols.size() == 3);
            CHECK(ln_phi_by_quadrature(pr, t, vols.front()) ==
                  doctest::Approx(ln_phi_by_quadrature(pr, t, vols.back())).epsilon(1e-7));
        }
    }
}

TEST_CASE("Peng-Robinson bad input gives clear errors") {
    const PengRobinson pr("pentane");
    CHECK_THROWS_AS((void)pr.state(-300.0, 1e4), asperity::InvalidParameter);
    CHECK_THROWS_AS((void)pr.state(300.0, 0.0), asperity::InvalidParameter);
    CHECK_THROWS_AS((void)pr.saturation_pressure_Pa(500.0), asperity::InvalidParameter);
    CHECK_THROWS_WITH_AS(PengRobinson("kryptonite"), doctest::Contains("kryptonite"),
                         std::invalid_argument);
}

TEST_CASE("a pressure without a finite Peng-Robinson state is refused") {
    const asperity::thermo::PengRobinson eos("pentane");
    // At 300 K and 1e11 Pa the liquid root gives ln phi beyond the range of a double.
    CHECK_THROWS_AS((void)eos.state(300.0, 1e11), asperity::InvalidParameter);
    CHECK_THROWS_AS((void)eos.state(300.0, 1e12), asperity::InvalidParameter);
    CHECK(std::isfinite(eos.state(300.0, 1e8).fugacity_coefficient));
}
