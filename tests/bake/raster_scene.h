#pragma once
/// @file raster_scene.h
/// Analytic test scenes built directly as InputMesh, and probes that read a rasterized tile's
/// CompactHeightfield at world positions. Used by the raster tests only.

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <queue>
#include <vector>

#include "nav/bake/input_mesh.h"
#include "nav/format/bake_config.h"
#include "nav/format/tile.h"
#include "raster_pipeline.h"

namespace nav::test {

/// Builds an InputMesh from quads and boxes.
class SceneBuilder {
 public:
  /// A planar quad a-b-c-d, oriented so its normal points along `facing` (the winding is fixed
  /// up if needed).
  SceneBuilder& quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 facing, uint8_t area = kAreaGround) {
    const Vec3 n = cross(sub(b, a), sub(c, a));
    if (n.x * facing.x + n.y * facing.y + n.z * facing.z < 0) std::swap(b, d);
    triangle(a, b, c, area);
    triangle(a, c, d, area);
    return *this;
  }
  /// An up-facing horizontal rectangle at height y.
  SceneBuilder& floor(float x0, float z0, float x1, float z1, float y, uint8_t area = kAreaGround) {
    return quad({x0, y, z0}, {x0, y, z1}, {x1, y, z1}, {x1, y, z0}, {0, 1, 0}, area);
  }
  /// A down-facing horizontal rectangle at height y (a one-sided ceiling).
  SceneBuilder& ceiling(float x0, float z0, float x1, float z1, float y) {
    return quad({x0, y, z0}, {x0, y, z1}, {x1, y, z1}, {x1, y, z0}, {0, -1, 0});
  }
  /// A closed box with outward-facing sides.
  SceneBuilder& box(Vec3 lo, Vec3 hi, uint8_t area = kAreaGround) {
    floor(lo.x, lo.z, hi.x, hi.z, hi.y, area);
    ceiling(lo.x, lo.z, hi.x, hi.z, lo.y);
    quad({lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {lo.x, lo.y, hi.z}, {-1, 0, 0});
    quad({hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}, {1, 0, 0});
    quad({lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}, {0, 0, -1});
    quad({lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {0, 0, 1});
    return *this;
  }
  /// One triangle as given.
  SceneBuilder& triangle(Vec3 a, Vec3 b, Vec3 c, uint8_t area = kAreaGround) {
    for (const Vec3& p : {a, b, c}) {
      mesh_.indices.push_back(static_cast<uint32_t>(mesh_.verts.size()));
      mesh_.verts.push_back(p);
      mesh_.bounds.expand(p);
    }
    mesh_.triAreas.push_back(area);
    return *this;
  }
  /// The finished mesh.
  const bake::InputMesh& mesh() const { return mesh_; }

 private:
  static Vec3 sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  static Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
  bake::InputMesh mesh_;
};

/// A single-tile bake of a small scene: the config (tile large enough for the whole scene),
/// the RasterLevel and tile (0, 0)'s compact heightfield.
struct RasterizedScene {
  BakeConfig config;
  std::unique_ptr<bake::RasterLevel> level;
  bake::CompactHeightfield field;

  /// Index of the walkable span (area != null) in the cell under world (x, z) whose floor is
  /// within 0.35 m of y, if any.
  std::optional<uint32_t> walkableSpanAt(float x, float y, float z) const {
    const auto cx = static_cast<int32_t>(std::floor((x - field.origin.x) / field.cellSizeM));
    const auto cz = static_cast<int32_t>(std::floor((z - field.origin.z) / field.cellSizeM));
    if (cx < 0 || cz < 0 || cx >= field.width || cz >= field.depth) return std::nullopt;
    const bake::CompactCell& cell = field.cells[static_cast<size_t>(field.cellIndex(cx, cz))];
    for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
      const float floorY = field.origin.y + static_cast<float>(field.spans[s].floorY) * field.cellHeightM;
      if (field.areas[s] != kAreaNull && std::fabs(floorY - y) <= 0.35f) return s;
    }
    return std::nullopt;
  }
  /// True when a walkable span exists at (x, y, z).
  bool walkable(float x, float y, float z) const { return walkableSpanAt(x, y, z).has_value(); }

  /// True when walkable spans at the two points are joined by walkable links.
  bool connected(Vec3 a, Vec3 b) const {
    const auto from = walkableSpanAt(a.x, a.y, a.z), to = walkableSpanAt(b.x, b.y, b.z);
    if (!from || !to) return false;
    std::vector<int32_t> spanCell(field.spans.size());
    for (int32_t c = 0; c < field.width * field.depth; ++c) {
      const bake::CompactCell& cell = field.cells[static_cast<size_t>(c)];
      for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) spanCell[s] = c;
    }
    std::vector<bool> seen(field.spans.size(), false);
    std::queue<uint32_t> open;
    open.push(*from);
    seen[*from] = true;
    while (!open.empty()) {
      const uint32_t s = open.front();
      open.pop();
      if (s == *to) return true;
      for (int dir = 0; dir < 4; ++dir) {
        const int64_t n = field.neighbourSpan(spanCell[s] % field.width, spanCell[s] / field.width, s, dir);
        if (n < 0 || seen[n] || field.areas[n] == kAreaNull) continue;
        seen[n] = true;
        open.push(static_cast<uint32_t>(n));
      }
    }
    return false;
  }

  /// Region id of the walkable span at (x, y, z), or 0.
  uint16_t regionAt(float x, float y, float z) const {
    const auto s = walkableSpanAt(x, y, z);
    return s ? field.regions[*s] : uint16_t{0};
  }
};

/// The default (paper) config with one tile big enough for a scene of up to ~25 m.
inline BakeConfig singleTileConfig() {
  BakeConfig config;
  config.tileSizeCells = 256;
  return config;
}

/// Rasterizes tile (0, 0) of `mesh` (which must outlive the result).
inline RasterizedScene rasterize(const bake::InputMesh& mesh, const BakeConfig& config = singleTileConfig()) {
  RasterizedScene scene;
  scene.config = config;
  auto level = bake::RasterLevel::create(mesh, config);
  if (!level.ok()) return scene;
  scene.level = std::move(level).value();
  bake::RasterTimings timings;
  auto field = scene.level->rasterizeTile(scene.level->tileRect(0, 0), timings);
  if (field.ok()) scene.field = std::move(field).value();
  return scene;
}

}  // namespace nav::test
