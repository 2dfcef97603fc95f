// Least-squares line against values worked by hand (below), and its refusals.
#include "asperity/dem/observe/line_fit.hpp"

#include <doctest/doctest.h>

#include <vector>

using namespace asperity::dem::observe;

TEST_CASE("line fit of four points worked by hand") {
    // x = 0..3, y = 1, 3, 2, 5: mean x 1.5, mean y 2.75, S_xx 5, S_xy 5.5, S_yy 8.75; slope
    // 1.1, intercept 1.1, SS_res = 8.75 - 1.1 x 5.5 = 2.7, R^2 = 1 - 2.7 / 8.75, slope error
    // sqrt(2.7 / (2 x 5)).
    const std::vector<double> x{0, 1, 2, 3}, y{1, 3, 2, 5};
    const LineFit f = fit_line(x, y);
    CHECK(f.points == 4);
    CHECK(f.slope == doctest::Approx(1.1).epsilon(1e-14));
    CHECK(f.intercept == doctest::Approx(1.1).epsilon(1e-14));
    CHECK(f.r_squared == doctest::Approx(1.0 - 2.7 / 8.75).epsilon(1e-14));
    CHECK(f.slope_error == doctest::Approx(0.5196152422706632).epsilon(1e-14));
}

TEST_CASE("line fit of exact lines") {
    const std::vector<double> x{-1, 0.5, 2}, y{-4, -1, 2}; // y = 2 x - 2
    const LineFit f = fit_line(x, y);
    CHECK(f.slope == doctest::Approx(2.0).epsilon(1e-14));
    CHECK(f.intercept == doctest::Approx(-2.0).epsilon(1e-14));
    CHECK(f.r_squared == doctest::Approx(1.0).epsilon(1e-14));
    CHECK(f.slope_error == doctest::Approx(0.0).epsilon(1e-12));
    const std::vector<double> flat{3, 3, 3};
    CHECK(fit_line(x, flat).r_squared == 1.0);
    CHECK(fit_line(x, flat).slope == 0.0);
}

TEST_CASE("line fit refuses what it cannot fit") {
    const std::vector<double> one{1}, two{1, 2}, same{4, 4}, three{1, 2, 3};
    CHECK_THROWS_AS((void)fit_line(one, one), asperity::InvalidParameter);
    CHECK_THROWS_AS((void)fit_line(two, three), asperity::InvalidParameter);
    CHECK_THROWS_WITH_AS((void)fit_line(same, two), doctest::Contains("S_xx"),
                         asperity::InvalidParameter);
}
