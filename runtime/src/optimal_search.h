#pragma once
/// @file optimal_search.h
/// Internal: the optimal any-angle search of PathOptions::optimal, in the class of Polyanya
/// (Cui, Harabor, Grastien, IJCAI 2017). A search node is an interval of a polygon's portal
/// piece (an internal edge, or the part of a tile-border edge one cross-tile link covers) with a
/// root: the last turning point of the paths it stands for, which see the whole interval; the
/// node's polygon is the one beyond the interval. Expanding a node projects the root through
/// the interval across that polygon: the pieces inside the cone keep the root (observable
/// successors), those beside it turn at an interval end that is a piece end (non-observable
/// successors, rooted there). A root on the line of a piece it touches (a vertex, or a start on
/// a polygon's edge) sees the whole polygon beyond: a "fan" node, which walks on round the
/// vertex. f = g(root) + the shortest root -> interval -> goal distance (the goal mirrored
/// across the interval's line when it lies on the root's side); roots reached at a higher g
/// than known are pruned. Lengths are XZ lengths, in doubles.
///
/// Threading: an OptimalScratch belongs to one NavQuery (one thread), like its other scratch.

#include <cstdint>
#include <vector>

#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/query_filter.h"
#include "optimal_interval.h"

namespace nav::runtime {

/// One node of the optimal search (see the file comment).
struct OptimalNode {
  optimal::P2 a, b;              ///< the interval; orient(root, a, b) >= 0 (b counter-clockwise of a)
  optimal::P2 root;              ///< the last turning point (or the start)
  double gM = 0;                 ///< XZ length start -> root
  double fM = 0;                 ///< gM + the heuristic
  PolyRef next;                  ///< the polygon beyond the interval (expanded into)
  PolyRef from;                  ///< the polygon on the root's side of the interval
  uint32_t parent = UINT32_MAX;  ///< parent node, UINT32_MAX for the start's successors
  uint32_t rootId = 0;           ///< index of the root in OptimalScratch::rootBestM
  float aY = 0, bY = 0;          ///< heights of a and b (used when one becomes a root)
  bool aTurn = false;            ///< a is an end of its portal piece: the path may turn round it
  bool bTurn = false;            ///< see aTurn
  bool fan = false;              ///< the root lies on the interval's line: it sees all of `next`
  bool goal = false;             ///< the end of a path: gM is its length (the end polygon is `next`)
  uint8_t fanDepth = 0;          ///< fan nodes in a row round one root (bounded)
  /// A fan node round a turning point sees only the side of the line boundFrom -> root where
  /// orient(boundFrom, root, p) * boundSign >= 0: past that line the parent's root sees the
  /// polygons itself. boundSign 0: no bound (a start on an edge).
  optimal::P2 boundFrom;
  int8_t boundSign = 0;
};

/// The optimal search's memory, kept between queries.
struct OptimalScratch {
  std::vector<OptimalNode> nodes;
  /// Open list entries (least f first, then the larger g).
  struct Open {
    double fM, gM;
    uint32_t node;
  };
  std::vector<Open> open;
  std::vector<double> rootBestM;  ///< per root id: the least g it was reached with
  /// Root id by the root's position rounded to 0.1 mm in XZ and 0.1 m in height (one corner
  /// seen from two tiles is one root; roots on different floors stay apart): an open-addressing
  /// table (linear probing), emptied in O(1) by a search stamp.
  struct RootSlot {
    int64_t x = 0, y = 0, z = 0;
    uint32_t id = 0;
    uint32_t stamp = 0;  // the slot is used when it equals `stamp`
  };
  std::vector<RootSlot> rootSlots;
  /// The nodes pushed, by root, polygon, interval (ends rounded to 0.1 mm) and a fan's bound: an
  /// equal node reached another way is pushed again only when its root's length is shorter
  /// (gM). Same table scheme.
  struct NodeSlot {
    uint64_t next = 0;
    int64_t ax = 0, az = 0, bx = 0, bz = 0, boundX = 0, boundZ = 0;
    double gM = 0;
    uint32_t rootId = 0;
    uint32_t stamp = 0;
    int8_t boundSign = 0;
    bool fan = false;
  };
  std::vector<NodeSlot> nodeSlots;
  size_t nodeSlotsUsed = 0;
  uint32_t stamp = 0;
  /// One portal piece of a polygon: a-b (an edge, or the part of it one cross-tile link covers)
  /// opening onto `target`, which the filter passes.
  struct Piece {
    optimal::P2 a, b;
    float aY = 0, bY = 0;
    PolyRef target;
    bool aCorner = true, bCorner = true;  ///< the end may be a turning point (not a closed-round vertex)
  };
  std::vector<Piece> pieces;    ///< the pieces of the polygon being expanded
  std::vector<uint32_t> chain;  ///< path reconstruction
};

/// What an optimal search found.
struct OptimalOutcome {
  bool reached = false;    ///< the end polygon was reached: `corridor` holds the optimal corridor
  bool budgetHit = false;  ///< maxNodes stopped the search (corridor: towards the node nearest the goal)
  double lengthM = 0;      ///< the optimal XZ length when reached
  uint32_t nodes = 0;      ///< search nodes created
};

/// The shortest XZ path from startPos (on startRef) to endPos (on endRef) over the polygons
/// `filter` passes, as a corridor (startRef first, adjacent polygons, endRef last when reached).
/// startRef != endRef, both valid and passing the filter. Exhausted without reaching the end:
/// reached = false and `corridor` = {startRef}. Throws std::bad_alloc.
OptimalOutcome searchOptimal(const Snapshot& snapshot, OptimalScratch& scratch, const QueryFilter& filter,
                             PolyRef startRef, const Vec3& startPos, PolyRef endRef, const Vec3& endPos,
                             uint32_t maxNodes, std::vector<PolyRef>& corridor);

}  // namespace nav::runtime
