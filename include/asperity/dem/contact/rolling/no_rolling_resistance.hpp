#pragma once
// Free rolling and twisting: no resistance torque.
#include "asperity/core/inline.hpp"
#include "asperity/dem/contact/concepts.hpp"

namespace asperity::dem {

struct NoRollingResistance {
    struct params {};
    struct state {};
    template <class R, class S>
    ASPERITY_HOT_INLINE static RollingResultT<R>
    evaluate(const params&, const ContactGeometryT<R>&, const NormalResultT<R>&,
             const std::type_identity_t<R>&, S&&) noexcept {
        return {};
    }
};

} // namespace asperity::dem
