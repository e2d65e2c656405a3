/// @file crowd_scenarios.cpp
/// Start and goal points of the crowd scenarios (see crowd_scenarios.h).

#include "crowd_scenarios.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace nav::cli {

namespace {

constexpr float kGridSlackM = 0.9f;        ///< gap between neighbouring grid and ring starts beyond touching
constexpr float kRandomSlackM = 0.1f;      ///< least gap between random starts beyond touching
constexpr float kGroupOffsetM = 20.0f;     ///< distance of the groups from the centre
constexpr float kRandomHalfSizeM = 45.0f;  ///< random points lie in |x|, |z| <= this
constexpr int kTriesPerPoint = 200;

/// The point on the mesh at `pointM` when the mesh lies under it (within 1 cm horizontally).
bool onMesh(runtime::NavQuery& query, const Vec3& pointM, Vec3& snappedM) {
  const runtime::NearestPoly nearest = query.findNearestPoly(pointM, {0.5f, 2.0f, 0.5f}, {});
  if (nearest.status != runtime::QueryStatus::Ok) return false;
  if (std::hypot(nearest.point.x - pointM.x, nearest.point.z - pointM.z) > 0.01f) return false;
  snappedM = nearest.point;
  return true;
}

/// Appends the trip when its start is on the mesh; false otherwise.
bool tryAdd(runtime::NavQuery& query, const Vec3& startM, const Vec3& goalM, std::vector<CrowdTrip>& trips) {
  Vec3 snappedM;
  if (!onMesh(query, startM, snappedM)) return false;
  trips.push_back({snappedM, goalM});
  return true;
}

/// Rings from 20 m outwards, `spacingM` apart, all agents targeting the centre.
std::vector<CrowdTrip> convergenceTrips(int agents, float spacingM, runtime::NavQuery& query) {
  std::vector<CrowdTrip> trips;
  for (float ringM = kGroupOffsetM; ringM < kRandomHalfSizeM + 5 && std::ssize(trips) < agents; ringM += spacingM) {
    const int slots = static_cast<int>(std::floor(2 * std::numbers::pi_v<float> * ringM / spacingM));
    for (int i = 0; i < slots && std::ssize(trips) < agents; ++i) {
      const float angle = 2 * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(slots);
      tryAdd(query, {ringM * std::cos(angle), 0, ringM * std::sin(angle)}, {0, 0, 0}, trips);
    }
  }
  return trips;
}

/// A square-ish grid of `count` points, `spacingM` apart, centred on (cxM, czM), row by row.
std::vector<Vec3> groupGrid(int count, float cxM, float czM, float spacingM) {
  const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<float>(count)))));
  const int rows = (count + columns - 1) / columns;
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i) {
    const float u = static_cast<float>(i % columns) - 0.5f * static_cast<float>(columns - 1);
    const float v = static_cast<float>(i / columns) - 0.5f * static_cast<float>(rows - 1);
    points.push_back({cxM + u * spacingM, 0, czM + v * spacingM});
  }
  return points;
}

/// Groups at `centres` (sizes split evenly, the first ones one larger), each agent going to
/// `mirror` of its start.
template <typename Mirror>
std::vector<CrowdTrip> groupTrips(int agents, const std::vector<Vec3>& centres, float spacingM,
                                  runtime::NavQuery& query, Mirror mirror) {
  std::vector<CrowdTrip> trips;
  const int groups = static_cast<int>(centres.size());
  for (int g = 0; g < groups; ++g) {
    const int count = agents / groups + (g < agents % groups ? 1 : 0);
    for (const Vec3& p : groupGrid(count, centres[g].x, centres[g].z, spacingM)) tryAdd(query, p, mirror(p), trips);
  }
  return trips;
}

/// Random starts at least `spacingM` apart, random goals.
Result<std::vector<CrowdTrip>> randomTrips(int agents, float spacingM, ScenarioRandom& random,
                                           runtime::NavQuery& query) {
  std::vector<CrowdTrip> trips;
  for (int tries = 0; std::ssize(trips) < agents && tries < agents * kTriesPerPoint; ++tries) {
    Result<Vec3> start = randomPointOnMesh(random, query);
    if (!start.ok()) return start.error();
    const Vec3 s = start.value();
    const bool crowded = std::any_of(trips.begin(), trips.end(), [&](const CrowdTrip& t) {
      return std::hypot(t.startM.x - s.x, t.startM.z - s.z) < spacingM;
    });
    if (crowded) continue;
    Result<Vec3> goal = randomPointOnMesh(random, query);
    if (!goal.ok()) return goal.error();
    trips.push_back({s, goal.value()});
  }
  return trips;
}

}  // namespace

float ScenarioRandom::unit() {
  state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
  return static_cast<float>(state_ >> 40) / 16777216.0f;
}

Result<Vec3> randomPointOnMesh(ScenarioRandom& random, runtime::NavQuery& query) {
  for (int i = 0; i < kTriesPerPoint; ++i) {
    const Vec3 pointM{(2 * random.unit() - 1) * kRandomHalfSizeM, 0, (2 * random.unit() - 1) * kRandomHalfSizeM};
    Vec3 snappedM;
    if (onMesh(query, pointM, snappedM)) return snappedM;
  }
  return makeError(ErrorKind::InvalidInput, "no mesh under the random points within 45 m of the origin");
}

Result<std::vector<CrowdTrip>> scenarioTrips(const std::string& scenario, int agents, float radiusM,
                                             ScenarioRandom& random, runtime::NavQuery& query) {
  const float spacingM = 2 * radiusM + kGridSlackM;
  const float d = kGroupOffsetM;
  std::vector<CrowdTrip> trips;
  if (scenario == "convergence") {
    trips = convergenceTrips(agents, spacingM, query);
  } else if (scenario == "opposing") {
    trips = groupTrips(agents, {{-d, 0, 0}, {d, 0, 0}}, spacingM, query, [](const Vec3& p) {
      return Vec3{-p.x, p.y, p.z};
    });
  } else if (scenario == "crossing") {
    trips = groupTrips(agents, {{d, 0, 0}, {-d, 0, 0}, {0, 0, d}, {0, 0, -d}}, spacingM, query, [](const Vec3& p) {
      return Vec3{-p.x, p.y, -p.z};
    });
  } else if (scenario == "random") {
    Result<std::vector<CrowdTrip>> placed = randomTrips(agents, 2 * radiusM + kRandomSlackM, random, query);
    if (!placed.ok()) return placed.error();
    trips = std::move(placed.value());
  } else {
    return makeError(ErrorKind::InvalidInput, "unknown scenario '" + scenario + "'");
  }
  if (std::ssize(trips) < agents) {
    return makeError(ErrorKind::InvalidInput, "scenario " + scenario + ": only " + std::to_string(trips.size()) +
                                                  " of " + std::to_string(agents) +
                                                  " agents could be placed on the mesh");
  }
  return trips;
}

}  // namespace nav::cli
