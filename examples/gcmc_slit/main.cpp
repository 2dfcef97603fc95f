// Grand canonical (muVT) CBMC of an n-alkane in the graphite slit of chapters 5 and 6: loading
// per slit unit cell at (T, P) with the fugacity from Peng-Robinson (or given), with the seed's
// move mix, block-average errors, per-move acceptance, speed, and a density profile plot.
// --checkpoint / --restart save and resume the whole run (mc_checkpoint_options.hpp).
#include "asperity/mc.hpp"
#include "asperity/mc/alkane_slit.hpp"
#include "example_support.hpp"
#include "mc_checkpoint_options.hpp"
#include "mc_run_options.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <ctime>
#include <iostream>

using namespace asperity;

int main(int argc, char** argv) {
    CLI::App app{"muVT CBMC of an n-alkane in a graphite slit pore (seed chapters 5-6)"};
    examples::SlitOptions options{.unit_cells = 4};
    examples::RunOptions run;
    std::string plot = "gcmc_slit_density.png";
    double height_A = 19.2;
    std::size_t trials = 10;
    bool pressures = false;
    examples::CheckpointOptions checkpointing;
    options.add_to(app);
    checkpointing.add_to(app);
    app.add_option("--height", height_A, "slit height between inner carbon layers [Å]");
    app.add_option("--trials", trials, "CBMC trial positions per site (seed: 10)")
        ->check(examples::PositiveCount);
    run.add_to(app, "moves discarded (step sizes tuned)");
    app.add_option("--plot", plot, "density profile PNG ('' for none)")
        ->check(examples::OptionalOutputFile);
    app.add_flag("--pressures", pressures,
                 "sample the solvation pressure (5.1) and the normal pressure conjugate to the "
                 "gap every 1000 moves (costs two energy recomputations per sample)");
    CLI11_PARSE(app, argc, argv);
    const std::string& species = options.species;
    try {
        // Each trial keeps at least a position and a Rosenbluth weight.
        examples::check_fits_in_memory("--trials", static_cast<double>(trials), 4 * sizeof(double));
        const mc::GrandCanonical ensemble = options.reservoir();
        auto system = options.slit(height_A);
        const auto moves_mix = mc::seed_move_mix(system.species(), trials);
        mc::Sampler sampler(ensemble, moves_mix, std::move(system), run.seed);
        const double per_cell = 1.0 / static_cast<double>(options.unit_cells);

        mc::stats::BlockAverage loading, energy, solvation, normal;
        mc::DensityProfile profile(0.0, height_A, 96, mc::ProfileBasis::site,
                                   sampler.system().species_id());
        auto& statistics = checkpointing.statistics;
        statistics.add("gLOD", loading).add("gENE", energy).add("gSOL", solvation);
        statistics.add("gNOR", normal).add("gPRF", profile);
        auto& identity = checkpointing.identity;
        identity = examples::slit_run_identity(options, run);
        identity.add("height_A", height_A);
        identity.add("trials", trials);
        identity.add("pressures", pressures);
        checkpointing.resume(sampler);
        const std::uint64_t done = sampler.moves_done();
        const std::uint64_t equilibrate = examples::phase_moves_left(0, run.equilibrate, done);
        const std::uint64_t production =
            examples::phase_moves_left(run.equilibrate, run.moves, done);

        examples::MoveProgress progress("gcmc_slit", equilibrate + production, !run.json);
        if (done <= run.equilibrate)
            sampler.equilibrate(equilibrate, [&](const auto& s) {
                progress(s);
                checkpointing.periodic(s);
            });

        const std::clock_t start = std::clock();
        sampler.run(production, [&](const auto& s) {
            progress(s);
            loading.add(static_cast<double>(s.system().molecule_count()) * per_cell);
            energy.add(s.energy_K());
            if (s.moves_done() % 1000 == 0) {
                profile.sample(s.system().model());
                if (pressures) {
                    solvation.add(s.system().model().solvation_pressure_Pa());
                    normal.add(mc::scaled_normal_pressure_Pa(s.system(), options.temperature_K));
                }
            }
            checkpointing.periodic(s);
        });
        const double cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;

        nlohmann::json out;
        options.add_json(out, ensemble);
        out["height_A"] = height_A;
        out["pressure_Pa"] = options.fugacity_given() ? nlohmann::json(nullptr)
                                                      : nlohmann::json(options.pressure_Pa);
        out["unit_cells"] = options.unit_cells;
        examples::Averages averages("gcmc_slit", run.moves);
        averages.put(out, "loading_per_unit_cell", "loading_error", loading);
        averages.put(out, "energy", "energy_error", energy);
        out["energy_drift"] = sampler.energy_drift_K();
        if (pressures) {
            averages.put(out, "solvation_pressure_Pa", "solvation_pressure_error", solvation, 1000);
            averages.put(out, "normal_pressure_Pa", "normal_pressure_error", normal, 1000);
        }
        nlohmann::json acceptance;
        for (std::size_t i = 0; i < decltype(sampler)::move_count; ++i)
            if (sampler.counters()[i].attempted > 0)
                acceptance[std::string(decltype(sampler)::Set::names[i])] =
                    sampler.counters()[i].acceptance();
        out["acceptance"] = acceptance;
        out["moves_per_second"] = averages.value_or_null(production > 0 && cpu_s > 0.0,
                                                         static_cast<double>(production) / cpu_s);
        out["model"] = options.model_description(trials);
        examples::OutputWrites writes("gcmc_slit");
        if (!plot.empty() && profile.samples() > 0) {
            examples::Series s{"site density", {}, {}};
            for (std::size_t b = 0; b < profile.bins(); ++b) {
                s.x.push_back(profile.z_A(b));
                s.y.push_back(profile.density_per_A3(b));
            }
            char title[96];
            std::snprintf(title, sizeof title, "%s in a %.2f Å slit, %.0f K, f = %.4g Pa",
                          species.c_str(), height_A, options.temperature_K, ensemble.fugacity_Pa());
            writes.attempt([&] { examples::plot_png(plot, title, "z [Å]", "sites per Å^3", {s}); });
        }
        const std::string unsaved = checkpointing.finish(sampler); // results printed anyway
        averages.warn();
        using A = examples::Averages;
        if (run.json)
            std::cout << out.dump() << "\n";
        else
            std::printf("loading = %s +- %s molecules per unit cell (f = %.6g Pa), %s moves/s\n",
                        A::text(out["loading_per_unit_cell"], "%.4f").c_str(),
                        A::text(out["loading_error"], "%.4f").c_str(), ensemble.fugacity_Pa(),
                        A::text(out["moves_per_second"], "%.0f").c_str());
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
