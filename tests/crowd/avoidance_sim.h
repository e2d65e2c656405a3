#pragma once
/// @file avoidance_sim.h
/// A small crowd simulation for the avoidance tests: every tick, each agent takes its nearest
/// neighbours (brute force, nearest first, ties by index), asks the solver for a velocity from
/// the state at the start of the tick, and all agents then move by Euler integration. It
/// measures how deep any pair or any agent and segment overlap at the end of each tick, and
/// when each agent first arrives.

#include <cstdint>
#include <span>
#include <vector>

#include "avoidance_solve.h"
#include "nav/crowd/avoidance.h"

namespace nav::crowd::test {

/// An agent of the simulation.
struct SimAgent {
  Vec2 positionM{};                ///< centre, metres
  Vec2 goalM{};                    ///< where it walks to, metres
  float radiusM = 0.3f;            ///< radius, metres
  float preferredSpeedMps = 1.4f;  ///< walking speed towards the goal, m/s
  Vec2 velocityMps{};              ///< the velocity of the last tick, m/s
  int arrivalTick = -1;            ///< the first tick it ended within SimConfig::arrivalM of its goal
};

/// How the simulation runs.
struct SimConfig {
  AvoidanceParams params;        ///< the solver's parameters
  float dtS = 1.0f / 30.0f;      ///< tick, seconds
  size_t maxNeighbours = 10;     ///< neighbours a query, nearest first
  float neighbourRangeM = 6.0f;  ///< the farthest neighbour, centre to centre, metres
  float arrivalM = 0.05f;        ///< distance to the goal that counts as arrived, metres
};

/// What a run measured.
struct SimReport {
  float maxPairPenetrationM = 0;     ///< deepest pair overlap at the end of any tick, metres
  float maxSegmentPenetrationM = 0;  ///< deepest agent-segment overlap at the end of any tick
  int ticks = 0;                     ///< ticks run
  int relaxedSolves = 0;             ///< solves that fell back to the least-violation program
  int lastArrivalTick = -1;          ///< the latest arrival, -1 when some agent never arrived
};

/// A running simulation.
class Simulation {
 public:
  Simulation(std::vector<SimAgent> agents, std::vector<AvoidanceSegment> segments, SimConfig config);
  /// Runs one tick and updates the report.
  void step();
  /// Runs until every agent arrived or `maxTicks` ticks ran; returns the report.
  const SimReport& runUntilArrived(int maxTicks);
  /// Runs `ticks` ticks; returns the report.
  const SimReport& run(int ticks);

  std::span<const SimAgent> agents() const { return agents_; }  ///< the agents now
  const SimReport& report() const { return report_; }           ///< what was measured so far
  bool allArrived() const;                                      ///< every agent arrived once

 private:
  std::vector<AvoidanceAgent> neighboursOf(size_t i) const;
  Vec2 preferredVelocity(const SimAgent& agent) const;
  void measure();

  std::vector<SimAgent> agents_;
  std::vector<AvoidanceSegment> segments_;
  SimConfig config_;
  SimReport report_;
};

/// `count` agents evenly spaced on a circle of `radiusM` around the origin, each walking to its
/// antipode.
std::vector<SimAgent> circleAgents(size_t count, float radiusM);
/// Distance from `p` to the segment, metres.
float distanceToSegment(Vec2 p, const AvoidanceSegment& segment);
/// The positions' and velocities' bits in agent order (for bit-identical comparisons).
std::vector<uint32_t> stateBits(std::span<const SimAgent> agents);

}  // namespace nav::crowd::test
