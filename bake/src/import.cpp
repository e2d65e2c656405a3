/// @file import.cpp
/// Level import through assimp. Walks the node tree itself (instead of assimp's
/// PreTransformVertices) so that node transforms are accumulated per instance (as Eigen
/// matrices) and area tags on nodes are inherited by their children. Tags: a node, mesh or
/// material name equal to or starting with "nav_exclude" removes the geometry; a name equal to
/// a known area tag ("water", "road", ...) or starting with "nav_area_" names an area; glTF
/// extras arrive as node metadata `nav_area` (string) and `nav_exclude` (bool). A node named
/// "door..." (isDoorNodeName) or with the extras `nav_door` (string) is a door volume with its
/// children: its triangles are not rasterized, their vertices give the volume (convex hull on
/// XZ, y range; docs/baking.md, "Doors"). Triangles with a non-finite coordinate or zero area are
/// dropped and counted.

#include "nav/bake/import.h"

#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Core>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <system_error>
#include <type_traits>
#include <unordered_set>

#include "door_volumes.h"
#include "nav/format/doors.h"
#include "nav/format/tile.h"

namespace nav::bake {
namespace {

/// Deepest node nesting walked; deeper trees (or cycles) are an input error.
constexpr int kMaxNodeDepth = 256;
/// Triangles with less area than this (m^2) count as degenerate.
constexpr double kMinTriangleAreaM2 = 1e-10;
/// Area names that tag geometry without the "nav_area_" prefix.
constexpr const char* kKnownAreaTags[] = {"water", "road", "grass", "mud", "door", "sand",
                                          "snow", "ice", "lava", "ladder", "jump"};
constexpr const char* kExcludePrefix = "nav_exclude";
constexpr const char* kAreaPrefix = "nav_area_";

std::string lowerCase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool startsWith(std::string_view text, std::string_view prefix) {
  return text.size() >= prefix.size() && text.substr(0, prefix.size()) == prefix;
}

/// The tag a name carries, if any.
struct Tag {
  bool exclude = false;   ///< geometry removed
  std::string areaName;   ///< named area, empty = none
  std::string doorName;   ///< the node starts a door volume of this name, empty = none
  int32_t door = -1;      ///< the door volume the geometry belongs to (walker's index), -1 = none
  int32_t marker = -1;    ///< the waypoint (walker's index) the geometry marks (isWaypointNodeName), -1 = none
};

Tag tagFromName(std::string_view rawName) {
  const std::string name = lowerCase(rawName);
  Tag tag;
  if (startsWith(name, kExcludePrefix)) {
    tag.exclude = true;
  } else if (startsWith(name, kAreaPrefix) && name.size() > std::string_view(kAreaPrefix).size()) {
    tag.areaName = name.substr(std::string_view(kAreaPrefix).size());
  } else {
    for (const char* known : kKnownAreaTags) {
      if (name == known) tag.areaName = name;
    }
  }
  return tag;
}

/// Combines a node's own name and glTF extras (metadata) into its tag.
Tag tagFromNode(const aiNode& node) {
  Tag tag = tagFromName(node.mName.C_Str());
  if (node.mMetaData == nullptr) return tag;
  bool excludeFlag = false;
  if (node.mMetaData->Get("nav_exclude", excludeFlag) && excludeFlag) tag.exclude = true;
  int32_t excludeInt = 0;
  if (node.mMetaData->Get("nav_exclude", excludeInt) && excludeInt != 0) tag.exclude = true;
  aiString area;
  if (node.mMetaData->Get("nav_area", area) && area.length > 0) {
    const Tag fromExtras = tagFromName(area.C_Str());
    tag.exclude = tag.exclude || fromExtras.exclude;
    tag.areaName = fromExtras.areaName.empty() ? lowerCase(area.C_Str()) : fromExtras.areaName;
  }
  aiString door;
  if (node.mMetaData->Get("nav_door", door) && door.length > 0) tag.doorName = door.C_Str();
  return tag;
}

/// The door a node starts: its extras' `nav_door` name, else its own name when it is a door
/// node's (isDoorNodeName); empty when it starts none.
Tag withDoorName(Tag tag, const aiNode& node) {
  if (tag.doorName.empty() && isDoorNodeName(node.mName.C_Str())) tag.doorName = node.mName.C_Str();
  return tag;
}

/// Most assimp warnings kept per import (the rest are counted in one closing line).
constexpr size_t kMaxAssimpWarnings = 20;

/// Collects assimp's warning and error lines during one import.
class AssimpWarningStream final : public Assimp::LogStream {
 public:
  void write(const char* message) override {
    std::string line(message);
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    if (lines_.size() < kMaxAssimpWarnings) {
      lines_.push_back("assimp: " + line);
    } else {
      ++skipped_;
    }
  }
  /// The collected lines, plus a count of those left out.
  std::vector<std::string> lines() const {
    std::vector<std::string> out = lines_;
    if (skipped_ > 0) out.push_back("assimp: " + std::to_string(skipped_) + " more warnings");
    return out;
  }

 private:
  std::vector<std::string> lines_;
  size_t skipped_ = 0;
};

/// assimp's logger is one per process: imports hold this while assimp runs.
std::mutex assimpLogMutex;

/// Routes assimp's warnings and errors to `stream` while alive (creating assimp's default
/// logger if none exists, and removing it again afterwards).
class ScopedAssimpLog {
 public:
  explicit ScopedAssimpLog(AssimpWarningStream& stream) : lock_(assimpLogMutex), stream_(stream) {
    createdLogger_ = Assimp::DefaultLogger::isNullLogger();
    if (createdLogger_) Assimp::DefaultLogger::create("", Assimp::Logger::NORMAL, 0);
    Assimp::DefaultLogger::get()->attachStream(&stream_, kSeverities);
  }
  ~ScopedAssimpLog() {
    Assimp::DefaultLogger::get()->detachStream(&stream_, kSeverities);
    if (createdLogger_) Assimp::DefaultLogger::kill();
  }
  ScopedAssimpLog(const ScopedAssimpLog&) = delete;
  ScopedAssimpLog& operator=(const ScopedAssimpLog&) = delete;

 private:
  static constexpr unsigned kSeverities = Assimp::Logger::Warn | Assimp::Logger::Err;
  std::lock_guard<std::mutex> lock_;
  AssimpWarningStream& stream_;
  bool createdLogger_ = false;
};

/// A node's transform to world space: assimp's 4x4 matrix for column vectors, in Eigen.
///
/// Every sum below runs in the order of assimp's aiMatrix4x4 operators (terms k = 0..3, left to
/// right). Eigen's product kernels order their sums by vectorization and FMA, which would make
/// the vertices, and so the bake's output bytes, depend on how navbake was compiled.
using NodeTransform = Eigen::Matrix4f;

static_assert(std::is_same_v<ai_real, float> && sizeof(aiMatrix4x4) == 16 * sizeof(float),
              "aiMatrix4x4 is 16 floats, row by row");

/// A node's own transform (assimp stores it row by row).
NodeTransform localTransform(const aiNode& node) {
  return Eigen::Map<const Eigen::Matrix<float, 4, 4, Eigen::RowMajor>>(&node.mTransformation.a1);
}

/// parent * child: a child node's transform to world space from its parent's and its own.
NodeTransform compose(const NodeTransform& parent, const NodeTransform& child) {
  NodeTransform out;
  for (int j = 0; j < 4; ++j) {
    out.col(j) = parent.col(0) * child(0, j) + parent.col(1) * child(1, j) + parent.col(2) * child(2, j) +
                 parent.col(3) * child(3, j);
  }
  return out;
}

/// The point `p` through the affine part of `transform` (the bottom row is not applied).
Vec3 transformPoint(const NodeTransform& transform, const aiVector3D& p) {
  const auto affine = transform.topRows<3>();
  const Eigen::Vector3f q = affine.col(0) * p.x + affine.col(1) * p.y + affine.col(2) * p.z + affine.col(3);
  return {q.x(), q.y(), q.z()};
}

/// True when `transform` mirrors (its linear part's determinant is negative). The six terms
/// are summed as aiMatrix4x4::Determinant() sums them for an affine matrix, so that a
/// near-singular transform (a zero scale), whose sign is rounding noise, gets assimp's answer.
bool mirrors(const NodeTransform& m) {
  const float determinant = m(0, 0) * m(1, 1) * m(2, 2) - m(0, 0) * m(1, 2) * m(2, 1) + m(0, 1) * m(1, 2) * m(2, 0) -
                            m(0, 1) * m(1, 0) * m(2, 2) + m(0, 2) * m(1, 0) * m(2, 1) - m(0, 2) * m(1, 1) * m(2, 0);
  return determinant < 0;
}

/// One kept triangle before area ids are numbered.
struct PendingTriangle {
  Vec3 corners[3];
  uint32_t areaTag = 0;  ///< 0 = ground, k = the walker's areaTags()[k - 1]
};

/// One door volume as the walk gathers it: the world-space corners of its triangles.
struct PendingDoor {
  std::string name;                ///< the door's name
  std::string nodeName;            ///< the node that starts it
  std::vector<PointXZ> cornersXZ;  ///< every corner, on XZ
  float minY = 0, maxY = 0;        ///< y range of the corners (valid when cornersXZ is not empty)
};

/// Walks the scene graph, gathering world-space triangles and counting what it drops.
class SceneWalker {
 public:
  SceneWalker(const aiScene& scene, ImportStats& stats) : scene_(scene), stats_(stats) {}

  /// Walks from the root; false when the tree is deeper than kMaxNodeDepth or has a cycle, or a
  /// door is named wrongly (doorError() says how).
  bool walk() {
    size_t faces = 0;  // each mesh once: a good guess, as most meshes have one instance
    for (unsigned m = 0; m < scene_.mNumMeshes; ++m) faces += scene_.mMeshes[m]->mNumFaces;
    triangles_.reserve(faces);
    return visit(*scene_.mRootNode, NodeTransform::Identity(), Tag{}, 0);
  }
  /// The kept triangles, in the order of the walk.
  const std::vector<PendingTriangle>& triangles() const { return triangles_; }
  /// The area names the triangles' areaTag values point at (tag k is areaTags()[k - 1]).
  const std::vector<std::string>& areaTags() const { return areaTags_; }
  /// The door volumes, in the order of the walk.
  const std::vector<PendingDoor>& doors() const { return doors_; }
  /// The waypoint nodes, in the order of the walk: each at the bottom centre of its marker's
  /// triangles, or at the node's origin when it has none.
  std::vector<Waypoint> waypoints() const {
    std::vector<Waypoint> out = waypoints_;
    for (size_t i = 0; i < out.size(); ++i) {
      const Aabb& box = markerBounds_[i];
      if (!box.empty()) out[i].posM = {(box.min.x + box.max.x) * 0.5f, box.min.y, (box.min.z + box.max.z) * 0.5f};
    }
    return out;
  }
  /// Why walk() stopped at a door, or empty.
  const std::string& doorError() const { return doorError_; }

 private:
  bool visit(const aiNode& node, const NodeTransform& parentTransform, const Tag& inherited, int depth) {
    if (depth > kMaxNodeDepth || !onPath_.insert(&node).second) return false;
    const NodeTransform transform = compose(parentTransform, localTransform(node));
    Tag tag = withDoorName(tagFromNode(node), node);
    tag.exclude = tag.exclude || inherited.exclude;
    if (tag.areaName.empty()) tag.areaName = inherited.areaName;
    tag.door = inherited.door;  // the children of a door node belong to its door
    if (tag.door < 0 && !tag.exclude && !tag.doorName.empty()) {
      tag.door = startDoor(tag.doorName, node.mName.C_Str());
      if (tag.door < 0) return false;
    }
    tag.marker = inherited.marker;  // a waypoint's children are its marker too
    if (tag.marker < 0 && tag.door < 0 && !tag.exclude && isWaypointNodeName(node.mName.C_Str())) {
      tag.marker = static_cast<int32_t>(waypoints_.size());
      waypoints_.push_back(Waypoint{node.mName.C_Str(), transformPoint(transform, aiVector3D(0, 0, 0))});
      markerBounds_.emplace_back();
    }
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      if (node.mMeshes[i] < scene_.mNumMeshes) addMesh(*scene_.mMeshes[node.mMeshes[i]], transform, tag);
    }
    bool ok = true;
    for (unsigned i = 0; i < node.mNumChildren && ok; ++i) {
      if (node.mChildren[i] != nullptr) ok = visit(*node.mChildren[i], transform, tag, depth + 1);
    }
    onPath_.erase(&node);
    return ok;
  }

  Tag meshTag(const aiMesh& mesh, const Tag& nodeTag) const {
    Tag tag = nodeTag;
    const Tag fromMesh = tagFromName(mesh.mName.C_Str());
    Tag fromMaterial;
    if (mesh.mMaterialIndex < scene_.mNumMaterials) {
      aiString materialName;
      if (scene_.mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_NAME, materialName) == AI_SUCCESS) {
        fromMaterial = tagFromName(materialName.C_Str());
      }
    }
    tag.exclude = tag.exclude || fromMesh.exclude || fromMaterial.exclude;
    if (!fromMesh.areaName.empty()) tag.areaName = fromMesh.areaName;
    if (!fromMaterial.areaName.empty()) tag.areaName = fromMaterial.areaName;
    return tag;
  }

  /// The areaTag value of `areaName` (0 for none), numbering new names as they come.
  uint32_t internArea(const std::string& areaName) {
    if (areaName.empty()) return 0;
    const auto [it, inserted] = areaTagIds_.try_emplace(areaName, static_cast<uint32_t>(areaTags_.size() + 1));
    if (inserted) areaTags_.push_back(areaName);
    return it->second;
  }

  /// Starts door volume `doorName` of node `nodeName`; -1 (and doorError_) when the name is too
  /// long or another node started a door of that name.
  int32_t startDoor(const std::string& doorName, const std::string& nodeName) {
    if (doorName.size() > kMaxDoorNameBytes) {
      doorError_ = "door node \"" + nodeName + "\": the door name \"" + doorName + "\" is " +
                   std::to_string(doorName.size()) + " bytes, at most " + std::to_string(kMaxDoorNameBytes);
      return -1;
    }
    const auto [it, inserted] = doorIds_.try_emplace(doorName, static_cast<int32_t>(doors_.size()));
    if (!inserted) {
      doorError_ = "door nodes \"" + doors_[size_t(it->second)].nodeName + "\" and \"" + nodeName +
                   "\" both name the door \"" + doorName + "\": give each door volume its own name";
      return -1;
    }
    doors_.push_back(PendingDoor{doorName, nodeName, {}, 0, 0});
    return it->second;
  }

  /// Adds the corners of `tri` to door volume `door`.
  void addDoorCorners(int32_t door, const PendingTriangle& tri) {
    PendingDoor& pending = doors_[size_t(door)];
    for (const Vec3& p : tri.corners) {
      if (pending.cornersXZ.empty()) pending.minY = pending.maxY = p.y;
      pending.cornersXZ.push_back({p.x, p.z});
      pending.minY = std::min(pending.minY, p.y);
      pending.maxY = std::max(pending.maxY, p.y);
    }
    ++stats_.doorTriangles;
  }

  void addMesh(const aiMesh& mesh, const NodeTransform& transform, const Tag& nodeTag) {
    const Tag tag = meshTag(mesh, nodeTag);
    const uint32_t areaTag = internArea(tag.areaName);
    // A mirroring transform flips the winding; swap two corners to keep ccw = outward.
    const bool mirrored = mirrors(transform);
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      ++stats_.trianglesRead;
      if (tag.exclude) {
        ++stats_.excluded;
        continue;
      }
      if (tag.marker >= 0) {
        ++stats_.markerTriangles;
        for (unsigned k = 0; k < face.mNumIndices; ++k) {
          if (face.mIndices[k] < mesh.mNumVertices) {
            const Vec3 p = transformPoint(transform, mesh.mVertices[face.mIndices[k]]);
            if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
              markerBounds_[size_t(tag.marker)].expand(p);
          }
        }
        continue;
      }
      PendingTriangle tri;
      bool valid = true;
      for (int k = 0; k < 3; ++k) {
        const unsigned index = face.mIndices[mirrored ? 2 - k : k];
        if (index >= mesh.mNumVertices) {
          valid = false;
          break;
        }
        tri.corners[k] = transformPoint(transform, mesh.mVertices[index]);
      }
      if (!valid || !isFinite(tri)) {
        ++stats_.droppedNonFinite;
        continue;
      }
      if (tag.door >= 0) {  // a door volume's corners, not solid geometry
        addDoorCorners(tag.door, tri);
        continue;
      }
      if (triangleAreaM2(tri) < kMinTriangleAreaM2) {
        ++stats_.droppedDegenerate;
        continue;
      }
      tri.areaTag = areaTag;
      triangles_.push_back(tri);
    }
  }

  static bool isFinite(const PendingTriangle& tri) {
    for (const Vec3& p : tri.corners) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    }
    return true;
  }

  static double triangleAreaM2(const PendingTriangle& tri) {
    const double ax = tri.corners[1].x - tri.corners[0].x, ay = tri.corners[1].y - tri.corners[0].y,
                 az = tri.corners[1].z - tri.corners[0].z;
    const double bx = tri.corners[2].x - tri.corners[0].x, by = tri.corners[2].y - tri.corners[0].y,
                 bz = tri.corners[2].z - tri.corners[0].z;
    const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    return 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
  }

  const aiScene& scene_;
  ImportStats& stats_;
  std::vector<PendingTriangle> triangles_;
  std::vector<Waypoint> waypoints_;
  std::vector<Aabb> markerBounds_;  // per waypoint: its marker triangles' box
  std::vector<std::string> areaTags_;
  std::map<std::string, uint32_t> areaTagIds_;
  std::vector<PendingDoor> doors_;
  std::map<std::string, int32_t> doorIds_;  ///< door name -> index into doors_
  std::string doorError_;
  std::unordered_set<const aiNode*> onPath_;
};

/// Exact bit pattern of a position, for welding identical vertices.
struct VertexKey {
  uint32_t bits[3];
  friend bool operator==(const VertexKey&, const VertexKey&) = default;
};

VertexKey keyOf(const Vec3& p) {
  VertexKey key;
  std::memcpy(&key.bits[0], &p.x, 4);
  std::memcpy(&key.bits[1], &p.y, 4);
  std::memcpy(&key.bits[2], &p.z, 4);
  return key;
}

/// Vertex ids by exact position: an open-addressing table (linear probing, at most half full)
/// in one allocation, instead of a node a vertex.
class VertexWelder {
 public:
  /// Room for about `expectedVertices` before the first growth.
  explicit VertexWelder(size_t expectedVertices) { slots_.resize(std::bit_ceil(std::max<size_t>(16, 2 * expectedVertices))); }

  /// The id of `key`'s vertex; `nextId` (and inserted = true) when it is new.
  uint32_t idOf(const VertexKey& key, uint32_t nextId, bool& inserted) {
    if (2 * (used_ + 1) > slots_.size()) grow();
    Slot& slot = find(slots_, key);
    inserted = slot.id == kEmpty;
    if (inserted) {
      slot = Slot{key, nextId};
      ++used_;
    }
    return slot.id;
  }

 private:
  static constexpr uint32_t kEmpty = UINT32_MAX;
  struct Slot {
    VertexKey key{};
    uint32_t id = kEmpty;
  };

  /// MurmurHash3's 64-bit finalizer: every input bit reaches the low bits the table uses
  /// (coordinates often end in runs of zero bits).
  static uint64_t mix(uint64_t h) {
    h = (h ^ (h >> 33)) * 0xff51afd7ed558ccdull;
    h = (h ^ (h >> 33)) * 0xc4ceb9fe1a85ec53ull;
    return h ^ (h >> 33);
  }
  static uint64_t hashOf(const VertexKey& key) {
    return mix((uint64_t{key.bits[0]} << 32 | key.bits[1]) ^ mix(uint64_t{key.bits[2]} + 0x9e3779b97f4a7c15ull));
  }

  /// The slot holding `key`, or the empty slot where it goes.
  static Slot& find(std::vector<Slot>& slots, const VertexKey& key) {
    const size_t mask = slots.size() - 1;
    for (size_t i = hashOf(key) & mask;; i = (i + 1) & mask) {
      if (slots[i].id == kEmpty || slots[i].key == key) return slots[i];
    }
  }

  void grow() {
    std::vector<Slot> bigger(2 * slots_.size());
    for (const Slot& slot : slots_) {
      if (slot.id != kEmpty) find(bigger, slot.key) = slot;
    }
    slots_ = std::move(bigger);
  }

  std::vector<Slot> slots_;
  size_t used_ = 0;
};

/// The door volumes of the walk that have corners (a door node without triangles gets a warning
/// instead), their area ids not yet set.
std::vector<DoorVolume> doorVolumes(const std::vector<PendingDoor>& pending, ImportStats& stats) {
  std::vector<DoorVolume> doors;
  for (const PendingDoor& door : pending) {
    if (door.cornersXZ.empty()) {
      stats.warnings.push_back("door node \"" + door.nodeName + "\" has no triangles: it makes no door");
      continue;
    }
    doors.push_back(DoorVolume{door.name, door.nodeName, 0, convexHullXZ(door.cornersXZ), door.minY, door.maxY});
  }
  return doors;
}

/// Per areaTag value 0 .. tagCount: whether a kept triangle carries it.
std::vector<bool> tagsInUse(const std::vector<PendingTriangle>& triangles, size_t tagCount) {
  std::vector<bool> used(tagCount + 1, false);
  for (const PendingTriangle& tri : triangles) used[tri.areaTag] = true;
  return used;
}

/// Numbers the area names 2.. sorted by name, each door's "door:NAME" among them, and sets the
/// doors' area ids. Only area names that kept triangles carry get an id.
Status numberAreas(const std::string& file, const std::vector<PendingTriangle>& triangles,
                   const std::vector<std::string>& areaTags, InputMesh& mesh, std::map<std::string, uint8_t>& areaIds) {
  const std::vector<bool> tagUsed = tagsInUse(triangles, areaTags.size());
  std::set<std::string> names;
  for (size_t tag = 1; tag < tagUsed.size(); ++tag) {
    if (!tagUsed[tag]) continue;
    if (isDoorAreaName(areaTags[tag - 1])) {
      return makeError(ErrorKind::InvalidInput,
                       file + ": the area tag \"" + areaTags[tag - 1] + "\" starts with \"" +
                           std::string(kDoorAreaPrefix) +
                           "\", which marks doors: name the node door_... or give it nav_door extras");
    }
    names.insert(areaTags[tag - 1]);
  }
  for (const DoorVolume& door : mesh.doors) names.insert(doorAreaName(door.name));
  if (names.size() > static_cast<size_t>(kAreaCount - 2)) {
    return makeError(ErrorKind::Limit, file + ": " + std::to_string(names.size()) + " area tags and doors (" +
                                           std::to_string(mesh.doors.size()) + " doors), at most " +
                                           std::to_string(kAreaCount - 2) + " in all");
  }
  for (const std::string& name : names) {
    const auto id = static_cast<uint8_t>(2 + areaIds.size());
    areaIds[name] = id;
    mesh.areaNames.push_back(AreaName{id, name.substr(0, 31)});
  }
  for (DoorVolume& door : mesh.doors) door.areaId = areaIds[doorAreaName(door.name)];
  return {};
}

/// Numbers the areas and doors (numberAreas) and builds the indexed mesh (shared vertices welded).
Result<InputMesh> buildMesh(const std::string& file, const std::vector<PendingTriangle>& triangles,
                            const std::vector<std::string>& areaTags, std::vector<DoorVolume> doors) {
  InputMesh mesh;
  mesh.doors = std::move(doors);
  std::map<std::string, uint8_t> areaIds;
  if (Status numbered = numberAreas(file, triangles, areaTags, mesh, areaIds); !numbered.ok()) return numbered.error();
  const std::vector<bool> tagUsed = tagsInUse(triangles, areaTags.size());
  std::vector<uint8_t> areaOfTag(areaTags.size() + 1, kAreaGround);
  for (size_t tag = 1; tag < tagUsed.size(); ++tag) {
    if (tagUsed[tag]) areaOfTag[tag] = areaIds[areaTags[tag - 1]];
  }
  // Vertex ids follow first appearance, so the table's hash never affects the output. A closed
  // mesh has about half as many vertices as triangles.
  VertexWelder welder(triangles.size() / 2);
  mesh.verts.reserve(triangles.size());
  mesh.indices.reserve(triangles.size() * 3);
  mesh.triAreas.reserve(triangles.size());
  for (const PendingTriangle& tri : triangles) {
    for (const Vec3& p : tri.corners) {
      bool inserted = false;
      const uint32_t id = welder.idOf(keyOf(p), static_cast<uint32_t>(mesh.verts.size()), inserted);
      if (inserted) {
        mesh.verts.push_back(p);
        mesh.bounds.expand(p);
      }
      mesh.indices.push_back(id);
    }
    mesh.triAreas.push_back(areaOfTag[tri.areaTag]);
  }
  return mesh;
}

}  // namespace

Result<ImportedLevel> importLevel(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    return makeError(ErrorKind::InvalidInput, file + ": cannot read (no such file)");
  if (std::filesystem::is_directory(path, ec))
    return makeError(ErrorKind::InvalidInput, file + ": cannot read (is a directory)");
  if (std::filesystem::file_size(path, ec) == 0 && !ec)
    return makeError(ErrorKind::InvalidInput, file + ": cannot read (empty file)");

  AssimpWarningStream warnings;
  ScopedAssimpLog log(warnings);
  Assimp::Importer importer;
  // Points and lines are removed; faces triangulated; no pre-transform (we walk the nodes).
  // No aiProcess_JoinIdenticalVertices: its epsilon search snaps an Inf corner onto a finite
  // vertex, hiding bad input; buildMesh() welds exact duplicates after the checks instead.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(file, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string reason = importer.GetErrorString();
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    return makeError(ErrorKind::InvalidInput, file + ": cannot read (" + (reason.empty() ? "no scene" : reason) + ")");
  }
  ImportedLevel level;
  level.stats.warnings = warnings.lines();
  SceneWalker walker(*scene, level.stats);
  if (!walker.walk()) {
    if (!walker.doorError().empty()) return makeError(ErrorKind::InvalidInput, file + ": " + walker.doorError());
    return makeError(ErrorKind::InvalidInput, file + ": cannot read (node tree deeper than " +
                                                  std::to_string(kMaxNodeDepth) + " or cyclic)");
  }
  if (walker.triangles().empty()) {
    const int64_t dropped = level.stats.droppedNonFinite + level.stats.droppedDegenerate + level.stats.excluded;
    return makeError(ErrorKind::InvalidInput, file + ": no usable triangles (" + std::to_string(level.stats.trianglesRead) +
                                                  " read, " + std::to_string(dropped) + " dropped)");
  }
  Result<InputMesh> mesh =
      buildMesh(file, walker.triangles(), walker.areaTags(), doorVolumes(walker.doors(), level.stats));
  if (!mesh.ok()) return mesh.error();
  level.mesh = std::move(mesh).value();
  level.mesh.waypoints = walker.waypoints();
  std::stable_sort(level.mesh.waypoints.begin(), level.mesh.waypoints.end(),
                   [](const Waypoint& a, const Waypoint& b) { return a.name < b.name; });
  return level;
}

}  // namespace nav::bake
