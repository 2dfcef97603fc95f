// Adsorption isotherms of an n-alkane in the graphite slit of chapter 6 (§§III-IV.B, Figs
// 6.7-6.11), with the desorption branch for hysteresis (Fig 6.10): muVT CBMC over a list or a
// log-spaced range of reservoir pressures (fugacities by Peng-Robinson), each point starting
// from the previous point's final configuration (mc/analysis/isotherm.hpp). Prints the loading
// per slit unit cell in molecules and carbon atoms, its block error, the equilibration test's
// verdict and the speed of every point; CSV (with percent of saturation) and a PNG of loading
// vs pressure. --journal DIR records every finished point; the same command resumes a killed
// sweep there, bit-identically, recomputing nothing it finished.
#include "asperity/mc.hpp"
#include "asperity/mc/alkane_slit.hpp"
#include "asperity/mc/analysis/isotherm.hpp"
#include "asperity/thermo/peng_robinson.hpp"
#include "example_support.hpp"
#include "value_lists.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace asperity;
namespace analysis = asperity::mc::analysis;

namespace {

// --pressures P1,P2,... (strictly increasing) or --pressure-range PMIN:PMAX:N (log spaced).
std::vector<double> pressure_list(const std::string& list, const std::string& range) {
    const std::string valid = "a finite pressure > 0 [Pa]";
    if (!range.empty())
        return examples::number_range("--pressure-range", range, "PMIN", "PMAX",
                                      examples::Spacing::logarithmic, valid);
    const std::vector<double> p = examples::number_list("--pressures", list, valid);
    for (std::size_t i = 1; i < p.size(); ++i)
        if (!(p[i] > p[i - 1]))
            examples::refuse("--pressures", list, "strictly increasing pressures");
    if (p.empty())
        examples::refuse("--pressures", list, "at least one pressure");
    return p;
}

struct Preset {
    const char* species;
    double height_A, temperature_K;
    const char* range;
    std::size_t unit_cells;
    std::uint64_t equilibrate, moves;
    const char* branch;
};
// demo: the pentane step in 19.2 Å at 300 K in a few minutes on 2 cores; seed: the seed's run
// lengths (5-10 million moves per point, four unit cells, chapter 6 §III).
constexpr Preset demo{"pentane", 19.2, 300.0, "3:30000:5", 1, 30000, 50000, "both"};
constexpr Preset seed{"pentane", 19.2, 300.0, "1:60000:15", 4, 2000000, 6000000, "both"};

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Adsorption isotherms of an n-alkane in a graphite slit, with desorption "
                 "(seed chapter 6, Figs 6.7-6.11)"};
    std::string species = "pentane", pressures = "100,1000,10000", range, branch = "adsorption";
    std::string desorption_start = "last", journal_dir, csv, png = "isotherm.png", preset;
    double height_A = 19.2, temperature_K = 300.0, cutoff_A = 12.0;
    std::size_t unit_cells = 4, trials = 10, threads = 1, stop_after = 0;
    std::uint64_t equilibrate = 200000, moves = 1000000, seed_value = 1;
    bool json = false;
    app.add_option("--species", species, "ethane ... pentadecane");
    app.add_option("--height", height_A, "slit height between inner carbon layers [Å]");
    app.add_option("--temperature", temperature_K, "temperature [K]");
    auto* list = app.add_option("--pressures", pressures,
                                "reservoir pressures P1,P2,... [Pa], strictly increasing");
    app.add_option("--pressure-range", range, "PMIN:PMAX:N, N log-spaced pressures [Pa]")
        ->excludes(list);
    app.add_option("--branch", branch, "adsorption, desorption (from a filled slit) or both")
        ->check(CLI::IsMember({"adsorption", "desorption", "both"}));
    app.add_option("--desorption-start", desorption_start,
                   "last: desorb from the adsorption branch's last state (seed); fresh: from "
                   "its own top-pressure point (independent of adsorption, runs in parallel)")
        ->check(CLI::IsMember({"last", "fresh"}));
    app.add_option("--unit-cells", unit_cells, "slit unit cells of 34.104 x 39.380 Å")
        ->check(examples::PositiveCount);
    app.add_option("--cutoff", cutoff_A, "LJ truncation radius [Å] (not shifted, no tail)");
    app.add_option("--trials", trials, "CBMC trial positions per site (seed: 10)")
        ->check(examples::PositiveCount);
    app.add_option("--equilibrate", equilibrate, "moves per point before averaging (tuned)")
        ->check(examples::Count);
    app.add_option("--moves", moves, "production moves per point (>= 2)")
        ->check(examples::count_at_least(2));
    app.add_option("--seed", seed_value, "random seed")->check(examples::Count);
    app.add_option("--threads", threads,
                   "threads for independent branches (adsorption and a fresh desorption)")
        ->check(examples::PositiveCount);
    app.add_option("--journal", journal_dir,
                   "directory recording every finished point; rerun the same command to "
                   "resume a killed sweep");
    app.add_option("--stop-after", stop_after,
                   "with --journal: compute at most this many points, then stop (0: all); the "
                   "same command goes on later, e.g. under a batch time limit")
        ->check(examples::Count);
    app.add_option("--csv", csv, "CSV of the points ('' for none)")
        ->check(examples::OptionalOutputFile);
    app.add_option("--png", png, "PNG of loading vs pressure ('' for none)")
        ->check(examples::OptionalOutputFile);
    app.add_option("--preset", preset,
                   "demo (pentane, 19.2 Å, 300 K, 3 Pa-30 kPa, both branches, ~2 min) or seed (the "
                   "seed's run "
                   "lengths); options given explicitly win")
        ->check(CLI::IsMember({"demo", "seed"}));
    app.add_flag("--json", json, "print one JSON line of results");
    CLI11_PARSE(app, argc, argv);
    if (!preset.empty()) {
        const Preset& p = preset == "demo" ? demo : seed;
        const auto unset = [&](const char* name) { return app.count(name) == 0; };
        if (unset("--species"))
            species = p.species;
        if (unset("--height"))
            height_A = p.height_A;
        if (unset("--temperature"))
            temperature_K = p.temperature_K;
        if (unset("--pressures") && unset("--pressure-range"))
            range = p.range;
        if (unset("--unit-cells"))
            unit_cells = p.unit_cells;
        if (unset("--equilibrate"))
            equilibrate = p.equilibrate;
        if (unset("--moves"))
            moves = p.moves;
        if (unset("--branch"))
            branch = p.branch;
    }
    try {
        analysis::IsothermPlan plan;
        plan.temperature_K = check::positive("--temperature", temperature_K, "K");
        plan.pressures_Pa = pressure_list(pressures, range);
        std::optional<thermo::PengRobinson> eos;
        try {
            eos.emplace(species);
        } catch (const std::exception& e) {
            examples::refuse("--species", species,
                             std::string("a known n-alkane (") + e.what() + ")");
        }
        for (const double p : plan.pressures_Pa)
            plan.fugacities_Pa.push_back(eos->fugacity_Pa(temperature_K, p));
        plan.branches = branch == "adsorption"   ? analysis::Branches::adsorption
                        : branch == "desorption" ? analysis::Branches::desorption
                                                 : analysis::Branches::both;
        plan.desorption_start = desorption_start == "fresh"
                                    ? analysis::DesorptionStart::fresh
                                    : analysis::DesorptionStart::last_adsorption_state;
        plan.equilibrate_moves = equilibrate;
        plan.production_moves = moves;
        plan.seed = seed_value;
        plan.unit_cells = unit_cells;
        plan.validate();

        const mc::AlkaneSlit slit = mc::alkane_slit(species, height_A, unit_cells, cutoff_A);
        const auto make_moves = [trials](const mc::AlkaneSlit& s) {
            return mc::seed_move_mix(s.species(), trials);
        };
        CheckpointIdentity options_id;
        options_id.add("trials", trials);
        options_id.add("fugacity", "Peng-Robinson");
        std::optional<analysis::IsothermJournal> journal;
        if (!journal_dir.empty())
            journal.emplace(journal_dir, analysis::isotherm_identity(slit, plan, options_id));
        analysis::IsothermJournal* const journal_ptr = journal ? &*journal : nullptr;

        const std::uint64_t total =
            analysis::pending_points(plan, journal_ptr) * (equilibrate + moves);
        examples::ProgressLine line("isotherm", static_cast<double>(total), !json);
        std::mutex progress_mutex;
        std::uint64_t done = 0;
        const auto progress = [&](std::uint64_t m) {
            const std::lock_guard lock(progress_mutex);
            done += m;
            line.update(static_cast<double>(done));
        };
        if (stop_after > 0 && !journal)
            examples::refuse("--stop-after", std::to_string(stop_after), "0 without --journal");
        analysis::SweepOptions sweep{journal_ptr, threads};
        if (stop_after > 0)
            sweep.point_limit = stop_after;
        const auto points = analysis::run_isotherm(slit, make_moves, plan, sweep, progress);
        const std::size_t planned = [&] {
            std::size_t n = 0;
            for (const auto& chain : analysis::isotherm_chains(plan))
                n += chain.size();
            return n;
        }();
        if (points.size() < planned)
            std::fprintf(stderr,
                         "isotherm: stopped after --stop-after %zu points; %zu of %zu done, run "
                         "the same command to go on\n",
                         stop_after, points.size(), planned);

        nlohmann::ordered_json out;
        out["species"] = species;
        out["temperature"] = temperature_K;
        out["height"] = height_A;
        out["points"] = nlohmann::ordered_json::array();
        for (const auto& p : points) {
            nlohmann::ordered_json j;
            j["pressure"] = p.pressure_Pa;
            j["fugacity"] = p.fugacity_Pa;
            j["branch"] = std::string(analysis::branch_name(p.branch));
            j["loading_per_unit_cell"] = p.loading_per_unit_cell;
            j["loading_error"] = p.loading_error;
            j["carbon_per_unit_cell"] = p.carbon_per_unit_cell;
            j["equilibrated"] = p.equilibrated;
            j["moves_per_second"] = p.moves_per_second;
            out["points"].push_back(j);
        }

        examples::OutputWrites writes("isotherm");
        if (!csv.empty())
            writes.attempt([&] {
                std::string text = "branch,pressure_Pa,fugacity_Pa,loading_per_unit_cell,"
                                   "loading_error,carbon_per_unit_cell,percent_of_saturation,"
                                   "drift_z,equilibrated,moves_per_second\n";
                for (const auto& p : points) {
                    text += std::string(analysis::branch_name(p.branch));
                    for (const double v : {p.pressure_Pa, p.fugacity_Pa, p.loading_per_unit_cell,
                                           p.loading_error, p.carbon_per_unit_cell,
                                           analysis::percent_of_saturation(p, points), p.drift_z})
                        text += "," + number_text(v);
                    text += p.equilibrated ? ",true," : ",false,";
                    text += number_text(p.moves_per_second) + "\n";
                }
                examples::write_file_atomically(csv, text);
            });
        if (!png.empty())
            writes.attempt([&] {
                examples::Series up{"adsorption", {}, {}}, down{"desorption", {}, {}};
                for (const auto& p : points) {
                    auto& s = p.branch == analysis::Branch::adsorption ? up : down;
                    s.x.push_back(std::log10(p.pressure_Pa));
                    s.y.push_back(p.loading_per_unit_cell);
                }
                // The desorption branch starts from the adsorption branch's last state.
                if (!down.x.empty() && !up.x.empty() &&
                    plan.desorption_start == analysis::DesorptionStart::last_adsorption_state) {
                    down.x.insert(down.x.begin(), up.x.back());
                    down.y.insert(down.y.begin(), up.y.back());
                }
                std::vector<examples::Series> series;
                for (auto* s : {&up, &down})
                    if (!s->x.empty())
                        series.push_back(*s);
                char title[128];
                std::snprintf(title, sizeof title, "%s in a %.2f Å slit at %.0f K", species.c_str(),
                              height_A, temperature_K);
                examples::plot_png(png, title, "log_{10}(P / Pa)", "molecules per unit cell",
                                   series);
            });
        if (json)
            std::cout << out.dump() << "\n";
        else
            for (const auto& p : points)
                std::printf("%-10s P = %10.4g Pa  f = %10.4g Pa  %8.4f +- %.4f molecules "
                            "(%7.3f C) per unit cell  %5.1f %%  %s  %.0f moves/s\n",
                            analysis::branch_name(p.branch).data(), p.pressure_Pa, p.fugacity_Pa,
                            p.loading_per_unit_cell, p.loading_error, p.carbon_per_unit_cell,
                            analysis::percent_of_saturation(p, points),
                            p.equilibrated ? "equilibrated" : "DRIFTING    ", p.moves_per_second);
        return writes.exit_code();
    } catch (const std::exception& error) {
        std::fprintf(stderr, "isotherm: %s\n", error.what());
        return 1;
    }
}
