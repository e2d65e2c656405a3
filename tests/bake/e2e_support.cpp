/// @file e2e_support.cpp
/// Shared steps of the end-to-end bake tests.

#include "e2e_support.h"

#include <catch2/catch.hpp>

#include "test_paths.h"

namespace nav::test {

namespace {

void addTriangle(bake::InputMesh& mesh, uint32_t a, uint32_t b, uint32_t c, uint8_t area) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
  mesh.triAreas.push_back(area);
}

uint32_t addVertex(bake::InputMesh& mesh, const Vec3& p) {
  mesh.verts.push_back(p);
  mesh.bounds.expand(p);
  return static_cast<uint32_t>(mesh.verts.size() - 1);
}

/// Adds quad a-b-c-d (counter-clockwise seen from outside) as two triangles.
void addQuad(bake::InputMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, uint8_t area) {
  const uint32_t ia = addVertex(mesh, a), ib = addVertex(mesh, b), ic = addVertex(mesh, c), id = addVertex(mesh, d);
  addTriangle(mesh, ia, ib, ic, area);
  addTriangle(mesh, ia, ic, id, area);
}

}  // namespace

const bake::ImportedLevel& courtyardLevel() {
  static const Result<bake::ImportedLevel> level = bake::importLevel(samplePath("courtyard.glb"));
  if (!level.ok()) FAIL("import of courtyard.glb failed: " << level.error().message);
  return level.value();
}

std::vector<uint8_t> bakeToNavBytes(const bake::InputMesh& mesh, const BakeConfig& config,
                                    const bake::BakeOptions& options, bake::BakeStats* stats) {
  Result<bake::BakeResult> baked = bake::bakeLevel(mesh, config, options);
  if (!baked.ok()) FAIL("bake failed: " << baked.error().message);
  Result<std::vector<uint8_t>> bytes = encodeNavFile(baked.value().header, baked.value().tiles);
  if (!bytes.ok()) FAIL("encode failed: " << bytes.error().message);
  if (stats != nullptr) *stats = baked.value().stats;
  return std::move(bytes).value();
}

// Seen from above (+Y) with +X east and +Z south, (x0,z0) -> (x0,z1) -> (x1,z1) -> (x1,z0) is
// counter-clockwise about +Y, so these windings face outwards.
void addFloor(bake::InputMesh& mesh, float minX, float minZ, float maxX, float maxZ, float y) {
  addQuad(mesh, {minX, y, minZ}, {minX, y, maxZ}, {maxX, y, maxZ}, {maxX, y, minZ}, kAreaGround);
}

void addBox(bake::InputMesh& mesh, const Vec3& lo, const Vec3& hi, uint8_t area) {
  addQuad(mesh, {lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, area);  // top
  addQuad(mesh, {lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}, area);  // bottom
  addQuad(mesh, {lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z}, area);  // -z
  addQuad(mesh, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, area);  // +z
  addQuad(mesh, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}, area);  // -x
  addQuad(mesh, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}, area);  // +x
}

}  // namespace nav::test
