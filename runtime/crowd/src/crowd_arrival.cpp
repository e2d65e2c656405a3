/// @file crowd_arrival.cpp
/// Arrival at a crowded target (see crowd_arrival.h): the neighbours that count are the agents
/// Arrived or Waiting with the same target that touch the agent ahead of it, towards the target.
/// The agent rests on them, like a grain in a pile under gravity pointing at the target, when two
/// hold it from both sides, or one lies straight ahead that is Waiting or stands on the target;
/// otherwise it slides round them (the solver moves it along their edge) into a gap nearer the
/// target. A crowd converging on one point then settles into a
/// dense pack round the agent on the point instead of pressing on it for ever.

#include "crowd_arrival.h"

#include <cmath>

namespace nav::crowd::detail {
namespace {

/// Targets this close (XZ) count as the same, metres: agents sent to one point have the same
/// target once put on the mesh, up to rounding.
constexpr float kSameTargetM = 0.1f;
/// How far beyond touching the grid is searched (agents moved since it was built), metres.
constexpr float kSearchSlackM = 0.5f;
/// Candidates looked at, nearest first: a disc touches at most six of its size.
constexpr size_t kMaxCandidates = 12;
/// A neighbour supports the agent when it lies within 60 degrees of the way to the target: two
/// such, one on each side, leave too narrow a gap between them for the agent (at most
/// 2 x sin 60 x (2 radii + gap) apart, less than the 4 radii it needs).
constexpr float kSupportCosine = 0.5f;
/// One neighbour within 15 degrees of the way to the target supports the agent alone when it is
/// Waiting (blocked itself) or arrived on the target (the first shell round it); an agent that
/// rested by contact has to be one of two.
constexpr float kStraightAheadCosine = 0.966f;

float lengthXz(float x, float z) { return std::sqrt(x * x + z * z); }  // std::hypot is slower
float distanceXz(const Vec3& a, const Vec3& b) { return lengthXz(a.x - b.x, a.z - b.z); }

}  // namespace

bool restsOnArrivedAtTarget(std::span<const CrowdAgent> agents, uint32_t index, const AgentGrid& grid,
                            float contactGapM, std::vector<uint32_t>& scratch, AgentGrid::Scratch& gridScratch) {
  const CrowdAgent& self = agents[index];
  const float rangeM = 2 * self.params.radiusM + contactGapM + kSearchSlackM;
  grid.query({self.feetM.x, self.feetM.z}, rangeM, index, kMaxCandidates, scratch, gridScratch);
  const float toTargetX = self.targetM.x - self.feetM.x, toTargetZ = self.targetM.z - self.feetM.z;
  const float toTargetM = lengthXz(toTargetX, toTargetZ);
  if (toTargetM <= 1e-4f) return false;
  bool left = false, right = false;
  for (uint32_t j : scratch) {
    const CrowdAgent& other = agents[j];
    const bool stopped = other.state == AgentState::Arrived || other.state == AgentState::Waiting;
    if (!other.alive || !stopped || !other.hasTarget) continue;
    if (distanceXz(other.targetM, self.targetM) > kSameTargetM) continue;
    const float dx = other.feetM.x - self.feetM.x, dz = other.feetM.z - self.feetM.z;
    const float centresM = lengthXz(dx, dz);
    if (centresM - self.params.radiusM - other.params.radiusM > contactGapM || centresM <= 1e-4f) continue;
    const float cosine = (dx * toTargetX + dz * toTargetZ) / (centresM * toTargetM);
    if (cosine < kSupportCosine) continue;
    if (cosine >= kStraightAheadCosine && !other.arrivedByContact) return true;
    const float side = toTargetX * dz - toTargetZ * dx;
    left = left || side > 0;
    right = right || side <= 0;
    if (left && right) return true;
  }
  return false;
}

}  // namespace nav::crowd::detail
