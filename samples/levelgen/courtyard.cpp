/// @file courtyard.cpp
/// courtyard.glb: every analytic feature the bake and runtime tests need, laid out from the
/// numbers in courtyard_layout.h (map: docs/samples.md). Walls, floors and platforms are closed
/// boxes so that vertical rays see both their top and bottom faces; the one exception is the
/// deliberately one-sided wall quad.

#include <vector>

#include "courtyard_layout.h"
#include "levels.h"
#include "scene_parts.h"

namespace nav::samples {
namespace {

namespace cy = courtyard;

/// A wall-height box from (x0, z0) to (x1, z1).
Box wallBox(double x0, double z0, double x1, double z1) {
  return boxOver({x0, z0, x1, z1}, 0.0, cy::kWallHeightM);
}

/// The footprint of a ramp and its landing together.
RectXZ rampAndLandingRect(double runM, double minZ) {
  return {cy::kRampFootX, minZ, cy::kRampFootX + runM + cy::kLandingLengthM, minZ + cy::kRampWidthM};
}

/// The ground slab, with holes where other solids reach down through it: the excluded platform
/// and the pool (so they replace the ground), and the ramps, landings and stairs (so that no
/// ground floor is left enclosed inside them, under a ceiling high enough to look walkable).
SceneNode ground() {
  SceneNode result = namedNode("ground");
  const Box slab = boxOver(cy::kGround, -cy::kGroundThicknessM, 0.0);
  std::vector<Box> holes;
  for (const RectXZ& rect : {cy::kExcludedRect, cy::kWaterRect, cy::kStairsRect,
                             rampAndLandingRect(cy::kRamp15RunM, cy::kRamp15MinZ),
                             rampAndLandingRect(cy::kRamp25RunM, cy::kRamp25MinZ),
                             rampAndLandingRect(cy::kRamp35RunM, cy::kRamp35MinZ)}) {
    holes.push_back(boxOver(rect, 0, 0));
  }
  addSlabWithHoles(result.mesh, slab, holes);
  return result;
}

SceneNode perimeterWalls() {
  SceneNode result = namedNode("perimeter_walls");
  const double t = cy::kWallThicknessM;
  const RectXZ g = cy::kGround;
  addBox(result.mesh, wallBox(g.minX, g.minZ, g.minX + t, g.maxZ));          // west
  addBox(result.mesh, wallBox(g.maxX - t, g.minZ, g.maxX, g.maxZ));          // east
  addBox(result.mesh, wallBox(g.minX + t, g.minZ, g.maxX - t, g.minZ + t));  // north
  addBox(result.mesh, wallBox(g.minX + t, g.maxZ - t, g.maxX - t, g.maxZ));  // south
  return result;
}

/// The five walls between the six north rooms; they reach the rooms' south wall line.
SceneNode roomDividers() {
  SceneNode result = namedNode("room_dividers");
  const double half = cy::kWallThicknessM / 2;
  for (int k = 1; k < 6; ++k) {
    const double x = cy::kRoomWidthM * k;
    addBox(result.mesh, wallBox(x - half, cy::kWallThicknessM, x + half, cy::kRoomSouthWallZ + half));
  }
  return result;
}

/// West and east edges of room `k`'s south wall (between the dividers or perimeter walls).
double roomWallWestX(int k) { return k == 0 ? cy::kWallThicknessM : cy::kRoomWidthM * k + cy::kWallThicknessM / 2; }
double roomWallEastX(int k) {
  return k == 5 ? cy::kGround.maxX - cy::kWallThicknessM : cy::kRoomWidthM * (k + 1) - cy::kWallThicknessM / 2;
}
double roomCentreX(int k) { return cy::kRoomWidthM * (k + 0.5); }

/// Room k's south wall with a centred gap `gapM` wide.
void addWallWithGap(Mesh& mesh, int k, double gapM) {
  const double half = cy::kWallThicknessM / 2;
  const double z0 = cy::kRoomSouthWallZ - half;
  const double z1 = cy::kRoomSouthWallZ + half;
  addBox(mesh, wallBox(roomWallWestX(k), z0, roomCentreX(k) - gapM / 2, z1));
  addBox(mesh, wallBox(roomCentreX(k) + gapM / 2, z0, roomWallEastX(k), z1));
}

SceneNode doorwayWall(int k, double doorM, const char* name) {
  SceneNode result = namedNode(name);
  addWallWithGap(result.mesh, k, doorM);
  return result;
}

/// Room k's south wall with a tunnel through it: two side walls and a roof from `heightM` up,
/// gabled above the wall height so that it leaves no unreachable flat island on top.
SceneNode tunnel(int k, double heightM, const char* name) {
  SceneNode result = namedNode(name);
  const double sideM = 0.3;
  const double outerM = cy::kTunnelClearWidthM + 2 * sideM;
  addWallWithGap(result.mesh, k, outerM);
  const double x0 = roomCentreX(k) - outerM / 2;
  const double x1 = roomCentreX(k) + outerM / 2;
  const double z0 = cy::kTunnelMinZ;
  const double z1 = cy::kTunnelMaxZ;
  addBox(result.mesh, boxOver({x0, z0, x0 + sideM, z1}, 0.0, heightM));
  addBox(result.mesh, boxOver({x1 - sideM, z0, x1, z1}, 0.0, heightM));
  addGabledBlock(result.mesh, boxOver({x0, z0, x1, z1}, heightM, cy::kTunnelRidgeY), asFloat(cy::kWallHeightM));
  return result;
}

SceneNode thinWall() {
  SceneNode result = namedNode("wall_5cm");
  const double half = cy::kThinWallThicknessM / 2;
  addBox(result.mesh, wallBox(roomWallWestX(4), cy::kRoomSouthWallZ - half, roomWallEastX(4),
                              cy::kRoomSouthWallZ + half));
  return result;
}

SceneNode oneSidedWall() {
  SceneNode result = namedNode("wall_one_sided");
  const float z = asFloat(cy::kRoomSouthWallZ);
  const float x0 = asFloat(roomWallWestX(5));
  const float x1 = asFloat(roomWallEastX(5));
  const float top = asFloat(cy::kWallHeightM);
  addOneSidedQuad(result.mesh, {x0, 0, z}, {x1, 0, z}, {x1, top, z}, {x0, top, z}, {0, 0, 1});
  return result;
}

/// A ramp rising east from kRampFootX over `runM` to y = 3, then its own landing tower.
void addRampWithLanding(Scene& scene, double runM, double minZ, const char* rampName, const char* landingName) {
  const double maxZ = minZ + cy::kRampWidthM;
  const double topX = cy::kRampFootX + runM;
  SceneNode ramp = namedNode(rampName);
  const auto bottom = asFloat(-cy::kGroundThicknessM);  // down through the hole in the ground
  addRampRisingX(ramp.mesh, boxOver({cy::kRampFootX, minZ, topX, maxZ}, 0.0, cy::kUpperFloorY), bottom);
  SceneNode landing = namedNode(landingName);
  addBox(landing.mesh, boxOver({topX, minZ, topX + cy::kLandingLengthM, maxZ}, -cy::kGroundThicknessM, cy::kUpperFloorY));
  scene.nodes.push_back(std::move(ramp));
  scene.nodes.push_back(std::move(landing));
}

SceneNode platform(const RectXZ& rect, double bottomY, double topY, const char* name) {
  SceneNode result = namedNode(name);
  addBox(result.mesh, boxOver(rect, bottomY, topY));
  return result;
}

SceneNode stairs() {
  SceneNode result = namedNode("stairs");
  addStairsRisingZ(result.mesh, boxOver(cy::kStairsRect, 0.0, cy::kUpperFloorY), cy::kStairSteps,
                   asFloat(-cy::kGroundThicknessM));  // down through the hole in the ground
  return result;
}

SceneNode slabA() {
  SceneNode result = namedNode("upper_slab_a");
  const double bottom = cy::kUpperFloorY - cy::kSlabThicknessM;
  addSlabWithHoles(result.mesh, boxOver(cy::kSlabARect, bottom, cy::kUpperFloorY), {boxOver(cy::kHoleRect, 0, 0)});
  return result;
}

}  // namespace

Scene buildCourtyard() {
  Scene scene;
  const double slabBottom = cy::kUpperFloorY - cy::kSlabThicknessM;
  scene.nodes.push_back(ground());
  scene.nodes.push_back(perimeterWalls());
  scene.nodes.push_back(roomDividers());
  scene.nodes.push_back(doorwayWall(0, cy::kDoorwayNarrowM, "wall_doorway_0.8m"));
  scene.nodes.push_back(doorwayWall(1, cy::kDoorwayWideM, "wall_doorway_1.6m"));
  scene.nodes.push_back(tunnel(2, cy::kTunnelLowHeightM, "tunnel_1.5m"));
  scene.nodes.push_back(tunnel(3, cy::kTunnelHighHeightM, "tunnel_2.4m"));
  scene.nodes.push_back(thinWall());
  scene.nodes.push_back(oneSidedWall());
  addRampWithLanding(scene, cy::kRamp15RunM, cy::kRamp15MinZ, "ramp_15deg", "landing_15deg");
  addRampWithLanding(scene, cy::kRamp25RunM, cy::kRamp25MinZ, "ramp_25deg", "landing_25deg");
  addRampWithLanding(scene, cy::kRamp35RunM, cy::kRamp35MinZ, "ramp_35deg", "landing_35deg");
  scene.nodes.push_back(platform(cy::kStep04Rect, 0.0, cy::kStep04HeightM, "step_0.4m"));
  scene.nodes.push_back(platform(cy::kStep07Rect, 0.0, cy::kStep07HeightM, "step_0.7m"));
  SceneNode excluded = platform(cy::kExcludedRect, -cy::kGroundThicknessM, cy::kExcludedTopY, "nav_exclude");
  excluded.navExclude = true;
  scene.nodes.push_back(std::move(excluded));
  SceneNode water = platform(cy::kWaterRect, -cy::kGroundThicknessM, 0.0, "water");
  water.navArea = "water";
  scene.nodes.push_back(std::move(water));
  scene.nodes.push_back(stairs());
  scene.nodes.push_back(platform(cy::kSlabBRect, slabBottom, cy::kUpperFloorY, "upper_slab_b"));
  scene.nodes.push_back(platform(cy::kBridgeRect, slabBottom, cy::kUpperFloorY, "bridge"));
  scene.nodes.push_back(slabA());
  return scene;
}

}  // namespace nav::samples
