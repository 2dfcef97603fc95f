#pragma once
// A constant cohesive (k > 0) or repulsive (k < 0) normal force of k particle weights acting
// while the surfaces are in contact, and not at all across a gap: the force of chapter 3 §V,
// where the A-A contact attracts and the B-B contact repels with five particle weights and the
// A-B contact spans -20 to +20 weights (Fig 3.3 right and Fig 3.5 right; the seed writes the
// magnitude only, in units of "the weight of one particle", W = m g):
//   F = -k W        while in contact (attraction negative, docs/conventions.md)
//   F = 0           otherwise.
// The seed's particles differ in size by up to 5 % around a mean diameter and it names one
// weight for all of them, so W is one number per type pair, not the weight of either particle of
// a contact: particle_weight(d, rho, g) gives m g of a sphere of the mean diameter d. The force
// is the same in every contact of the pair whatever the two sizes.
// Potential energy (AdhesionResult::potential_energy): U(alpha) = -k W alpha in contact, 0
// otherwise, so force = dU/d alpha and U is continuous at touching (alpha = 0); the energy budget
// stays closed. acts_in_contact: combine with a non-adhesive normal law (Hertz). The friction load
// is Contact::friction_load, the contact's repulsive load: the constant force does not enter it
// directly, but a cohesive contact is pressed deeper, which raises the elastic force and with it
// the Coulomb limit mu F_n of (3.2), as in the seed's F_t = min(k_t s, mu F_n).
#include "asperity/core/error.hpp"
#include "asperity/core/inline.hpp"
#include "asperity/core/lanes.hpp"
#include "asperity/dem/contact/concepts.hpp"

#include <numbers>
#include <string_view>

namespace asperity::dem {

struct ConstantForce {
    static constexpr std::string_view name = "constant-force"; ///< law_name.hpp
    struct params {
        double weights = 0.0;         ///< k [-]: > 0 cohesive, < 0 repulsive, 0 none
        double particle_weight = 0.0; ///< W = m g [N] of one particle
        double cohesive_force = 0.0;  ///< k W [N], derived: the attraction while in contact
    };
    struct state {};
    static constexpr bool acts_in_contact = true;

    /// k [-] finite (any sign), particle_weight W [N] > 0.
    static params from_weights(double weights, double particle_weight) {
        check::finite("weights", weights);
        check::positive("particle_weight", particle_weight, "N");
        return {weights, particle_weight, weights * particle_weight};
    }

    /// W = rho g pi d^3 / 6 [N] of a sphere: diameter d [m] > 0, density rho [kg/m^3] > 0,
    /// gravity g [m/s^2] > 0.
    [[nodiscard]] static double particle_weight(double diameter, double density, double gravity) {
        check::positive("diameter", diameter, "m");
        check::positive("density", density, "kg/m^3");
        check::positive("gravity", gravity, "m/s^2");
        return density * gravity * std::numbers::pi * diameter * diameter * diameter / 6.0;
    }

    template <class R, class S>
    [[nodiscard]] ASPERITY_HOT_INLINE static AdhesionResultT<R>
    evaluate(const params& p, const ContactGeometryT<R>& g, const NormalResultT<R>& n,
             S&&) noexcept {
        AdhesionResultT<R> r;
        r.force = lanes::select(n.in_contact, R(-p.cohesive_force), R(0.0));
        r.potential_energy = lanes::select(n.in_contact, -p.cohesive_force * g.overlap, R(0.0));
        return r;
    }
    [[nodiscard]] static constexpr double interaction_range(const params&, double) noexcept {
        return 0.0;
    }
};

} // namespace asperity::dem
