// The angle constants the engine's rooms share (degrees in files and on screen, radians in the
// math), so that a file does not define its own pi. Constant data; any thread.
#pragma once

namespace kjosim {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;  // deg -> rad: multiply
inline constexpr double kDegPerRad = 180.0 / kPi;  // rad -> deg: multiply

}  // namespace kjosim
