/// @file levelgen_support.cpp
/// assimp import and a brute-force Moller-Trumbore ray cast for the sample-level tests.

#include "levelgen_support.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

namespace nav::test::levelgen {
namespace {

V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

V3 toV3(const aiVector3D& v) { return {v.x, v.y, v.z}; }

std::string metadataText(const aiMetadata& meta, unsigned i) {
  const aiMetadataEntry& entry = meta.mValues[i];
  switch (entry.mType) {
    case AI_BOOL: return *static_cast<bool*>(entry.mData) ? "true" : "false";
    case AI_AISTRING: return static_cast<aiString*>(entry.mData)->C_Str();
    case AI_INT32: return std::to_string(*static_cast<int32_t*>(entry.mData));
    default: return "?";
  }
}

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, Level& level) {
  const aiMatrix4x4 world = parent * node.mTransformation;
  const std::string name = node.mName.C_Str();
  if (node.mMetaData) {
    for (unsigned i = 0; i < node.mMetaData->mNumProperties; ++i) {
      level.extras[name][node.mMetaData->mKeys[i].C_Str()] = metadataText(*node.mMetaData, i);
    }
  }
  if (node.mNumMeshes > 0) level.nodeNames.push_back(name);
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      Triangle triangle;
      triangle.a = toV3(world * mesh.mVertices[face.mIndices[0]]);
      triangle.b = toV3(world * mesh.mVertices[face.mIndices[1]]);
      triangle.c = toV3(world * mesh.mVertices[face.mIndices[2]]);
      if (mesh.HasNormals()) triangle.storedNormal = toV3(mesh.mNormals[face.mIndices[0]]);
      triangle.node = name;
      triangle.lo = {std::min({triangle.a.x, triangle.b.x, triangle.c.x}), std::min({triangle.a.y, triangle.b.y, triangle.c.y}),
                     std::min({triangle.a.z, triangle.b.z, triangle.c.z})};
      triangle.hi = {std::max({triangle.a.x, triangle.b.x, triangle.c.x}), std::max({triangle.a.y, triangle.b.y, triangle.c.y}),
                     std::max({triangle.a.z, triangle.b.z, triangle.c.z})};
      level.triangles.push_back(triangle);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], world, level);
}

std::optional<Level> fromScene(const aiScene* scene, const Assimp::Importer& importer, std::string* error) {
  if (scene == nullptr || scene->mRootNode == nullptr) {
    if (error) *error = importer.GetErrorString();
    return std::nullopt;
  }
  Level level;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), level);
  return level;
}

}  // namespace

std::optional<Level> importWithAssimp(const std::filesystem::path& path, std::string* error) {
  Assimp::Importer importer;
  return fromScene(importer.ReadFile(path.string(), aiProcess_Triangulate), importer, error);
}

V3 windingNormal(const Triangle& t) {
  const V3 n = cross(sub(t.b, t.a), sub(t.c, t.a));
  const double length = std::sqrt(dot(n, n));
  return {n.x / length, n.y / length, n.z / length};
}

std::optional<Hit> castRay(const Level& level, V3 origin, V3 direction, double maxDistance,
                           const std::string& skipNode) {
  std::optional<Hit> best;
  // Along an axis, a triangle can only be hit when the ray's two fixed coordinates lie within
  // its bounds: a cheap rejection before the full test.
  const bool fixedX = direction.x == 0, fixedY = direction.y == 0, fixedZ = direction.z == 0;
  for (const Triangle& t : level.triangles) {
    if ((fixedX && (origin.x < t.lo.x || origin.x > t.hi.x)) || (fixedY && (origin.y < t.lo.y || origin.y > t.hi.y)) ||
        (fixedZ && (origin.z < t.lo.z || origin.z > t.hi.z))) {
      continue;
    }
    if (!skipNode.empty() && t.node == skipNode) continue;
    const V3 edge1 = sub(t.b, t.a);
    const V3 edge2 = sub(t.c, t.a);
    const V3 p = cross(direction, edge2);
    const double det = dot(edge1, p);
    if (std::abs(det) < 1e-12) continue;  // parallel to the triangle
    const V3 s = sub(origin, t.a);
    const double u = dot(s, p) / det;
    if (u < 0 || u > 1) continue;
    const V3 q = cross(s, edge1);
    const double v = dot(direction, q) / det;
    if (v < 0 || u + v > 1) continue;
    const double distance = dot(edge2, q) / det;
    if (distance < 0 || distance > maxDistance) continue;
    if (!best || distance < best->distance) best = Hit{distance, windingNormal(t), t.node};
  }
  return best;
}

namespace {

/// Sum of the distances to the first faces along `d` and along -d from `from`.
double widthAlong(const Level& level, V3 from, V3 d) {
  const auto a = castRay(level, from, d);
  const auto b = castRay(level, from, {-d.x, -d.y, -d.z});
  return (a ? a->distance : 1e9) + (b ? b->distance : 1e9);
}

}  // namespace

int enclosedFloorColumns(const Level& level, double sizeX, double sizeZ, std::string* report) {
  // Walk down each column; from an up-facing surface, a ray up that first meets a face looking
  // up (the solid's top, seen from inside) means the surface is inside that solid.
  int enclosed = 0;
  for (double x = 0.25; x < sizeX; x += 0.5) {
    for (double z = 0.25; z < sizeZ; z += 0.5) {
      double fromY = 100.0;
      while (const auto down = castRay(level, {x, fromY, z}, {0, -1, 0})) {
        const double y = fromY - down->distance;
        fromY = y - 1e-3;
        if (down->normal.y <= 0.5) continue;
        const V3 inside{x, y + 1e-3, z};
        const auto up = castRay(level, inside, {0, 1, 0});
        if (!up || up->normal.y <= 0 || up->distance < 2.0) continue;
        if (widthAlong(level, inside, {1, 0, 0}) < 1.0 || widthAlong(level, inside, {0, 0, 1}) < 1.0) continue;
        ++enclosed;
        if (report) {
          std::ostringstream line;
          line << "(" << x << ", " << y << ", " << z << ") in " << up->node << "\n";
          *report += line.str();
        }
      }
    }
  }
  return enclosed;
}

std::vector<uint8_t> readBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

}  // namespace nav::test::levelgen
