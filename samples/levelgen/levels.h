#pragma once
/// @file levels.h
/// The sample levels navbake_levelgen writes. Their feature coordinates are in
/// courtyard_layout.h; docs/samples.md has a map of each.
///
/// Threading: pure functions of their arguments; safe from any thread.

#include <cstdint>

#include "gltf_writer.h"

namespace nav::samples {

/// courtyard.glb: two storeys and one of every analytic feature (see courtyard_layout.h).
Scene buildCourtyard();

/// maze.glb: a seeded 21 x 21 maze of 2 m wall cells on a floor (nav::samples::maze).
Scene buildMaze(uint64_t seed);

/// A sizeM x sizeM heightmap of gentle hills with scattered box buildings, at most
/// terrain::kMaxGridCells^2 * 2 ground triangles (320k) plus the buildings.
Scene buildTerrain(double sizeM, uint64_t seed);

/// splitmix64 (Steele, Lea, Flood 2014): a tiny deterministic generator, identical everywhere.
class SplitMix64 {
 public:
  /// A generator whose sequence is fixed by `seed`.
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  /// The next 64 random bits.
  uint64_t next();
  /// A uniform integer in [0, bound) (bound > 0; the tiny modulo bias is irrelevant here).
  uint32_t below(uint32_t bound) { return static_cast<uint32_t>(next() % bound); }
  /// A uniform double in [0, 1).
  double unit() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }

 private:
  uint64_t state_;
};

}  // namespace nav::samples
