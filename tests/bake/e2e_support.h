#pragma once
/// @file e2e_support.h
/// Shared steps of the end-to-end bake tests: import a sample level once per process, bake to
/// the bytes of a .nav, build small synthetic InputMeshes.
///
/// Threading: the cached import is guarded by a function-local static (thread-safe init).

#include <cstdint>
#include <filesystem>
#include <vector>

#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "nav/format/container.h"

namespace nav::test {

/// samples/levels/courtyard.glb, imported once per test process (REQUIREs success).
const bake::ImportedLevel& courtyardLevel();

/// Bakes and encodes to .nav bytes (REQUIREs success); `stats` receives the bake's stats if given.
std::vector<uint8_t> bakeToNavBytes(const bake::InputMesh& mesh, const BakeConfig& config,
                                    const bake::BakeOptions& options = {}, bake::BakeStats* stats = nullptr);

/// Appends an axis-aligned box (12 outward-facing triangles) with area `area` to `mesh`.
void addBox(bake::InputMesh& mesh, const Vec3& min, const Vec3& max, uint8_t area = kAreaGround);

/// Appends a horizontal quad at height y, facing up, over [minX, maxX] x [minZ, maxZ].
void addFloor(bake::InputMesh& mesh, float minX, float minZ, float maxX, float maxZ, float y);

}  // namespace nav::test
