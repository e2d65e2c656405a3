#pragma once
/// @file geometry.h
/// The plain value types the format and every module above it share: points and boxes in metres.

#include <algorithm>
#include <cstdint>

namespace nav {

/// A point or vector in world space, metres, +Y up.
struct Vec3 {
  float x = 0, y = 0, z = 0;  ///< components in metres
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

/// An axis-aligned box in world space, metres. Empty when min > max on any axis.
struct Aabb {
  Vec3 min{1e30f, 1e30f, 1e30f};     ///< lowest corner
  Vec3 max{-1e30f, -1e30f, -1e30f};  ///< highest corner
  /// Grows the box to contain `p`.
  void expand(const Vec3& p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
  }
  /// Grows the box to contain `other`.
  void expand(const Aabb& other) {
    if (other.empty()) return;
    expand(other.min);
    expand(other.max);
  }
  /// True when the box contains no point.
  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  friend bool operator==(const Aabb&, const Aabb&) = default;
};

}  // namespace nav
