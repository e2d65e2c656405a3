/// @file contours.cpp
/// Pipeline stage "contours", after Recast's rcBuildContours (Mononen): walk the boundary of each
/// region cell edge by cell edge (raw contour), then simplify it the Douglas-Peucker way: keep the
/// vertices where the neighbouring region or area changes, add back the raw vertex farthest from
/// each wall segment until every raw vertex is within maxEdgeErrorCells, and split wall edges
/// longer than maxEdgeLengthCells. Segments are always scanned from their lexicographically lower
/// end so that both sides of a shared edge simplify identically. Hole contours are bridged into
/// their region's outline with the shortest diagonal that crosses no edge.

#include "contours.h"

#include <algorithm>
#include <map>

#include "mesh_geometry.h"

namespace nav::bake {
namespace {

/// A simplified vertex remembers which raw vertex it came from.
struct SimplifiedVertex {
  int32_t x = 0, y = 0, z = 0;
  size_t rawIndex = 0;
};

uint16_t regionOf(const CompactHeightfield& chf, int64_t span) { return span < 0 ? 0 : chf.regions[span]; }

/// Per span: bit `dir` set when the edge towards `dir` borders another region (or nothing).
std::vector<uint8_t> boundaryEdges(const CompactHeightfield& chf) {
  std::vector<uint8_t> edges(chf.spans.size(), 0);
  const CellBox box = chf.cellsToVisit();
  for (int32_t cz = box.minZ; cz <= box.maxZ; ++cz) {
    for (int32_t cx = box.minX; cx <= box.maxX; ++cx) {
      const CompactCell& cell = chf.cells[chf.cellIndex(cx, cz)];
      for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
        const uint16_t region = chf.regions[s];
        if (region == kNoRegion || (region & kBorderRegionBit)) continue;
        uint8_t bits = 0;
        for (int dir = 0; dir < 4; ++dir) {
          if (regionOf(chf, chf.neighbourSpan(cx, cz, s, dir)) != region) bits |= uint8_t(1u << dir);
        }
        edges[s] = bits;
      }
    }
  }
  return edges;
}

/// Height of the corner clockwise-ahead of edge `dir` of span `s` (the highest of the up to four
/// spans around it) and whether it is a tile-border vertex.
int32_t cornerHeight(const CompactHeightfield& chf, int32_t cx, int32_t cz, uint32_t s, int dir,
                     bool& isBorderVertex) {
  const int nextDir = (dir + 1) & 3;
  int32_t height = chf.spans[s].floorY;
  uint32_t codes[4] = {uint32_t(chf.regions[s]) | (uint32_t(chf.areas[s]) << 16), 0, 0, 0};
  auto code = [&](int64_t span) { return uint32_t(chf.regions[span]) | (uint32_t(chf.areas[span]) << 16); };
  if (int64_t a = chf.neighbourSpan(cx, cz, s, dir); a >= 0) {
    height = std::max(height, chf.spans[a].floorY);
    codes[1] = code(a);
    const int32_t ax = cx + kDirOffsetX[dir], az = cz + kDirOffsetZ[dir];
    if (int64_t d = chf.neighbourSpan(ax, az, uint32_t(a), nextDir); d >= 0) {
      height = std::max(height, chf.spans[d].floorY);
      codes[2] = code(d);
    }
  }
  if (int64_t b = chf.neighbourSpan(cx, cz, s, nextDir); b >= 0) {
    height = std::max(height, chf.spans[b].floorY);
    codes[3] = code(b);
    const int32_t bx = cx + kDirOffsetX[nextDir], bz = cz + kDirOffsetZ[nextDir];
    if (int64_t d = chf.neighbourSpan(bx, bz, uint32_t(b), dir); d >= 0) {
      height = std::max(height, chf.spans[d].floorY);
      codes[2] = code(d);
    }
  }
  // A border vertex: two neighbouring corners in the same border region, the other two inside
  // the tile with one area, no empty corner.
  isBorderVertex = false;
  for (int j = 0; j < 4; ++j) {
    const uint32_t a = codes[j], b = codes[(j + 1) & 3], c = codes[(j + 2) & 3], d = codes[(j + 3) & 3];
    const bool twoSameBorder = (a & b & kBorderRegionBit) && a == b;
    const bool twoInterior = ((c | d) & kBorderRegionBit) == 0;
    const bool interiorSameArea = (c >> 16) == (d >> 16);
    const bool noEmpty = a != 0 && b != 0 && c != 0 && d != 0;
    if (twoSameBorder && twoInterior && interiorSameArea && noEmpty) isBorderVertex = true;
  }
  return height;
}

/// Walks one region boundary starting at span `s`, clearing the edge bits it visits.
std::vector<ContourVertex> walkContour(const CompactHeightfield& chf, int32_t cx, int32_t cz, uint32_t s,
                                       std::vector<uint8_t>& edges) {
  int dir = 0;
  while (!(edges[s] & (1u << dir))) ++dir;
  const int startDir = dir;
  const uint32_t startSpan = s;
  std::vector<ContourVertex> raw;
  const size_t iterationLimit = 4 * chf.spans.size() + 16;
  for (size_t iteration = 0; iteration < iterationLimit; ++iteration) {
    if (edges[s] & (1u << dir)) {
      bool isBorderVertex = false;
      ContourVertex v;
      v.y = cornerHeight(chf, cx, cz, s, dir, isBorderVertex);
      v.x = cx + (dir == 1 || dir == 2 ? 1 : 0);
      v.z = cz + (dir == 0 || dir == 1 ? 1 : 0);
      const int64_t n = chf.neighbourSpan(cx, cz, s, dir);
      v.flags = regionOf(chf, n);
      if (n >= 0 && chf.areas[n] != chf.areas[s]) v.flags |= kContourAreaBorder;
      if (isBorderVertex) v.flags |= kContourBorderVertex;
      raw.push_back(v);
      edges[s] &= uint8_t(~(1u << dir));
      dir = (dir + 1) & 3;
    } else {
      const int64_t n = chf.neighbourSpan(cx, cz, s, dir);
      if (n < 0) break;  // cannot happen: a non-boundary edge has a same-region neighbour
      cx += kDirOffsetX[dir];
      cz += kDirOffsetZ[dir];
      s = uint32_t(n);
      dir = (dir + 3) & 3;
    }
    if (s == startSpan && dir == startDir) break;
  }
  return raw;
}

bool lowerXZ(int32_t ax, int32_t az, int32_t bx, int32_t bz) { return ax < bx || (ax == bx && az < bz); }

SimplifiedVertex fromRaw(const std::vector<ContourVertex>& raw, size_t i) { return {raw[i].x, raw[i].y, raw[i].z, i}; }

/// The vertices that must survive simplification: region or area changes, else two extremes.
std::vector<SimplifiedVertex> seedVertices(const std::vector<ContourVertex>& raw) {
  std::vector<SimplifiedVertex> kept;
  const size_t n = raw.size();
  const bool hasConnections =
      std::any_of(raw.begin(), raw.end(), [](const ContourVertex& v) { return (v.flags & kContourRegionMask) != 0; });
  if (hasConnections) {
    for (size_t i = 0; i < n; ++i) {
      const ContourVertex& a = raw[i];
      const ContourVertex& b = raw[(i + 1) % n];
      const bool regionChanges = (a.flags & kContourRegionMask) != (b.flags & kContourRegionMask);
      const bool areaChanges = (a.flags & kContourAreaBorder) != (b.flags & kContourAreaBorder);
      if (regionChanges || areaChanges) kept.push_back(fromRaw(raw, i));
    }
  }
  if (kept.empty()) {
    size_t lowest = 0, highest = 0;
    for (size_t i = 1; i < n; ++i) {
      if (lowerXZ(raw[i].x, raw[i].z, raw[lowest].x, raw[lowest].z)) lowest = i;
      if (lowerXZ(raw[highest].x, raw[highest].z, raw[i].x, raw[i].z)) highest = i;
    }
    kept.push_back(fromRaw(raw, lowest));
    kept.push_back(fromRaw(raw, highest));
  }
  return kept;
}

/// Douglas-Peucker refinement of wall and area-border segments.
void refineByError(const std::vector<ContourVertex>& raw, std::vector<SimplifiedVertex>& kept, double maxErrorSq) {
  const size_t rawCount = raw.size();
  for (size_t i = 0; i < kept.size();) {
    const SimplifiedVertex a = kept[i];
    const SimplifiedVertex b = kept[(i + 1) % kept.size()];
    // Scan from the lexicographically lower end so shared edges simplify the same on both sides.
    const bool forward = lowerXZ(a.x, a.z, b.x, b.z);
    const size_t step = forward ? 1 : rawCount - 1;
    size_t ci = forward ? (a.rawIndex + 1) % rawCount : (b.rawIndex + rawCount - 1) % rawCount;
    const size_t end = forward ? b.rawIndex : a.rawIndex;
    const ContourVertex& first = raw[ci];
    double worst = 0;
    size_t worstIndex = rawCount;
    if ((first.flags & kContourRegionMask) == 0 || (first.flags & kContourAreaBorder)) {
      const SimplifiedVertex& lo = forward ? a : b;
      const SimplifiedVertex& hi = forward ? b : a;
      for (; ci != end; ci = (ci + step) % rawCount) {
        const double d = distanceToSegmentSqXZ(raw[ci], lo, hi);
        if (d > worst) { worst = d; worstIndex = ci; }
      }
    }
    if (worstIndex != rawCount && worst > maxErrorSq) {
      kept.insert(kept.begin() + long(i) + 1, fromRaw(raw, worstIndex));
    } else {
      ++i;
    }
  }
}

/// Splits wall segments longer than maxEdgeLengthCells at their middle raw vertex.
void splitLongWalls(const std::vector<ContourVertex>& raw, std::vector<SimplifiedVertex>& kept, int32_t maxLength) {
  if (maxLength <= 0) return;
  const size_t rawCount = raw.size();
  const int64_t maxLengthSq = int64_t(maxLength) * maxLength;
  for (size_t i = 0; i < kept.size();) {
    const SimplifiedVertex a = kept[i];
    const SimplifiedVertex b = kept[(i + 1) % kept.size()];
    size_t split = rawCount;
    const bool isWall = (raw[(a.rawIndex + 1) % rawCount].flags & kContourRegionMask) == 0;
    const int64_t dx = b.x - a.x, dz = b.z - a.z;
    if (isWall && dx * dx + dz * dz > maxLengthSq) {
      const size_t rawSteps = (b.rawIndex + rawCount - a.rawIndex) % rawCount;
      if (rawSteps > 1) {
        const bool forward = lowerXZ(a.x, a.z, b.x, b.z);
        split = (a.rawIndex + (forward ? rawSteps / 2 : (rawSteps + 1) / 2)) % rawCount;
      }
    }
    if (split != rawCount) {
      kept.insert(kept.begin() + long(i) + 1, fromRaw(raw, split));
    } else {
      ++i;
    }
  }
}

/// A contour that collapsed to a segment gets the raw vertex farthest from it back.
void ensureTriangle(const std::vector<ContourVertex>& raw, std::vector<SimplifiedVertex>& kept) {
  while (kept.size() < 3) {
    double worst = -1;
    size_t worstIndex = 0;
    for (size_t i = 0; i < raw.size(); ++i) {
      double d = 1e30;
      for (size_t k = 0; k < kept.size(); ++k) {
        d = std::min(d, distanceToSegmentSqXZ(raw[i], kept[k], kept[(k + 1) % kept.size()]));
      }
      if (d > worst) { worst = d; worstIndex = i; }
    }
    if (worst <= 0) return;
    // Insert where the raw vertex lies along the contour: after the kept vertex that precedes it.
    const size_t n = raw.size();
    size_t at = kept.size();
    for (size_t k = 0; k < kept.size() && at == kept.size(); ++k) {
      const size_t from = kept[k].rawIndex, to = kept[(k + 1) % kept.size()].rawIndex;
      const size_t span = (to + n - from) % n == 0 ? n : (to + n - from) % n;
      const size_t offset = (worstIndex + n - from) % n;
      if (offset > 0 && offset < span) at = k + 1;
    }
    kept.insert(kept.begin() + long(at), fromRaw(raw, worstIndex));
  }
}

std::vector<ContourVertex> simplify(const std::vector<ContourVertex>& raw, const ContourParams& params) {
  std::vector<SimplifiedVertex> kept = seedVertices(raw);
  refineByError(raw, kept, double(params.maxEdgeErrorCells) * params.maxEdgeErrorCells);
  splitLongWalls(raw, kept, params.maxEdgeLengthCells);
  ensureTriangle(raw, kept);
  std::vector<ContourVertex> out;
  out.reserve(kept.size());
  for (const SimplifiedVertex& k : kept) {
    // The edge leaving this vertex runs along raw edge rawIndex -> rawIndex + 1, whose neighbour
    // region is stored on raw vertex rawIndex + 1.
    const ContourVertex& edgeStart = raw[(k.rawIndex + 1) % raw.size()];
    uint32_t flags = (edgeStart.flags & (kContourRegionMask | kContourAreaBorder)) |
                     (raw[k.rawIndex].flags & kContourBorderVertex);
    out.push_back({k.x, k.y, k.z, flags});
  }
  return out;
}

/// Removes consecutive vertices with equal x and z.
void removeDegenerateSegments(std::vector<ContourVertex>& verts) {
  for (size_t i = 0; i < verts.size() && verts.size() > 1;) {
    const size_t next = (i + 1) % verts.size();
    if (sameXZ(verts[i], verts[next])) {
      verts.erase(verts.begin() + long(next));
      if (next < i) --i;
    } else {
      ++i;
    }
  }
}

// --- holes -------------------------------------------------------------------------------

size_t leftmostVertex(const std::vector<ContourVertex>& v) {
  size_t best = 0;
  for (size_t i = 1; i < v.size(); ++i) {
    if (lowerXZ(v[i].x, v[i].z, v[best].x, v[best].z)) best = i;
  }
  return best;
}

/// True when p lies inside the cone of polygon vertex i (between its two edges, inner side).
bool inCone(const std::vector<ContourVertex>& poly, size_t i, const ContourVertex& p) {
  const size_t n = poly.size();
  const ContourVertex& prev = poly[(i + n - 1) % n];
  const ContourVertex& at = poly[i];
  const ContourVertex& next = poly[(i + 1) % n];
  if (leftOfOrOn(prev, at, next)) return leftOf(at, p, prev) && leftOf(p, at, next);
  return !(leftOfOrOn(at, p, next) && leftOfOrOn(p, at, prev));
}

/// True when segment a-b crosses an edge of `poly` that does not end at a or b.
bool crossesContour(const ContourVertex& a, const ContourVertex& b, const std::vector<ContourVertex>& poly) {
  const size_t n = poly.size();
  for (size_t k = 0; k < n; ++k) {
    const ContourVertex& e0 = poly[k];
    const ContourVertex& e1 = poly[(k + 1) % n];
    if (sameXZ(e0, a) || sameXZ(e1, a) || sameXZ(e0, b) || sameXZ(e1, b)) continue;
    if (segmentsIntersect(a, b, e0, e1)) return true;
  }
  return false;
}

/// outline[ia] .. outline[ia] (closed), hole[ib] .. hole[ib] (closed): one polygon.
std::vector<ContourVertex> bridge(const std::vector<ContourVertex>& outline, size_t ia,
                                  const std::vector<ContourVertex>& hole, size_t ib) {
  std::vector<ContourVertex> merged;
  merged.reserve(outline.size() + hole.size() + 2);
  for (size_t k = 0; k <= outline.size(); ++k) merged.push_back(outline[(ia + k) % outline.size()]);
  for (size_t k = 0; k <= hole.size(); ++k) merged.push_back(hole[(ib + k) % hole.size()]);
  return merged;
}

/// Bridges `hole` into `outline` with the shortest valid diagonal; false when none exists.
bool mergeHole(std::vector<ContourVertex>& outline, const std::vector<ContourVertex>& hole,
               const std::vector<std::vector<ContourVertex>>& otherHoles) {
  const size_t start = leftmostVertex(hole);
  for (size_t k = 0; k < hole.size(); ++k) {
    const size_t ib = (start + k) % hole.size();
    const ContourVertex& hv = hole[ib];
    std::vector<std::pair<int64_t, size_t>> candidates;
    for (size_t ia = 0; ia < outline.size(); ++ia) {
      if (!inCone(outline, ia, hv)) continue;
      const int64_t dx = outline[ia].x - hv.x, dz = outline[ia].z - hv.z;
      candidates.push_back({dx * dx + dz * dz, ia});
    }
    std::sort(candidates.begin(), candidates.end());
    for (const auto& [distSq, ia] : candidates) {
      const ContourVertex& ov = outline[ia];
      bool blocked = crossesContour(ov, hv, outline) || crossesContour(ov, hv, hole);
      for (const auto& other : otherHoles) blocked = blocked || crossesContour(ov, hv, other);
      if (blocked) continue;
      outline = bridge(outline, ia, hole, ib);
      return true;
    }
  }
  return false;
}

bool pointInPolygon(const std::vector<ContourVertex>& poly, const ContourVertex& p) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const ContourVertex& a = poly[i];
    const ContourVertex& b = poly[j];
    if ((a.z > p.z) != (b.z > p.z) &&
        double(p.x) < double(b.x - a.x) * double(p.z - a.z) / double(b.z - a.z) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

/// Merges the holes of one region into the outline that contains them.
void mergeRegionHoles(std::vector<Contour>& regionContours, ContourSet& set, std::vector<std::string>& warnings) {
  std::vector<size_t> outlines;
  std::vector<std::vector<ContourVertex>> holes;
  for (size_t i = 0; i < regionContours.size(); ++i) {
    if (contourSignedArea2(regionContours[i].verts) < 0) outlines.push_back(i);
    else holes.push_back(regionContours[i].verts);
  }
  if (holes.empty()) return;
  const uint16_t region = regionContours.front().region;
  if (outlines.empty()) {
    warnings.push_back("region " + std::to_string(region) + ": hole contour without outline, dropped");
    regionContours.clear();
    return;
  }
  // Left to right, so that a bridge never has to cross a hole merged later.
  std::sort(holes.begin(), holes.end(), [](const auto& a, const auto& b) {
    const ContourVertex& la = a[leftmostVertex(a)];
    const ContourVertex& lb = b[leftmostVertex(b)];
    return lowerXZ(la.x, la.z, lb.x, lb.z);
  });
  for (size_t h = 0; h < holes.size(); ++h) {
    size_t target = outlines.front();
    for (size_t o : outlines) {
      if (pointInPolygon(regionContours[o].verts, holes[h][leftmostVertex(holes[h])])) target = o;
    }
    std::vector<std::vector<ContourVertex>> later(holes.begin() + long(h) + 1, holes.end());
    if (mergeHole(regionContours[target].verts, holes[h], later)) {
      ++set.holesMerged;
    } else {
      warnings.push_back("region " + std::to_string(region) + ": could not bridge a hole into its outline");
    }
  }
  std::vector<Contour> kept;
  for (size_t o : outlines) kept.push_back(std::move(regionContours[o]));
  regionContours = std::move(kept);
}

}  // namespace

int64_t contourSignedArea2(const std::vector<ContourVertex>& verts) {
  int64_t area = 0;
  for (size_t i = 0; i < verts.size(); ++i) {
    const ContourVertex& a = verts[i];
    const ContourVertex& b = verts[(i + 1) % verts.size()];
    area += int64_t(a.x) * b.z - int64_t(b.x) * a.z;
  }
  return area;
}

ContourSet buildContours(const CompactHeightfield& chf, const ContourParams& params,
                         std::vector<std::string>& warnings) {
  std::vector<uint8_t> edges = boundaryEdges(chf);
  std::map<uint16_t, std::vector<Contour>> byRegion;
  const CellBox box = chf.cellsToVisit();
  for (int32_t cz = box.minZ; cz <= box.maxZ; ++cz) {
    for (int32_t cx = box.minX; cx <= box.maxX; ++cx) {
      const CompactCell& cell = chf.cells[chf.cellIndex(cx, cz)];
      for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
        if (edges[s] == 0) continue;
        std::vector<ContourVertex> raw = walkContour(chf, cx, cz, s, edges);
        if (raw.size() < 3) continue;  // cannot happen: a closed cell boundary has >= 4 corners
        Contour contour;
        contour.region = chf.regions[s];
        contour.area = chf.areas[s];
        contour.verts = simplify(raw, params);
        removeDegenerateSegments(contour.verts);
        if (contour.verts.size() < 3) {
          warnings.push_back("region " + std::to_string(contour.region) + ": contour collapsed to " +
                             std::to_string(contour.verts.size()) + " vertices, dropped");
          continue;
        }
        byRegion[contour.region].push_back(std::move(contour));
      }
    }
  }
  ContourSet set;
  for (auto& [region, contours] : byRegion) {
    mergeRegionHoles(contours, set, warnings);
    for (Contour& c : contours) set.contours.push_back(std::move(c));
  }
  return set;
}

}  // namespace nav::bake
