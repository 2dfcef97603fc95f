// Solvation pressure vs gap (chapter 5 §IV, Fig 5.2): muVT CBMC of an n-alkane between graphite
// walls (gcmc_slit's model) at each gap of a list, every gap an independent state point run on
// --threads threads; prints P_s (5.1) with its block error per gap, the zeros of P_s(h) with
// their stability (dP_s/dh < 0 is stable; mc/analysis/solvation_curve.hpp), the normalised gap
// (h - sigma_C) / sigma_CH2, and the gap a load squeezes a wide film to (P_s = load on a stable
// branch; 250 MPa gives about 11 Å in the seed). --journal FILE records every finished gap
// (core/sweep.hpp); the same command resumes a killed sweep there, recomputing no finished gap.
//
//   solvation --preset demo --threads 2 --journal demo.journal --png ps.png   (a few minutes)
//   solvation --preset seed --threads 2 --journal seed.journal                (the seed's lengths)
#include "asperity/core/sweep.hpp"
#include "asperity/mc.hpp"
#include "asperity/mc/alkane_slit.hpp"
#include "asperity/mc/analysis/solvation_curve.hpp"
#include "example_support.hpp"
#include "mc_run_options.hpp"
#include "value_lists.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace asperity;
namespace analysis = asperity::mc::analysis;

namespace {
// --gaps H1:H2:N (N evenly spaced, N >= 2) or --gap-list H1,H2,... (sorted; at least two,
// no repeats).
std::vector<double> gap_list(const std::string& range, const std::string& list) {
    const std::string valid = "a finite gap > 0 [Å]";
    if (!range.empty())
        return examples::number_range("--gaps", range, "H1", "H2", examples::Spacing::linear,
                                      valid);
    std::vector<double> h = examples::number_list("--gap-list", list, valid);
    std::sort(h.begin(), h.end());
    if (h.size() < 2 || std::adjacent_find(h.begin(), h.end()) != h.end())
        examples::refuse("--gap-list", list, "at least two distinct gaps [Å]");
    return h;
}

// A generator seed per gap from the run's seed and the gap's bits (splitmix64), so a gap keeps
// its chain when the list is reordered or extended.
std::uint64_t gap_seed(std::uint64_t seed, double gap_A) {
    std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (std::bit_cast<std::uint64_t>(gap_A) | 1U);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

std::string exact(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

double field(const SweepRecord& record, const std::string& name) {
    for (const auto& [key, value] : record)
        if (key == name)
            return std::stod(value);
    throw std::runtime_error("solvation: journal record lacks '" + name + "'");
}

struct Preset {
    const char* species;
    double temperature_K, pressure_Pa;
    const char* gaps;
    std::size_t unit_cells;
    std::uint64_t equilibrate, moves;
};
// demo: pentane at 300 K and 200 kPa (Fig 5.2's state) over 8 gaps from 7 to 14.7 Å, one unit
// cell, short runs; seed: Fig 5.2's range 6.5-20 Å every 0.5 Å, four unit cells, runs of the
// seed's length (millions of moves per point).
constexpr Preset demo{"pentane", 300.0, 2.0e5, "7:14.7:8", 1, 20000, 40000};
constexpr Preset seed{"pentane", 300.0, 2.0e5, "6.5:20:28", 4, 2000000, 5000000};

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Solvation pressure (5.1) vs wall gap by muVT CBMC, its zeros and stability, and "
                 "the gap under a load (seed chapter 5, Fig 5.2)"};
    examples::SlitOptions options{.pressure_Pa = 2.0e5};
    examples::RunOptions run{.equilibrate = 200000, .moves = 1000000};
    std::string range, list, journal, csv, png = "solvation.png",
                                           png_normalised = "solvation_normalised.png", preset;
    double load_Pa = 2.5e8;
    std::size_t threads = 1, trials = 10;
    std::uint64_t sample_every = 100;
    options.add_to(app);
    run.add_to(app, "moves per gap discarded (step sizes tuned)");
    auto* gaps_option = app.add_option("--gaps", range, "H1:H2:N, N evenly spaced gaps [Å]");
    app.add_option("--gap-list", list, "gaps H1,H2,... [Å] between the inner carbon layers")
        ->excludes(gaps_option);
    app.add_option("--load", load_Pa, "normal load [Pa] whose equilibrium gap is reported");
    app.add_option("--threads", threads, "gaps run at once")->check(examples::PositiveCount);
    app.add_option("--trials", trials, "CBMC trial positions per site (seed: 10)")
        ->check(examples::PositiveCount);
    app.add_option("--sample-every", sample_every,
                   "production moves between solvation-pressure samples")
        ->check(examples::PositiveCount);
    app.add_option("--journal", journal,
                   "file recording every finished gap; the same command resumes a killed sweep "
                   "('' for a temporary one)");
    app.add_option("--csv", csv, "CSV of the points ('' for none)")
        ->check(examples::OptionalOutputFile);
    app.add_option("--png", png, "PNG of P_s vs gap ('' for none)")
        ->check(examples::OptionalOutputFile);
    app.add_option("--png-normalised", png_normalised,
                   "PNG of P_s vs (h - sigma_C) / sigma_CH2 ('' for none)")
        ->check(examples::OptionalOutputFile);
    app.add_option("--preset", preset,
                   "demo (pentane 300 K 200 kPa, 8 gaps 7-14.7 Å, short runs, ~3 min on 2 "
                   "threads) or seed (Fig 5.2: 6.5-20 Å, seed run lengths); options given "
                   "explicitly win")
        ->check(CLI::IsMember({"demo", "seed"}));
    CLI11_PARSE(app, argc, argv);
    if (!preset.empty()) {
        const Preset& p = preset == "demo" ? demo : seed;
        const auto unset = [&](const char* name) { return app.count(name) == 0; };
        if (unset("--species"))
            options.species = p.species;
        if (unset("--temperature"))
            options.temperature_K = p.temperature_K;
        if (unset("--pressure"))
            options.pressure_Pa = p.pressure_Pa;
        if (unset("--gaps") && unset("--gap-list"))
            range = p.gaps;
        if (unset("--unit-cells"))
            options.unit_cells = p.unit_cells;
        if (unset("--equilibrate"))
            run.equilibrate = p.equilibrate;
        if (unset("--moves"))
            run.moves = p.moves;
    }
    std::filesystem::path temporary;
    try {
        if (range.empty() && list.empty())
            examples::refuse("--gaps/--gap-list", "", "a gap range H1:H2:N or a list H1,H2,...");
        const std::vector<double> gaps = gap_list(range, list);
        check::finite("load_Pa", load_Pa);
        if (run.moves / sample_every < 2)
            examples::refuse("--moves", std::to_string(run.moves),
                             "at least 2 x --sample-every = " + std::to_string(2 * sample_every) +
                                 " (two solvation-pressure samples per gap)");
        const mc::GrandCanonical ensemble = options.reservoir();
        (void)options.slit(gaps.front()); // refuses a bad cut-off, cell count or gap up front
        // Every parameter of a point's run is in its key, so a journal never mixes runs.
        std::vector<SweepPoint> points;
        for (const double h : gaps)
            points.push_back(SweepPoint{{{"gap_A", exact(h)},
                                         {"species", options.species},
                                         {"temperature_K", exact(options.temperature_K)},
                                         {"fugacity_Pa", exact(ensemble.fugacity_Pa())},
                                         {"unit_cells", std::to_string(options.unit_cells)},
                                         {"cutoff_A", exact(options.cutoff_A)},
                                         {"trials", std::to_string(trials)},
                                         {"equilibrate", std::to_string(run.equilibrate)},
                                         {"moves", std::to_string(run.moves)},
                                         {"sample_every", std::to_string(sample_every)},
                                         {"seed", std::to_string(run.seed)}}});
        const double per_cell = 1.0 / static_cast<double>(options.unit_cells);
        const auto compute = [&](const SweepPoint& point) {
            const double h = field(point.parameters, "gap_A");
            auto system = options.slit(h);
            const auto mix = mc::seed_move_mix(system.species(), trials);
            mc::Sampler sampler(ensemble, mix, std::move(system), gap_seed(run.seed, h));
            sampler.equilibrate(run.equilibrate, [](const auto&) {});
            mc::stats::BlockAverage solvation, loading;
            sampler.run(run.moves, [&](const auto& s) {
                loading.add(static_cast<double>(s.system().molecule_count()) * per_cell);
                if (s.moves_done() % sample_every == 0)
                    solvation.add(s.system().model().solvation_pressure_Pa());
            });
            return SweepRecord{{"solvation_pressure_Pa", exact(solvation.mean())},
                               {"solvation_error_Pa", exact(solvation.error())},
                               {"loading_per_unit_cell", exact(loading.mean())},
                               {"loading_error", exact(loading.error())}};
        };
        SweepOptions sweep;
        sweep.threads = static_cast<unsigned>(threads);
        if (journal.empty()) {
            temporary = std::filesystem::temp_directory_path() /
                        ("solvation-" + std::to_string(gap_seed(run.seed, gaps.size())) + "-" +
                         std::to_string(std::random_device{}()) + ".journal");
            sweep.journal = temporary;
            sweep.sync = false;
        } else {
            sweep.journal = journal;
        }
        examples::ProgressLine progress("solvation gaps", static_cast<double>(points.size()),
                                        !run.json);
        sweep.progress = [&](std::size_t done, std::size_t) {
            progress.update(static_cast<double>(done));
        };
        const SweepOutcome outcome = run_sweep(points, compute, sweep);

        std::vector<analysis::SolvationSample> curve;
        nlohmann::json out, rows = nlohmann::json::array();
        examples::Series ps{"solvation_pressure_Pa", {}, {}}, error{"solvation_error_Pa", {}, {}},
            normalised{"normalised_gap", {}, {}}, loading{"loading_per_unit_cell", {}, {}},
            loading_error{"loading_error", {}, {}};
        for (std::size_t i = 0; i < gaps.size(); ++i) {
            const SweepRecord& r = outcome.results[i];
            curve.push_back(
                {gaps[i], field(r, "solvation_pressure_Pa"), field(r, "solvation_error_Pa")});
            for (auto* s : {&ps, &error, &normalised, &loading, &loading_error})
                s->x.push_back(gaps[i]);
            ps.y.push_back(curve.back().pressure_Pa);
            error.y.push_back(curve.back().error_Pa);
            normalised.y.push_back(analysis::normalised_gap(gaps[i]));
            loading.y.push_back(field(r, "loading_per_unit_cell"));
            loading_error.y.push_back(field(r, "loading_error"));
            rows.push_back({{"gap_A", gaps[i]},
                            {"normalised_gap", normalised.y.back()},
                            {"solvation_pressure_Pa", ps.y.back()},
                            {"solvation_error_Pa", error.y.back()},
                            {"loading_per_unit_cell", loading.y.back()},
                            {"loading_error", loading_error.y.back()}});
        }
        const auto zeros = analysis::solvation_zero_crossings(curve);
        const auto loaded = analysis::equilibrium_gap_under_load(curve, load_Pa);
        options.add_json(out, ensemble);
        out["pressure_Pa"] = options.fugacity_given() ? nlohmann::json(nullptr)
                                                      : nlohmann::json(options.pressure_Pa);
        out["unit_cells"] = options.unit_cells;
        out["model"] = options.model_description(trials);
        out["sigma_carbon_A"] = analysis::carbon_sigma_A;
        out["sigma_ch2_A"] = analysis::ch2_sigma_A;
        out["points"] = rows;
        nlohmann::json zero_rows = nlohmann::json::array();
        for (const auto& z : zeros)
            zero_rows.push_back({{"gap_A", z.gap_A},
                                 {"gap_error_A", z.gap_error_A},
                                 {"normalised_gap", analysis::normalised_gap(z.gap_A)},
                                 {"slope_Pa_per_A", z.slope_Pa_per_A},
                                 {"stable", z.stable},
                                 {"resolved", z.resolved}});
        out["zero_crossings"] = zero_rows;
        out["load_Pa"] = load_Pa;
        out["equilibrium_gap_A"] = loaded ? nlohmann::json(loaded->gap_A) : nlohmann::json();
        out["equilibrium_gap_error_A"] =
            loaded ? nlohmann::json(loaded->gap_error_A) : nlohmann::json();
        out["resumed"] = outcome.resumed;
        out["computed"] = outcome.computed;

        examples::OutputWrites writes("solvation");
        if (!csv.empty())
            writes.attempt([&] {
                examples::write_file_atomically(
                    csv,
                    examples::csv_text("gap_A", {normalised, ps, error, loading, loading_error}));
            });
        const std::string state = options.species + ", " + exact(options.temperature_K) + " K";
        if (!png.empty())
            writes.attempt([&] {
                examples::plot_png(png, "solvation pressure, " + state, "gap h [Å]", "P_s [Pa]",
                                   {{"P_s", ps.x, ps.y}});
            });
        if (!png_normalised.empty())
            writes.attempt([&] {
                examples::Series by_layers{"P_s", normalised.y, ps.y};
                examples::plot_png(png_normalised, "solvation pressure, " + state,
                                   "(h - sigma_C) / sigma_CH2", "P_s [Pa]", {by_layers});
            });
        if (!temporary.empty())
            std::filesystem::remove(temporary);
        if (run.json) {
            std::cout << out.dump() << "\n";
        } else {
            std::printf("%10s %10s %14s %12s\n", "gap [Å]", "layers", "P_s [Pa]", "error [Pa]");
            for (const auto& s : curve)
                std::printf("%10.3f %10.3f %14.5g %12.3g\n", s.gap_A,
                            analysis::normalised_gap(s.gap_A), s.pressure_Pa, s.error_Pa);
            for (const auto& z : zeros)
                std::printf("P_s = 0 at %.3f +- %.3f Å (%s%s)\n", z.gap_A, z.gap_error_A,
                            z.stable ? "stable" : "unstable",
                            z.resolved ? "" : "; a neighbour within 2 errors of 0");
            if (loaded)
                std::printf("under %.4g Pa the gap settles at %.3f +- %.3f Å\n", load_Pa,
                            loaded->gap_A, loaded->gap_error_A);
            else
                std::printf("no stable gap carries %.4g Pa in the sampled range\n", load_Pa);
        }
        return writes.exit_code();
    } catch (const std::exception& e) {
        if (!temporary.empty()) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
        }
        std::fprintf(stderr, "solvation: %s\n", e.what());
        return 1;
    }
}
