// examples/slab_adhesion: atomistic London adhesion between two gold slabs (seed ch. 1 §IV.C,
// Figures 1.5-1.8, include/asperity/dem/scenario/atomistic_slab.hpp) and its hand-off to the
// DEM van der Waals laws:
//   1. Figure 1.6: the exact force for 1 .. --layers layers each, with the fraction from the face
//      layers and from the first 10 layers;
//   2. the continuum limit: the smooth slabs' force per area against A/(6 pi D^3), D = gap - a/2,
//      and the D at which the continuum agrees;
//   3. Figure 1.8: the force against the depth of a sinusoidal roughness (period --period atomic
//      diameters), a cut-off sum with a rigorous truncation bound;
//   4. the hand-off: the effective Hamaker constant A_eff = A F(d)/F(0) of the deepest roughness
//      in the Hamaker law (3.3) for two gold spheres, beside the smooth A and Rabinovich's law
//      (1.42) with the profile's rms (d/4) and period.
//
//   slab_adhesion                       demo preset (seconds)
//   slab_adhesion --preset seed --csv out/slab --png out/slab --json
// Lengths of the atomistic part are in Å (option names say so), the DEM hand-off in SI.
// Adhesive forces of the DEM laws are negative (conventions.md); the slab sums are attractions
// reported as positive magnitudes.
#include "asperity/dem/contact/adhesion/hamaker.hpp"
#include "asperity/dem/contact/adhesion/rabinovich.hpp"
#include "asperity/dem/scenario/atomistic_slab.hpp"

#include "example_support.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace asperity;
using namespace asperity::dem::scenario;

struct Options {
    std::string preset = "demo";
    double side = 0, gap = 4.0, hamaker = 4.0e-19, cutoff = 0, period = 20.0;
    double max_depth = 20.0, depth_step = 0;
    unsigned layers = 0, rough_layers = 0, threads = 1;
    std::string rough_faces = "one";
    double sphere_radius = 5e-6, sphere_gap = dem::Hamaker::seed_min_gap;
    std::string csv, png;
    bool json = false;
};

// Fills the options the user left unset from the preset.
void apply_preset(Options& o, const CLI::App& app) {
    const bool seed = o.preset == "seed";
    auto unset = [&](const char* name) { return app.count(name) == 0; };
    if (unset("--side"))
        o.side = seed ? 400.0 : 200.0;
    if (unset("--layers"))
        o.layers = seed ? 40 : 30;
    if (unset("--rough-layers"))
        o.rough_layers = seed ? 40 : 32;
    if (unset("--cutoff"))
        o.cutoff = seed ? 30.0 : 16.0;
    if (unset("--depth-step"))
        o.depth_step = seed ? 1.0 : 4.0;
}

std::vector<double> depths_in_diameters(const Options& o) {
    check::non_negative("max_depth", o.max_depth, "atomic diameters");
    check::positive("depth_step", o.depth_step, "atomic diameters");
    std::vector<double> depths;
    for (int k = 1; k * o.depth_step <= o.max_depth * (1 + 1e-12); ++k)
        depths.push_back(k * o.depth_step);
    return depths;
}

void write_outputs(const Options& o, const LayerStudy& layers,
                   const std::vector<RoughnessPoint>& rough, double diameter,
                   examples::OutputWrites& writes) {
    examples::Series layer_force{"force_N", {}, {}};
    for (std::size_t n = 0; n < layers.force.size(); ++n) {
        layer_force.x.push_back(static_cast<double>(n + 1));
        layer_force.y.push_back(layers.force[n]);
    }
    examples::Series ratio{"ratio_to_smooth", {}, {}}, force{"force_N", {}, {}},
        bound{"truncation_bound_N", {}, {}}, low{"ratio_low", {}, {}}, high{"ratio_high", {}, {}},
        a_eff{"effective_hamaker_J", {}, {}};
    for (const auto& p : rough) {
        const double d = p.depth_angstrom / diameter;
        for (auto* s : {&ratio, &force, &bound, &low, &high, &a_eff})
            s->x.push_back(d);
        ratio.y.push_back(p.ratio_to_smooth);
        force.y.push_back(p.sum.force);
        bound.y.push_back(p.sum.truncation_bound);
        low.y.push_back(p.ratio_low);
        high.y.push_back(p.ratio_high);
        a_eff.y.push_back(p.effective_hamaker);
    }
    if (!o.csv.empty()) {
        writes.attempt([&] {
            examples::write_file_atomically(o.csv + "_layers.csv",
                                            examples::csv_text("layers", {layer_force}));
        });
        writes.attempt([&] {
            examples::write_file_atomically(
                o.csv + "_roughness.csv",
                examples::csv_text("depth_diameters", {force, bound, ratio, low, high, a_eff}));
        });
    }
    if (!o.png.empty()) {
        examples::Series nano{"London sum", layer_force.x, {}};
        for (const double f : layer_force.y)
            nano.y.push_back(1e9 * f);
        writes.attempt([&] {
            if (!examples::plot_png(o.png + "_layers.png",
                                    "Adhesion force between gold slabs (Figure 1.6)",
                                    "layers in each slab", "force [nN]", {nano}))
                std::fprintf(stderr, "slab_adhesion: gnuplot unavailable, no %s_layers.png\n",
                             o.png.c_str());
        });
        writes.attempt([&] {
            if (!examples::plot_png(
                    o.png + "_roughness.png", "Adhesion force against roughness depth (Figure 1.8)",
                    "peak-to-valley depth [atomic diameters]", "force / smooth force",
                    {{"F/F0 (centre of the bounds)", ratio.x, ratio.y},
                     {"lower bound", low.x, low.y},
                     {"upper bound", high.x, high.y}}))
                std::fprintf(stderr, "slab_adhesion: gnuplot unavailable, no %s_roughness.png\n",
                             o.png.c_str());
        });
    }
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{"London adhesion between FCC gold slabs, smooth and rough (seed ch. 1 §IV.C), "
                 "and the effective Hamaker constant handed to a DEM law."};
    app.add_option("--preset", o.preset,
                   "demo (200 Å, 30 layers, 6 depths: seconds) or seed (400 Å, 40 layers, "
                   "21 depths); explicit options override it")
        ->check(CLI::IsMember({"demo", "seed"}));
    app.add_option("--side", o.side, "lateral side of each slab [Å]");
    app.add_option("--gap", o.gap, "centre-to-centre gap between the facing layers [Å]");
    app.add_option("--hamaker", o.hamaker, "Hamaker constant of gold A [J] (default 4.0e-19)");
    app.add_option("--layers", o.layers, "largest number of layers per slab for Figure 1.6, >= 10")
        ->check(examples::PositiveCount);
    app.add_option("--rough-layers", o.rough_layers,
                   "layers per slab of the roughness series (deep enough for --max-depth)")
        ->check(examples::PositiveCount);
    app.add_option("--cutoff", o.cutoff, "pair cut-off of the roughness sums [Å]");
    app.add_option("--period", o.period, "roughness period [atomic diameters]");
    app.add_option("--max-depth", o.max_depth,
                   "deepest peak-to-valley roughness [atomic diameters]");
    app.add_option("--depth-step", o.depth_step, "roughness depth step [atomic diameters]");
    app.add_option("--rough-faces", o.rough_faces,
                   "one (a rough slab facing a smooth one) or both (peaks facing peaks)")
        ->check(CLI::IsMember({"one", "both"}));
    app.add_option("--sphere-radius", o.sphere_radius,
                   "hand-off: radius of each of two gold spheres [m]");
    app.add_option("--sphere-gap", o.sphere_gap, "hand-off: surface gap of the spheres [m]");
    app.add_option("--threads", o.threads, "threads of the roughness sums")
        ->check(examples::PositiveCount);
    app.add_option("--csv", o.csv, "write PREFIX_layers.csv and PREFIX_roughness.csv");
    app.add_option("--png", o.png, "write PREFIX_layers.png and PREFIX_roughness.png (gnuplot)");
    app.add_flag("--json", o.json, "print one JSON line of results");
    CLI11_PARSE(app, argc, argv);
    apply_preset(o, app);

    for (const auto& [prefix, suffixes] :
         {std::pair{o.csv, std::vector<std::string>{"_layers.csv", "_roughness.csv"}},
          std::pair{o.png, std::vector<std::string>{"_layers.png", "_roughness.png"}}})
        for (const auto& suffix : suffixes)
            if (!prefix.empty())
                if (const auto problem = examples::output_path_problem(prefix + suffix);
                    !problem.empty()) {
                    std::fprintf(stderr, "slab_adhesion: cannot write output: %s\n",
                                 problem.c_str());
                    return 1;
                }

    examples::OutputWrites writes("slab_adhesion");
    try {
        AtomisticSlabSetup input;
        input.side_angstrom = o.side;
        input.gap_angstrom = o.gap;
        input.hamaker_constant = o.hamaker;
        input.cutoff_angstrom = o.cutoff;
        input.roughness_period_diameters = o.period;
        input.rough_faces = o.rough_faces == "both" ? RoughFaces::both : RoughFaces::one;
        const AtomisticSlabSetup setup = AtomisticSlabSetup::make(input);
        const double diameter = 2.0 * setup.atom_radius_angstrom;
        const std::vector<double> depths = depths_in_diameters(o);
        const FccLattice lattice = setup.lattice();
        const int rough_layers = static_cast<int>(o.rough_layers);
        // the valleys must stay inside the slab: (layers - 1) a/2 >= deepest depth
        const double deepest = depths.empty() ? 0.0 : depths.back() * diameter;
        const double needed = std::ceil(deepest / lattice.layer_spacing() - 1e-9) + 1.0;
        if (rough_layers < needed)
            throw InvalidParameter("rough_layers", rough_layers,
                                   "[" + std::to_string(static_cast<int>(needed)) +
                                       ", inf): deep enough for --max-depth");
        check::in_range("layers", o.layers, 10, 100000);
        check::positive("sphere_radius", o.sphere_radius, "m");
        check::positive("sphere_gap", o.sphere_gap, "m");

        const LayerStudy layers = layer_study(setup, static_cast<int>(o.layers));
        const ContinuumComparison continuum =
            continuum_comparison(setup, static_cast<int>(o.layers));
        std::vector<double> depths_angstrom;
        for (const double d : depths)
            depths_angstrom.push_back(d * diameter);
        examples::ProgressLine progress("slab_adhesion roughness sums",
                                        static_cast<double>(depths.size() + 1), true);
        const auto rough =
            roughness_study(setup, depths_angstrom, rough_layers, static_cast<int>(o.threads),
                            [&](double done) { progress.update(done); });

        // hand-off to the DEM laws: two spheres of radius R, R* = R/2, at the gap z
        const RoughnessPoint& deepest_point = rough.back();
        const double r_eff = 0.5 * o.sphere_radius;
        const double f_smooth =
            dem::Hamaker::force_at_gap(setup.hamaker_constant, r_eff, o.sphere_gap);
        const double f_effective =
            dem::Hamaker::force_at_gap(deepest_point.effective_hamaker, r_eff, o.sphere_gap);
        const double period_m = setup.roughness_period_diameters * diameter * 1e-10;
        const double rms_m = 0.25 * deepest_point.depth_angstrom * 1e-10;
        const auto rabinovich = dem::Rabinovich::from_roughness(
            setup.hamaker_constant, rms_m, period_m, 10.0 * o.sphere_gap, o.sphere_gap);
        const double f_rabinovich = dem::Rabinovich::force_at_gap(rabinovich, r_eff, o.sphere_gap);

        write_outputs(o, layers, rough, diameter, writes);
        const FccSlab slab = setup.slab(static_cast<int>(o.layers));
        if (o.json) {
            nlohmann::json depth_list = nlohmann::json::array(),
                           ratio_list = nlohmann::json::array();
            for (const auto& p : rough) {
                depth_list.push_back(p.depth_angstrom / diameter);
                ratio_list.push_back(p.ratio_to_smooth);
            }
            const nlohmann::json line = {
                {"preset", o.preset},
                {"lattice_constant_angstrom", lattice.lattice_constant()},
                {"sites_per_row", slab.sites_per_row()},
                {"london_c_joule_angstrom6", setup.london_c()},
                {"layers", o.layers},
                {"first_pair_fraction", layers.first_pair_fraction},
                {"ten_layer_fraction", layers.ten_layer_fraction},
                {"smooth_force", layers.force.back()},
                {"smooth_force_per_area", continuum.finite_pressure},
                {"infinite_slab_force_per_area", continuum.infinite_pressure},
                {"continuum_gap_angstrom", continuum.continuum_gap},
                {"continuum_force_per_area", continuum.continuum_pressure},
                {"matching_gap_angstrom", continuum.matching_gap},
                {"roughness_depth_diameters", depth_list},
                {"roughness_ratio", ratio_list},
                {"deepest_ratio", deepest_point.ratio_to_smooth},
                {"deepest_ratio_low", deepest_point.ratio_low},
                {"deepest_ratio_high", deepest_point.ratio_high},
                {"deepest_truncation_bound", deepest_point.sum.truncation_bound},
                {"effective_hamaker", deepest_point.effective_hamaker},
                {"sphere_force_smooth", f_smooth},
                {"sphere_force_effective", f_effective},
                {"sphere_force_rabinovich", f_rabinovich}};
            std::cout << line.dump() << '\n';
        } else {
            std::printf("FCC gold: r %.3g Å, a = 2 sqrt(2) r = %.4g Å, %d x %d sites (%.4g Å), "
                        "gap %.3g Å, A %.3g J, C %.4g J Å^6\n",
                        setup.atom_radius_angstrom, lattice.lattice_constant(),
                        slab.sites_per_row(), slab.sites_per_row(), slab.side(), setup.gap_angstrom,
                        setup.hamaker_constant, setup.london_c());
            std::printf("Figure 1.6 (%u layers each): force %.5g N\n", o.layers,
                        layers.force.back());
            std::printf("  face layers alone        %.1f %% (seed: > 40 %%)\n",
                        100 * layers.first_pair_fraction);
            std::printf("  first 10 layers          %.2f %% (seed: 99 %%)\n",
                        100 * layers.ten_layer_fraction);
            std::printf(
                "continuum limit: finite slabs %.4g Pa, infinite %.4g Pa; "
                "A/(6 pi D^3) at D = gap - a/2 = %.3g Å: %.4g Pa; they agree at D = %.3g Å\n",
                continuum.finite_pressure, continuum.infinite_pressure, continuum.continuum_gap,
                continuum.continuum_pressure, continuum.matching_gap);
            std::printf(
                "Figure 1.8 (period %.3g diameters, %d layers, cut-off %.3g Å, %s rough):\n",
                setup.roughness_period_diameters, rough_layers, setup.cutoff_angstrom,
                o.rough_faces == "both" ? "both faces" : "one face");
            std::printf("  depth [diam]  force [N]      bound [N]   F/F0        [low, high]\n");
            for (const auto& p : rough)
                std::printf("  %11.3g  %-13.5g  %-10.3g  %-10.4g  [%.4g, %.4g]\n",
                            p.depth_angstrom / diameter, p.sum.force, p.sum.truncation_bound,
                            p.ratio_to_smooth, p.ratio_low, p.ratio_high);
            std::printf("hand-off: A_eff = %.4g J at depth %.3g nm; two spheres R = %.3g m at "
                        "z = %.3g m:\n",
                        deepest_point.effective_hamaker, 0.1 * deepest_point.depth_angstrom,
                        o.sphere_radius, o.sphere_gap);
            std::printf("  Hamaker (3.3), smooth A   %.5g N\n", f_smooth);
            std::printf("  Hamaker (3.3), A_eff      %.5g N\n", f_effective);
            std::printf("  Rabinovich (1.42), rms %.3g m, lambda %.3g m: %.5g N\n", rms_m, period_m,
                        f_rabinovich);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "slab_adhesion: %s\n", e.what());
        return 1;
    }
    return writes.exit_code();
}
