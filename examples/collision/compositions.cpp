// The explicit list of compositions examples/collision compiles — the meaningful ones, not the
// product of all laws — and the one-time dispatch from names to a compiled type.
#include "compositions.hpp"

#include "asperity/dem/contact.hpp"
#include "asperity/dem/contact/composition_registry.hpp"
#include "example_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string_view>
#include <tuple>
#include <type_traits>

namespace asperity::examples::collision {
namespace {

using namespace asperity::dem;

// ---- the compiled compositions: the command line names their laws (law_name.hpp) -------------
using Compositions = CompositionRegistry<
    // Hertz with the dissertation's and the peers' damping and friction (chapters 1-3)
    Contact<Hertz>, Contact<Hertz, NoDamping, HistorySpring>, Contact<Hertz, NoDamping, Mindlin>,
    Contact<Hertz, NoDamping, MindlinRescale>, Contact<Hertz, Viscoelastic>,
    Contact<Hertz, Viscoelastic, HistorySpring>, Contact<Hertz, Viscoelastic, Mindlin>,
    Contact<Hertz, Viscoelastic, MindlinRescale>, Contact<Hertz, LinearDamping>,
    Contact<Hertz, LinearDamping, HistorySpring>, Contact<Hertz, RestitutionDamping>,
    Contact<Hertz, RestitutionDamping, HistorySpring>, Contact<Hertz, RestitutionDamping, Mindlin>,
    Contact<Hertz, RestitutionDamping, MindlinRescale>,
    // Hertz with surface forces acting across the gap and in contact (chapter 1 §IV, chapter 3)
    Contact<Hertz, NoDamping, Frictionless, Hamaker>,
    Contact<Hertz, Viscoelastic, HistorySpring, Hamaker>,
    Contact<Hertz, NoDamping, Frictionless, CapillaryBridge>,
    Contact<Hertz, Viscoelastic, HistorySpring, CapillaryBridge>,
    Contact<Hertz, NoDamping, Frictionless, Rumpf>,
    Contact<Hertz, Viscoelastic, HistorySpring, Rumpf>,
    Contact<Hertz, NoDamping, Frictionless, Rabinovich>,
    Contact<Hertz, Viscoelastic, HistorySpring, Rabinovich>,
    Contact<Hertz, NoDamping, Frictionless, LianCapillaryBridge>,
    Contact<Hertz, Viscoelastic, HistorySpring, LianCapillaryBridge>,
    // linear spring-dashpot, as users of the peer codes know it
    Contact<LinearSpring>, Contact<LinearSpring, LinearDamping>,
    Contact<LinearSpring, LinearDamping, HistorySpring>,
    Contact<LinearSpring, RestitutionDamping, HistorySpring>,
    // DMT (1.40)
    Contact<Dmt>, Contact<Dmt, Viscoelastic, HistorySpring>,
    // JKR, Thornton-Yin and Hamaker jump-in, with and without hysteresis (chapter 4)
    Contact<Jkr>, Contact<Jkr, NoDamping, ThorntonYin>,
    Contact<Jkr, NoDamping, Frictionless, HamakerPreContact>,
    Contact<Jkr, NoDamping, ThorntonYin, HamakerPreContact>, Contact<Jkr, Viscoelastic>,
    Contact<Jkr, Viscoelastic, ThorntonYin>, Contact<JkrHysteretic>,
    Contact<JkrHysteretic, NoDamping, ThorntonYin>,
    Contact<JkrHysteretic, NoDamping, Frictionless, HamakerPreContact>,
    Contact<JkrHysteretic, NoDamping, ThorntonYin, HamakerPreContact>>;

// ---- material of the pair ------------------------------------------------------------------
struct Pair {
    double r_eff; // R* [m]
    double m_eff; // m* [kg]
    double e_eff; // E* [Pa] (from --kn when given: E* = 3 K_n / (4 sqrt(R*)))
    double g_eff; // G* [Pa]
    bool wall;
};

/// The wall's material: rigid unless --wall-youngs gives it one (--wall-poisson defaults to
/// --poisson, --wall-shear-modulus to E_w / (2 (1 + nu_w))).
WallMaterial wall_material_of(const Options& o) {
    if (!o.wall_youngs) {
        if (o.wall_poisson)
            throw InvalidParameter("wall_poisson", *o.wall_poisson,
                                   "only with --wall-youngs (the wall is rigid without it)");
        if (o.wall_shear_modulus)
            throw InvalidParameter("wall_shear_modulus", *o.wall_shear_modulus,
                                   "only with --wall-youngs (the wall is rigid without it)");
        return rigid;
    }
    const double nu = o.wall_poisson.value_or(o.poisson);
    if (o.wall_shear_modulus)
        return Elastic::with_shear_modulus(
            check::positive("wall_youngs", *o.wall_youngs, "Pa"),
            check::in_range("wall_poisson", nu, 0.0, 0.5, true),
            check::positive("wall_shear_modulus", *o.wall_shear_modulus, "Pa"));
    return Elastic::isotropic(check::positive("wall_youngs", *o.wall_youngs, "Pa"),
                              check::in_range("wall_poisson", nu, 0.0, 0.5, true));
}

Pair pair_of(const Options& o) {
    const bool wall = o.target == "wall";
    const Elastic m = o.shear_modulus
                          ? Elastic::with_shear_modulus(o.youngs, o.poisson, *o.shear_modulus)
                          : Elastic::isotropic(o.youngs, o.poisson);
    check::positive("radius", o.radius, "m");
    check::positive("density", o.density, "kg/m^3");
    if (!wall && (o.wall_youngs || o.wall_poisson || o.wall_shear_modulus))
        throw std::invalid_argument("--wall-youngs, --wall-poisson and --wall-shear-modulus "
                                    "need --target wall");
    const double mass = 4.0 / 3.0 * std::numbers::pi * std::pow(o.radius, 3) * o.density;
    // Against the wall R* = R and m* = m, and E*, G* those of the sphere's material against the
    // wall's (1.4, 4.3, 4.4): rigid by default, E* = E/(1 - nu^2), G* = G/(2 - nu).
    Pair p = wall ? Pair{o.radius, mass, 0.0, 0.0, true}
                  : Pair{0.5 * o.radius, 0.5 * mass, effective_youngs_modulus(m, m),
                         effective_shear_modulus(m, m), false};
    if (wall) {
        const WallMaterial w = wall_material_of(o);
        p.e_eff = effective_youngs_modulus(m, w);
        p.g_eff = effective_shear_modulus(m, w);
    }
    if (o.kn && o.normal != "linear")
        p.e_eff = 3.0 * check::positive("kn", *o.kn, "N m^-3/2") / (4.0 * std::sqrt(p.r_eff));
    return p;
}

double release_rate_loading(const Options& o) {
    if (o.gamma_a)
        return *o.gamma_a;
    if (o.gamma)
        return 2.0 * *o.gamma;
    throw std::invalid_argument("this normal law needs --gamma (per surface) or --gamma-a");
}

double required(const std::optional<double>& value, const char* flag, const char* why) {
    if (!value)
        throw std::invalid_argument(std::string(why) + " needs " + flag);
    return *value;
}

// ---- parameters of each law from the options ------------------------------------------------
template <class Law>
struct Make;

template <>
struct Make<Hertz> {
    static Hertz::params from(const Options& o, const Pair& p) {
        return o.kn ? Hertz::from_stiffness(*o.kn) : Hertz::from_modulus(p.e_eff);
    }
};
template <>
struct Make<LinearSpring> {
    static LinearSpring::params from(const Options& o, const Pair&) {
        return LinearSpring::from_stiffness(required(o.kn, "--kn [N/m]", "--normal linear"));
    }
};
template <>
struct Make<Jkr> {
    static Jkr::params from(const Options& o, const Pair& p) {
        return Jkr::from_energy_release_rate(p.e_eff, release_rate_loading(o),
                                             o.adhesion == "hamaker-jkr");
    }
};
template <>
struct Make<JkrHysteretic> {
    static JkrHysteretic::params from(const Options& o, const Pair& p) {
        return JkrHysteretic::from_energy_release_rates(
            p.e_eff, release_rate_loading(o), required(o.gamma_r, "--gamma-r", "--hysteresis"),
            o.naive_switch ? JkrHysteretic::SwitchRule::naive
                           : JkrHysteretic::SwitchRule::pinned_radius,
            o.adhesion == "hamaker-jkr");
    }
};
template <>
struct Make<Dmt> {
    static Dmt::params from(const Options& o, const Pair& p) {
        const double gamma = 0.5 * release_rate_loading(o);
        return o.kn ? Dmt::from_stiffness(*o.kn, gamma) : Dmt::from_modulus(p.e_eff, gamma);
    }
};
template <>
struct Make<NoDamping> {
    static NoDamping::params from(const Options&, const Pair&) { return {}; }
};
template <>
struct Make<Viscoelastic> {
    static Viscoelastic::params from(const Options& o, const Pair&) {
        return Viscoelastic::from_coefficient(o.kd.value_or(380.0));
    }
};
template <>
struct Make<LinearDamping> {
    static LinearDamping::params from(const Options& o, const Pair&) {
        return LinearDamping::from_coefficient(required(o.kd, "--kd [N s/m]", "--damping linear"));
    }
};
template <>
struct Make<RestitutionDamping> {
    static RestitutionDamping::params from(const Options& o, const Pair&) {
        const double e = required(o.restitution, "--restitution", "--damping restitution");
        return o.normal == "linear" ? RestitutionDamping::for_linear_spring(e)
                                    : RestitutionDamping::for_hertz(e);
    }
};
template <>
struct Make<Frictionless> {
    static Frictionless::params from(const Options&, const Pair&) { return {}; }
};
template <>
struct Make<HistorySpring> {
    static HistorySpring::params from(const Options& o, const Pair&) {
        return HistorySpring::from_stiffness(o.kt.value_or(4.34e5), o.mu);
    }
};
template <>
struct Make<Mindlin> {
    static Mindlin::params from(const Options& o, const Pair& p) {
        return o.kt ? Mindlin::from_stiffness(*o.kt, o.mu)
                    : Mindlin::from_shear_modulus(p.g_eff, o.mu);
    }
};
template <> // the same parameters (K_t or G*, mu) as Mindlin
struct Make<MindlinRescale> : Make<Mindlin> {};
template <>
struct Make<ThorntonYin> {
    static ThorntonYin::params from(const Options& o, const Pair& p) {
        return ThorntonYin::from_moduli(p.e_eff, p.g_eff, o.mu);
    }
};
template <>
struct Make<NoAdhesion> {
    static NoAdhesion::params from(const Options&, const Pair&) { return {}; }
};
template <>
struct Make<Hamaker> {
    static Hamaker::params from(const Options& o, const Pair&) {
        return Hamaker::from_constant(o.hamaker, o.adhesion_cutoff);
    }
};
template <>
struct Make<HamakerPreContact> {
    static HamakerPreContact::params from(const Options& o, const Pair&) {
        return HamakerPreContact::from_energy_release_rate(release_rate_loading(o),
                                                           o.adhesion_cutoff);
    }
};
template <>
struct Make<CapillaryBridge> {
    static CapillaryBridge::params from(const Options& o, const Pair&) {
        return CapillaryBridge::from_liquid(
            o.surface_tension, o.contact_angle_degrees * std::numbers::pi / 180.0, o.liquid_volume);
    }
};
template <>
struct Make<LianCapillaryBridge> {
    static LianCapillaryBridge::params from(const Options& o, const Pair& p) {
        return LianCapillaryBridge::from_liquid(o.surface_tension,
                                                o.contact_angle_degrees * std::numbers::pi / 180.0,
                                                o.liquid_volume, p.r_eff);
    }
};
template <>
struct Make<Rumpf> {
    static Rumpf::params from(const Options& o, const Pair&) {
        return Rumpf::from_asperity(o.hamaker, o.asperity_radius, o.adhesion_cutoff);
    }
};
template <>
struct Make<Rabinovich> {
    static Rabinovich::params from(const Options& o, const Pair&) {
        return Rabinovich::from_roughness(o.hamaker, o.rms_roughness, o.asperity_spacing,
                                          o.adhesion_cutoff);
    }
};

/// How much finer than t_c / --steps-per-contact the step is: 10 where the force jumps (JKR
/// making and breaking contact, Hamaker jump-in); 20 with RestitutionDamping, whose dashpot sees
/// the half-step velocity, an O(C omega dt) error in e (1000 steps per contact: 1.1 % at
/// e = 0.05 on a linear spring; 20000: < 1.2e-4 from e = 0.05 to 0.95, so the run returns the
/// requested e to 1e-3).
template <class Model>
constexpr double refinement() {
    if (Model::normal_law::is_adhesive)
        return 10.0;
    return std::is_same_v<typename Model::damping_law, RestitutionDamping> ? 20.0 : 1.0;
}

/// The shortest time of the collision [s]: the Hertz contact time at the normal impact speed
/// (or pi sqrt(m*/k) for a linear spring), and for two spheres the time their relative path, a
/// straight line at the impact angle, stays within touching distance 2R: the chord 2 (2R)
/// cos(angle) / speed. Near grazing the chord is far the shorter (89.999 degrees at 1 m/s:
/// 4.2e-8 s against t_c = 9e-5 s), and a step from t_c alone would put the whole contact in one
/// or two steps (and report e = 1.79 for an elastic pair).
template <class Model>
double contact_time(const Options& o, const Pair& p) {
    check::in_range("angle", o.angle_degrees, 0.0, 90.0, true);
    const double cos_angle = std::cos(o.angle_degrees * std::numbers::pi / 180.0);
    const double v_n = o.speed * cos_angle;
    const double t_c =
        std::is_same_v<typename Model::normal_law, LinearSpring>
            ? std::numbers::pi * std::sqrt(p.m_eff / *o.kn)
            : hertz_contact_time(p.m_eff, p.r_eff, p.e_eff, check::positive("speed", v_n, "m/s"));
    return p.wall ? t_c : std::min(t_c, 2.0 * (2.0 * o.radius) * cos_angle / o.speed);
}

/// Time step: contact_time() over --steps-per-contact, refined by refinement<Model>().
template <class Model>
double time_step(const Options& o, const Pair& p) {
    // The engine's rule for a contact time (TimeStepCheck::collision_time): at least 15 steps.
    if (!(o.steps_per_contact >= 15.0))
        throw InvalidParameter("steps_per_contact", o.steps_per_contact,
                               "[15, inf): fewer steps per contact time than the time-step "
                               "check allows (1000 recommended)");
    const double dt = contact_time<Model>(o, p) / o.steps_per_contact / refinement<Model>();
    // Near grazing the normal motion per step v cos(angle) dt shrinks towards the spacing of
    // doubles at the positions (~R): each step then rounds it by up to half that spacing, the
    // same way every step, and the rebound is rounding (1e-3 of e at 1000 spacings per step).
    const double distance = p.wall ? o.radius : 2.0 * o.radius;
    const double spacing = std::nextafter(distance, 2.0 * distance) - distance;
    const double normal_step = o.speed * std::cos(o.angle_degrees * std::numbers::pi / 180.0) * dt;
    if (!(normal_step >= 1000.0 * spacing)) {
        char range[280];
        std::snprintf(range, sizeof range,
                      "[0, 90) degrees, and here less: the normal motion per step (%.3g m) is "
                      "under 1000 times the spacing of doubles at the contact distance (%.3g m), "
                      "so the rebound would be rounding; lower --angle or --steps-per-contact",
                      normal_step, spacing);
        throw InvalidParameter("angle", o.angle_degrees, range);
    }
    // The same rule for the tangential spring of constant stiffness K_t: its half period
    // pi sqrt(m_t / K_t) with m_t = 2 m* / 7 (a solid sphere's slip under spring, spin included:
    // 1/m_t = 1/m* + R^2/I*) must take at least 15 steps.
    if constexpr (std::is_same_v<typename Model::tangential_law, HistorySpring>) {
        const double k_t = o.kt.value_or(4.34e5), m_t = 2.0 * p.m_eff / 7.0;
        const double k_t_max = m_t * std::pow(std::numbers::pi / (15.0 * dt), 2);
        char range[240];
        std::snprintf(range, sizeof range,
                      "(0, %.4g] N/m at this time step: the tangential spring's half period pi "
                      "sqrt(2 m* / (7 K_t)) needs 15 steps (raise --steps-per-contact to allow a "
                      "stiffer spring)",
                      k_t_max);
        if (!(k_t <= k_t_max))
            throw InvalidParameter("kt", k_t, range);
    }
    return dt;
}

/// The recorded force-overlap curve is capped at this size [bytes].
inline constexpr double curve_limit_bytes = 1e9;

template <class Model>
Run run(const Options& o) {
    const Pair pair = pair_of(o);
    typename Model::params params;
    params.normal = Make<typename Model::normal_law>::from(o, pair);
    params.damping = Make<typename Model::damping_law>::from(o, pair);
    params.tangential = Make<typename Model::tangential_law>::from(o, pair);
    params.adhesion = Make<typename Model::adhesion_law>::from(o, pair);

    scenario::CollisionSetup setup;
    setup.target = pair.wall ? scenario::CollisionTarget::wall : scenario::CollisionTarget::sphere;
    setup.radius = o.radius;
    setup.density = o.density;
    setup.impact_speed = o.speed;
    setup.impact_angle = o.angle_degrees * std::numbers::pi / 180.0;
    setup.time_step = time_step<Model>(o, pair);
    // "stuck" after 20 contact times in interaction (examples/collision contract), counted
    // from the start of the interaction range, which the driver starts just outside.
    const double contact = setup.time_step * o.steps_per_contact * refinement<Model>();
    const double approach =
        Model::interaction_range(params, pair.r_eff) / (o.speed * std::cos(setup.impact_angle));
    setup.max_time = approach + 20.0 * contact;
    setup.record_curve = !o.curve.empty();
    // Every step of the run (two of free flight, then at most max_time / dt) may add a point.
    const double points = setup.max_time / setup.time_step + 3.0;
    const double bytes = points * static_cast<double>(sizeof(scenario::CurvePoint));
    if (setup.record_curve && !(bytes <= curve_limit_bytes)) {
        char why[320];
        std::snprintf(why, sizeof why,
                      "--curve: too large: the run may record %.3g points, needing %.3g GB (the "
                      "curve is limited to %.3g GB); lower --steps-per-contact (%g) or drop "
                      "--curve",
                      points, bytes / 1e9, curve_limit_bytes / 1e9, o.steps_per_contact);
        throw std::invalid_argument(why);
    }
    return {scenario::simulate_collision<Model>(params, setup),
            describe(composition_names_v<Model>), setup.time_step};
}

/// The names the options select: --hysteresis picks the hysteretic JKR law.
CompositionNames names_of(const Options& o) {
    // An option the chosen laws would not read is refused, not ignored.
    const auto refuse_unless = [](bool used, bool given, const char* option, const char* needs) {
        if (given && !used)
            throw std::invalid_argument(std::string(option) + " needs " + needs);
    };
    refuse_unless(o.hysteresis, o.naive_switch, "--naive-switch", "--hysteresis");
    refuse_unless(o.hysteresis, o.gamma_r.has_value(), "--gamma-r", "--hysteresis");
    refuse_unless(o.damping == "restitution", o.restitution.has_value(), "--restitution",
                  "--damping restitution");
    refuse_unless(o.damping == "viscoelastic" || o.damping == "linear", o.kd.has_value(), "--kd",
                  "--damping viscoelastic or linear");
    refuse_unless(o.tangential == "history" || o.tangential.starts_with("mindlin"),
                  o.kt.has_value(), "--kt", "--tangential history, mindlin or mindlin-rescale");
    refuse_unless(o.target == "wall", o.wall_youngs.has_value(), "--wall-youngs", "--target wall");
    if (o.hysteresis && o.normal != "jkr")
        throw std::invalid_argument("--hysteresis needs --normal jkr, not " + o.normal);
    return {o.hysteresis ? std::string_view(JkrHysteretic::name) : std::string_view(o.normal),
            o.damping, o.tangential, o.adhesion, "none"};
}

} // namespace

Run run_collision(const Options& options) {
    // Names are matched once; the chosen composition then runs as one compiled type.
    return Compositions::dispatch(names_of(options),
                                  [&]<class Model>() { return run<Model>(options); });
}

std::vector<std::string> compiled_law_names(std::string_view CompositionNames::*role) {
    const auto names = Compositions::names(role);
    return {names.begin(), names.end()};
}

void write_curve(const std::string& csv_path, const Run& run) {
    std::string text = "time_s,overlap_m,normal_force_N,in_contact\n";
    Series force{"total normal force", {}, {}};
    char row[128];
    // At most ~4000 rows: the integration takes far more steps than a plot needs.
    const auto& curve = run.outcome.curve;
    const std::size_t stride = std::max<std::size_t>(1, curve.size() / 4000);
    for (std::size_t k = 0; k < curve.size(); k += stride) {
        const auto& point = curve[k];
        std::snprintf(row, sizeof row, "%.10g,%.10g,%.10g,%d\n", point.time, point.overlap,
                      point.normal_force, point.in_contact ? 1 : 0);
        text += row;
        force.x.push_back(point.overlap * 1e6);
        force.y.push_back(point.normal_force);
    }
    write_file_atomically(csv_path, text);
    std::string png = csv_path;
    if (png.size() > 4 && png.ends_with(".csv"))
        png.resize(png.size() - 4);
    png += ".png";
    plot_png(png, "Force-overlap curve: " + run.composition, "overlap alpha [um]",
             "normal force [N] (repulsive > 0)", {force});
}

} // namespace asperity::examples::collision
