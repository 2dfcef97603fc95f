#pragma once
// No tangential force (frictionless spheres).
#include "asperity/core/inline.hpp"
#include "asperity/dem/contact/concepts.hpp"

namespace asperity::dem {

struct Frictionless {
    struct params {};
    struct state {};
    template <class R, class S>
    ASPERITY_HOT_INLINE static TangentialResultT<R>
    evaluate(const params&, const ContactGeometryT<R>&, const NormalResultT<R>&,
             const std::type_identity_t<R>&, const std::type_identity_t<R>&, S&&) noexcept {
        return {};
    }
};

} // namespace asperity::dem
