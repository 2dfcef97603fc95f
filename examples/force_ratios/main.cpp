// examples/force_ratios: Table 1.4 of the seed, the dimensionless force ratios (1.22)-(1.27)
// for particles from 1 mm down to 10 nm with Table 1.3's properties (glass in air), and the
// adhesion-paradox size of ch. 1 §IV.C for both forms of Hamaker's force.
//
//   force_ratios                      # the table, exact values next to the seed's powers
//   force_ratios --fluid-viscosity 1e-3 --sizes 1e-4 1e-6 --csv water.csv --json
#include "asperity/dem/scenario/force_ratios.hpp"

#include "example_support.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

namespace scenario = asperity::dem::scenario;

struct Row {
    const char* name;  ///< JSON and CSV key
    const char* label; ///< the seed's row label
    double scenario::ForceRatios::*ratio;
    std::array<int, 6> seed_exponent; ///< Table 1.4 as printed
};
constexpr std::array<Row, 6> rows{{
    {"gravity_viscous",
     "grav./vis.",
     &scenario::ForceRatios::gravity_viscous,
     {5, 3, 1, -1, -3, -5}},
    {"inertial_viscous",
     "inert./vis.",
     &scenario::ForceRatios::inertial_viscous,
     {3, 2, 1, 0, -1, -2}},
    {"gravity_inertial",
     "grav./inert.",
     &scenario::ForceRatios::gravity_inertial,
     {2, 1, 0, -1, -2, -3}},
    {"adhesive_viscous", "adh./vis.", &scenario::ForceRatios::adhesive_viscous, {2, 2, 2, 2, 2, 2}},
    {"adhesive_inertial",
     "adh./inert.",
     &scenario::ForceRatios::adhesive_inertial,
     {-1, 0, 1, 2, 3, 4}},
    {"adhesive_gravity",
     "adh./grav.",
     &scenario::ForceRatios::adhesive_gravity,
     {-3, -1, 1, 3, 5, 7}},
}};
const std::vector<double> table_sizes{1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};

int floor_exponent(double x) {
    return static_cast<int>(std::floor(std::log10(x)));
}
int nearest_exponent(double x) {
    return static_cast<int>(std::lround(std::log10(x)));
}

} // namespace

int main(int argc, char** argv) {
    scenario::ForceRatioMaterial m;
    scenario::AdhesionParadoxInput paradox;
    std::vector<double> sizes = table_sizes;
    std::string csv;
    bool json = false;
    CLI::App app{"Dimensionless force ratios (1.22)-(1.27), Table 1.4, and the adhesion-paradox "
                 "size (ch. 1 §IV.C); SI units, defaults from Table 1.3 (glass in air)."};
    app.add_option("--sizes", sizes,
                   "particle sizes R [m] of (1.22)-(1.27) (Table 1.4's 'diameters')")
        ->capture_default_str();
    app.add_option("--density", m.density, "solid density rho [kg/m^3], > 0")
        ->capture_default_str();
    app.add_option("--fluid-viscosity", m.fluid_viscosity, "fluid viscosity eta [Pa s], > 0")
        ->capture_default_str();
    app.add_option("--surface-energy", m.surface_energy, "solid surface energy gamma [J/m^2], > 0")
        ->capture_default_str();
    app.add_option("--roughness-factor", m.roughness_factor, "surface roughness factor f_r, > 0")
        ->capture_default_str();
    app.add_option("--gravity", m.gravity, "gravitational acceleration g [m/s^2], > 0")
        ->capture_default_str();
    app.add_option("--velocity", m.velocity, "characteristic velocity v [m/s], > 0")
        ->capture_default_str();
    app.add_option("--hamaker-constant", paradox.hamaker_constant,
                   "Hamaker constant A [J] of the paradox size, > 0")
        ->capture_default_str();
    app.add_option("--separation", paradox.separation,
                   "contact separation z0 [m] of the paradox size, > 0")
        ->capture_default_str();
    app.add_option("--csv", csv, "write the ratios to FILE (one row per size)")
        ->check(asperity::examples::OutputFile);
    app.add_flag("--json", json, "print one JSON line: the rows and the paradox sizes");
    CLI11_PARSE(app, argc, argv);

    asperity::examples::OutputWrites writes("force_ratios");
    try {
        paradox.density = m.density;
        paradox.gravity = m.gravity;
        m.validate();
        std::vector<scenario::ForceRatios> ratios;
        for (const double size : sizes)
            ratios.push_back(scenario::force_ratios(m, size));
        const double d_derivative =
            scenario::adhesion_paradox_diameter(paradox, scenario::HamakerForm::derivative_of_1_30);
        const double d_printed =
            scenario::adhesion_paradox_diameter(paradox, scenario::HamakerForm::printed_1_31);
        // The seed's powers apply to Table 1.3's material at Table 1.4's sizes only.
        const scenario::ForceRatioMaterial table_material;
        const bool seed_table = sizes == table_sizes && m.density == table_material.density &&
                                m.fluid_viscosity == table_material.fluid_viscosity &&
                                m.surface_energy == table_material.surface_energy &&
                                m.roughness_factor == table_material.roughness_factor &&
                                m.gravity == table_material.gravity &&
                                m.velocity == table_material.velocity;

        if (!csv.empty()) {
            std::vector<asperity::examples::Series> series;
            for (const auto& row : rows) {
                asperity::examples::Series s{row.name, sizes, {}};
                for (const auto& r : ratios)
                    s.y.push_back(r.*row.ratio);
                series.push_back(std::move(s));
            }
            writes.attempt([&] {
                asperity::examples::write_file_atomically(
                    csv, asperity::examples::csv_text("size_m", series));
            });
        }
        if (json) {
            nlohmann::json out;
            out["material"] = {{"density", m.density},
                               {"fluid_viscosity", m.fluid_viscosity},
                               {"surface_energy", m.surface_energy},
                               {"roughness_factor", m.roughness_factor},
                               {"gravity", m.gravity},
                               {"velocity", m.velocity}};
            out["rows"] = nlohmann::json::array();
            for (std::size_t c = 0; c < sizes.size(); ++c) {
                nlohmann::json row = {{"size", sizes[c]}};
                for (const auto& r : rows) {
                    row[r.name] = ratios[c].*r.ratio;
                    if (seed_table)
                        row[std::string(r.name) + "_seed_exponent"] = r.seed_exponent[c];
                }
                out["rows"].push_back(row);
            }
            out["hamaker_constant"] = paradox.hamaker_constant;
            out["separation"] = paradox.separation;
            out["paradox_diameter_derivative_1_30"] = d_derivative;
            out["paradox_diameter_printed_1_31"] = d_printed;
            std::cout << out.dump() << '\n';
        } else {
            std::printf("Dimensionless force ratios (1.22)-(1.27); R = particle size [m]\n%-13s",
                        "ratio");
            for (const double size : sizes)
                std::printf(" %18.3g", size);
            std::printf("\n");
            int marked = 0;
            for (const auto& row : rows) {
                std::printf("%-13s", row.label);
                for (std::size_t c = 0; c < sizes.size(); ++c) {
                    const double x = ratios[c].*row.ratio;
                    if (seed_table) {
                        // The seed prints 10^floor(log10 x); '*' where the nearest power differs.
                        const int seed = row.seed_exponent[c];
                        const bool differs = nearest_exponent(x) != seed;
                        marked += differs;
                        std::printf(" %9.3g (10^%-2d)%s", x, seed,
                                    floor_exponent(x) != seed ? "!"
                                    : differs                 ? "*"
                                                              : " ");
                    } else {
                        std::printf(" %18.4g", x);
                    }
                }
                std::printf("\n");
            }
            if (seed_table)
                std::printf("(10^n): Table 1.4 as printed, which is 10^floor(log10 x) in every "
                            "cell; * = %d cells where the nearest power differs; ! = printed "
                            "power inconsistent with x\n",
                            marked);
            std::printf("\nAdhesion paradox (ch. 1 §IV.C): two touching equal spheres, A = %g J, "
                        "z0 = %g m, rho = %g kg/m^3, g = %g m/s^2\n",
                        paradox.hamaker_constant, paradox.separation, paradox.density,
                        paradox.gravity);
            std::printf("  F = A R*/(6 z0^2)  (-dW/dz of (1.30)):  diameter %.4g mm\n",
                        1e3 * d_derivative);
            std::printf("  F = A R*/(12 z0^2) ((1.31) as printed): diameter %.4g mm\n",
                        1e3 * d_printed);
            std::printf("  the seed's 1.6 mm for silica is the first form\n");
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "force_ratios: %s\n", e.what());
        return 1;
    }
    return writes.exit_code();
}
