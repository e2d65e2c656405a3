/// @file crowd_routes_test.cpp
/// Routes: the paper's phase 3, an agent following a curved waypoint network. A PointGraph of
/// nine nodes on an arc (and a dearer chord) over a 20 x 20 m open grid level gives the path; the
/// agent passes every waypoint in order, within its pass distance, and arrives at the last.

#include <catch2/catch.hpp>

#include <cmath>

#include "core_fixtures.h"
#include "crowd_fixture.h"
#include "nav/crowd/crowd.h"
#include "nav/runtime/point_graph.h"

using namespace nav;
using namespace nav::crowd;
using nav::crowd::test::kDtS;

TEST_CASE("the paper's phase 3: an agent follows a point-graph path through every waypoint in order",
          "[crowd][routes]") {
  nav::test::GridSpec spec;
  spec.cells = 20;
  runtime::NavMesh mesh(nav::test::gridParams(spec));
  REQUIRE(mesh.addTile(nav::test::makeGridTile(spec)).ok());
  // Nine nodes on a half circle of radius 8 m round (10, 0, 2), and a chord 0 -> 8 that costs more.
  std::vector<runtime::GraphNode> nodes;
  for (int i = 0; i < 9; ++i) {
    const float angle = static_cast<float>(M_PI) * static_cast<float>(i) / 8.0f;
    nodes.push_back({{10.0f - 8.0f * std::cos(angle), 0, 2.0f + 8.0f * std::sin(angle)}});
  }
  std::vector<runtime::GraphEdgeInput> edges;
  for (uint32_t i = 0; i + 1 < 9; ++i) edges.push_back({i, i + 1});
  edges.push_back({0, 8, 100.0f});
  Result<runtime::PointGraph> graph = runtime::PointGraph::build(nodes, edges, true);
  REQUIRE(graph.ok());
  runtime::GraphQuery graphQuery(graph.value());
  std::vector<uint32_t> path;
  REQUIRE(graphQuery.findPath(0, 8, {}, path).status == runtime::QueryStatus::Ok);
  REQUIRE(path.size() == 9);
  std::vector<Vec3> route;
  for (const uint32_t n : path) route.push_back(graph.value().nodes()[n].posM);

  Crowd crowd(mesh);
  const AgentId id = nav::crowd::test::addAt(crowd, {2.0f, 0, 0.5f});
  CHECK(crowd.setRoute(id, {}) == CrowdStatus::InvalidInput);
  const Vec3 offMesh{50, 0, 50};
  CHECK(crowd.setRoute(id, std::span<const Vec3>(&offMesh, 1)) == CrowdStatus::NotOnMesh);
  REQUIRE(crowd.setRoute(id, route) == CrowdStatus::Ok);
  std::vector<float> closestM(route.size(), 1e9f);
  std::vector<int> closestTick(route.size(), -1);
  bool arrived = false;
  for (int t = 0; t < 1500 && !arrived; ++t) {
    REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
    const AgentResult agent = crowd.agent(id);
    REQUIRE(agent.status == CrowdStatus::Ok);
    for (size_t i = 0; i < route.size(); ++i) {
      const float d = std::hypot(agent.view.feetM.x - route[i].x, agent.view.feetM.z - route[i].z);
      if (d < closestM[i]) {
        closestM[i] = d;
        closestTick[i] = t;
      }
    }
    arrived = agent.view.state == AgentState::Arrived;
  }
  CHECK(arrived);
  const float passM = std::max(humanoidAgent().pickNextWaypointDistanceM, humanoidAgent().radiusM);
  for (size_t i = 0; i < route.size(); ++i) {
    CAPTURE(i);
    CHECK(closestM[i] <= passM + 0.15f);
    if (i > 0) CHECK(closestTick[i] > closestTick[i - 1]);  // in order
  }
  // setTarget drops the route: the agent goes straight to the new target.
  REQUIRE(crowd.setRoute(id, route) == CrowdStatus::Ok);
  REQUIRE(crowd.setTarget(id, {18.0f, 0, 0.5f}) == CrowdStatus::Ok);
  for (int t = 0; t < 600; ++t) REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
  const AgentResult last = crowd.agent(id);
  CHECK(last.view.state == AgentState::Arrived);
  CHECK(std::hypot(last.view.feetM.x - 18.0f, last.view.feetM.z - 0.5f) <= 0.1f);
}
