/// @file mesh.cpp
/// Solids as outward-wound flat-shaded triangles (see mesh.h).

#include "mesh.h"

#include <algorithm>
#include <cmath>

namespace nav::samples {
namespace {

Vec3 sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

Vec3 normalized(Vec3 v) {
  const float length = std::sqrt(dot(v, v));
  return {v.x / length, v.y / length, v.z / length};
}

}  // namespace

void addFacing(Mesh& mesh, const std::vector<Vec3>& corners, Vec3 outward) {
  std::vector<Vec3> ordered = corners;
  Vec3 normal = cross(sub(ordered[1], ordered[0]), sub(ordered[2], ordered[0]));
  if (dot(normal, outward) < 0) {
    std::reverse(ordered.begin(), ordered.end());
    normal = Vec3{-normal.x, -normal.y, -normal.z};
  }
  normal = normalized(normal);
  const auto first = static_cast<uint32_t>(mesh.positions.size());
  for (const Vec3& corner : ordered) {
    mesh.positions.push_back(corner);
    mesh.normals.push_back(normal);
  }
  for (uint32_t i = 1; i + 1 < ordered.size(); ++i) {  // a fan: the polygon is convex
    mesh.indices.insert(mesh.indices.end(), {first, first + i, first + i + 1});
  }
}

void addBox(Mesh& mesh, const Box& box) {
  const Vec3 lo = box.min;
  const Vec3 hi = box.max;
  addFacing(mesh, {{lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}}, {0, 1, 0});
  addFacing(mesh, {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}}, {0, -1, 0});
  addFacing(mesh, {{lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {lo.x, lo.y, hi.z}}, {-1, 0, 0});
  addFacing(mesh, {{hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}}, {1, 0, 0});
  addFacing(mesh, {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}}, {0, 0, -1});
  addFacing(mesh, {{lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}}, {0, 0, 1});
}

void addRampRisingX(Mesh& mesh, const Box& box, float bottomY) {
  const Vec3 lo = box.min;
  const Vec3 hi = box.max;
  // The slope's outward normal: +z crossed with the rising direction points up and back (-x).
  const Vec3 slopeUp = cross({0, 0, 1}, sub({hi.x, hi.y, lo.z}, {lo.x, lo.y, lo.z}));
  addFacing(mesh, {{lo.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {lo.x, lo.y, hi.z}}, slopeUp);
  addFacing(mesh, {{lo.x, bottomY, lo.z}, {hi.x, bottomY, lo.z}, {hi.x, bottomY, hi.z}, {lo.x, bottomY, hi.z}},
            {0, -1, 0});
  addFacing(mesh, {{hi.x, bottomY, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, bottomY, hi.z}}, {1, 0, 0});
  const bool hasFoot = bottomY < lo.y;  // a low front face under the foot of the slope
  if (hasFoot) {
    addFacing(mesh, {{lo.x, bottomY, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, bottomY, hi.z}}, {-1, 0, 0});
  }
  for (const float z : {lo.z, hi.z}) {  // the two side faces: triangles, or trapezoids with a foot
    const Vec3 outward{0, 0, z == lo.z ? -1.0f : 1.0f};
    if (hasFoot) {
      addFacing(mesh, {{lo.x, bottomY, z}, {hi.x, bottomY, z}, {hi.x, hi.y, z}, {lo.x, lo.y, z}}, outward);
    } else {
      addFacing(mesh, {{lo.x, lo.y, z}, {hi.x, bottomY, z}, {hi.x, hi.y, z}}, outward);
    }
  }
}

void addStairsRisingZ(Mesh& mesh, const Box& box, int steps, float bottomY) {
  const float treadM = (box.max.z - box.min.z) / static_cast<float>(steps);
  const float riserM = (box.max.y - box.min.y) / static_cast<float>(steps);
  for (int k = 1; k <= steps; ++k) {
    const float z0 = box.min.z + treadM * static_cast<float>(k - 1);
    const float z1 = k == steps ? box.max.z : box.min.z + treadM * static_cast<float>(k);
    const float top = k == steps ? box.max.y : box.min.y + riserM * static_cast<float>(k);
    addBox(mesh, {{box.min.x, bottomY, z0}, {box.max.x, top, z1}});
  }
}

void addGabledBlock(Mesh& mesh, const Box& box, float eaveY) {
  const Vec3 lo = box.min;
  const Vec3 hi = box.max;
  const float ridgeX = (lo.x + hi.x) / 2;
  const float halfWidth = (hi.x - lo.x) / 2;
  const float rise = hi.y - eaveY;
  addFacing(mesh, {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}}, {0, -1, 0});
  if (eaveY > lo.y) {
    addFacing(mesh, {{lo.x, lo.y, lo.z}, {lo.x, eaveY, lo.z}, {lo.x, eaveY, hi.z}, {lo.x, lo.y, hi.z}}, {-1, 0, 0});
    addFacing(mesh, {{hi.x, lo.y, lo.z}, {hi.x, eaveY, lo.z}, {hi.x, eaveY, hi.z}, {hi.x, lo.y, hi.z}}, {1, 0, 0});
  }
  // The slopes' outward normals point up and away from the ridge.
  addFacing(mesh, {{lo.x, eaveY, lo.z}, {ridgeX, hi.y, lo.z}, {ridgeX, hi.y, hi.z}, {lo.x, eaveY, hi.z}},
            {-rise, halfWidth, 0});
  addFacing(mesh, {{hi.x, eaveY, lo.z}, {ridgeX, hi.y, lo.z}, {ridgeX, hi.y, hi.z}, {hi.x, eaveY, hi.z}},
            {rise, halfWidth, 0});
  for (const float z : {lo.z, hi.z}) {  // the two pentagonal ends
    std::vector<Vec3> end = {{lo.x, lo.y, z}, {hi.x, lo.y, z}, {hi.x, eaveY, z}, {ridgeX, hi.y, z}, {lo.x, eaveY, z}};
    if (eaveY <= lo.y) end = {{lo.x, lo.y, z}, {hi.x, lo.y, z}, {ridgeX, hi.y, z}};
    addFacing(mesh, end, {0, 0, z == lo.z ? -1.0f : 1.0f});
  }
}

void addSlabWithHoles(Mesh& mesh, const Box& slab, const std::vector<Box>& holes) {
  // Cut the slab into bands at every hole's north and south edge; in each band, lay boxes
  // between the holes that cross it.
  std::vector<float> zBreaks = {slab.min.z, slab.max.z};
  for (const Box& hole : holes) zBreaks.insert(zBreaks.end(), {hole.min.z, hole.max.z});
  std::sort(zBreaks.begin(), zBreaks.end());
  zBreaks.erase(std::unique(zBreaks.begin(), zBreaks.end()), zBreaks.end());
  for (size_t band = 0; band + 1 < zBreaks.size(); ++band) {
    const float z0 = zBreaks[band];
    const float z1 = zBreaks[band + 1];
    std::vector<Box> crossing;
    for (const Box& hole : holes) {
      if (hole.min.z < z1 && hole.max.z > z0) crossing.push_back(hole);
    }
    std::sort(crossing.begin(), crossing.end(), [](const Box& a, const Box& b) { return a.min.x < b.min.x; });
    float x = slab.min.x;
    for (const Box& hole : crossing) {
      if (hole.min.x > x) addBox(mesh, {{x, slab.min.y, z0}, {hole.min.x, slab.max.y, z1}});
      x = std::max(x, hole.max.x);
    }
    if (slab.max.x > x) addBox(mesh, {{x, slab.min.y, z0}, {slab.max.x, slab.max.y, z1}});
  }
}

void addOneSidedQuad(Mesh& mesh, Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 outward) {
  addFacing(mesh, {a, b, c, d}, outward);
}

}  // namespace nav::samples
