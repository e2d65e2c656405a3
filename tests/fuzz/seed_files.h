#pragma once
/// @file seed_files.h
/// Small, valid .nav files and tile blobs built from hand-made tiles through the format API.
/// They seed the fuzzers' corpus (make_corpus.cpp) and are the "real files" the corruption
/// tests truncate and flip (tests/format/corruption_*.cpp), so neither needs the baker.
///
/// Threading: pure functions, safe from any thread.

#include <cstdint>
#include <string>
#include <vector>

#include "nav/format/container.h"
#include "nav/format/result.h"
#include "nav/format/tile.h"

namespace nav::seed {

/// Shape of a hand-made navmesh: a tilesX x tilesZ grid of tiles, each a square grid of quads.
struct SeedShape {
  int32_t tilesX = 2;          ///< tile columns (>= 1)
  int32_t tilesZ = 2;          ///< tile rows (>= 1)
  int32_t quadsPerSide = 4;    ///< quads along each side of a tile (1 .. 64)
  float cellSizeM = 0.25f;     ///< config cell size; a tile is 32 cells wide
  bool withDetail = true;      ///< add a raised centre detail vertex and 4 detail triangles per quad
  bool withBvTree = true;      ///< add a median-split BV tree over the polygons
};

/// The header a SeedShape's file carries: the paper preset (cell size from the shape), grid at
/// the origin, one named area ("water", id 2).
NavHeader makeSeedHeader(const SeedShape& shape);
/// Tile (tileX, tileZ) of the shape: quads CCW seen from above, internal edges linked, edges on
/// an inner tile boundary marked as portals, outer edges walls; every 5th quad is area 2.
TileData makeSeedTile(const SeedShape& shape, int32_t tileX, int32_t tileZ);
/// The bytes of a complete .nav holding every tile of the shape, in (z, x) order.
Result<std::vector<uint8_t>> makeSeedNavFile(const SeedShape& shape);

/// Which decoder a seed file is for.
enum class SeedKind {
  NavFile,   ///< a whole .nav container (fuzz_nav_file)
  TileBlob,  ///< a raw, uncompressed tile blob (fuzz_tile)
};

/// One file of the fuzzers' seed corpus.
struct SeedFile {
  SeedKind kind = SeedKind::NavFile;  ///< the decoder it feeds
  std::string name;                   ///< file name, e.g. "nav-2x2-quads4-detail-bv.nav"
  std::vector<uint8_t> bytes;         ///< contents (empty if the encoder refused the shape)
};

/// The seed corpus: a few .nav files and tile blobs of different shapes (with and without
/// detail meshes and BV trees). Every one must decode; the corruption tests check that.
std::vector<SeedFile> seedCorpus();

}  // namespace nav::seed
