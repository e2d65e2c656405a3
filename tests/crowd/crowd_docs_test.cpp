// docs/crowd.md's parameter tables against the code: every AgentParams, CrowdConfig and
// DensityParams field's default (and vehicleAgent()'s value) as the tables give them.

#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "nav/crowd/crowd.h"
#include "test_paths.h"

namespace nav::crowd::test {
namespace {

/// The cells of every table row of docs/crowd.md whose first cell is a `field`, by field name.
std::map<std::string, std::vector<std::string>> docRows() {
  std::ifstream in(nav::test::sourceDir() / "docs" / "crowd.md");
  std::map<std::string, std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream cellsIn(line.substr(1));
    std::string cell;
    while (std::getline(cellsIn, cell, '|')) cells.push_back(cell.substr(1, cell.size() - 2));
    const std::string name = cells.at(0).substr(1, cells.at(0).size() - 2);
    rows.try_emplace(name, cells);
  }
  return rows;
}

std::string number(float value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

TEST_CASE("docs/crowd.md gives every agent parameter's default and the vehicle's value", "[crowd][docs]") {
  const auto rows = docRows();
  const AgentParams human = humanoidAgent(), vehicle = vehicleAgent();
  const std::vector<std::tuple<std::string, float, float>> fields{
      {"radiusM", human.radiusM, vehicle.radiusM},
      {"heightM", human.heightM, vehicle.heightM},
      {"maxSpeedMps", human.maxSpeedMps, vehicle.maxSpeedMps},
      {"maxAccelerationMps2", human.maxAccelerationMps2, vehicle.maxAccelerationMps2},
      {"maxTurnRateDegPerS", human.maxTurnRateDegPerS, vehicle.maxTurnRateDegPerS},
      {"repathIntervalS", human.repathIntervalS, vehicle.repathIntervalS},
      {"slowDownDistanceM", human.slowDownDistanceM, vehicle.slowDownDistanceM},
      {"pickNextWaypointDistanceM", human.pickNextWaypointDistanceM, vehicle.pickNextWaypointDistanceM},
  };
  for (const auto& [name, humanValue, vehicleValue] : fields) {
    CAPTURE(name);
    REQUIRE(rows.count(name) == 1);
    REQUIRE(rows.at(name).size() >= 4);
    CHECK(rows.at(name)[2] == number(humanValue));
    CHECK(rows.at(name)[3] == number(vehicleValue));
  }
}

TEST_CASE("docs/crowd.md gives every crowd setting's default", "[crowd][docs]") {
  const auto rows = docRows();
  const CrowdConfig config;
  const std::vector<std::pair<std::string, float>> fields{
      {"maxNeighbours", static_cast<float>(config.maxNeighbours)},
      {"neighbourRangeM", config.neighbourRangeM},
      {"separationSlackM", config.separationSlackM},
      {"separationIterations", static_cast<float>(config.separationIterations)},
      {"arrivalDistanceM", config.arrivalDistanceM},
      {"threads", static_cast<float>(config.threads)},
      {"doorWaitCostM", config.doorWaitCostM},
  };
  for (const auto& [name, value] : fields) {
    CAPTURE(name);
    REQUIRE(rows.count(name) == 1);
    CHECK(rows.at(name)[2] == number(value));
  }
  REQUIRE(rows.count("deterministicPaths") == 1);
  CHECK(rows.at("deterministicPaths")[2] == (config.deterministicPaths ? "true" : "false"));
}

TEST_CASE("docs/crowd.md gives every density setting's default", "[crowd][docs]") {
  const auto rows = docRows();
  const DensityParams density = CrowdConfig{}.density;
  REQUIRE(rows.count("enabled") == 1);
  CHECK(rows.at("enabled")[2] == (density.enabled ? "true" : "false"));
  const std::vector<std::pair<std::string, float>> fields{
      {"sensingRadiusM", density.sensingRadiusM},
      {"lookaheadPolys", static_cast<float>(density.lookaheadPolys)},
      {"thresholdPerM2", density.thresholdPerM2},
      {"costWeight", density.costWeight},
      {"minRepathIntervalS", density.minRepathIntervalS},
      {"cellSizeM", density.cellSizeM},
      {"smoothingRadiusM", density.smoothingRadiusM},
  };
  for (const auto& [name, value] : fields) {
    CAPTURE(name);
    REQUIRE(rows.count(name) == 1);
    CHECK(rows.at(name)[2] == number(value));
  }
}

}  // namespace
}  // namespace nav::crowd::test
