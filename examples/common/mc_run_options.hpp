#pragma once
// Shared by the Monte Carlo example programs (lj_nvt, gcmc_slit, grand_isostress): the command
// line options of a run and of a slit with its reservoir, the averages of the results (null
// without samples, with a warning), and a progress line counted in moves. Not part of the
// library.
#include "asperity/mc/alkane_slit.hpp"
#include "asperity/mc/ensemble/grand_canonical.hpp"
#include "asperity/mc/stats/block_average.hpp"
#include "example_support.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace asperity::examples {

/// --equilibrate, --moves, --seed, --json.
struct RunOptions {
    std::uint64_t equilibrate = 200000;
    std::uint64_t moves = 1000000;
    std::uint64_t seed = 1;
    bool json = false;

    void add_to(CLI::App& app, const std::string& equilibrate_help) {
        app.add_option("--equilibrate", equilibrate, equilibrate_help)->check(examples::Count);
        app.add_option("--moves", moves, "production moves")->check(examples::Count);
        app.add_option("--seed", seed, "random seed")->check(examples::Count);
        app.add_flag("--json", json, "print one JSON line of results");
    }
};

/// An n-alkane slit in contact with a reservoir: --species, --temperature [K], --pressure [Pa]
/// (fugacity by Peng-Robinson), --fugacity [Pa] (overrides --pressure when > 0), --unit-cells,
/// --cutoff [Å] (every LJ term truncated there, not shifted; the seed is silent, 12 Å default).
struct SlitOptions {
    std::string species = "pentane";
    double temperature_K = 300.0;
    double pressure_Pa = 1.0e4;
    double fugacity_Pa = 0.0;
    std::size_t unit_cells = 1;
    double cutoff_A = 12.0;

    void add_to(CLI::App& app) {
        app.add_option("--species", species, "ethane ... pentadecane");
        app.add_option("--temperature", temperature_K, "temperature [K]");
        app.add_option("--pressure", pressure_Pa,
                       "reservoir pressure [Pa] (fugacity by Peng-Robinson)");
        app.add_option("--fugacity", fugacity_Pa, "reservoir fugacity [Pa] (overrides --pressure)")
            ->check(CLI::Validator(
                [](const std::string& text) -> std::string {
                    double f = 0.0;
                    try {
                        f = std::stod(text);
                    } catch (const std::exception&) {
                    }
                    return std::isfinite(f) && f > 0.0
                               ? std::string()
                               : "must be a finite fugacity > 0 [Pa], not '" + text + "'";
                },
                "FUGACITY>0", "FUGACITY"));
        app.add_option("--unit-cells", unit_cells, "slit unit cells of 34.104 x 39.380 Å")
            ->check(examples::PositiveCount);
        app.add_option("--cutoff", cutoff_A,
                       "LJ truncation radius [Å] of every term (not shifted; at most half the "
                       "smallest lateral cell length)");
    }
    [[nodiscard]] bool fugacity_given() const { return fugacity_Pa > 0.0; }
    [[nodiscard]] mc::GrandCanonical reservoir() const {
        return fugacity_given()
                   ? mc::GrandCanonical(temperature_K, fugacity_Pa)
                   : mc::GrandCanonical::from_pressure(species, temperature_K, pressure_Pa);
    }
    /// The seed's slit (mc::alkane_slit) of height_A [Å] between the inner carbon layers. The
    /// unit cells and the cut-off are checked first: the wall grids of a cut-off too long for
    /// the cell took minutes to tabulate before the system refused it.
    [[nodiscard]] mc::AlkaneSlit slit(double height_A) const {
        // A filled slit holds ~10 molecules per unit cell: 1e9 cells would not fit in memory,
        // and the cell layout is found by trial division up to sqrt(unit_cells).
        check::in_range("unit_cells", static_cast<double>(unit_cells), 1.0, 1e9);
        const auto [cells_x, cells_y] = mc::slit_cell_layout(unit_cells);
        const double half_cell =
            0.5 * std::min(static_cast<double>(cells_x) * mc::GraphiteSlit::unit_cell_x_A(),
                           static_cast<double>(cells_y) * mc::GraphiteSlit::unit_cell_y_A());
        if (!(cutoff_A > 0.0 && cutoff_A <= half_cell)) {
            std::ostringstream range;
            range << "(0, " << half_cell << "] Å: at most half the smallest lateral length of the "
                  << cells_x << " x " << cells_y
                  << " unit-cell slit (more --unit-cells allow more)";
            throw InvalidParameter("cutoff_A", cutoff_A, range.str());
        }
        return mc::alkane_slit(species, height_A, unit_cells, cutoff_A);
    }
    /// The keys every reservoir example prints: species, temperature_K, fugacity [Pa] of the
    /// ensemble `used` (made by reservoir()).
    void add_json(nlohmann::json& out, const mc::GrandCanonical& used) const {
        out["species"] = species;
        out["temperature_K"] = temperature_K;
        out["fugacity"] = used.fugacity_Pa();
        out["cutoff_A"] = cutoff_A;
    }
    /// The model line of the JSON output.
    [[nodiscard]] std::string model_description(std::size_t trials) const {
        std::ostringstream m;
        m << "LJ truncated at " << cutoff_A
          << " Å, not shifted, no tail correction; graphite grids; k = " << trials;
        return m.str();
    }
};

/// The averages of a run's JSON line. A run too short to sample a quantity reports null, never
/// 0 +- 0: the mean is null without a sample, the error (and a spread) without two; warn()
/// then names each such key on stderr. The exit code stays 0: the run did what it was asked.
class Averages {
public:
    /// `production_moves`: the --moves of the run, quoted in the warning.
    Averages(std::string program, std::uint64_t production_moves)
        : program_(std::move(program)), moves_(production_moves) {}

    /// out[mean_key] and out[error_key] of `a`, sampled every `every` production moves.
    void put(nlohmann::json& out, const std::string& mean_key, const std::string& error_key,
             const mc::stats::BlockAverage& a, std::uint64_t every = 1) {
        out[mean_key] = value_or_null(a.count() > 0, a.mean());
        out[error_key] = value_or_null(a.count() > 1, a.error());
        if (a.count() < 2)
            missing_.push_back(
                mean_key + (a.count() == 0 ? " has no sample" : " has 1 sample") +
                " (sampled every " +
                (every == 1 ? "production move" : std::to_string(every) + " production moves") +
                ", --moves " + std::to_string(moves_) + ")");
    }
    /// out[key] = the standard deviation of the samples of `a` (null with fewer than two).
    static void put_spread(nlohmann::json& out, const std::string& key,
                           const mc::stats::BlockAverage& a) {
        out[key] = value_or_null(a.count() > 1, std::sqrt(a.variance()));
    }
    [[nodiscard]] static nlohmann::json value_or_null(bool defined, double value) {
        return defined ? nlohmann::json(value) : nlohmann::json(nullptr);
    }
    /// `value` printed with `format` ("%.5f"), or "none" when null.
    [[nodiscard]] static std::string text(const nlohmann::json& value, const char* format) {
        if (value.is_null())
            return "none";
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, format, value.get<double>());
        return buffer;
    }
    /// Prints "<program>: warning: <key> has no sample (...): reported as null" for each.
    void warn() const {
        for (const auto& m : missing_)
            std::fprintf(stderr, "%s: warning: %s: reported as null\n", program_.c_str(),
                         m.c_str());
    }

private:
    std::string program_;
    std::uint64_t moves_;
    std::vector<std::string> missing_;
};

/// A progress line counted in moves; pass it (by reference) as a sampler callback.
class MoveProgress {
public:
    MoveProgress(std::string label, std::uint64_t total_moves, bool enabled)
        : line_(std::move(label), static_cast<double>(total_moves), enabled) {}
    template <class Sampler>
    void operator()(const Sampler&) {
        line_.update(static_cast<double>(++done_));
    }

private:
    ProgressLine line_;
    std::uint64_t done_ = 0;
};

} // namespace asperity::examples
