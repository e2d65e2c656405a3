#pragma once
/// @file packing.h
/// The densest packing of equal discs, for the crowd tests that judge how tightly agents settle
/// at a shared target (the crowd's own tests and the navbench crowd CLI tests).

#include <cmath>

namespace nav::test {

/// Area fraction of the hexagonal packing of equal discs (pi / sqrt(12)).
inline constexpr double kHexPackingDensity = 0.9069;

/// The radius of the circle `agents` discs of `radiusM` fill at the hexagonal packing's density.
inline double packingRadiusM(int agents, double radiusM) { return radiusM * std::sqrt(agents / kHexPackingDensity); }

}  // namespace nav::test
