// Grand isostress (muPzzAT) CBMC of an n-alkane between graphite walls (chapter 5 §VI): the gap
// fluctuates under a normal load while molecules exchange with a reservoir at (T, P). The run
// first fills the slit in muVT at the starting gap (an empty slit at zero load would collapse
// before it fills), then switches the gap move on (acceptance (5.2)), equilibrates and samples
// the gap, the loading and the solvation pressure (5.1). --checkpoint / --restart save and
// resume the whole run (mc_checkpoint_options.hpp).
#include "asperity/mc.hpp"
#include "asperity/mc/alkane_slit.hpp"
#include "example_support.hpp"
#include "mc_checkpoint_options.hpp"
#include "mc_run_options.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

using namespace asperity;

int main(int argc, char** argv) {
    CLI::App app{"muPzzAT (grand isostress) CBMC of an n-alkane between graphite walls"};
    examples::SlitOptions options{.pressure_Pa = 2.0e5};
    examples::RunOptions run{.equilibrate = 1000000, .moves = 2000000};
    std::string plot = "grand_isostress_gap.png", trace_csv;
    double gap_A = 9.0, load_Pa = 0.0;
    examples::CheckpointOptions checkpointing;
    options.add_to(app);
    checkpointing.add_to(app);
    app.add_option("--gap", gap_A, "starting gap between the inner carbon layers [Å]");
    app.add_option("--load", load_Pa, "normal stress P_zz on the walls [Pa] (5.2)");
    run.add_to(app, "moves of muVT fill at the starting gap, and as many again with the gap free");
    app.add_option("--plot", plot, "gap trace PNG ('' for none)")
        ->check(examples::OptionalOutputFile);
    app.add_option("--trace", trace_csv,
                   "CSV of move, gap, loading, solvation and normal pressure every 1000 "
                   "production moves ('' for none)")
        ->check(examples::OptionalOutputFile);
    CLI11_PARSE(app, argc, argv);
    const std::string& species = options.species;
    try {
        const mc::GrandCanonical ensemble = options.reservoir();
        auto system = options.slit(gap_A);
        constexpr std::size_t trials = 10; // the seed's k
        const auto mix = mc::seed_isostress_mix(system.species(), trials);
        mc::Sampler sampler(mc::GrandIsostress(ensemble, load_Pa), mix, std::move(system),
                            run.seed);
        constexpr std::size_t gap_move = 5;
        const double per_cell = 1.0 / static_cast<double>(options.unit_cells);
        mc::stats::BlockAverage gap, loading, solvation, normal;
        examples::Series trace{"gap", {}, {}}, trace_loading{"loading_per_unit_cell", {}, {}},
            trace_solvation{"solvation_pressure_Pa", {}, {}},
            trace_normal{"normal_pressure_Pa", {}, {}};
        auto& statistics = checkpointing.statistics;
        statistics.add("iGAP", gap).add("iLOD", loading).add("iSOL", solvation);
        statistics.add("iNOR", normal).add("iTRX", trace.x).add("iTRG", trace.y);
        statistics.add("iTRL", trace_loading.y).add("iTRS", trace_solvation.y);
        statistics.add("iTRN", trace_normal.y);
        auto& identity = checkpointing.identity;
        identity = examples::slit_run_identity(options, run);
        identity.add("gap_A", gap_A);
        identity.add("load_Pa", load_Pa);
        checkpointing.resume(sampler);
        const std::uint64_t done = sampler.moves_done(), e = run.equilibrate;
        const std::uint64_t fill = examples::phase_moves_left(0, e, done);
        const std::uint64_t gap_free = examples::phase_moves_left(e, e, done);
        const std::uint64_t production = examples::phase_moves_left(2 * e, run.moves, done);
        examples::MoveProgress progress("grand_isostress", fill + gap_free + production, !run.json);
        const auto equilibration = [&](const auto& s) {
            progress(s);
            checkpointing.periodic(s);
        };
        if (done <= e) {
            sampler.enable(gap_move, false);
            sampler.equilibrate(fill, equilibration);
        }
        if (done <= 2 * e) {
            sampler.enable(gap_move, true);
            sampler.equilibrate(gap_free, equilibration);
        }

        sampler.run(production, [&](const auto& s) {
            progress(s);
            gap.add(s.system().gap_A());
            loading.add(static_cast<double>(s.system().molecule_count()) * per_cell);
            if (s.moves_done() % 1000 == 0) {
                const double p_solvation = s.system().model().solvation_pressure_Pa();
                const double p_normal =
                    mc::scaled_normal_pressure_Pa(s.system(), options.temperature_K);
                solvation.add(p_solvation);
                normal.add(p_normal);
                const double x = static_cast<double>(s.moves_done());
                trace.x.push_back(x);
                trace.y.push_back(s.system().gap_A());
                trace_loading.y.push_back(static_cast<double>(s.system().molecule_count()) *
                                          per_cell);
                trace_solvation.y.push_back(p_solvation);
                trace_normal.y.push_back(p_normal);
            }
            checkpointing.periodic(s);
        });
        nlohmann::json out;
        options.add_json(out, ensemble);
        out["model"] = options.model_description(trials);
        out["initial_gap_A"] = gap_A;
        out["load_Pa"] = load_Pa;
        examples::Averages averages("grand_isostress", run.moves);
        averages.put(out, "gap_mean", "gap_error", gap);
        examples::Averages::put_spread(out, "gap_std", gap); // the fluctuation, cf. the seed's +-
        averages.put(out, "loading_per_unit_cell", "loading_error", loading);
        averages.put(out, "solvation_pressure_Pa", "solvation_pressure_error", solvation, 1000);
        // Conjugate to the gap, wall-wall and cut-off jumps included: averages to the load.
        averages.put(out, "normal_pressure_Pa", "normal_pressure_error", normal, 1000);
        const auto& gap_counter = sampler.counters()[gap_move];
        out["gap_acceptance"] =
            averages.value_or_null(gap_counter.attempted > 0, gap_counter.acceptance());
        out["energy_drift"] = sampler.energy_drift_K();
        examples::OutputWrites writes("grand_isostress");
        if (!plot.empty() && !trace.x.empty())
            writes.attempt([&] {
                examples::plot_png(plot, "grand isostress gap, " + species, "move", "gap [Å]",
                                   {trace});
            });
        if (!trace_csv.empty())
            writes.attempt([&] {
                examples::write_file_atomically(
                    trace_csv, examples::csv_text(
                                   "move", {trace, trace_loading, trace_solvation, trace_normal}));
            });
        const std::string unsaved = checkpointing.finish(sampler); // results printed anyway
        averages.warn();
        using A = examples::Averages;
        if (run.json)
            std::cout << out.dump() << "\n";
        else
            std::printf("gap = %s +- %s Å, loading = %s +- %s per unit cell\n",
                        A::text(out["gap_mean"], "%.3f").c_str(),
                        A::text(out["gap_error"], "%.3f").c_str(),
                        A::text(out["loading_per_unit_cell"], "%.3f").c_str(),
                        A::text(out["loading_error"], "%.3f").c_str());
        if (!unsaved.empty()) {
            std::fprintf(stderr, "%s\n", unsaved.c_str());
            return 1;
        }
        return writes.exit_code();
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 1;
    }
    return 0;
}
