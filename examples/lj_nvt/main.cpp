// Lennard-Jones fluid in NVT (reduced units), the reference case of the NIST Standard Reference
// Simulation Website: mean energy per particle and pressure with block-average errors.
#include "asperity/mc.hpp"
#include "asperity/mc/lj_bulk.hpp"
#include "example_support.hpp"
#include "mc_run_options.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

using namespace asperity;

int main(int argc, char** argv) {
    CLI::App app{"LJ fluid NVT Monte Carlo (reduced units; NIST SRSW reference conditions)"};
    double temperature = 0.85, density = 0.776, cutoff = 3.0;
    std::string tail = "on";
    std::size_t n = 500;
    examples::RunOptions run;
    app.add_option("--temperature", temperature, "T* = k_B T / epsilon");
    app.add_option("--density", density, "rho* = N sigma^3 / V");
    app.add_option("--cutoff", cutoff, "r_c* (truncated, not shifted)");
    app.add_option("--tail", tail, "analytic tail corrections: on|off")
        ->check(CLI::IsMember({"on", "off"}));
    app.add_option("--n", n, "number of particles")->check(examples::PositiveCount);
    run.add_to(app, "moves discarded (step size tuned)");
    CLI11_PARSE(app, argc, argv);
    try {
        examples::check_fits_in_memory("--n", static_cast<double>(n), 3 * sizeof(double));
        check::positive("density", density, "rho*"); // before the step size is set from it
        mc::Translation translation;
        translation.step.set_maximum(0.5 * std::cbrt(static_cast<double>(n) / density));
        mc::Sampler sampler(mc::Canonical(temperature),
                            mc::MoveSet<mc::Translation>({1.0}, translation),
                            mc::lj_bulk(n, density, cutoff, tail == "on"), run.seed);
        examples::MoveProgress progress("lj_nvt", run.equilibrate + run.moves, !run.json);
        sampler.equilibrate(run.equilibrate, progress);
        // Sample once per sweep (N moves): the virial costs O(N^2).
        mc::stats::BlockAverage energy, pressure;
        sampler.run(run.moves, [&](const auto& s) {
            progress(s);
            if (s.moves_done() % n != 0)
                return;
            energy.add(s.energy_K() / static_cast<double>(n));
            pressure.add(mc::one_site_pressure(s.system(), temperature));
        });
        nlohmann::json out;
        out["temperature"] = temperature;
        out["density"] = density;
        out["cutoff"] = cutoff;
        out["tail"] = tail;
        out["n"] = n;
        // Sampled once per sweep: a run shorter than --n moves has no sample (null, a warning).
        examples::Averages averages("lj_nvt", run.moves);
        averages.put(out, "energy_per_particle", "energy_error", energy, n);
        averages.put(out, "pressure", "pressure_error", pressure, n);
        const auto& counter = sampler.counters()[0];
        out["acceptance"] = averages.value_or_null(counter.attempted > 0, counter.acceptance());
        out["step_size"] = sampler.moves().get<0>().step.value();
        out["energy_drift"] = sampler.energy_drift_K() / static_cast<double>(n);
        averages.warn();
        using A = examples::Averages;
        if (run.json)
            std::cout << out.dump() << "\n";
        else
            std::printf("U/N = %s +- %s, P = %s +- %s (acceptance %s)\n",
                        A::text(out["energy_per_particle"], "%.5f").c_str(),
                        A::text(out["energy_error"], "%.5f").c_str(),
                        A::text(out["pressure"], "%.5f").c_str(),
                        A::text(out["pressure_error"], "%.5f").c_str(),
                        A::text(out["acceptance"], "%.3f").c_str());
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 1;
    }
    return 0;
}
