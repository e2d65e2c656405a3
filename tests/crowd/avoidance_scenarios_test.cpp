// Simulations of the avoidance solver (avoidance_sim.h): every agent runs the solver each tick
// (1/30 s) from the state at the start of the tick and moves by Euler integration. Agents have a
// radius of 0.3 m and walk at 1.4 m/s unless a case says otherwise; the solver's parameters are
// the defaults (2 s, 0.5 s, 1.5 m/s).

#include <catch2/catch.hpp>

#include <cmath>

#include "avoidance_sim.h"

namespace nav::crowd::test {
namespace {

/// The deepest overlap allowed at the end of a tick, metres.
constexpr float kPenetrationBoundM = 0.02f;
constexpr float kDtS = 1.0f / 30.0f;

/// Ticks to walk `distanceM` straight at 1.4 m/s.
int straightTicks(float distanceM) { return static_cast<int>(std::ceil(distanceM / 1.4f / kDtS)); }

TEST_CASE("two agents head-on pass each other, each keeping to its right", "[crowd][avoidance][scenario]") {
  // Exactly on one line, each preferring to walk through the other.
  Simulation sim({{.positionM = {-5, 0}, .goalM = {5, 0}}, {.positionM = {5, 0}, .goalM = {-5, 0}}}, {}, {});
  float minZ = 0, maxZ = 0;
  while (!sim.allArrived() && sim.report().ticks < 600) {
    sim.step();
    minZ = std::min(minZ, sim.agents()[0].positionM.z);
    maxZ = std::max(maxZ, sim.agents()[0].positionM.z);
  }
  CAPTURE(sim.report().maxPairPenetrationM, sim.report().lastArrivalTick);
  CHECK(sim.report().maxPairPenetrationM <= kPenetrationBoundM);
  // The detour costs little: the straight walk (215 ticks) plus 10 %.
  REQUIRE(sim.allArrived());
  CHECK(sim.report().lastArrivalTick <= straightTicks(10.0f) * 11 / 10);
  // The agent walking +x keeps to its right, +z (seen from above, +Y up), and so does the other.
  CHECK(maxZ > 0.1f);
  CHECK(minZ >= 0.0f);
  CHECK(sim.agents()[1].positionM.z <= 1e-3f);
}

TEST_CASE("an agent walking into a wall stops at its radius and walks round its end", "[crowd][avoidance][scenario]") {
  const AvoidanceSegment wall{{-2, 2}, {2, 2}};
  SECTION("straight at it: it stops in front") {
    Simulation sim({{.positionM = {0, 0}, .goalM = {0, 5}}}, {wall}, {});
    for (int tick = 0; tick < 300; ++tick) {
      sim.step();
      REQUIRE(sim.agents()[0].positionM.z <= 2.0f - 0.3f + kPenetrationBoundM);
    }
    CHECK(sim.report().maxSegmentPenetrationM <= kPenetrationBoundM);
    CHECK(sim.agents()[0].positionM.z >= 1.6f);  // it got there, and waits
  }
  SECTION("at an angle: it slides along the wall, round the end and arrives") {
    Simulation sim({{.positionM = {0, 0}, .goalM = {3, 5}}}, {wall}, {});
    sim.runUntilArrived(600);
    CAPTURE(sim.report().maxSegmentPenetrationM, sim.report().lastArrivalTick);
    CHECK(sim.report().maxSegmentPenetrationM <= kPenetrationBoundM);
    CHECK(sim.allArrived());
  }
}

TEST_CASE("two agents head-on in a 1.2 m corridor pass without overlap or deadlock", "[crowd][avoidance][scenario]") {
  // Radius 0.25 m: side by side they need 1 m of the 1.2 m. Exactly on the centre line, the
  // symmetric case where plain ORCA slows both to a standstill (half_planes.cpp, the cutoff
  // disc's symmetry breaker).
  const std::vector<AvoidanceSegment> walls{{{-10, 0.6f}, {10, 0.6f}}, {{-10, -0.6f}, {10, -0.6f}}};
  Simulation sim({{.positionM = {-8, 0}, .goalM = {8, 0}, .radiusM = 0.25f},
                  {.positionM = {8, 0}, .goalM = {-8, 0}, .radiusM = 0.25f}},
                 walls, {});
  sim.runUntilArrived(1200);
  CAPTURE(sim.report().maxPairPenetrationM, sim.report().maxSegmentPenetrationM, sim.report().lastArrivalTick);
  CHECK(sim.report().maxPairPenetrationM <= 0.0f);
  CHECK(sim.report().maxSegmentPenetrationM <= kPenetrationBoundM);
  // Passing takes a sidestep of 0.1 m each: the straight walk (343 ticks) plus 10 %.
  REQUIRE(sim.allArrived());
  CHECK(sim.report().lastArrivalTick <= straightTicks(16.0f) * 11 / 10);
}

TEST_CASE("100 agents on a 20 m circle cross to the antipodes", "[crowd][avoidance][scenario]") {
  Simulation sim(circleAgents(100, 20.0f), {}, {});
  sim.runUntilArrived(3000);
  const SimReport& report = sim.report();
  CAPTURE(report.maxPairPenetrationM, report.lastArrivalTick, report.relaxedSolves);
  // Everyone meets in the middle at once: the least-violation program runs there.
  CHECK(report.relaxedSolves > 0);
  // Measured 3.0 cm (docs/crowd.md): the 2 cm target is not met in this case yet.
  CHECK(report.maxPairPenetrationM <= 0.035f);
  CHECK_NOFAIL(report.maxPairPenetrationM <= kPenetrationBoundM);
  // The jam in the middle costs time: measured 1.7x the straight walk of 40 m (858 ticks);
  // twice the straight walk leaves room without hiding a deadlock (which never arrives).
  REQUIRE(sim.allArrived());
  CHECK(report.lastArrivalTick <= 2 * straightTicks(40.0f));
}

TEST_CASE("100 agents converging on one point pack round it", "[crowd][avoidance][scenario]") {
  std::vector<SimAgent> agents = circleAgents(100, 20.0f);
  for (SimAgent& agent : agents) agent.goalM = {0, 0};
  Simulation sim(agents, {}, {});
  sim.run(1500);
  const SimReport& report = sim.report();
  CAPTURE(report.maxPairPenetrationM, report.relaxedSolves);
  // Only one can stand at the goal: every other agent is pressed by those behind it, and the
  // half-planes have no common point (the least-violation program).
  CHECK(report.relaxedSolves > 1000);
  // Measured 3.7 cm (docs/crowd.md): the 2 cm target is not met in this case yet.
  CHECK(report.maxPairPenetrationM <= 0.04f);
  CHECK_NOFAIL(report.maxPairPenetrationM <= kPenetrationBoundM);
  // Packed: 100 discs of 0.3 m would fill a disc of 3 m radius at a packing density of 1; all
  // lie within 4.5 m (measured 4.2 m), and nobody moves faster than a shuffle (measured 0.2 m/s).
  float farthestM = 0, fastestMps = 0;
  for (const SimAgent& agent : sim.agents()) {
    farthestM = std::max(farthestM, std::hypot(agent.positionM.x, agent.positionM.z));
    fastestMps = std::max(fastestMps, std::hypot(agent.velocityMps.x, agent.velocityMps.z));
  }
  CAPTURE(farthestM, fastestMps);
  CHECK(farthestM <= 4.5f);
  CHECK(fastestMps <= 0.5f);
}

TEST_CASE("a 100-agent run is bit-identical when run again", "[crowd][avoidance][scenario][determinism]") {
  Simulation first(circleAgents(100, 20.0f), {}, {});
  Simulation second(circleAgents(100, 20.0f), {}, {});
  first.run(450);  // into the jam in the middle, where the least-violation program runs
  second.run(450);
  CHECK(first.report().relaxedSolves > 0);
  CHECK(stateBits(first.agents()) == stateBits(second.agents()));
}

}  // namespace
}  // namespace nav::crowd::test
