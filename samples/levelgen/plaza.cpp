/// @file plaza.cpp
/// plaza.glb: the open level of the crowd scenarios, laid out from the numbers in
/// plaza_layout.h (map: docs/samples.md): a 100 m x 100 m ground, a 1.5 m wall round it and
/// eight gabled pillars on a 30 m circle. Every part is a closed box or gabled block; the
/// pillars stand in holes cut in the ground so that no floor is enclosed inside them.

#include <string>
#include <vector>

#include "levels.h"
#include "plaza_layout.h"
#include "scene_parts.h"

namespace nav::samples {
namespace {

namespace pz = plaza;

/// A box over (x0, z0) .. (x1, z1) from height y0 to y1.
Box boxFrom(double x0, double z0, double x1, double z1, double y0, double y1) {
  return {{asFloat(x0), asFloat(y0), asFloat(z0)}, {asFloat(x1), asFloat(y1), asFloat(z1)}};
}

/// Pillar k's footprint from the slab's underside to its gable ridge.
Box pillarBox(int k) {
  const Point3& centre = pz::kPillarCentres[k];
  const double half = pz::kPillarSizeM / 2;
  return boxFrom(centre.x - half, centre.z - half, centre.x + half, centre.z + half, -pz::kGroundThicknessM,
                 pz::kPillarRidgeY);
}

/// The ground slab with a hole under each pillar.
SceneNode ground() {
  SceneNode result = namedNode("ground");
  const RectXZ g = pz::kGround;
  std::vector<Box> holes;
  for (int k = 0; k < pz::kPillarCount; ++k) holes.push_back(pillarBox(k));
  addSlabWithHoles(result.mesh, boxFrom(g.minX, g.minZ, g.maxX, g.maxZ, -pz::kGroundThicknessM, 0.0), holes);
  return result;
}

/// Four walls just outside the ground square; east and west run the full length, corners included.
SceneNode perimeterWalls() {
  SceneNode result = namedNode("perimeter_walls");
  const double in = pz::kGroundHalfSizeM;
  const double out = pz::kGroundHalfSizeM + pz::kWallThicknessM;
  const double y0 = pz::kWallBottomY;
  const double y1 = pz::kWallHeightM;
  addBox(result.mesh, boxFrom(-out, -out, -in, out, y0, y1));  // west
  addBox(result.mesh, boxFrom(in, -out, out, out, y0, y1));    // east
  addBox(result.mesh, boxFrom(-in, -out, in, -in, y0, y1));    // north
  addBox(result.mesh, boxFrom(-in, in, in, out, y0, y1));      // south
  return result;
}

/// Pillar k: node "pillar_k", vertical sides to the eave, then the 60 degree gable.
SceneNode pillar(int k) {
  SceneNode result = namedNode("pillar_" + std::to_string(k));
  addGabledBlock(result.mesh, pillarBox(k), asFloat(pz::kPillarEaveY));
  return result;
}

}  // namespace

Scene buildPlaza() {
  Scene scene;
  scene.nodes.push_back(ground());
  scene.nodes.push_back(perimeterWalls());
  for (int k = 0; k < pz::kPillarCount; ++k) scene.nodes.push_back(pillar(k));
  return scene;
}

}  // namespace nav::samples
