// Factorial designs against the seed's Tables 1.1-1.2 (ch. 1 §II.C) and the textbook alias
// structure of the 2^(4-1) design with D = ABC (Montgomery: resolution IV, I = ABCD).
#include "asperity/core/factorial_design.hpp"
#include "asperity/core/factorial_effects.hpp"

#include <doctest/doctest.h>

#include <array>
#include <string>
#include <vector>

using asperity::EffectWord;
using asperity::FactorialDesign;

namespace {

EffectWord word(const std::string& letters) {
    EffectWord w;
    for (const char c : letters)
        w = w * EffectWord::of(c - 'A');
    return w;
}

// Table 1.1: runs 1-8 of K_s (A), mu (B), K_d (C), K_n (D) and the mean angle of repose [deg].
constexpr std::array<std::array<int, 4>, 8> table_1_1_levels{{{-1, -1, -1, -1},
                                                              {+1, -1, -1, +1},
                                                              {-1, +1, -1, +1},
                                                              {+1, +1, -1, -1},
                                                              {-1, -1, +1, +1},
                                                              {+1, -1, +1, -1},
                                                              {-1, +1, +1, -1},
                                                              {+1, +1, +1, +1}}};
constexpr std::array<double, 8> table_1_1_angle{19.64, 19.70, 26.60, 26.50,
                                                19.73, 19.88, 26.28, 26.65};

} // namespace

TEST_CASE("the 2^(4-1) design with D = ABC is Table 1.1's design matrix") {
    const auto design = FactorialDesign::parse("2^(4-1): D=ABC");
    REQUIRE(design.runs() == 8);
    for (std::size_t run = 0; run < 8; ++run)
        for (int f = 0; f < 4; ++f)
            CHECK(design.level(run, f) == table_1_1_levels[run][f]);
    CHECK(design.text() == "2^(4-1): D=ABC");
    CHECK(FactorialDesign::parse(design.text()).text() == design.text());
}

TEST_CASE("Table 1.2 from Table 1.1: the effect is the difference of the high and low means") {
    const auto design = FactorialDesign::fractional(4, {"D = ABC"});
    const auto& y = table_1_1_angle;
    // By hand (runs 1-based as in Table 1.1): high minus low means, four runs each.
    const double k_s = (y[1] + y[3] + y[5] + y[7] - y[0] - y[2] - y[4] - y[6]) / 4.0;
    const double mu = (y[2] + y[3] + y[6] + y[7] - y[0] - y[1] - y[4] - y[5]) / 4.0;
    const double k_d = (y[4] + y[5] + y[6] + y[7] - y[0] - y[1] - y[2] - y[3]) / 4.0;
    const double k_n = (y[1] + y[2] + y[4] + y[7] - y[0] - y[3] - y[5] - y[6]) / 4.0;
    // The sums written out: 0.48 / 4, 27.08 / 4, 0.10 / 4, 0.38 / 4.
    CHECK(k_s == doctest::Approx(0.12).epsilon(1e-12));
    CHECK(mu == doctest::Approx(6.77).epsilon(1e-12));
    CHECK(k_d == doctest::Approx(0.025).epsilon(1e-12));
    CHECK(k_n == doctest::Approx(0.095).epsilon(1e-12));

    const auto effects = asperity::main_and_two_factor_effects(design, y);
    REQUIRE(effects.size() == 7); // A, B, C, D, AB (= CD), AC (= BD), AD (= BC)
    const std::array<double, 4> by_hand{k_s, mu, k_d, k_n};
    // The seed prints 0.12, 6.77, 0.02, 0.10 (K_d = 0.025 printed as 0.02, K_n = 0.095 as 0.10).
    const std::array<double, 4> seed{0.12, 6.77, 0.02, 0.10};
    for (int f = 0; f < 4; ++f) {
        CHECK(effects[f].word == EffectWord::of(f));
        CHECK(effects[f].value == doctest::Approx(by_hand[f]).epsilon(1e-12));
        CHECK(std::abs(effects[f].value - seed[f]) <= 0.005 + 1e-12);
    }
    // Two-factor effects are small (the seed: "there were not any two-way effects"): AB = CD
    // from the contrast signs of runs 1-8 (+ - - + + - - +).
    const double ab = (y[0] - y[1] - y[2] + y[3] + y[4] - y[5] - y[6] + y[7]) / 4.0;
    CHECK(effects[4].word == word("AB"));
    CHECK(effects[4].value == doctest::Approx(ab).epsilon(1e-12));
    for (std::size_t e = 4; e < effects.size(); ++e)
        CHECK(std::abs(effects[e].value) < 0.2);
    // The effect is not half the difference (the regression coefficient).
    CHECK(effects[1].value == doctest::Approx(2.0 * 3.385).epsilon(1e-12));
}

TEST_CASE("2^(4-1), D = ABC: resolution IV, I = ABCD, the textbook aliases") {
    const auto design = FactorialDesign::parse("2^(4-1): D=ABC");
    CHECK(design.defining_relation_text() == "I = ABCD");
    CHECK(design.resolution() == 4);
    const std::vector<std::pair<std::string, std::string>> textbook{
        {"A", "BCD"}, {"B", "ACD"}, {"C", "ABD"}, {"D", "ABC"},
        {"AB", "CD"}, {"AC", "BD"}, {"AD", "BC"}};
    for (const auto& [effect, alias] : textbook) {
        const auto aliases = design.aliases(word(effect));
        REQUIRE(aliases.size() == 1);
        CHECK(aliases[0].word == word(alias));
        CHECK(aliases[0].sign == 1);
    }
    const auto effects = asperity::main_and_two_factor_effects(design, table_1_1_angle);
    CHECK(effects[4].aliases[0].word == word("CD"));
    CHECK(effects[5].aliases[0].word == word("BD"));
    CHECK(effects[6].aliases[0].word == word("BC"));
    // The complementary half fraction: I = -ABCD, A = -BCD.
    const auto minus = FactorialDesign::parse("2^(4-1): D=-ABC");
    CHECK(minus.defining_relation_text() == "I = -ABCD");
    CHECK(minus.aliases(word("A"))[0].sign == -1);
    CHECK(minus.level(0, 3) == 1);
}

TEST_CASE("2^(5-2) with D = AB, E = AC: resolution III, I = ABD = ACE = BCDE") {
    const auto design = FactorialDesign::parse("2^(5-2): D=AB, E=AC");
    CHECK(design.runs() == 8);
    CHECK(design.defining_relation_text() == "I = ABD = ACE = BCDE");
    CHECK(design.resolution() == 3);
    const auto a = design.aliases(word("A"));
    REQUIRE(a.size() == 3);
    CHECK(a[0].word == word("BD"));
    CHECK(a[1].word == word("CE"));
    CHECK(a[2].word == word("ABCDE"));
}

TEST_CASE("a full 2^3 design recovers a linear model's coefficients (effect = 2 b)") {
    const auto design = FactorialDesign::full(3);
    CHECK(design.runs() == 8);
    CHECK(design.resolution() == 0);
    CHECK(design.defining_relation_text() == "I");
    // y = 10 + 2 x_A - 3 x_B + 0.5 x_C + 1.5 x_A x_B - 0.25 x_B x_C, written on the levels of
    // standard order directly (A fastest).
    std::vector<double> y;
    for (int run = 0; run < 8; ++run) {
        const double a = (run & 1) ? 1 : -1, b = (run & 2) ? 1 : -1, c = (run & 4) ? 1 : -1;
        y.push_back(10 + 2 * a - 3 * b + 0.5 * c + 1.5 * a * b - 0.25 * b * c);
    }
    const auto effects = asperity::main_and_two_factor_effects(design, y);
    REQUIRE(effects.size() == 6);
    const std::array<double, 6> expected{4.0, -6.0, 1.0, 3.0, 0.0, -0.5}; // A B C AB AC BC
    for (std::size_t e = 0; e < 6; ++e) {
        CHECK(effects[e].value == doctest::Approx(expected[e]).epsilon(1e-12).scale(1.0));
        CHECK(effects[e].aliases.empty());
    }
    CHECK(asperity::factorial_effect(design, word("ABC"), y) ==
          doctest::Approx(0.0).scale(1.0).epsilon(1e-12));
}

TEST_CASE("bad designs and generators are refused naming the text, position and range") {
    using asperity::InvalidParameter;
    const auto refused = [](auto make, const std::string& needle) {
        try {
            make();
        } catch (const InvalidParameter& e) {
            const std::string what = e.what();
            INFO(what);
            CHECK(what.find(needle) != std::string::npos);
            return;
        }
        FAIL("not refused: " << needle);
    };
    refused([] { (void)FactorialDesign::full(0); }, "[1, 26]");
    refused([] { (void)FactorialDesign::full(27); }, "'factorial design factors k' = 27");
    refused([] { (void)FactorialDesign::full(21); }, "base factors k - p");
    refused([] { (void)FactorialDesign::fractional(4, {"D=ABX"}); }, "a base factor A..C");
    refused([] { (void)FactorialDesign::fractional(4, {"D=ABD"}); }, "generator 'D=ABD'");
    refused([] { (void)FactorialDesign::fractional(4, {"D=AAB"}); }, "each at most once");
    refused([] { (void)FactorialDesign::fractional(4, {"C=AB"}); }, "a generated factor D");
    refused([] { (void)FactorialDesign::fractional(4, {"D=A"}); }, "two or more");
    refused([] { (void)FactorialDesign::fractional(4, {"D ABC"}); }, "'='");
    refused([] { (void)FactorialDesign::fractional(5, {"D=AB", "D=AC"}); }, "named once");
    refused([] { (void)FactorialDesign::fractional(2, {"B=A", "A=B"}); }, "[0, k - 1] = [0, 1]");
    refused([] { (void)FactorialDesign::parse("2^(4-1)"); }, "exactly p = 1");
    refused([] { (void)FactorialDesign::parse("3^4"); }, "\"2^k\"");
    refused([] { (void)FactorialDesign::parse("2^(4-1) D=ABC"); }, "at character");
    refused(
        [] {
            (void)asperity::factorial_effect(FactorialDesign::full(2), word("A"),
                                             std::vector<double>{1, 2, 3});
        },
        "'responses' = 3");
}
