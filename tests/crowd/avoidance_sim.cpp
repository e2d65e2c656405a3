/// @file avoidance_sim.cpp
/// The avoidance tests' crowd simulation (see avoidance_sim.h).

#include "avoidance_sim.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <utility>

namespace nav::crowd::test {
namespace {

Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.z - b.z}; }
float length(Vec2 a) { return std::sqrt(a.x * a.x + a.z * a.z); }

}  // namespace

Simulation::Simulation(std::vector<SimAgent> agents, std::vector<AvoidanceSegment> segments, SimConfig config)
    : agents_(std::move(agents)), segments_(std::move(segments)), config_(config) {}

std::vector<AvoidanceAgent> Simulation::neighboursOf(size_t i) const {
  std::vector<std::pair<float, size_t>> byDistance;
  for (size_t j = 0; j < agents_.size(); ++j) {
    const float distanceM = length(sub(agents_[j].positionM, agents_[i].positionM));
    if (j != i && distanceM <= config_.neighbourRangeM) byDistance.emplace_back(distanceM, j);
  }
  std::sort(byDistance.begin(), byDistance.end());
  if (byDistance.size() > config_.maxNeighbours) byDistance.resize(config_.maxNeighbours);
  std::vector<AvoidanceAgent> neighbours;
  for (const auto& [distanceM, j] : byDistance) {
    neighbours.push_back({agents_[j].positionM, agents_[j].velocityMps, agents_[j].radiusM});
  }
  return neighbours;
}

Vec2 Simulation::preferredVelocity(const SimAgent& agent) const {
  const Vec2 toGoal = sub(agent.goalM, agent.positionM);
  const float distanceM = length(toGoal);
  if (distanceM <= 1e-6f) return {};
  const float speedMps = std::min(agent.preferredSpeedMps, distanceM / config_.dtS);
  return {toGoal.x / distanceM * speedMps, toGoal.z / distanceM * speedMps};
}

void Simulation::step() {
  std::vector<Vec2> velocities(agents_.size());
  for (size_t i = 0; i < agents_.size(); ++i) {
    const SimAgent& agent = agents_[i];
    const std::vector<AvoidanceAgent> neighbours = neighboursOf(i);
    const detail::AvoidanceSolution solution =
        detail::solveAvoidance({agent.positionM, agent.velocityMps, agent.radiusM}, neighbours, segments_,
                               preferredVelocity(agent), config_.params, config_.dtS);
    if (solution.solved != detail::AvoidanceCase::Feasible) ++report_.relaxedSolves;
    velocities[i] = solution.velocityMps;
  }
  for (size_t i = 0; i < agents_.size(); ++i) {
    SimAgent& agent = agents_[i];
    agent.velocityMps = velocities[i];
    agent.positionM = {agent.positionM.x + velocities[i].x * config_.dtS,
                       agent.positionM.z + velocities[i].z * config_.dtS};
  }
  ++report_.ticks;
  measure();
}

void Simulation::measure() {
  for (size_t i = 0; i < agents_.size(); ++i) {
    SimAgent& agent = agents_[i];
    for (size_t j = i + 1; j < agents_.size(); ++j) {
      const float overlapM = agent.radiusM + agents_[j].radiusM - length(sub(agents_[j].positionM, agent.positionM));
      report_.maxPairPenetrationM = std::max(report_.maxPairPenetrationM, overlapM);
    }
    for (const AvoidanceSegment& segment : segments_) {
      const float overlapM = agent.radiusM - distanceToSegment(agent.positionM, segment);
      report_.maxSegmentPenetrationM = std::max(report_.maxSegmentPenetrationM, overlapM);
    }
    if (agent.arrivalTick < 0 && length(sub(agent.goalM, agent.positionM)) <= config_.arrivalM) {
      agent.arrivalTick = report_.ticks;
    }
  }
  if (allArrived()) {
    report_.lastArrivalTick = 0;
    for (const SimAgent& agent : agents_)
      report_.lastArrivalTick = std::max(report_.lastArrivalTick, agent.arrivalTick);
  }
}

bool Simulation::allArrived() const {
  return std::all_of(agents_.begin(), agents_.end(), [](const SimAgent& agent) { return agent.arrivalTick >= 0; });
}

const SimReport& Simulation::runUntilArrived(int maxTicks) {
  while (!allArrived() && report_.ticks < maxTicks) step();
  return report_;
}

const SimReport& Simulation::run(int ticks) {
  for (int i = 0; i < ticks; ++i) step();
  return report_;
}

std::vector<SimAgent> circleAgents(size_t count, float radiusM) {
  std::vector<SimAgent> agents;
  for (size_t i = 0; i < count; ++i) {
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(count);
    const Vec2 position{static_cast<float>(radiusM * std::cos(angle)), static_cast<float>(radiusM * std::sin(angle))};
    agents.push_back({.positionM = position, .goalM = {-position.x, -position.z}});
  }
  return agents;
}

float distanceToSegment(Vec2 p, const AvoidanceSegment& segment) {
  const Vec2 along = sub(segment.bM, segment.aM), fromA = sub(p, segment.aM);
  const float alongSq = along.x * along.x + along.z * along.z;
  const float t = alongSq > 0 ? std::clamp((fromA.x * along.x + fromA.z * along.z) / alongSq, 0.0f, 1.0f) : 0.0f;
  return length({fromA.x - along.x * t, fromA.z - along.z * t});
}

std::vector<uint32_t> stateBits(std::span<const SimAgent> agents) {
  std::vector<uint32_t> bits;
  for (const SimAgent& agent : agents) {
    for (float value : {agent.positionM.x, agent.positionM.z, agent.velocityMps.x, agent.velocityMps.z}) {
      bits.push_back(std::bit_cast<uint32_t>(value));
    }
  }
  return bits;
}

}  // namespace nav::crowd::test
