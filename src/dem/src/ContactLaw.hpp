// Contact laws (private to the library): the registry of the laws a ContactConfig can select by
// name, and the resolved law of each material pair.
//
// A law is a small type (laws/*.hpp) with its coefficients and:
//   static constexpr const char* name;                 // ContactConfig::law
//   static Law make(const ContactConfig&, LawCoefficients&);  // validates: ConfigError naming
//                                                      // "contacts.<pair>.<entry>"
//   static constexpr bool usesBodies;                  // force needs R*, m* (block rEff, mEff)
//   static constexpr bool weightsDashpot;              // dashpot jumps at the contact's ends:
//                                                      // the kernels weight it (doc/dem.md 1.4)
//   void toLanes(ContactBlockBuffer&, int t) const;    // its per-pair coefficients, b.coef[*][t]
//   template <class Contact> void gather(ContactBlockBuffer&, int t, bool first,
//                                        double& entryEta, const Contact&) const;
//       // per contact and step: what it keeps in the list entry (entryEta, from the first step)
//       // and its per-contact inputs; Contact offers impactSpeed(), massDyn(), massDry(), rEff(),
//       // stokesMass(binary), stokesRadius(binary), computed only when asked for
//   template <int D> static double force(const ContactBlockBuffer&, int lane, int t, double delta,
//       double vn, double weight, const double (&vt)[D], double (&x)[D], double (&ft)[D],
//       double& kn);
//       // normal force (returned) and tangential force ft of one contact, from the overlap, the
//       // normal velocity at the force time vn (< 0 approaching), the dashpot weight, the
//       // tangential contact-point velocity vt and the trial spring history x (updated); kn: its
//       // normal stiffness (for the rolling spring); inline and branch-free: it is the body of
//       // the kernels' vectorised loops
//   double contactTime(const CheckedContact&) const;   // for World::contactTimes
//   double restitution(const CheckedContact&) const;
//   double stableStep(const CheckedContact&) const;    // explicit stability limit of the step
//   double speedLimit(double ra, double rb, double ma, double mb) const;  // blow-up check
// The kernels (ContactForces.cpp) are templates on the law and on the rolling-resistance kind
// (laws/RollingResistance.hpp, any law), instantiated for every law listed in ContactLaws; both
// are chosen once per kernel call (a kernel runs one law and one rolling kind).
// A new law: one header in laws/ and its entry in ContactLaws below.
#pragma once

#include "laws/HertzMindlin.hpp"
#include "laws/LinearSpringDashpot.hpp"
#include "laws/Lubrication.hpp"
#include "laws/RollingResistance.hpp"

#include <string>
#include <tuple>
#include <vector>

namespace dem::detail {

// The registry: every law a ContactConfig can name (kind = index in this list).
using ContactLaws = std::tuple<LinearSpringDashpot, HertzMindlin>;
constexpr int nLawKinds = static_cast<int>(std::tuple_size_v<ContactLaws>);

template <class T>
struct LawTag {
    using type = T;
};

template <RollingKind K>
struct RollingTag {
    static constexpr RollingKind kind = K;
};
// Calls f(RollingTag<K>{}) for the rolling kind k.
template <class F>
decltype(auto) withRollingKind(RollingKind k, F&& f) {
    switch (k) {
        case RollingKind::constantTorque:
            return f(RollingTag<RollingKind::constantTorque>{});
        case RollingKind::epsd:
            return f(RollingTag<RollingKind::epsd>{});
        default:
            return f(RollingTag<RollingKind::none>{});
    }
}

// Calls f(LawTag<Law>{}) for the law of the given kind (0 <= kind < nLawKinds).
template <std::size_t K = 0, class F>
decltype(auto) withLawKind(int kind, F&& f) {
    if constexpr (K + 1 < std::tuple_size_v<ContactLaws>) {
        if (kind != static_cast<int>(K)) return withLawKind<K + 1>(kind, std::forward<F>(f));
    }
    return f(LawTag<std::tuple_element_t<K, ContactLaws>>{});
}

// One table per law kind (nMaterials x nMaterials each): the kernels read the law's own type.
template <class T>
struct TablesOf;
template <class... L>
struct TablesOf<std::tuple<L...>> {
    using type = std::tuple<std::vector<L>...>;
};
using LawTables = TablesOf<ContactLaws>::type;

// The kind of the law named `law` (ContactConfig::law) or a ConfigError naming the entry.
int lawKindOf(const std::string& law, const std::string& pairName);
const char* lawName(int kind);

// The law of one material pair: which kind, and (in LawTables) its coefficients.
struct PairLaw {
    bool defined = false;
    std::string name;  // "glass-glass"
    int kind = -1;     // index in ContactLaws
    RollingResistance rolling;
    Lubrication lubrication;  // beside any law (off unless ContactConfig::lubrication)
};

}  // namespace dem::detail
