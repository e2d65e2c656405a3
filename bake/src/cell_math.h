#pragma once
/// @file cell_math.h
/// Internal to nav::bake: float-to-cell rounding used by the voxelizer's hot loops.
///
/// Threading: pure functions.

#include <cstdint>

namespace nav::bake {

/// std::floor(value) as an integer, without the library rounding call; the same result for
/// every finite value within int32 range.
inline int32_t floorToInt(float value) {
  const auto truncated = static_cast<int32_t>(value);
  return static_cast<float>(truncated) > value ? truncated - 1 : truncated;
}

/// std::ceil(value) as an integer, without the library rounding call; the same result for
/// every finite value within int32 range.
inline int32_t ceilToInt(float value) {
  const auto truncated = static_cast<int32_t>(value);
  return static_cast<float>(truncated) < value ? truncated + 1 : truncated;
}

}  // namespace nav::bake
