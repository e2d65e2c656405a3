/// @file waypoint_graph.cpp
/// Waypoint sight lines with Embree occlusion rays against every triangle of the level, and the
/// point graph file they make. One ray a pair of waypoints (n (n - 1) / 2 rays): waypoint networks
/// are small (tens to a few thousand nodes).

#include "nav/bake/waypoint_graph.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <new>

namespace nav::bake {

namespace {

/// An Embree device and a committed scene of the level's triangles, released together.
class SightScene {
 public:
  explicit SightScene(const InputMesh& mesh) {
    device_ = rtcNewDevice("threads=1");
    if (device_ == nullptr) return;
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), mesh.verts.size()));
    auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(uint32_t), mesh.triangleCount()));
    if (vertices != nullptr && indices != nullptr) {
      for (size_t v = 0; v < mesh.verts.size(); ++v) {
        vertices[3 * v] = mesh.verts[v].x;
        vertices[3 * v + 1] = mesh.verts[v].y;
        vertices[3 * v + 2] = mesh.verts[v].z;
      }
      std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
      rtcCommitGeometry(geometry);
      rtcAttachGeometry(scene_, geometry);
      ready_ = true;
    }
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_);
  }
  ~SightScene() {
    if (scene_ != nullptr) rtcReleaseScene(scene_);
    if (device_ != nullptr) rtcReleaseDevice(device_);
  }
  SightScene(const SightScene&) = delete;
  SightScene& operator=(const SightScene&) = delete;

  /// True when the scene was built.
  bool ready() const { return ready_; }
  /// True when no triangle crosses the open segment a -> b.
  bool clear(const Vec3& a, const Vec3& b) const {
    RTCRay ray{};
    ray.org_x = a.x;
    ray.org_y = a.y;
    ray.org_z = a.z;
    ray.dir_x = b.x - a.x;
    ray.dir_y = b.y - a.y;
    ray.dir_z = b.z - a.z;
    ray.tnear = 0.0f;
    ray.tfar = 1.0f;
    ray.mask = 0xffffffffu;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcOccluded1(scene_, &context, &ray);
    return ray.tfar >= 0.0f;  // Embree sets tfar to -inf on a hit
  }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  bool ready_ = false;
};

float distanceM(const Vec3& a, const Vec3& b) {
  const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// `text` as a JSON string literal.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// A float as the shortest text that reads back to it.
std::string number(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", static_cast<double>(value));
  return text;
}

}  // namespace

Result<std::vector<std::pair<uint32_t, uint32_t>>> visibleWaypointPairs(const InputMesh& mesh,
                                                                        const WaypointGraphParams& params) {
  if (!(params.liftM > 0) || !std::isfinite(params.liftM) || !(params.maxEdgeM >= 0) ||
      !std::isfinite(params.maxEdgeM)) {
    return makeError(ErrorKind::InvalidInput, "waypoint graph: lift must be > 0 and the longest edge >= 0 (finite)");
  }
  try {
    const SightScene scene(mesh);
    if (!scene.ready()) return makeError(ErrorKind::Internal, "embree: cannot build the waypoint sight scene");
    std::vector<std::pair<uint32_t, uint32_t>> pairs;
    const std::vector<Waypoint>& points = mesh.waypoints;
    for (uint32_t i = 0; i < points.size(); ++i) {
      const Vec3 a{points[i].posM.x, points[i].posM.y + params.liftM, points[i].posM.z};
      for (uint32_t j = i + 1; j < points.size(); ++j) {
        const Vec3 b{points[j].posM.x, points[j].posM.y + params.liftM, points[j].posM.z};
        if (params.maxEdgeM > 0 && distanceM(a, b) > params.maxEdgeM) continue;
        if (scene.clear(a, b)) pairs.emplace_back(i, j);
      }
    }
    return pairs;
  } catch (const std::bad_alloc&) {
    return makeError(ErrorKind::Limit, "waypoint graph: out of memory");
  }
}

Result<std::string> waypointGraphJson(const InputMesh& mesh, const WaypointGraphParams& params) {
  Result<std::vector<std::pair<uint32_t, uint32_t>>> pairs = visibleWaypointPairs(mesh, params);
  if (!pairs.ok()) return pairs.error();
  std::string names, nodes, edges;
  for (const Waypoint& waypoint : mesh.waypoints) {
    names += (names.empty() ? "" : ", ") + quoted(waypoint.name);
    nodes += (nodes.empty() ? "[" : ", [") + number(waypoint.posM.x) + ", " + number(waypoint.posM.y) + ", " +
             number(waypoint.posM.z) + "]";
  }
  for (const auto& [a, b] : pairs.value()) {
    edges += (edges.empty() ? "[" : ", [") + std::to_string(a) + ", " + std::to_string(b) + "]";
  }
  return "{\"names\": [" + names + "],\n \"nodes\": [" + nodes + "],\n \"edges\": [" + edges +
         "],\n \"bidirectional\": true}\n";
}

}  // namespace nav::bake
