#pragma once
/// @file levels.h
/// The sample levels navbake_levelgen writes. Their feature coordinates are in
/// courtyard_layout.h, door_rooms_layout.h and plaza_layout.h; docs/samples.md has a map of each.
///
/// Threading: pure functions of their arguments; safe from any thread.

#include <cstdint>

#include "gltf_writer.h"
#include "splitmix64.h"

namespace nav::samples {

/// courtyard.glb: two storeys and one of every analytic feature (see courtyard_layout.h).
Scene buildCourtyard();

/// door_rooms.glb: two 8 m rooms joined by a 1.6 m doorway holding the door volume `door_main`
/// (see door_rooms_layout.h).
Scene buildDoorRooms();
/// maze.glb: a seeded 21 x 21 maze of 2 m wall cells on a floor (nav::samples::maze).
Scene buildMaze(uint64_t seed);

/// plaza.glb: a walled 100 m x 100 m ground with eight pillars on a 30 m circle (see plaza_layout.h).
Scene buildPlaza();

/// A sizeM x sizeM heightmap of gentle hills with scattered box buildings, at most
/// terrain::kMaxGridCells^2 * 2 ground triangles (320k) plus the buildings.
Scene buildTerrain(double sizeM, uint64_t seed);

}  // namespace nav::samples
