/// @file obstacle_scenario.cpp
/// Placement of `navbench obstacles`' swinging boxes, the per-version footprint record and the
/// checked random path query (obstacle_scenario.h).

#include "obstacle_scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace nav::cli {

namespace {

using runtime::NavQuery;
using runtime::QueryFilter;
using runtime::QueryStatus;

/// The union of every resident tile's bounds.
Aabb levelBox(const runtime::NavMesh& mesh) {
  Aabb box;
  const std::shared_ptr<const runtime::Snapshot> snapshot = mesh.snapshot();
  for (const runtime::TileKey& key : snapshot->tileKeys()) box.expand(snapshot->tileAt(key)->bounds);
  return box;
}

/// True when the surface runs free of walls for `lengthM` both ways along (dx, dz) from `at`.
bool freeBothWays(NavQuery& query, const runtime::NearestPoly& at, float dx, float dz, float lengthM) {
  for (const float sign : {1.0f, -1.0f}) {
    const Vec3 end{at.point.x + sign * dx * lengthM, at.point.y, at.point.z + sign * dz * lengthM};
    const runtime::RaycastResult ray = query.raycast(at.ref, at.point, end, QueryFilter{});
    if (ray.status != QueryStatus::Ok || ray.hit) return false;
  }
  return true;
}

/// The open candidate points of a grid over `box` for swings along x (first) or z (second).
struct Candidate {
  Vec3 groundM;
  bool freeX = false;  ///< a swing along x runs free
  bool freeZ = false;  ///< a swing along z runs free
};

/// `acrossToo`: the ground must also be free across the swing for the grown half size (else
/// a box may block a narrow corridor, as in the maze).
std::vector<Candidate> openCandidates(NavQuery& query, const Aabb& box, const PlacementParams& params, bool acrossToo) {
  const float areaM2 = (box.max.x - box.min.x) * (box.max.z - box.min.z);
  const float stepM = params.spacingM > 0 ? params.spacingM : std::max(1.0f, std::sqrt(areaM2 / 4000.0f));
  constexpr float kMarginM = 0.3f;
  const float reachX = params.halfExtentsM.x + params.agentRadiusM + kMarginM;
  const float reachZ = params.halfExtentsM.z + params.agentRadiusM + kMarginM;
  const Vec3 searchBox{stepM * 0.25f, (box.max.y - box.min.y) * 0.5f + 1.0f, stepM * 0.25f};
  std::vector<Candidate> open;
  for (float z = box.min.z + stepM * 0.5f; z < box.max.z; z += stepM) {
    for (float x = box.min.x + stepM * 0.5f; x < box.max.x; x += stepM) {
      const runtime::NearestPoly at =
          query.findNearestPoly({x, (box.min.y + box.max.y) * 0.5f, z}, searchBox, QueryFilter{});
      if (at.status != QueryStatus::Ok || !at.overPoly) continue;
      const bool freeX = freeBothWays(query, at, 1, 0, params.amplitudeM + reachX) &&
                         (!acrossToo || freeBothWays(query, at, 0, 1, reachZ));
      const bool freeZ = freeBothWays(query, at, 0, 1, params.amplitudeM + reachZ) &&
                         (!acrossToo || freeBothWays(query, at, 1, 0, reachX));
      if (freeX || freeZ) open.push_back({at.point, freeX, freeZ});
    }
  }
  return open;
}

float distanceSqXZ(const Vec3& a, const Vec3& b) { return (a.x - b.x) * (a.x - b.x) + (a.z - b.z) * (a.z - b.z); }

}  // namespace

Vec3 ObstacleSwing::centerAt(double tS) const {
  const auto offsetM = static_cast<float>(amplitudeM * std::sin(2.0 * std::numbers::pi * tS / periodS));
  return alongX ? Vec3{restM.x + offsetM, restM.y, restM.z} : Vec3{restM.x, restM.y, restM.z + offsetM};
}

Result<std::vector<ObstacleSwing>> placeObstacles(const runtime::NavMesh& mesh, NavQuery& query,
                                                  const PlacementParams& params) {
  std::vector<Candidate> open = openCandidates(query, levelBox(mesh), params, true);
  if (static_cast<int>(open.size()) < params.count) open = openCandidates(query, levelBox(mesh), params, false);
  std::vector<ObstacleSwing> swings;
  std::vector<float> nearestSq(open.size(), std::numeric_limits<float>::max());
  size_t next = 0;  // farthest-first from the first open candidate
  while (static_cast<int>(swings.size()) < params.count && !open.empty()) {
    const Candidate& pick = open[next];
    const bool wantX = swings.size() % 2 == 0;  // x and z alternately, where the ground allows
    const bool alongX = wantX ? pick.freeX : !pick.freeZ;
    swings.push_back({{pick.groundM.x, pick.groundM.y + params.halfExtentsM.y, pick.groundM.z},
                      alongX,
                      params.amplitudeM,
                      params.periodS});
    float farthestSq = -1;
    for (size_t i = 0; i < open.size(); ++i) {
      nearestSq[i] = std::min(nearestSq[i], distanceSqXZ(open[i].groundM, pick.groundM));
      if (nearestSq[i] > farthestSq) farthestSq = nearestSq[i], next = i;
    }
    if (farthestSq <= 0) break;  // every open place is taken
  }
  if (static_cast<int>(swings.size()) < params.count) {
    return makeError(ErrorKind::InvalidInput, "the level has open ground for " + std::to_string(swings.size()) +
                                                  " of " + std::to_string(params.count) + " obstacles");
  }
  return swings;
}

void FootprintHistory::record(uint64_t version, std::vector<dynamic::Footprint> footprints) {
  auto shared = std::make_shared<const std::vector<dynamic::Footprint>>(std::move(footprints));
  {
    std::lock_guard lock(mutex_);
    byVersion_[version] = std::move(shared);
  }
  recorded_.notify_all();
}

std::shared_ptr<const std::vector<dynamic::Footprint>> FootprintHistory::at(uint64_t version) const {
  std::unique_lock lock(mutex_);
  recorded_.wait(lock, [&] { return !byVersion_.empty() && byVersion_.rbegin()->first >= version; });
  auto it = byVersion_.upper_bound(version);  // the last record at or before version
  return it == byVersion_.begin() ? std::make_shared<const std::vector<dynamic::Footprint>>() : std::prev(it)->second;
}

bool pathCrosses(std::span<const runtime::PathCorner> corners, const std::vector<dynamic::Footprint>& footprints) {
  for (size_t i = 1; i < corners.size(); ++i) {
    for (const dynamic::Footprint& footprint : footprints) {
      if (dynamic::segmentCrossesFootprint(corners[i - 1].pos, corners[i].pos, footprint, kCrossingToleranceM))
        return true;
    }
  }
  return false;
}

CheckedPath checkedRandomPath(NavQuery& query, uint64_t& rngState, const FootprintHistory& history,
                              PathScratch& scratch) {
  CheckedPath out;
  runtime::SnapshotHold hold(query);
  const QueryFilter filter;
  const runtime::RandomPoint start = query.findRandomPoint(filter, rngState);
  const runtime::RandomPoint goal = query.findRandomPoint(filter, rngState);
  out.version = query.snapshot() != nullptr ? query.snapshot()->version() : 0;
  if (start.status != QueryStatus::Ok || goal.status != QueryStatus::Ok) {
    out.failed = true;
    return out;
  }
  const runtime::PathResult path =
      query.findPath(start.ref, goal.ref, start.point, goal.point, filter, scratch.corridor);
  if (path.status != QueryStatus::Ok && path.status != QueryStatus::Partial) {
    out.failed = true;
    return out;
  }
  const runtime::StraightPathResult straight =
      query.findStraightPath(start.point, goal.point, scratch.corridor, scratch.corners);
  if (straight.status != QueryStatus::Ok) {
    out.failed = true;
    return out;
  }
  out.crosses = pathCrosses(scratch.corners, *history.at(out.version));
  return out;
}

}  // namespace nav::cli
