// Private helpers of dem::World's source files (World.cpp, WorldNeighbours.cpp, WorldReports.cpp):
// message formatting, the sphere-mass formula, trap-free finiteness tests.
#pragma once

#include "dem/Config.hpp"

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

namespace dem::worldDetail {

inline std::string fmt(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

inline std::string fmt(const Vec3& v) {
    std::ostringstream s;
    s.precision(9);
    s << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ')';
    return s.str();
}

inline bool finite(const Vec3& v) { return v.allFinite(); }

// The mass of a sphere, the DEM's one formula (its arithmetic order fixed: particle masses are
// part of the bitwise-reproducible state)
inline double sphereMass(double density, double r) {
    constexpr double pi = 3.14159265358979323846;
    return density * 4.0 / 3.0 * pi * r * r * r;
}

// Trap-free tests: OpenFOAM runs with FP traps on (FOAM_SIGFPE), where inf - inf (Eigen's
// allFinite), an ordered compare or max with NaN, or a float-to-int conversion out of range
// raise SIGFPE. The bit pattern of |v| orders like |v|, with inf and NaN above every finite value.
inline std::int64_t absBits(double v) {
    std::int64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b & 0x7fffffffffffffff;
}
constexpr std::int64_t infBits = 0x7ff0000000000000;
inline bool finiteBits(double v) { return absBits(v) < infBits; }
inline bool finiteBits(const double* v) { return finiteBits(v[0]) && finiteBits(v[1]) && finiteBits(v[2]); }

}  // namespace dem::worldDetail
