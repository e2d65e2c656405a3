/// @file door_volumes.cpp
/// Door volume geometry: the door node name rule, the XZ convex hull (Andrew's monotone chain,
/// in double precision so that the corners and so the bake's bytes do not depend on the
/// compiler's float contraction) and the point-in-convex-polygon test (all edge cross products
/// of one sign).

#include "door_volumes.h"

#include <algorithm>
#include <cctype>

namespace nav::bake {
namespace {

/// Twice the signed area of triangle (o, a, b) on XZ: > 0 when o -> a -> b turns counter-clockwise in (x, z).
double cross(const PointXZ& o, const PointXZ& a, const PointXZ& b) {
  return (double(a.x) - o.x) * (double(b.z) - o.z) - (double(a.z) - o.z) * (double(b.x) - o.x);
}

/// Appends the chain of one side of the hull over `sorted` to `hull` (its last corner is left
/// off, as it starts the other side's chain).
template <class Iterator>
void appendChain(Iterator first, Iterator last, std::vector<PointXZ>& hull) {
  const size_t start = hull.size();
  for (Iterator it = first; it != last; ++it) {
    while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), *it) <= 0) hull.pop_back();
    hull.push_back(*it);
  }
  hull.pop_back();
}

}  // namespace

namespace {

/// True when `nodeName`, in lower case, starts with `word`, and is not an assimp FBX helper.
bool isMarkerWord(std::string_view nodeName, std::string_view word) {
  // assimp's FBX importer puts pivot helpers "NAME_$AssimpFbx$_Translation" (and the like) above
  // the node NAME: the node itself starts the door, below them.
  constexpr std::string_view kAssimpFbxHelper = "$AssimpFbx$";
  if (nodeName.size() < word.size() || nodeName.find(kAssimpFbxHelper) != std::string_view::npos) return false;
  for (size_t i = 0; i < word.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(nodeName[i])) != word[i]) return false;
  }
  return true;
}

}  // namespace

bool isDoorNodeName(std::string_view nodeName) { return isMarkerWord(nodeName, "door"); }

bool isWaypointNodeName(std::string_view nodeName) { return isMarkerWord(nodeName, "waypoint"); }

std::vector<PointXZ> convexHullXZ(std::vector<PointXZ> points) {
  std::sort(points.begin(), points.end(),
            [](const PointXZ& a, const PointXZ& b) { return a.x != b.x ? a.x < b.x : a.z < b.z; });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<PointXZ> hull;
  appendChain(points.begin(), points.end(), hull);
  appendChain(points.rbegin(), points.rend(), hull);
  return hull;
}

bool insideConvexXZ(std::span<const PointXZ> hull, float x, float z) {
  if (hull.size() < 3) return false;
  const PointXZ p{x, z};
  bool anyPositive = false, anyNegative = false;
  for (size_t i = 0; i < hull.size(); ++i) {
    const double side = cross(hull[i], hull[(i + 1) % hull.size()], p);
    anyPositive = anyPositive || side > 0;
    anyNegative = anyNegative || side < 0;
  }
  return !(anyPositive && anyNegative);
}

std::vector<uint32_t> doorsReachingBox(const InputMesh& mesh, const BoxXZ& box) {
  std::vector<uint32_t> found;
  for (uint32_t d = 0; d < mesh.doors.size(); ++d) {
    const std::vector<PointXZ>& hull = mesh.doors[d].hullXZ;
    if (hull.empty()) continue;
    BoxXZ own{hull[0].x, hull[0].z, hull[0].x, hull[0].z};
    for (const PointXZ& p : hull) {
      own = {std::min(own.minX, p.x), std::min(own.minZ, p.z), std::max(own.maxX, p.x), std::max(own.maxZ, p.z)};
    }
    if (own.maxX >= box.minX && own.minX <= box.maxX && own.maxZ >= box.minZ && own.minZ <= box.maxZ)
      found.push_back(d);
  }
  return found;
}

}  // namespace nav::bake
