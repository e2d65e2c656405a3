/// @file optimal_search.cpp
/// The optimal any-angle search (optimal_search.h): node generation, the search loop, and the
/// corridor of the node chain. Every root is a point a path may pass (the start, or an end of a
/// portal piece, which is a polygon vertex or where a cross-tile link or a wall begins), so every
/// node stands for real paths. Turning is allowed at every piece end but a tile's vertices that
/// polygons close round (MeshTile::innerVerts) when the filter passes the start's whole island: a
/// superset of the obstacle corners, which keeps the search optimal whatever the filter cuts away.
/// Equal nodes reached twice (same root, polygon, interval and fan bound, no shorter) are pushed once.

#include "optimal_search.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "islands.h"
#include "mesh_access.h"

namespace nav::runtime {

namespace {

using optimal::P2;

P2 xzOf(const Vec3& v) { return {v.x, v.z}; }

using Piece = OptimalScratch::Piece;

/// Fan nodes in a row round one root are bounded (a vertex has few polygons round it).
constexpr uint8_t kMaxFanDepth = 16;
/// A root reached this much longer than its best is pruned, metres.
constexpr double kPruneSlackM = 1e-9;

/// v x perM rounded to the nearest integer (half away from zero), inline.
int64_t quantized(double v, double perM) {
  const double scaled = v * perM;
  return static_cast<int64_t>(scaled + (scaled >= 0 ? 0.5 : -0.5));
}

/// Squared distance from p to segment [a, b], m^2.
double distSqToSegment(P2 p, P2 a, P2 b) {
  const P2 edge = b - a;
  const double lengthSq = optimal::dot(edge, edge);
  const double t = lengthSq > 0 ? std::clamp(optimal::dot(p - a, edge) / lengthSq, 0.0, 1.0) : 0.0;
  return optimal::distSq(p, a + optimal::scaled(edge, t));
}

/// A root candidate: a point with its height, reached with length gM; a turning point keeps the
/// root it turned from (boundFrom) and the side of that line it turns to (boundSign, 0: none).
struct Root {
  P2 pos;
  float y = 0;
  double gM = 0;
  uint32_t id = 0;
  P2 boundFrom;
  int8_t boundSign = 0;
};

/// One optimal search towards (endRef, endPos). Not thread-safe (it writes the scratch); lives
/// for one call.
class OptimalSearch {
 public:
  OptimalSearch(const Snapshot& snapshot, OptimalScratch& scratch, const QueryFilter& filter, PolyRef endRef,
                const Vec3& endPos, uint32_t maxNodes)
      : snapshot_(snapshot), s_(scratch), filter_(filter), endRef_(endRef), goal_(xzOf(endPos)), maxNodes_(maxNodes) {}

  /// Whether closed-round vertices are known not to be corners: when the filter passes every
  /// polygon of the start's island (else a polygon it rejects may touch any vertex).
  void knowCorners(PolyRef startRef) {
    const detail::IslandTable* islands = detail::dataOf(snapshot_).islands();
    innerExact_ =
        islands != nullptr && islands->acceptsAll(islands->islandOf(snapshot_, startRef), filter_.usableAreaMask(),
                                                  filter_.includeFlags, filter_.excludeFlags);
  }

  OptimalOutcome run(PolyRef startRef, const Vec3& startPos, std::vector<PolyRef>& corridor) {
    s_.nodes.clear();
    s_.open.clear();
    s_.rootBestM.clear();
    beginRoots();
    startRef_ = startRef;
    Root start{xzOf(startPos), startPos.y, 0, 0, {}, 0};
    start.id = rootIdOf(start.pos, start.y, 0);
    piecesOf(startRef, PolyRef{});
    for (const Piece& piece : s_.pieces) offer(piece, piece.a, piece.b, start, startRef, UINT32_MAX, 0, true);
    OptimalOutcome outcome;
    while (!s_.open.empty() && !budgetHit_) {
      const uint32_t index = popOpen();
      const OptimalNode& node = s_.nodes[index];
      if (node.goal) {
        outcome.reached = true;
        outcome.lengthM = node.gM;
        writeCorridor(startRef, index, corridor);
        break;
      }
      if (node.gM > s_.rootBestM[node.rootId] + kPruneSlackM) continue;  // its root was reached shorter since
      expand(index);
    }
    outcome.budgetHit = budgetHit_ && !outcome.reached;
    if (outcome.budgetHit) {
      writeCorridor(startRef, nearestToGoal(), corridor);
    } else if (!outcome.reached) {
      corridor.assign(1, startRef);
    }
    outcome.nodes = static_cast<uint32_t>(s_.nodes.size());
    return outcome;
  }

 private:
  /// The pieces of polygon `ref` onto polygons the filter passes, but those onto `skip`.
  void piecesOf(PolyRef ref, PolyRef skip) {
    s_.pieces.clear();
    piecesRef_ = ref;
    const detail::SlotEntry& entry = detail::dataOf(snapshot_).slots()[slotOf(ref)];
    const std::vector<Vec3>& verts = entry.tile->data.verts;
    const std::vector<uint8_t>& inner = entry.tile->innerVerts;
    // An internal link's ends are the tile's own vertices (a cross-tile link's are interpolated):
    // one closed round by polygons is no corner, when every polygon round it passes the filter.
    auto corner = [&](const Vec3& v) {
      const std::less<const Vec3*> before;
      if (!innerExact_ || before(&v, verts.data()) || !before(&v, verts.data() + verts.size())) return true;
      const auto index = static_cast<size_t>(&v - verts.data());
      return index >= inner.size() || inner[index] == 0;
    };
    forEachNeighbourPoly(snapshot_, entry, ref,
                         [&](PolyRef next, const Poly& poly, uint32_t, int, const Vec3& a, const Vec3& b) {
                           if (next == skip || !filter_.passes(poly) || deadEnd(next)) return;
                           s_.pieces.push_back(Piece{xzOf(a), xzOf(b), a.y, b.y, next, corner(a), corner(b)});
                         });
  }

  /// A polygon other than the end one with a single neighbour: entered, the path cannot go on.
  bool deadEnd(PolyRef ref) const {
    if (ref == endRef_) return false;
    const detail::MeshTile& tile = *detail::dataOf(snapshot_).slots()[slotOf(ref)].tile;
    const detail::PolyLinks links = tile.polyLinks[polyIndexOf(ref)];
    return links.count <= 1 && !links.hasPortal;
  }

  /// The id of the root at (pos, y) reached with length gM, or UINT32_MAX when it was reached
  /// shorter before (pruned).
  uint32_t rootIdOf(P2 pos, float y, double gM) {
    if (2 * (s_.rootBestM.size() + 1) > s_.rootSlots.size()) growRoots();
    const int64_t x = quantized(pos.x, 1e4), h = quantized(y, 10.0), z = quantized(pos.z, 1e4);
    const size_t mask = s_.rootSlots.size() - 1;
    for (size_t i = hashOf(x, h, z) & mask;; i = (i + 1) & mask) {
      OptimalScratch::RootSlot& slot = s_.rootSlots[i];
      if (slot.stamp != s_.stamp) {  // not known: a new root
        slot = OptimalScratch::RootSlot{x, h, z, static_cast<uint32_t>(s_.rootBestM.size()), s_.stamp};
        s_.rootBestM.push_back(gM);
        return slot.id;
      }
      if (slot.x != x || slot.y != h || slot.z != z) continue;
      double& best = s_.rootBestM[slot.id];
      if (gM > best + kPruneSlackM) return UINT32_MAX;
      best = std::min(best, gM);
      return slot.id;
    }
  }

  static size_t hashOf(int64_t x, int64_t y, int64_t z) {
    const uint64_t h = static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull ^
                       static_cast<uint64_t>(y) * 0xC2B2AE3D27D4EB4Full ^
                       static_cast<uint64_t>(z) * 0x165667B19E3779F9ull;
    return static_cast<size_t>(h ^ (h >> 29));
  }

  /// False when an equal node (root, polygon, interval, fan or not) was pushed before; else
  /// remembers this one.
  bool firstTime(const OptimalNode& node) {
    if (2 * (s_.nodeSlotsUsed + 1) > s_.nodeSlots.size()) growNodeSlots();
    OptimalScratch::NodeSlot key;
    key.next = node.next.value;
    key.ax = quantized(node.a.x, 1e4), key.az = quantized(node.a.z, 1e4);
    key.bx = quantized(node.b.x, 1e4), key.bz = quantized(node.b.z, 1e4);
    key.boundX = quantized(node.boundFrom.x, 1e4), key.boundZ = quantized(node.boundFrom.z, 1e4);
    key.gM = node.gM;
    key.rootId = node.rootId;
    key.stamp = s_.stamp;
    key.boundSign = node.boundSign;
    key.fan = node.fan;
    const size_t mask = s_.nodeSlots.size() - 1;
    for (size_t i = nodeHashOf(key) & mask;; i = (i + 1) & mask) {
      OptimalScratch::NodeSlot& slot = s_.nodeSlots[i];
      if (slot.stamp != s_.stamp) {
        slot = key;
        ++s_.nodeSlotsUsed;
        return true;
      }
      if (slot.next == key.next && slot.ax == key.ax && slot.az == key.az && slot.bx == key.bx && slot.bz == key.bz &&
          slot.rootId == key.rootId && slot.fan == key.fan && slot.boundSign == key.boundSign &&
          slot.boundX == key.boundX && slot.boundZ == key.boundZ) {
        if (key.gM >= slot.gM - kPruneSlackM) return false;
        slot.gM = key.gM;
        return true;
      }
    }
  }

  static size_t nodeHashOf(const OptimalScratch::NodeSlot& k) {
    uint64_t h = k.next * 0x9E3779B97F4A7C15ull;
    for (const int64_t v : {k.ax, k.az, k.bx, k.bz, k.boundX, k.boundZ, int64_t{k.rootId}})
      h = (h ^ static_cast<uint64_t>(v)) * 0xC2B2AE3D27D4EB4Full;
    return static_cast<size_t>(h ^ (h >> 31));
  }

  /// Doubles the node table, keeping this search's entries.
  void growNodeSlots() {
    std::vector<OptimalScratch::NodeSlot> old(std::max<size_t>(256, s_.nodeSlots.size() * 2));
    old.swap(s_.nodeSlots);
    const size_t mask = s_.nodeSlots.size() - 1;
    for (const OptimalScratch::NodeSlot& slot : old) {
      if (slot.stamp != s_.stamp) continue;
      size_t i = nodeHashOf(slot) & mask;
      while (s_.nodeSlots[i].stamp == s_.stamp) i = (i + 1) & mask;
      s_.nodeSlots[i] = slot;
    }
  }

  /// Empties the root and node tables (a new stamp; the slots are cleared when the stamp wraps).
  void beginRoots() {
    if (s_.rootSlots.empty()) s_.rootSlots.resize(256);
    if (s_.nodeSlots.empty()) s_.nodeSlots.resize(256);
    s_.nodeSlotsUsed = 0;
    if (++s_.stamp == 0) {
      std::fill(s_.rootSlots.begin(), s_.rootSlots.end(), OptimalScratch::RootSlot{});
      std::fill(s_.nodeSlots.begin(), s_.nodeSlots.end(), OptimalScratch::NodeSlot{});
      s_.stamp = 1;
    }
  }

  /// Doubles the root table, keeping this search's roots.
  void growRoots() {
    std::vector<OptimalScratch::RootSlot> old(s_.rootSlots.size() * 2);
    old.swap(s_.rootSlots);
    const size_t mask = s_.rootSlots.size() - 1;
    for (const OptimalScratch::RootSlot& slot : old) {
      if (slot.stamp != s_.stamp) continue;
      size_t i = hashOf(slot.x, slot.y, slot.z) & mask;
      while (s_.rootSlots[i].stamp == s_.stamp) i = (i + 1) & mask;
      s_.rootSlots[i] = slot;
    }
  }

  /// Offers the part p0-p1 of `piece` as a node rooted at `root`, reached from polygon `from`
  /// (the polygon piecesOf read last). `rootOnBoundary`: the root lies in or on `from`, so it sees
  /// all of its boundary.
  void offer(const Piece& piece, P2 p0, P2 p1, const Root& root, PolyRef from, uint32_t parent, uint8_t fanDepth,
             bool rootOnBoundary) {
    OptimalNode node;
    node.root = root.pos;
    node.gM = root.gM;
    node.rootId = root.id;
    node.next = piece.target;
    node.from = from;
    node.parent = parent;
    if (distSqToSegment(root.pos, p0, p1) <
        optimal::kSameM * optimal::kSameM) {  // the root sees all of the polygon beyond
      if (fanDepth >= kMaxFanDepth || optimal::same(p0, p1)) return;
      node.a = p0;
      node.b = p1;
      node.fan = true;
      node.boundFrom = root.boundFrom;
      node.boundSign = root.boundSign;
      node.fanDepth = static_cast<uint8_t>(fanDepth + 1);
      node.fM = root.gM + optimal::dist(root.pos, goal_);
      push(node);
      return;
    }
    const bool point = optimal::same(p0, p1);
    auto endHeight = [&](P2 p, float& y) {  // a piece end the path may turn round
      if (optimal::same(p, piece.a)) return y = piece.aY, piece.aCorner;
      if (optimal::same(p, piece.b)) return y = piece.bY, piece.bCorner;
      return false;
    };
    float y0 = 0, y1 = 0;
    bool turn0 = endHeight(p0, y0), turn1 = endHeight(p1, y1);
    if (point && !turn0) return;                           // sees nothing beyond
    if (!point && optimal::collinear(p0, p1, root.pos)) {  // along the piece's line: turn at its near end
      if (rootOnBoundary) turnAtNearEnd(piece, root, from, parent);
      return;
    }
    if (optimal::orient(root.pos, p0, p1) < 0) std::swap(p0, p1), std::swap(y0, y1), std::swap(turn0, turn1);
    node.a = p0;
    node.b = p1;
    node.aY = y0;
    node.bY = y1;
    node.aTurn = turn0;
    node.bTurn = turn1;
    node.fM = root.gM + optimal::viaIntervalM(root.pos, p0, p1, goal_);
    push(node);
  }

  /// The root, on `from`'s boundary on the line of `piece` (which it does not touch), sees the
  /// piece's near end along that line: the path may turn there into the piece's polygon, on the
  /// side of the line away from `from` (the polygon piecesOf read last).
  void turnAtNearEnd(const Piece& piece, const Root& root, PolyRef from, uint32_t parent) {
    const bool aNear = optimal::dist(root.pos, piece.a) <= optimal::dist(root.pos, piece.b);
    Root turn{aNear ? piece.a : piece.b, aNear ? piece.aY : piece.bY, 0, 0, root.pos, 0};
    turn.gM = root.gM + optimal::dist(root.pos, turn.pos);
    turn.boundSign = optimal::orient(root.pos, turn.pos, centroidOf(piecesRef_)) > 0 ? -1 : 1;
    turn.id = rootIdOf(turn.pos, turn.y, turn.gM);
    if (turn.id != UINT32_MAX) offer(piece, piece.a, piece.b, turn, from, parent, 0, false);
  }

  /// The mean of polygon `ref`'s corners in XZ (a point inside it).
  P2 centroidOf(PolyRef ref) const {
    const PolyView p = view(snapshot_, ref);
    Vec3 verts[geo::kMaxVerts];
    const int count = geo::polyVerts(*p.tile, *p.poly, verts);
    P2 sum;
    for (int i = 0; i < count; ++i) sum = sum + xzOf(verts[i]);
    return optimal::scaled(sum, 1.0 / count);
  }

  void push(const OptimalNode& node) {
    if (node.fM >= bestGoalM_) return;  // the goal pops first
    if (!node.goal && !firstTime(node)) return;
    if (node.goal) bestGoalM_ = node.fM;
    if (maxNodes_ != 0 && s_.nodes.size() >= maxNodes_) {
      budgetHit_ = true;
      return;
    }
    const auto index = static_cast<uint32_t>(s_.nodes.size());
    s_.nodes.push_back(node);
    s_.open.push_back(OptimalScratch::Open{node.fM, node.gM, index});
    std::push_heap(s_.open.begin(), s_.open.end(), Later{});
  }

  /// Heap order: least f first, then the longer g (nearer the goal).
  struct Later {
    bool operator()(const OptimalScratch::Open& x, const OptimalScratch::Open& y) const {
      return x.fM > y.fM || (x.fM == y.fM && x.gM < y.gM);
    }
  };

  uint32_t popOpen() {
    std::pop_heap(s_.open.begin(), s_.open.end(), Later{});
    const uint32_t index = s_.open.back().node;
    s_.open.pop_back();
    return index;
  }

  void expand(uint32_t index) {
    const OptimalNode node = s_.nodes[index];  // a copy: offering grows the node vector
    if (node.next == endRef_) offerGoal(node, index);
    piecesOf(node.next, node.from);
    if (node.fan) {  // the root lies on the polygon's boundary: all of it (on the bound's side) is in sight
      const Root root{node.root, 0, node.gM, node.rootId, node.boundFrom, node.boundSign};
      for (const Piece& piece : s_.pieces) {
        if (node.next == startRef_ && node.boundSign == 0) break;  // round the start: back where it began
        P2 p0 = piece.a, p1 = piece.b;
        if (node.boundSign != 0 && !optimal::clipToHalfPlane(node.boundFrom, node.root, node.boundSign, p0, p1))
          continue;
        offer(piece, p0, p1, root, node.next, index, node.fanDepth, true);
      }
      return;
    }
    const Root root{node.root, 0, node.gM, node.rootId, {}, 0};
    Root rootA{node.a, node.aY, node.gM + optimal::dist(node.root, node.a), UINT32_MAX, node.root, -1};
    Root rootB{node.b, node.bY, node.gM + optimal::dist(node.root, node.b), UINT32_MAX, node.root, 1};
    if (node.aTurn) rootA.id = rootIdOf(rootA.pos, rootA.y, rootA.gM);
    if (node.bTurn) rootB.id = rootIdOf(rootB.pos, rootB.y, rootB.gM);
    const bool pointInterval = optimal::same(node.a, node.b);
    for (const Piece& piece : s_.pieces) {
      P2 p0 = piece.a, p1 = piece.b;  // inside the cone: the root sees it (a point interval's ray: its turns cover it)
      if (!pointInterval && optimal::clipToHalfPlane(node.root, node.a, 1, p0, p1) &&
          optimal::clipToHalfPlane(node.root, node.b, -1, p0, p1)) {
        offer(piece, p0, p1, root, node.next, index, 0, false);
      }
      p0 = piece.a, p1 = piece.b;  // beyond the ray through a: round a
      if (rootA.id != UINT32_MAX && optimal::clipToHalfPlane(node.root, node.a, -1, p0, p1)) {
        offer(piece, p0, p1, rootA, node.next, index, 0, true);
      }
      p0 = piece.a, p1 = piece.b;  // beyond the ray through b: round b
      if (rootB.id != UINT32_MAX && optimal::clipToHalfPlane(node.root, node.b, 1, p0, p1)) {
        offer(piece, p0, p1, rootB, node.next, index, 0, true);
      }
    }
  }

  /// The end node of the paths through `node` into the end polygon: straight to the goal when
  /// the root sees it through the interval, else round the nearer interval end (the polygon is
  /// convex, so the goal is in sight from any point of its boundary).
  void offerGoal(const OptimalNode& node, uint32_t index) {
    double lengthM = node.gM + optimal::dist(node.root, goal_);
    if (!node.fan) {
      const double sideA = optimal::orient(node.root, node.a, goal_), sideB = optimal::orient(node.root, node.b, goal_);
      if (sideA < 0) {
        lengthM = node.gM + optimal::dist(node.root, node.a) + optimal::dist(node.a, goal_);
      } else if (sideB > 0) {
        lengthM = node.gM + optimal::dist(node.root, node.b) + optimal::dist(node.b, goal_);
      }
    }
    OptimalNode end = node;
    end.goal = true;
    end.gM = end.fM = lengthM;
    end.parent = index;
    push(end);
  }

  /// The created node whose heuristic part (f - g) is least: nearest the goal.
  uint32_t nearestToGoal() const {
    uint32_t best = 0;
    for (uint32_t i = 1; i < s_.nodes.size(); ++i) {
      if (s_.nodes[i].fM - s_.nodes[i].gM < s_.nodes[best].fM - s_.nodes[best].gM) best = i;
    }
    return best;
  }

  /// startRef, then the polygon beyond each node's interval from the first node to `last`.
  void writeCorridor(PolyRef startRef, uint32_t last, std::vector<PolyRef>& corridor) {
    s_.chain.clear();
    for (uint32_t i = last; i != UINT32_MAX; i = s_.nodes[i].parent) {
      if (!s_.nodes[i].goal) s_.chain.push_back(i);
    }
    corridor.clear();
    corridor.push_back(startRef);
    for (size_t k = s_.chain.size(); k-- > 0;) corridor.push_back(s_.nodes[s_.chain[k]].next);
  }

  const Snapshot& snapshot_;
  OptimalScratch& s_;
  const QueryFilter& filter_;
  const PolyRef endRef_;
  const P2 goal_;
  const uint32_t maxNodes_;
  bool budgetHit_ = false;
  PolyRef startRef_;
  PolyRef piecesRef_;
  bool innerExact_ = false;      // see knowCorners
  double bestGoalM_ = INFINITY;  // the shortest goal node pushed  // the polygon piecesOf read last
};

}  // namespace

OptimalOutcome searchOptimal(const Snapshot& snapshot, OptimalScratch& scratch, const QueryFilter& filter,
                             PolyRef startRef, const Vec3& startPos, PolyRef endRef, const Vec3& endPos,
                             uint32_t maxNodes, std::vector<PolyRef>& corridor) {
  OptimalSearch search(snapshot, scratch, filter, endRef, endPos, maxNodes);
  search.knowCorners(startRef);
  return search.run(startRef, startPos, corridor);
}

}  // namespace nav::runtime
