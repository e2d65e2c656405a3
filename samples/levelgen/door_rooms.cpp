/// @file door_rooms.cpp
/// door_rooms.glb: two rooms joined by one doorway holding a door volume, laid out from the
/// numbers in door_rooms_layout.h (map: docs/samples.md). Every part is a closed box; the floor
/// slab has the wall block's footprint cut out, so that no floor is enclosed inside the block.

#include <string>
#include <vector>

#include "door_rooms_layout.h"
#include "levels.h"
#include "scene_parts.h"

namespace nav::samples {
namespace {

namespace dr = door_rooms;

/// The floor slab of both rooms and the doorway, the wall block's footprint cut out.
SceneNode floorSlab() {
  SceneNode result = namedNode("floor");
  const std::vector<Box> holes = {boxOver(dr::kWallBlockNorth, dr::kWallBottomY, dr::kFloorY),
                                  boxOver(dr::kWallBlockSouth, dr::kWallBottomY, dr::kFloorY)};
  addSlabWithHoles(result.mesh, boxOver(dr::kFloor, dr::kWallBottomY, dr::kFloorY), holes);
  return result;
}

/// Four walls round the outside of the floor; west and east run the full length, corners included.
SceneNode outerWalls() {
  SceneNode result = namedNode("outer_walls");
  const RectXZ f = dr::kFloor;
  const double t = dr::kWallThicknessM;
  const double y0 = dr::kWallBottomY, y1 = dr::kWallHeightM;
  addBox(result.mesh, boxOver({f.minX - t, f.minZ - t, f.minX, f.maxZ + t}, y0, y1));  // west
  addBox(result.mesh, boxOver({f.maxX, f.minZ - t, f.maxX + t, f.maxZ + t}, y0, y1));  // east
  addBox(result.mesh, boxOver({f.minX, f.minZ - t, f.maxX, f.minZ}, y0, y1));          // north
  addBox(result.mesh, boxOver({f.minX, f.maxZ, f.maxX, f.maxZ + t}, y0, y1));          // south
  return result;
}

/// The solid block between the rooms, either side of the doorway.
SceneNode wallBlock() {
  SceneNode result = namedNode("middle_wall");
  addBox(result.mesh, boxOver(dr::kWallBlockNorth, dr::kWallBottomY, dr::kWallHeightM));
  addBox(result.mesh, boxOver(dr::kWallBlockSouth, dr::kWallBottomY, dr::kWallHeightM));
  return result;
}

/// The door volume filling the doorway (navbake marks the floor inside it, never rasterizes it).
SceneNode doorVolume() {
  SceneNode result = namedNode(dr::kDoorNodeName);
  addBox(result.mesh, boxOver(dr::kDoorVolume, dr::kDoorBottomY, dr::kDoorTopY));
  return result;
}

}  // namespace

Scene buildDoorRooms() {
  Scene scene;
  scene.nodes.push_back(floorSlab());
  scene.nodes.push_back(outerWalls());
  scene.nodes.push_back(wallBlock());
  scene.nodes.push_back(doorVolume());
  return scene;
}

}  // namespace nav::samples
