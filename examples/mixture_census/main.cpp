// examples/mixture_census: the contact analysis of chapter 3 §IV (Fig 3.4). Pours a binary bed
// of A and B spheres (periodic box, flat floor) at each composition x_a, with a friction
// coefficient and a constant force in particle weights per type pair, and counts A-A, A-B and
// B-B contacts against random mixing, x^2, 2x(1-x), (1-x)^2 (observe/mixture_census.hpp), with
// the segregation index s = 1 - n_AB / E[n_AB] during the pour.
//   mixture_census --x-a 0.1 0.3 0.5 0.7 0.9 --csv census.csv --plot census.png
//   mixture_census --x-a 0.5 --k-aa 5 --k-bb -5 --k-ab 20 --json
#include "mixture_bed.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

using namespace asperity;
using namespace asperity::examples::mixture;

namespace {

// A finite number in [lo, hi] (CLI::Range lets "nan" through).
CLI::Validator finite_in(double lo, double hi) {
    char range[64];
    std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
    return CLI::Validator(
        [lo, hi, range = std::string(range)](const std::string& text) -> std::string {
            double v = 0;
            if (CLI::detail::lexical_cast(text, v) && std::isfinite(v) && v >= lo && v <= hi)
                return {};
            return "must be a finite number in " + range + ", not '" + text + "'";
        },
        "FLOAT in " + std::string(range), "FINITE_IN");
}

// NaN (no contacts, x = 0 or 1) as JSON null.
nlohmann::json number(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json share(const observe::PairShare& p) {
    return {{"count", p.count},
            {"observed", number(p.observed)},
            {"binomial", p.binomial},
            {"expected", number(p.expected)},
            {"standard_error", number(p.standard_error)},
            {"z", p.z}};
}

nlohmann::json composition(double x_a, const PourResult& r) {
    const auto& c = r.census;
    nlohmann::json over_time = nlohmann::json::array();
    for (const auto& [t, s] : r.index_over_time)
        over_time.push_back({t, number(s)});
    return {{"x_a", x_a},
            {"number_fraction_a", number(c.number_fraction_a)},
            {"contact_fraction_a", number(c.contact_fraction_a)},
            {"particles_a", c.particles_a},
            {"particles_b", c.particles_b},
            {"contacts", c.contacts},
            {"aa", share(c.aa)},
            {"ab", share(c.ab)},
            {"bb", share(c.bb)},
            {"chi_squared", c.chi_squared},
            {"degrees_of_freedom", c.degrees_of_freedom},
            {"p_value", c.p_value},
            {"segregation_index", number(c.segregation_index)},
            {"segregation_index_error", number(c.segregation_index_error)},
            {"segregation_index_over_time", over_time},
            {"simulated_time", r.time},
            {"steps", r.steps}};
}

void print(double x_a, const PourResult& r) {
    const auto& c = r.census;
    std::printf("x_a %.3f: %zu A, %zu B, %zu contacts (x = %.4f, A share of contact ends %.4f)\n",
                x_a, c.particles_a, c.particles_b, c.contacts, c.number_fraction_a,
                c.contact_fraction_a);
    std::printf("  pair  observed  binomial  expected  std.err      z\n");
    const auto row = [](const char* name, const observe::PairShare& p) {
        std::printf("  %-4s  %8.4f  %8.4f  %8.4f  %7.4f  %6.2f\n", name, p.observed, p.binomial,
                    p.expected, p.standard_error, p.z);
    };
    row("A-A", c.aa);
    row("A-B", c.ab);
    row("B-B", c.bb);
    std::printf("  chi^2 %.3f (%d dof, p = %.3g); segregation index %.4f +- %.4f\n", c.chi_squared,
                c.degrees_of_freedom, c.p_value, c.segregation_index, c.segregation_index_error);
    std::printf("  index over time:");
    for (const auto& [t, s] : r.index_over_time)
        std::printf(" %.3fs:%.3f", t, s);
    std::printf("\n");
}

std::vector<examples::Series> census_series(const std::vector<double>& xs,
                                            const std::vector<PourResult>& runs) {
    std::vector<examples::Series> out{{"observed_aa", xs, {}},
                                      {"observed_ab", xs, {}},
                                      {"observed_bb", xs, {}},
                                      {"binomial_aa", xs, {}},
                                      {"binomial_ab", xs, {}},
                                      {"binomial_bb", xs, {}},
                                      {"error_aa", xs, {}},
                                      {"error_ab", xs, {}},
                                      {"error_bb", xs, {}},
                                      {"z_aa", xs, {}},
                                      {"z_ab", xs, {}},
                                      {"z_bb", xs, {}},
                                      {"number_fraction_a", xs, {}},
                                      {"segregation_index", xs, {}},
                                      {"segregation_index_error", xs, {}},
                                      {"contacts", xs, {}}};
    for (const auto& r : runs) {
        const auto& c = r.census;
        const double values[] = {c.aa.observed,
                                 c.ab.observed,
                                 c.bb.observed,
                                 c.aa.binomial,
                                 c.ab.binomial,
                                 c.bb.binomial,
                                 c.aa.standard_error,
                                 c.ab.standard_error,
                                 c.bb.standard_error,
                                 c.aa.z,
                                 c.ab.z,
                                 c.bb.z,
                                 c.number_fraction_a,
                                 c.segregation_index,
                                 c.segregation_index_error,
                                 static_cast<double>(c.contacts)};
        for (std::size_t k = 0; k < out.size(); ++k)
            out[k].y.push_back(values[k]);
    }
    return out;
}

// Fig 3.4: the random-mixing lines and the observed fractions against x.
void write_plot(const std::string& png, const std::vector<examples::Series>& table) {
    std::vector<examples::Series> lines{
        {"A-A random x^2", {}, {}}, {"A-B random 2x(1-x)", {}, {}}, {"B-B random (1-x)^2", {}, {}}};
    for (int k = 0; k <= 50; ++k) {
        const double x = k / 50.0;
        const double y[] = {x * x, 2 * x * (1 - x), (1 - x) * (1 - x)};
        for (int p = 0; p < 3; ++p) {
            lines[p].x.push_back(x);
            lines[p].y.push_back(y[p]);
        }
    }
    const char* names[] = {"A-A observed", "A-B observed", "B-B observed"};
    for (int p = 0; p < 3; ++p) // observed against the observed x
        lines.push_back({names[p], table[12].y, table[p].y});
    if (!examples::plot_png(png, "Contacts in a binary mixture (Fig 3.4)",
                            "number fraction of A, x", "fraction of contacts", lines))
        throw FileError("gnuplot is not available or failed: no plot written to '" + png + "'");
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Contacts A-A, A-B, B-B of a poured binary bed against random mixing (seed "
                 "ch. 3 §IV, Fig 3.4), with per-type-pair friction and constant forces in "
                 "particle weights (SI units)"};
    app.option_defaults()->always_capture_default();
    PourOptions o;
    std::vector<double> xs{0.1, 0.3, 0.5, 0.7, 0.9};
    std::string csv, plot;
    bool json = false;
    app.add_option("--x-a", xs, "compositions: number fraction of A, each")
        ->check(finite_in(0.0, 1.0))
        ->expected(1, 100);
    app.add_option("--n", o.n, "spheres per pour, [2, 1e6]")
        ->check(examples::PositiveCount)
        ->check(CLI::Range(std::size_t{2}, std::size_t{1000000}));
    app.add_option("--diameter-a", o.diameter_a, "diameter of A [m]")->check(finite_in(1e-6, 0.1));
    app.add_option("--diameter-b", o.diameter_b, "diameter of B [m]")->check(finite_in(1e-6, 0.1));
    app.add_option("--width", o.width, "box side in diameters of A")->check(finite_in(4.0, 100.0));
    app.add_option("--mu-aa", o.mu_aa, "friction coefficient A-A [-], >= 0")
        ->check(finite_in(0.0, 10.0));
    app.add_option("--mu-bb", o.mu_bb, "friction coefficient B-B [-], >= 0")
        ->check(finite_in(0.0, 10.0));
    app.add_option("--mu-ab", o.mu_ab, "friction coefficient A-B [-], >= 0")
        ->check(finite_in(0.0, 10.0));
    app.add_option("--k-aa", o.k_aa,
                   "constant force A-A in contact [particle weights], + attracts, - repels")
        ->check(finite_in(-1e3, 1e3));
    app.add_option("--k-bb", o.k_bb, "constant force B-B [particle weights]")
        ->check(finite_in(-1e3, 1e3));
    app.add_option("--k-ab", o.k_ab, "constant force A-B [particle weights]")
        ->check(finite_in(-1e3, 1e3));
    app.add_option("--softening", o.softening,
                   "divide K_n and k_t by s (K_d by sqrt s) for a larger time step")
        ->check(finite_in(1.0, 1e4));
    app.add_option("--samples", o.samples, "segregation-index snapshots per pour")
        ->check(examples::PositiveCount);
    app.add_option("--seed", o.seed, "insertion seed (mt19937_64)")->check(examples::Count);
    app.add_option("--threads", o.threads, "force-loop threads")->check(examples::PositiveCount);
    app.add_option("--csv", csv, "write one row per composition to this CSV file")
        ->check(examples::OutputFile);
    app.add_option("--plot", plot, "write the Fig 3.4 style plot to this PNG file")
        ->check(examples::OutputFile);
    app.add_flag("--json", json, "print one JSON line of results on stdout");
    CLI11_PARSE(app, argc, argv);

    examples::OutputWrites writes("mixture_census");
    try {
        std::vector<PourResult> runs;
        for (const double x : xs) {
            PourOptions one = o;
            one.x_a = x;
            one.seed = o.seed + runs.size();
            runs.push_back(pour(one));
        }
        const auto table = census_series(xs, runs);
        if (!csv.empty())
            writes.attempt(
                [&] { examples::write_file_atomically(csv, examples::csv_text("x_a", table)); });
        if (!plot.empty())
            writes.attempt([&] { write_plot(plot, table); });
        if (json) {
            nlohmann::json out;
            out["compositions"] = nlohmann::json::array();
            for (std::size_t k = 0; k < xs.size(); ++k)
                out["compositions"].push_back(composition(xs[k], runs[k]));
            out["n"] = o.n;
            out["mu"] = {{"aa", o.mu_aa}, {"bb", o.mu_bb}, {"ab", o.mu_ab}};
            out["k_weights"] = {{"aa", o.k_aa}, {"bb", o.k_bb}, {"ab", o.k_ab}};
            out["softening"] = o.softening;
            out["seed"] = o.seed;
            out["threads"] = o.threads;
            std::cout << out.dump() << std::endl;
        } else {
            for (std::size_t k = 0; k < xs.size(); ++k)
                print(xs[k], runs[k]);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "mixture_census: %s\n", e.what());
        return 1;
    }
    return writes.exit_code();
}
