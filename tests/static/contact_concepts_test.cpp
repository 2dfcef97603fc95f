// Compile-time checks of the policy concepts: the shipped laws satisfy their role; things that
// are not laws do not. (A composition that double counts adhesion fails with a static_assert
// whose message is in contact.hpp; that negative case cannot be a test that compiles.)
#include "asperity/dem/contact.hpp"

#include <doctest/doctest.h>

using namespace asperity::dem;

static_assert(NormalLaw<Hertz>);
static_assert(DampingLaw<NoDamping>);
static_assert(TangentialLaw<Frictionless>);
static_assert(AdhesionLaw<NoAdhesion>);
static_assert(RollingLaw<NoRollingResistance>);

// Every shipped law satisfies its role.
static_assert(NormalLaw<LinearSpring> && NormalLaw<Jkr> && NormalLaw<JkrHysteretic> &&
              NormalLaw<Dmt>);
static_assert(DampingLaw<Viscoelastic> && DampingLaw<LinearDamping> &&
              DampingLaw<RestitutionDamping>);
static_assert(TangentialLaw<HistorySpring> && TangentialLaw<Mindlin> && TangentialLaw<ThorntonYin>);
static_assert(AdhesionLaw<Hamaker> && AdhesionLaw<HamakerExact> && AdhesionLaw<HamakerPreContact> &&
              AdhesionLaw<CapillaryBridge> && AdhesionLaw<Rumpf> && AdhesionLaw<Rabinovich> &&
              AdhesionLaw<ConstantForce>);
static_assert(RollingLaw<ConstantRollingTorque> && RollingLaw<EpsdRolling> &&
              RollingLaw<TwistingSpring> &&
              RollingLaw<RollingAndTwisting<EpsdRolling, TwistingSpring>>);
// Adhesive normal laws say so; in-contact adhesion laws say so (Contact rejects the pair).
static_assert(Jkr::is_adhesive && JkrHysteretic::is_adhesive && Dmt::is_adhesive &&
              !Hertz::is_adhesive && !LinearSpring::is_adhesive);
static_assert(Hamaker::acts_in_contact && !HamakerPreContact::acts_in_contact &&
              ConstantForce::acts_in_contact);

// Adhesive normal laws name their friction load (Contact::friction_load).
// The library's normal laws set sqrt_overlap themselves (Contact derives it for others).
static_assert(ReportsSqrtOverlap<Hertz> && ReportsSqrtOverlap<LinearSpring> &&
              ReportsSqrtOverlap<Jkr> && ReportsSqrtOverlap<JkrHysteretic> &&
              ReportsSqrtOverlap<Dmt>);
static_assert(DefinesFrictionLoad<Jkr> && DefinesFrictionLoad<JkrHysteretic> &&
              DefinesFrictionLoad<Dmt> && !DefinesFrictionLoad<Hertz>);

// The lane capability of each role (lane_concepts.hpp), and of the compositions built from them.
static_assert(LaneNormalLaw<Hertz> && LaneDampingLaw<Viscoelastic> && LaneDampingLaw<NoDamping> &&
              LaneTangentialLaw<HistorySpring> && LaneTangentialLaw<Frictionless> &&
              LaneAdhesionLaw<NoAdhesion> && LaneRollingLaw<NoRollingResistance>);
static_assert(!LaneNormalLaw<Jkr> && !LaneTangentialLaw<ThorntonYin> && !LaneAdhesionLaw<Hamaker>);
static_assert(Contact<Hertz, Viscoelastic, HistorySpring>::lane_parallel);
static_assert(!Contact<Hertz, Viscoelastic, HistorySpring, Hamaker>::lane_parallel);

// A state with fields must say how it swaps (swapped_state.hpp); an empty one need not.
struct UnswappableState {
    int x = 0;
};
static_assert(!SwappableState<UnswappableState> && SwappableState<Hertz::state> &&
              SwappableState<HistorySpring::state>);

static_assert(!NormalLaw<int>);
static_assert(!NormalLaw<NoDamping>, "a damping law is not a normal law");
static_assert(!TangentialLaw<Hertz>);
static_assert(!AdhesionLaw<Hertz>, "Hertz lacks acts_in_contact and the adhesion signature");

// Empty policies take no space in the per-contact state.
static_assert(sizeof(Contact<Hertz>::state) == 1);

TEST_CASE("a composition of none-policies reduces to the bare normal law") {
    using Model = Contact<Hertz>;
    Model::params p;
    p.normal = Hertz::from_stiffness(1e9);
    ContactGeometry g;
    g.normal = asperity::Vec3{1.0, 0.0, 0.0};
    g.overlap = 1e-6;
    g.effective_radius = 1e-3;
    const auto r = Model::evaluate(p, g, Model::state{});
    CHECK(r.force_i.x() == doctest::Approx(1e9 * 1e-9).epsilon(1e-14));
    CHECK(r.force_i.y() == 0.0);
    CHECK(r.torque_i.norm() == 0.0);
    CHECK(r.active);
}
