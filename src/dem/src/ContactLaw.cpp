#include "ContactLaw.hpp"

#include "dem/ContactLaws.hpp"

#include <limits>
#include <sstream>

namespace dem::detail {

std::string formatNumber(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

void failEntry(const std::string& entry, double value, const std::string& what) {
    throw ConfigError(entry + " = " + formatNumber(value) + ": " + what);
}

double restitutionOfDashpot(double eta, double k, double mEff) {
    const double zeta = eta / (2.0 * std::sqrt(mEff * k));
    if (zeta >= 1.0) return 0.0;
    return std::exp(-pi * zeta / std::sqrt(1.0 - zeta * zeta));
}

double dashpotOfRestitution(double e, double k, double mEff) {
    const double critical = 2.0 * std::sqrt(mEff * k);
    if (e <= 0.0) return critical;
    if (e >= 1.0) return 0.0;
    const double l = std::log(e);
    return critical * (-l) / std::sqrt(pi * pi + l * l);
}

double contactTimeOfDashpot(double eta, double k, double mEff) {
    const double omega0 = std::sqrt(k / mEff);
    const double zeta = eta / (2.0 * std::sqrt(mEff * k));
    if (zeta >= 1.0) return std::numeric_limits<double>::infinity();
    return pi / (omega0 * std::sqrt(1.0 - zeta * zeta));
}

double liquidRestitution(double eDry, double stokes, double stokesCritical) {
    if (!(stokes > stokesCritical)) return 0.0;
    return eDry * (1.0 - stokesCritical / stokes);
}

double LawCoefficients::get(const std::string& key) {
    if (!has(key)) throw ConfigError(base_ + key + ": missing (law " + law_ + ")");
    return map_.at(key);
}

double LawCoefficients::get(const std::string& key, double fallback) {
    return has(key) ? map_.at(key) : fallback;
}

std::string LawCoefficients::known() const {
    std::string s;
    for (const auto& k : asked_) s += (s.empty() ? "" : ", ") + k;
    return s.empty() ? "none" : s;
}

void LawCoefficients::finish() const {
    for (const auto& [key, value] : map_)
        if (!asked_.count(key))
            throw ConfigError(base_ + key + " = " + formatNumber(value) + ": not a coefficient of law " +
                              law_ + " (its coefficients: " + known() + ")" +
                              (key.rfind("rolling", 0) == 0 ? "; rolling resistance needs `rolling`" : "") +
                              (key.rfind("lubrication", 0) == 0 && !asked_.count("lubricationCutoff")
                                   ? "; lubrication needs `lubrication true`"
                                   : ""));
}

namespace {
template <std::size_t K = 0>
void lawNames(std::string& s) {
    if constexpr (K < std::tuple_size_v<ContactLaws>) {
        s += (K == 0 ? "" : ", ");
        s += std::tuple_element_t<K, ContactLaws>::name;
        lawNames<K + 1>(s);
    }
}
template <std::size_t K = 0>
int kindOf(const std::string& law) {
    if constexpr (K < std::tuple_size_v<ContactLaws>) {
        if (law == std::tuple_element_t<K, ContactLaws>::name) return static_cast<int>(K);
        return kindOf<K + 1>(law);
    }
    return -1;
}
}  // namespace

int lawKindOf(const std::string& law, const std::string& pairName) {
    const int kind = kindOf(law);
    if (kind < 0) {
        std::string known;
        lawNames(known);
        throw ConfigError("contacts." + pairName + ".law = \"" + law + "\": no such contact law (known: " +
                          known + ")");
    }
    return kind;
}

const char* lawName(int kind) {
    return withLawKind(kind, [](auto tag) { return decltype(tag)::type::name; });
}

}  // namespace dem::detail

namespace dem {

std::vector<std::string> contactLawNames() {
    std::vector<std::string> names;
    for (int kind = 0; kind < detail::nLawKinds; ++kind) names.emplace_back(detail::lawName(kind));
    return names;
}

}  // namespace dem
