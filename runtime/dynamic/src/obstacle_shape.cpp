/// @file obstacle_shape.cpp
/// Obstacle footprints: the grown outline of a box or a cylinder in XZ and the y range that
/// blocks an agent, and the segment test paths are checked with.

#include "nav/dynamic/obstacle_shape.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace nav::dynamic {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Error invalid(const std::string& what) { return makeError(ErrorKind::InvalidInput, "obstacle: " + what); }

/// (x, z) of the local point (u, v) turned by `yawRad` and moved to `center`.
Vec3 placed(const ObstaclePose& pose, float u, float v, float y) {
  const float c = std::cos(pose.yawRad);
  const float s = std::sin(pose.yawRad);
  return {pose.centerM.x + c * u - s * v, y, pose.centerM.z + s * u + c * v};
}

float halfHeightM(const ObstacleShape& shape) {
  return shape.kind == ShapeKind::Box ? shape.halfExtentsM.y : shape.heightM * 0.5f;
}

/// Outline points counter-clockwise in (x, z) for a rectangle of half sizes hx, hz.
std::vector<Vec3> rectangle(const ObstaclePose& pose, float hx, float hz) {
  const float y = pose.centerM.y;
  return {placed(pose, -hx, -hz, y), placed(pose, hx, -hz, y), placed(pose, hx, hz, y), placed(pose, -hx, hz, y)};
}

/// The regular polygon circumscribing the circle of `radiusM` (its edges touch the circle).
std::vector<Vec3> circumscribed(const ObstaclePose& pose, float radiusM) {
  const float cornerM = radiusM / std::cos(std::numbers::pi_v<float> / kCylinderSides);
  std::vector<Vec3> outline;
  outline.reserve(kCylinderSides);
  for (int i = 0; i < kCylinderSides; ++i) {
    const float angle = (2.0f * std::numbers::pi_v<float> * static_cast<float>(i)) / kCylinderSides;
    outline.push_back(placed(pose, cornerM * std::cos(angle), cornerM * std::sin(angle), pose.centerM.y));
  }
  return outline;
}

}  // namespace

Status validateObstacle(const ObstacleShape& shape, const ObstaclePose& pose) {
  if (!finite(pose.centerM) || !std::isfinite(pose.yawRad)) return invalid("pose is not finite");
  if (shape.kind == ShapeKind::Box) {
    if (!finite(shape.halfExtentsM)) return invalid("box half extents are not finite");
    if (!(shape.halfExtentsM.x > 0 && shape.halfExtentsM.y > 0 && shape.halfExtentsM.z > 0)) {
      return invalid("box half extents must be > 0");
    }
    return {};
  }
  if (shape.kind != ShapeKind::Cylinder) return invalid("unknown shape kind");
  if (!std::isfinite(shape.radiusM) || !std::isfinite(shape.heightM)) return invalid("cylinder size is not finite");
  if (!(shape.radiusM > 0 && shape.heightM > 0)) return invalid("cylinder radius and height must be > 0");
  return {};
}

Footprint obstacleFootprint(const ObstacleShape& shape, const ObstaclePose& pose, const AgentSize& agent) {
  Footprint footprint;
  footprint.outline = shape.kind == ShapeKind::Box
                          ? rectangle(pose, shape.halfExtentsM.x + agent.radiusM, shape.halfExtentsM.z + agent.radiusM)
                          : circumscribed(pose, shape.radiusM + agent.radiusM);
  const float half = halfHeightM(shape);
  footprint.minYM = pose.centerM.y - half - agent.heightM;
  footprint.maxYM = pose.centerM.y + half;
  return footprint;
}

Aabb footprintBounds(const Footprint& footprint) {
  Aabb box;
  for (const Vec3& p : footprint.outline) box.expand(Vec3{p.x, footprint.minYM, p.z});
  box.expand(Vec3{box.min.x, footprint.maxYM, box.min.z});
  return box;
}

bool segmentCrossesFootprint(const Vec3& a, const Vec3& b, const Footprint& footprint, float toleranceM) {
  if (std::max(a.y, b.y) < footprint.minYM || std::min(a.y, b.y) > footprint.maxYM) return false;
  const size_t n = footprint.outline.size();
  float enterT = 0;
  float leaveT = 1;
  for (size_t i = 0; i < n; ++i) {  // Cyrus-Beck: clip a -> b to each inner half-plane
    const Vec3& p = footprint.outline[i];
    const Vec3& q = footprint.outline[(i + 1) % n];
    const float lengthM = std::hypot(q.x - p.x, q.z - p.z);
    if (lengthM <= 0) continue;
    const float nx = (q.z - p.z) / lengthM;  // outward normal of a counter-clockwise (x, z) edge
    const float nz = -(q.x - p.x) / lengthM;
    const float da = nx * (a.x - p.x) + nz * (a.z - p.z) + toleranceM;  // < 0: inside the shrunk edge
    const float db = nx * (b.x - p.x) + nz * (b.z - p.z) + toleranceM;
    if (da >= 0 && db >= 0) return false;
    if (da < 0 && db < 0) continue;
    const float t = da / (da - db);
    if (da >= 0) enterT = std::max(enterT, t);
    else leaveT = std::min(leaveT, t);
    if (enterT >= leaveT) return false;
  }
  if (enterT >= leaveT) return false;
  // The part inside in XZ must also meet the footprint's height range (a path on a storey or a
  // ramp above the obstacle passes over it).
  const float enterY = a.y + (b.y - a.y) * enterT;
  const float leaveY = a.y + (b.y - a.y) * leaveT;
  return std::max(enterY, leaveY) >= footprint.minYM && std::min(enterY, leaveY) <= footprint.maxYM;
}

}  // namespace nav::dynamic
