#pragma once
// Velocity profile of a plane shear flow between two plates (flow along x, gradient along z;
// the sheared plates of ch. 3 §VI and the Couette cell of ch. 4 §IV), its shear rate and the
// effective viscosity eta = tau / gamma_dot (ch. 3 §VI: "the shear stress that the top plate
// experienced ... divided by the shear strain [rate]").
//
//   VelocityProfile profile(20);
//   every k steps in the steady window:
//       profile.sample(sim.particles(), z_bottom, z_top);            // time-averaged v_x(z)
//       rates.push_back(shear_rate(sim.particles(), z_bottom, z_top)); // gamma_dot(t)
//   const auto eta = effective_viscosity(steady_window(stress), steady_window(rates));
//   profile.fit().r_squared                                            // linearity
//
// The free particles whose centres lie between the plate surfaces z_bottom < z < z_top count;
// bins are equal fractions of the current gap (the top plate may move along z), and each bin
// keeps the mean z and the mean v_x of its samples, so a linear field is recovered exactly
// whatever the binning.
#include "asperity/core/error.hpp"
#include "asperity/dem/observe/line_fit.hpp"
#include "asperity/dem/observe/steady_state.hpp"
#include "asperity/dem/particles/particle_store.hpp"

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace asperity::dem::observe {

namespace detail {
// Calls f(z, v_x) for each free particle with z_bottom < z < z_top.
template <class F>
void for_each_sheared(const ParticleStore& p, double z_bottom, double z_top, F&& f) {
    if (!(z_top > z_bottom))
        throw InvalidParameter("shear gap z_top - z_bottom", z_top - z_bottom, "(0, inf) m");
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i) {
        const double z = p.position(i).z();
        if (p.is_free(i) && z > z_bottom && z < z_top)
            f(z, p.velocity(i).x());
    }
}
} // namespace detail

class VelocityProfile {
public:
    struct Bin {
        double z = 0.0;   ///< mean height of the samples [m]
        double v_x = 0.0; ///< mean flow velocity [m/s]
        std::size_t samples = 0;
    };

    /// bins: number of equal slices of the gap (>= 2).
    explicit VelocityProfile(std::size_t bins)
        : sum_z_(check_bins(bins), 0.0), sum_v_(bins, 0.0), count_(bins, 0.0) {}

    /// Adds one configuration: every free particle with z_bottom < z < z_top [m].
    void sample(const ParticleStore& p, double z_bottom, double z_top) {
        const double width = (z_top - z_bottom) / static_cast<double>(count_.size());
        detail::for_each_sheared(p, z_bottom, z_top, [&](double z, double v) {
            const auto k =
                std::min(count_.size() - 1, static_cast<std::size_t>((z - z_bottom) / width));
            sum_z_[k] += z;
            sum_v_[k] += v;
            count_[k] += 1.0;
        });
        ++configurations_;
    }

    [[nodiscard]] std::size_t configurations() const noexcept { return configurations_; }
    [[nodiscard]] std::vector<Bin> bins() const {
        std::vector<Bin> out(count_.size());
        for (std::size_t k = 0; k < count_.size(); ++k)
            if (count_[k] > 0.0)
                out[k] = {sum_z_[k] / count_[k], sum_v_[k] / count_[k],
                          static_cast<std::size_t>(count_[k])};
        return out;
    }
    /// v_x against z over the bins with samples (at least two): slope = the shear rate of the
    /// mean profile [1/s], r_squared = its linearity.
    [[nodiscard]] LineFit fit() const {
        std::vector<double> z, v;
        for (const Bin& b : bins())
            if (b.samples > 0) {
                z.push_back(b.z);
                v.push_back(b.v_x);
            }
        return fit_line(z, v);
    }

    /// Checkpoint: configurations, then per bin the sums of z, v_x and the count (exact).
    [[nodiscard]] std::vector<double> state() const {
        std::vector<double> out{static_cast<double>(configurations_)};
        for (std::size_t k = 0; k < count_.size(); ++k)
            out.insert(out.end(), {sum_z_[k], sum_v_[k], count_[k]});
        return out;
    }
    void restore(std::span<const double> s) {
        if (s.size() != 1 + 3 * count_.size())
            throw InvalidParameter("velocity profile state size", static_cast<double>(s.size()),
                                   std::to_string(1 + 3 * count_.size()));
        configurations_ = static_cast<std::size_t>(s[0]);
        for (std::size_t k = 0; k < count_.size(); ++k) {
            sum_z_[k] = s[1 + 3 * k];
            sum_v_[k] = s[2 + 3 * k];
            count_[k] = s[3 + 3 * k];
        }
    }

private:
    static std::size_t check_bins(std::size_t bins) {
        check::at_least("velocity profile bins", static_cast<double>(bins), 2.0, "2");
        return bins;
    }
    std::vector<double> sum_z_, sum_v_, count_;
    std::size_t configurations_ = 0;
};

/// Instantaneous shear rate [1/s]: the slope of the least-squares line v_x(z) through the free
/// particles between the plates (at least two, not all at one height).
[[nodiscard]] inline double shear_rate(const ParticleStore& p, double z_bottom, double z_top) {
    std::vector<double> z, v;
    detail::for_each_sheared(p, z_bottom, z_top, [&](double zi, double vi) {
        z.push_back(zi);
        v.push_back(vi);
    });
    return fit_line(z, v).slope;
}

/// Shear stress on a plate [Pa] from the force of the particles on it [N] and its area [m^2]:
/// tau = -F_x / A, positive when the particles resist a plate moving along +x.
[[nodiscard]] inline double plate_shear_stress(const Vec3& force_on_plate, double area) {
    return -force_on_plate.x() / check::positive("plate area", area, "m^2");
}

/// Effective viscosity eta = tau / gamma_dot [Pa s] with the first-order propagated error
/// sqrt((s_tau / gamma)^2 + (eta s_gamma / gamma)^2) (= eta sqrt((s_tau / tau)^2 + (s_gamma /
/// gamma)^2)) of two steady windows.
struct Viscosity {
    double stress = 0.0, stress_error = 0.0;         ///< [Pa]
    double shear_rate = 0.0, shear_rate_error = 0.0; ///< [1/s]
    double viscosity = 0.0, viscosity_error = 0.0;   ///< [Pa s]
};
[[nodiscard]] inline Viscosity effective_viscosity(const SteadyWindow& stress,
                                                   const SteadyWindow& rate) {
    if (rate.mean == 0.0)
        throw InvalidParameter("mean shear rate", rate.mean, "non-zero 1/s (the bed flows)");
    Viscosity v;
    v.stress = stress.mean;
    v.stress_error = stress.mean_error;
    v.shear_rate = rate.mean;
    v.shear_rate_error = rate.mean_error;
    v.viscosity = stress.mean / rate.mean;
    const double a = stress.mean_error / rate.mean;
    const double b = v.viscosity * rate.mean_error / rate.mean;
    v.viscosity_error = std::sqrt(a * a + b * b);
    return v;
}

} // namespace asperity::dem::observe
