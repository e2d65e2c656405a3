/// @file surface_move.cpp
/// Surface moves (see surface_move.h).

#include "surface_move.h"

#include <algorithm>
#include <cmath>

namespace nav::crowd::detail {
namespace {

/// How far short of a wall a move stops, metres.
constexpr float kWallBackOffM = 0.001f;

struct Leg {
  bool ok = false;
  bool hit = false;
  runtime::PolyRef poly;
  Vec3 pointM;
  Vec3 wallNormal;
};

/// One raycast leg, stopped kWallBackOffM short of a wall.
Leg castLeg(runtime::NavQuery& query, const runtime::QueryFilter& filter, runtime::PolyRef startPoly,
            const Vec3& startM, const Vec3& goalM, std::vector<runtime::PolyRef>& crossed) {
  Leg leg;
  const runtime::RaycastResult ray = query.raycast(startPoly, startM, goalM, filter, crossed);
  if (!runtime::hasResult(ray.status) || !ray.lastPoly) return leg;
  leg.ok = true;
  leg.hit = ray.hit;
  leg.poly = ray.lastPoly;
  leg.wallNormal = ray.hitNormal;
  const float dx = goalM.x - startM.x, dz = goalM.z - startM.z;
  const float lengthM = std::sqrt(dx * dx + dz * dz);
  const float t = ray.hit && lengthM > 0 ? std::max(ray.t - kWallBackOffM / lengthM, 0.0f) : ray.t;
  leg.pointM = {startM.x + dx * t, startM.y, startM.z + dz * t};
  return leg;
}

/// `pointM` put on the surface of `poly` (clamped into it, at its height).
Vec3 onSurface(runtime::NavQuery& query, runtime::PolyRef poly, const Vec3& pointM) {
  const runtime::PolyPoint closest = query.closestPointOnPoly(poly, pointM);
  return closest.status == runtime::QueryStatus::Ok ? closest.point : pointM;
}

}  // namespace

SurfacePosition moveOnSurface(runtime::NavQuery& query, const runtime::QueryFilter& filter, runtime::PolyRef startPoly,
                              const Vec3& startM, const Vec3& goalM, std::vector<runtime::PolyRef>& crossed) {
  SurfacePosition result;
  Leg leg = castLeg(query, filter, startPoly, startM, goalM, crossed);
  if (!leg.ok) return result;
  if (leg.hit) {
    // Slide: the motion left, without its component into the wall.
    const Vec3 rest{goalM.x - leg.pointM.x, 0, goalM.z - leg.pointM.z};
    const float into = rest.x * leg.wallNormal.x + rest.z * leg.wallNormal.z;
    const Vec3 slideGoal{leg.pointM.x + rest.x - into * leg.wallNormal.x, leg.pointM.y,
                         leg.pointM.z + rest.z - into * leg.wallNormal.z};
    const Vec3 slideStart = onSurface(query, leg.poly, leg.pointM);
    const Leg slide = castLeg(query, filter, leg.poly, slideStart, slideGoal, crossed);
    if (slide.ok) leg = slide;
  }
  result.ok = true;
  result.poly = leg.poly;
  result.pointM = onSurface(query, leg.poly, leg.pointM);
  return result;
}

}  // namespace nav::crowd::detail
