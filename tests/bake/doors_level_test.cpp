/// @file doors_level_test.cpp
/// Door volumes from level files (docs/baking.md, "Doors"): samples/levels/door_rooms.glb bakes
/// to two rooms joined only through the door `door_main`; glTF extras `nav_door` name a door; the
/// node name rule; navbake's one-line errors (a name too long, one name for two volumes, more
/// doors than area ids) and its warning for a door over no floor, each naming the node.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>

#include "door_rooms_layout.h"
#include "door_volumes.h"
#include "doors_support.h"
#include "e2e_support.h"
#include "levelgen_support.h"
#include "levels.h"
#include "nav/format/doors.h"
#include "test_paths.h"

namespace {

namespace dr = nav::samples::door_rooms;

/// `scene` written as FILE.glb in `dir`.
std::filesystem::path writeScene(const nav::samples::Scene& scene, const std::filesystem::path& dir,
                                 const std::string& file) {
  const std::filesystem::path path = dir / file;
  REQUIRE(nav::samples::writeFileAtomically(path, nav::samples::encodeGlb(scene)).ok());
  return path;
}

/// A 10 m floor (node "floor") and a 1 m box over `box` in a node called `nodeName`.
nav::samples::Scene floorAndBox(const std::string& nodeName, const nav::samples::Box& box) {
  nav::samples::Scene scene;
  nav::samples::SceneNode floor;
  floor.name = "floor";
  nav::samples::addBox(floor.mesh, {{-5, -0.2f, -5}, {5, 0, 5}});
  scene.nodes.push_back(floor);
  nav::samples::SceneNode boxNode;
  boxNode.name = nodeName;
  nav::samples::addBox(boxNode.mesh, box);
  scene.nodes.push_back(boxNode);
  return scene;
}

const nav::samples::Box kDoorBox{{-0.5f, 0, -1}, {0.5f, 2, 1}};

/// What a navbake run printed and returned.
struct NavbakeRun {
  int exitCode = -1;
  std::string err;
};

/// Runs the built navbake on `input` (output beside it); exitCode -1 when navbake is not built.
NavbakeRun runNavbake(const std::filesystem::path& input) {
  const std::filesystem::path navbake = nav::test::binaryDir() / "cli" / "navbake";
  NavbakeRun run;
  if (!std::filesystem::exists(navbake)) return run;
  const std::filesystem::path errFile = input.parent_path() / "stderr.txt";
  const std::string command = "'" + navbake.string() + "' '" + input.string() + "' -o '" +
                              (input.parent_path() / "out.nav").string() + "' > /dev/null 2> '" + errFile.string() +
                              "'";
  const int status = std::system(command.c_str());
  const std::vector<uint8_t> bytes = nav::test::levelgen::readBytes(errFile);
  run.err.assign(bytes.begin(), bytes.end());
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -2;
  return run;
}

uint32_t readU32(const std::vector<uint8_t>& bytes, size_t at) {
  return uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8 | uint32_t(bytes[at + 2]) << 16 |
         uint32_t(bytes[at + 3]) << 24;
}

void appendU32(std::vector<uint8_t>& out, uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(uint8_t(value >> shift));
}

/// `glb` (as encodeGlb writes it: a JSON chunk, then a BIN chunk) with its JSON changed by `edit`.
std::vector<uint8_t> editGlbJson(const std::vector<uint8_t>& glb, const std::function<void(nlohmann::json&)>& edit) {
  const uint32_t jsonBytes = readU32(glb, 12);
  nlohmann::json gltf = nlohmann::json::parse(glb.begin() + 20, glb.begin() + 20 + jsonBytes);
  edit(gltf);
  std::string text = gltf.dump();
  while (text.size() % 4 != 0) text.push_back(' ');
  const std::vector<uint8_t> binChunk(glb.begin() + 20 + jsonBytes, glb.end());  // length, type, data
  std::vector<uint8_t> out;
  appendU32(out, 0x46546C67u);  // "glTF"
  appendU32(out, 2);
  appendU32(out, uint32_t(12 + 8 + text.size() + binChunk.size()));
  appendU32(out, uint32_t(text.size()));
  appendU32(out, 0x4E4F534Au);  // "JSON"
  out.insert(out.end(), text.begin(), text.end());
  out.insert(out.end(), binChunk.begin(), binChunk.end());
  return out;
}

int countLines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST_CASE("doors: door_rooms.glb joins its rooms through the door door_main only", "[bake][doors][samples]") {
  nav::Result<nav::bake::ImportedLevel> level = nav::bake::importLevel(nav::test::samplePath("door_rooms.glb"));
  REQUIRE(level.ok());
  REQUIRE(level.value().mesh.doors.size() == 1);
  const nav::bake::DoorVolume& door = level.value().mesh.doors[0];
  CHECK(door.name == dr::kDoorNodeName);
  CHECK(door.minY == Approx(dr::kDoorBottomY));
  CHECK(door.maxY == Approx(dr::kDoorTopY));
  CHECK(door.hullXZ.size() == 4);
  const nav::test::BakedNav nav =
      nav::test::loadBaked(nav::test::bakeToNavBytes(level.value().mesh, nav::paperPreset()));
  REQUIRE(nav.file.header.areas.size() == 1);
  CHECK(nav.file.header.areas[0].name == "door:door_main");
  const uint8_t doorArea = nav.file.header.areas[0].id;

  // Polygons in both rooms and in the door; the door's within the doorway (x -1 .. 1, its
  // 1.6 m eroded by the 0.5 m radius on each side to 0.6 m).
  const nav::Aabb doorBox = nav::test::boundsOfArea(nav, doorArea);
  REQUIRE_FALSE(doorBox.empty());
  CHECK(doorBox.min.x == Approx(dr::kDoorway.minX).margin(0.11));
  CHECK(doorBox.max.x == Approx(dr::kDoorway.maxX).margin(0.11));
  CHECK(doorBox.min.z == Approx(dr::kDoorway.minZ + 0.5).margin(0.11));
  CHECK(doorBox.max.z == Approx(dr::kDoorway.maxZ - 0.5).margin(0.11));
  const nav::Vec3 west{float(dr::kWestRoomCentre.x), 0, float(dr::kWestRoomCentre.z)};
  const nav::Vec3 east{float(dr::kEastRoomCentre.x), 0, float(dr::kEastRoomCentre.z)};
  const nav::test::PathOutcome open = nav::test::pathBetween(nav, west, east, {});
  REQUIRE(open.found);
  CHECK(open.complete);
  nav::runtime::QueryFilter closed;
  closed.excludeArea(doorArea);
  const nav::test::PathOutcome shut = nav::test::pathBetween(nav, west, east, closed);
  REQUIRE(shut.found);
  CHECK_FALSE(shut.complete);
  CHECK(shut.lastCorner.x == Approx(dr::kDoorway.minX).margin(0.2));
}

TEST_CASE("doors: glTF extras nav_door name the door of any node", "[bake][doors]") {
  const std::filesystem::path dir = nav::test::scratchDir("doors_extras");
  nav::samples::Scene scene = floorAndBox("gate_box", kDoorBox);
  scene.nodes[1].navDoor = "front_gate";
  nav::Result<nav::bake::ImportedLevel> level = nav::bake::importLevel(writeScene(scene, dir, "extras.glb"));
  REQUIRE(level.ok());
  const nav::bake::InputMesh& mesh = level.value().mesh;
  REQUIRE(mesh.doors.size() == 1);
  CHECK(mesh.doors[0].name == "front_gate");
  CHECK(mesh.doors[0].nodeName == "gate_box");
  CHECK(mesh.triangleCount() == 12);  // the floor's box only: the door's triangles are no geometry
  CHECK(level.value().stats.doorTriangles == 12);
  REQUIRE(mesh.areaNames.size() == 1);
  CHECK(mesh.areaNames[0].name == "door:front_gate");
  CHECK(mesh.doors[0].areaId == mesh.areaNames[0].id);
}

TEST_CASE("doors: node names starting with door mark door volumes", "[bake][doors]") {
  using nav::bake::isDoorNodeName;
  for (const char* name : {"door", "door_main", "Door01", "DOOR.001", "door-a", "doorway_1.6m", "doors", "Doorframe"}) {
    INFO(name);
    CHECK(isDoorNodeName(name));
  }
  for (const char* name : {"backdoor", "wall_doorway_1.6m", "do", "", "door_main_$AssimpFbx$_Translation"}) {
    INFO(name);
    CHECK_FALSE(isDoorNodeName(name));
  }
  const std::filesystem::path dir = nav::test::scratchDir("doors_names");
  nav::Result<nav::bake::ImportedLevel> solid =
      nav::bake::importLevel(writeScene(floorAndBox("block_by_the_door", kDoorBox), dir, "doorway.glb"));
  REQUIRE(solid.ok());
  CHECK(solid.value().mesh.doors.empty());
  CHECK(solid.value().mesh.triangleCount() == 24);
  nav::Result<nav::bake::ImportedLevel> door =
      nav::bake::importLevel(writeScene(floorAndBox("Door01", kDoorBox), dir, "door.glb"));
  REQUIRE(door.ok());
  REQUIRE(door.value().mesh.doors.size() == 1);
  CHECK(door.value().mesh.doors[0].name == "Door01");
}

TEST_CASE("doors: the children of a door node belong to its door, in world space", "[bake][doors]") {
  // A parent node "door_turned" (no mesh of its own), turned 45 degrees about +Y and moved to
  // x = 2, over the box node "panel" (x -0.5 .. 0.5, z -1 .. 1): the volume is the box's turned
  // outline, a rectangle whose corners lie at the turned box corners.
  const std::filesystem::path dir = nav::test::scratchDir("doors_children");
  const std::vector<uint8_t> flat = nav::samples::encodeGlb(floorAndBox("panel", kDoorBox));
  const double s = std::sqrt(0.5);
  const std::vector<uint8_t> nested = editGlbJson(flat, [](nlohmann::json& gltf) {
    const nlohmann::json turn = {0.0, std::sin(M_PI / 8), 0.0, std::cos(M_PI / 8)};  // quaternion x y z w
    gltf["nodes"].push_back(
        {{"name", "door_turned"}, {"children", {1}}, {"rotation", turn}, {"translation", {2.0, 0.0, 0.0}}});
    gltf["scenes"][0]["nodes"] = {0, 2};
  });
  const std::filesystem::path path = dir / "nested.glb";
  REQUIRE(nav::samples::writeFileAtomically(path, nested).ok());
  nav::Result<nav::bake::ImportedLevel> level = nav::bake::importLevel(path);
  REQUIRE(level.ok());
  REQUIRE(level.value().mesh.doors.size() == 1);
  const nav::bake::DoorVolume& door = level.value().mesh.doors[0];
  CHECK(door.name == "door_turned");
  CHECK(door.nodeName == "door_turned");
  CHECK(level.value().mesh.triangleCount() == 12);  // the floor only
  REQUIRE(door.hullXZ.size() == 4);
  // A rotation by +45 degrees about +Y maps (x, z) to (x c + z s, -x s + z c).
  for (const auto& [x, z] : {std::pair{-0.5, -1.0}, {0.5, -1.0}, {0.5, 1.0}, {-0.5, 1.0}}) {
    const double wx = 2.0 + x * s + z * s, wz = -x * s + z * s;
    bool found = false;
    for (const nav::bake::PointXZ& p : door.hullXZ)
      found = found || (std::abs(p.x - wx) < 1e-4 && std::abs(p.z - wz) < 1e-4);
    INFO("corner " << wx << ", " << wz);
    CHECK(found);
  }
}

TEST_CASE("doors: a door name too long, or one name for two volumes, is an error naming the node", "[bake][doors]") {
  const std::filesystem::path dir = nav::test::scratchDir("doors_errors");
  const std::string longName = "door_" + std::string(nav::kMaxDoorNameBytes, 'x');
  const std::filesystem::path tooLong = writeScene(floorAndBox(longName, kDoorBox), dir, "long.glb");
  nav::Result<nav::bake::ImportedLevel> level = nav::bake::importLevel(tooLong);
  REQUIRE_FALSE(level.ok());
  CHECK(level.error().kind == nav::ErrorKind::InvalidInput);
  CHECK(level.error().message.find(longName) != std::string::npos);

  nav::samples::Scene twice = floorAndBox("door_a", kDoorBox);
  nav::samples::SceneNode second = twice.nodes[1];
  second.name = "side_gate";
  second.navDoor = "door_a";
  twice.nodes.push_back(second);
  level = nav::bake::importLevel(writeScene(twice, dir, "twice.glb"));
  REQUIRE_FALSE(level.ok());
  CHECK(level.error().message.find("\"side_gate\"") != std::string::npos);
  CHECK(level.error().message.find("\"door_a\"") != std::string::npos);

  const std::filesystem::path twicePath = dir / "twice.glb";
  const NavbakeRun run = runNavbake(tooLong);
  if (run.exitCode == -1) {
    WARN("navbake not built: its exit code is not checked");
    return;
  }
  CHECK(run.exitCode == 2);
  CHECK(countLines(run.err) == 1);
  CHECK(run.err.find(longName) != std::string::npos);
  const NavbakeRun sameName = runNavbake(twicePath);
  CHECK(sameName.exitCode == 2);
  CHECK(countLines(sameName.err) == 1);
  CHECK(sameName.err.find("\"side_gate\"") != std::string::npos);
}

TEST_CASE("doors: a door node without triangles makes no door and says so", "[bake][doors]") {
  const std::filesystem::path dir = nav::test::scratchDir("doors_empty_node");
  const std::vector<uint8_t> glb =
      editGlbJson(nav::samples::encodeGlb(floorAndBox("crate", kDoorBox)), [](nlohmann::json& gltf) {
        gltf["nodes"].push_back({{"name", "door_empty"}});
        gltf["scenes"][0]["nodes"].push_back(gltf["nodes"].size() - 1);
      });
  const std::filesystem::path path = dir / "empty_door.glb";
  REQUIRE(nav::samples::writeFileAtomically(path, glb).ok());
  nav::Result<nav::bake::ImportedLevel> level = nav::bake::importLevel(path);
  REQUIRE(level.ok());
  CHECK(level.value().mesh.doors.empty());
  CHECK(level.value().mesh.areaNames.empty());
  const std::vector<std::string>& warnings = level.value().stats.warnings;
  CHECK(std::count_if(warnings.begin(), warnings.end(), [](const std::string& w) {
          return w.find("door node \"door_empty\" has no triangles") != std::string::npos;
        }) == 1);
}

TEST_CASE("doors: more doors and areas than the 62 area ids is an error", "[bake][doors]") {
  const std::filesystem::path dir = nav::test::scratchDir("doors_limit");
  nav::samples::Scene scene = floorAndBox("door_0", kDoorBox);
  for (int k = 1; k <= 62; ++k) {
    nav::samples::SceneNode door = scene.nodes[1];
    door.name = "door_" + std::to_string(k);
    scene.nodes.push_back(door);
  }
  nav::Result<nav::bake::ImportedLevel> level = nav::bake::importLevel(writeScene(scene, dir, "many.glb"));
  REQUIRE_FALSE(level.ok());
  CHECK(level.error().kind == nav::ErrorKind::Limit);
  CHECK(level.error().message.find("63 area tags and doors") != std::string::npos);
  scene.nodes.pop_back();  // 62 doors fit
  CHECK(nav::bake::importLevel(writeScene(scene, dir, "enough.glb")).ok());
}

TEST_CASE("doors: navbake warns in one line naming a door node with no polygon under it", "[bake][doors]") {
  const std::filesystem::path dir = nav::test::scratchDir("doors_warning");
  const std::filesystem::path input =
      writeScene(floorAndBox("door_floating", {{-0.5f, 20, -1}, {0.5f, 22, 1}}), dir, "floating.glb");
  const NavbakeRun run = runNavbake(input);
  if (run.exitCode == -1) {
    WARN("skipped: navbake not built");
    return;
  }
  CHECK(run.exitCode == 0);
  int warnings = 0;
  size_t at = 0;
  while ((at = run.err.find("warning: door node \"door_floating\"", at)) != std::string::npos) {
    ++warnings;
    ++at;
  }
  CHECK(warnings == 1);
}
