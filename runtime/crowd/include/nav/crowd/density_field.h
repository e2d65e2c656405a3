#pragma once
/// @file density_field.h
/// DensityField: how packed the agents stand, in agents per square metre, over the navmesh. Two
/// views, rebuilt together from the agents' feet points and polygons (rebuild, once a tick):
///
/// - per polygon: the agents whose feet stand on it / its XZ area (from the mesh);
/// - per cell of a square XZ grid (cellSizeM, 1 m by default): the agents whose feet lie in it,
///   which densityAroundPerM2 reads to count the agents within a radius of any point. Navmesh
///   polygons can be large (the plaza's span tens of metres), so the grid is what an agent
///   senses with.
///
/// costOverlay turns the per-polygon view into a PolyCostOverlay for A* (nav/runtime/poly_cost.h):
/// walking a metre through a polygon costs costWeight x its density extra, so a polygon packed
/// with 2 agents/m^2 at weight 1 costs 3 per metre instead of 1 (for area cost 1). Units of the
/// weight: cost per metre per (agent / m^2), i.e. extra metres a metre per agent a square metre.
/// A polygon smaller than the smoothing disc takes the density round its centre instead of its
/// own count / area: one agent on a 0.4 m cell is 6 agents/m^2 by count but not a crowd.
///
/// Deterministic: the agents are sorted by polygon and by cell (ties by their index), no
/// unordered container is iterated, so the same agents give bit-identical answers.
///
/// Threading: rebuild() writes; every const member may be called from any number of threads at
/// once between rebuilds. The overlay costOverlay() returns is immutable and may be shared with
/// any thread (e.g. inside a PathRequest) and outlives the field.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "nav/crowd/avoidance.h"
#include "nav/format/geometry.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/poly_cost.h"
#include "nav/runtime/poly_ref.h"

namespace nav::crowd {

/// One agent as the density field sees it.
struct DensityAgent {
  Vec3 feetM;             ///< feet point, metres
  runtime::PolyRef poly;  ///< polygon under the feet (null: counted in the grid only)
};

/// One polygon's share of the field.
struct PolyDensity {
  runtime::PolyRef ref;    ///< the polygon
  uint32_t agents = 0;     ///< agents whose feet stand on it
  float areaM2 = 0;        ///< its XZ area, m^2
  float densityPerM2 = 0;  ///< agents / areaM2
  Vec2 centreM;            ///< its XZ centre (vertex mean), metres
};

/// Agents per square metre per polygon and per grid cell. See the file comment.
class DensityField {
 public:
  /// A field whose sensing grid has square cells of `cellSizeM` metres (clamped to >= 0.1 m;
  /// non-finite: 1 m).
  explicit DensityField(float cellSizeM = 1.0f) noexcept;

  /// Rebuilds both views from `agents` (index = position in the span) on `snapshot`'s polygons.
  /// Agents with a non-finite feet point are left out; a polygon `snapshot` does not hold (stale,
  /// null) is left out of the per-polygon view. Allocates (keeps its capacity between rebuilds).
  void rebuild(const runtime::Snapshot& snapshot, std::span<const DensityAgent> agents);

  /// Agents per m^2 on polygon `ref` (0 when none stands on it or the field does not know it).
  float polyDensityPerM2(runtime::PolyRef ref) const noexcept;
  /// The polygons with agents on them, sorted by ref.
  std::span<const PolyDensity> polys() const noexcept { return polys_; }
  /// Agents whose feet lie within `radiusM` of `centreM` (XZ, the circle's edge included),
  /// leaving out agent `excludeIndex` (e.g. the one sensing; UINT32_MAX: none).
  uint32_t agentsWithin(Vec2 centreM, float radiusM, uint32_t excludeIndex = UINT32_MAX) const noexcept;
  /// agentsWithin / (pi radiusM^2): agents per m^2 round a point (0 for a radius that is not
  /// positive and finite). Walls inside the circle are not subtracted from its area.
  float densityAroundPerM2(Vec2 centreM, float radiusM, uint32_t excludeIndex = UINT32_MAX) const noexcept;
  /// Side of a sensing cell, metres.
  float cellSizeM() const noexcept { return cellSizeM_; }

  /// The per-polygon view as an A* cost overlay: extra cost per metre = costWeight x density
  /// (agents/m^2) on every polygon with agents, where a polygon of less area than a disc of
  /// `smoothingRadiusM` takes densityAroundPerM2(its centre, smoothingRadiusM) (0: every polygon
  /// its own agents / area). Null when costWeight is not positive and finite (or memory ran
  /// out): no overlay, area costs only.
  std::shared_ptr<const runtime::PolyCostOverlay> costOverlay(float costWeight,
                                                              float smoothingRadiusM = 0) const noexcept;
  /// The density costOverlay gives `poly` (an element of polys()), agents/m^2.
  float smoothedDensityPerM2(const PolyDensity& poly, float smoothingRadiusM) const noexcept;

 private:
  /// An agent in the sensing grid.
  struct CellAgent {
    int64_t cell = 0;  // packed (row, column)
    uint32_t index = 0;
    Vec2 positionM;
  };
  int64_t cellOf(float x, float z) const noexcept;
  void rebuildPolys(const runtime::Snapshot& snapshot, std::span<const DensityAgent> agents);
  void rebuildCells(std::span<const DensityAgent> agents);

  float cellSizeM_;
  std::vector<PolyDensity> polys_;  // sorted by ref
  std::vector<CellAgent> cells_;    // sorted by (cell, index)
  std::vector<runtime::PolyRef> scratch_;
};

}  // namespace nav::crowd
