/// @file diff_svg.cpp
/// SVG rendering of a tile diff; see diff_svg.h. Plain SVG 1.1 text, no dependencies.

#include "diff_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace nav::cli {

namespace {

constexpr double kDrawingPx = 900;  // the larger world extent maps to this many pixels
constexpr double kMarginPx = 20;
constexpr double kTitlePx = 50;
constexpr double kLegendPx = 100;  // three rows of two legend items

struct ChangeStyle {
  const char* fill;
  const char* label;
};

ChangeStyle styleOf(TileChange change) {
  switch (change) {
    case TileChange::Added: return {"#2ca02c", "added tile (only in after)"};
    case TileChange::Removed: return {"#d62728", "removed tile (only in before)"};
    case TileChange::Changed: return {"#ff7f0e", "changed tile (content hash differs)"};
    case TileChange::Unchanged: return {"none", "unchanged tile"};
  }
  return {"none", ""};
}

std::string escapeXml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

// World XZ rectangle, metres.
struct RectXZ {
  double minX = 0, minZ = 0, maxX = 0, maxZ = 0;
};

// Maps world XZ to picture pixels.
class Projection {
 public:
  explicit Projection(const RectXZ& world) : world_(world) {
    double extent = std::max({world.maxX - world.minX, world.maxZ - world.minZ, 1e-3});
    scale_ = kDrawingPx / extent;
  }
  double px(double x) const { return kMarginPx + (x - world_.minX) * scale_; }
  double py(double z) const { return kTitlePx + (z - world_.minZ) * scale_; }
  double widthPx() const { return 2 * kMarginPx + (world_.maxX - world_.minX) * scale_; }
  double drawingBottomPx() const { return py(world_.maxZ); }

 private:
  RectXZ world_;
  double scale_ = 1;
};

// The grid the picture uses: the after file's, else the before file's.
const TileGrid& pictureGrid(const LoadedNav& before, const LoadedNav& after) {
  return after.file.header.grid.tileSizeM > 0 ? after.file.header.grid : before.file.header.grid;
}

RectXZ tileRect(const TileGrid& grid, const TileRecord& record) {
  if (grid.tileSizeM > 0) {
    double x0 = grid.originX + record.x * double{grid.tileSizeM};
    double z0 = grid.originZ + record.z * double{grid.tileSizeM};
    return {x0, z0, x0 + grid.tileSizeM, z0 + grid.tileSizeM};
  }
  return {record.bounds.min.x, record.bounds.min.z, record.bounds.max.x, record.bounds.max.z};
}

const TileRecord& recordOf(const LoadedNav& before, const LoadedNav& after, const TileDiffEntry& e) {
  return e.after ? after.file.tiles[*e.after] : before.file.tiles[*e.before];
}

RectXZ worldRect(const LoadedNav& before, const LoadedNav& after, const std::vector<TileDiffEntry>& diff) {
  Aabb box;
  box.expand(navmeshBounds(before));
  box.expand(navmeshBounds(after));
  RectXZ r{box.min.x, box.min.z, box.max.x, box.max.z};
  if (box.empty()) r = {0, 0, 1, 1};
  const TileGrid& grid = pictureGrid(before, after);
  for (const TileDiffEntry& e : diff) {
    RectXZ t = tileRect(grid, recordOf(before, after, e));
    r = {std::min(r.minX, t.minX), std::min(r.minZ, t.minZ), std::max(r.maxX, t.maxX), std::max(r.maxZ, t.maxZ)};
  }
  return r;
}

void drawRect(std::ostringstream& svg, const Projection& p, const RectXZ& r, const std::string& attributes) {
  svg << "<rect x=\"" << num(p.px(r.minX)) << "\" y=\"" << num(p.py(r.minZ)) << "\" width=\""
      << num(p.px(r.maxX) - p.px(r.minX)) << "\" height=\"" << num(p.py(r.maxZ) - p.py(r.minZ)) << "\" "
      << attributes << "/>\n";
}

void drawGrid(std::ostringstream& svg, const Projection& p, const RectXZ& world, const TileGrid& grid) {
  if (!(grid.tileSizeM > 0)) return;
  svg << "<g stroke=\"#bbbbbb\" stroke-width=\"0.7\">\n";
  const double size = grid.tileSizeM;
  for (double k = std::floor((world.minX - grid.originX) / size); grid.originX + k * size <= world.maxX + 1e-6; ++k) {
    double x = grid.originX + k * size;
    svg << "<line x1=\"" << num(p.px(x)) << "\" y1=\"" << num(p.py(world.minZ)) << "\" x2=\"" << num(p.px(x))
        << "\" y2=\"" << num(p.py(world.maxZ)) << "\"/>\n";
  }
  for (double k = std::floor((world.minZ - grid.originZ) / size); grid.originZ + k * size <= world.maxZ + 1e-6; ++k) {
    double z = grid.originZ + k * size;
    svg << "<line x1=\"" << num(p.px(world.minX)) << "\" y1=\"" << num(p.py(z)) << "\" x2=\"" << num(p.px(world.maxX))
        << "\" y2=\"" << num(p.py(z)) << "\"/>\n";
  }
  svg << "</g>\n";
}

void drawPolygons(std::ostringstream& svg, const Projection& p, const TileData& tile, const std::string& attributes) {
  svg << "<g " << attributes << ">\n";
  for (const Poly& poly : tile.polys) {
    svg << "<polygon points=\"";
    for (int i = 0; i < poly.vertCount; ++i) {
      const Vec3& v = tile.verts[poly.verts[i]];
      svg << (i ? " " : "") << num(p.px(v.x)) << "," << num(p.py(v.z));
    }
    svg << "\"/>\n";
  }
  svg << "</g>\n";
}

void drawLegend(std::ostringstream& svg, double top) {
  struct Item {
    std::string swatch;
    std::string label;
  };
  const std::vector<Item> items = {
      {"fill=\"#2ca02c\" fill-opacity=\"0.35\" stroke=\"#2ca02c\" stroke-width=\"2\"", styleOf(TileChange::Added).label},
      {"fill=\"#d62728\" fill-opacity=\"0.35\" stroke=\"#d62728\" stroke-width=\"2\"", styleOf(TileChange::Removed).label},
      {"fill=\"#ff7f0e\" fill-opacity=\"0.35\" stroke=\"#ff7f0e\" stroke-width=\"2\"", styleOf(TileChange::Changed).label},
      {"fill=\"white\" stroke=\"#bbbbbb\"", "unchanged tile (grid)"},
      {"fill=\"#9ecae1\" fill-opacity=\"0.7\" stroke=\"#3182bd\"", "polygon in the after file"},
      {"fill=\"none\" stroke=\"#7b1fa2\" stroke-dasharray=\"4 2\" stroke-width=\"1.2\"", "polygon in the before file (changed/removed tiles)"},
  };
  svg << "<g font-family=\"sans-serif\" font-size=\"13\">\n";
  for (size_t i = 0; i < items.size(); ++i) {
    double x = kMarginPx + static_cast<double>(i % 2) * 420;
    double y = top + 10 + static_cast<double>(i / 2) * 26;
    svg << "<rect x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\"28\" height=\"16\" " << items[i].swatch << "/>\n";
    svg << "<text x=\"" << num(x + 36) << "\" y=\"" << num(y + 13) << "\">" << escapeXml(items[i].label) << "</text>\n";
  }
  svg << "</g>\n";
}

}  // namespace

std::string renderDiffSvg(const LoadedNav& before, const LoadedNav& after, const std::vector<TileDiffEntry>& diff,
                          const std::string& beforeName, const std::string& afterName) {
  const RectXZ world = worldRect(before, after, diff);
  const Projection p(world);
  const TileGrid& grid = pictureGrid(before, after);
  const double width = std::max(p.widthPx(), 860.0);
  const double legendTop = p.drawingBottomPx() + 20;
  const double height = legendTop + kLegendPx;
  size_t counts[4] = {};
  for (const TileDiffEntry& e : diff) ++counts[static_cast<int>(e.change)];

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height) << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << num(kMarginPx) << "\" y=\"22\" font-family=\"sans-serif\" font-size=\"16\" font-weight=\"bold\">"
      << "navinspect diff: " << escapeXml(beforeName) << " -&gt; " << escapeXml(afterName) << "</text>\n"
      << "<text x=\"" << num(kMarginPx) << "\" y=\"40\" font-family=\"sans-serif\" font-size=\"12\">" << counts[0]
      << " added, " << counts[1] << " removed, " << counts[2] << " changed, " << counts[3]
      << " unchanged tiles; top view, +x right, +z down</text>\n";
  for (const TileDiffEntry& e : diff) {
    if (e.change == TileChange::Unchanged) continue;
    drawRect(svg, p, tileRect(grid, recordOf(before, after, e)),
             std::string("fill=\"") + styleOf(e.change).fill + "\" fill-opacity=\"0.35\"");
  }
  for (const TileData& tile : after.tiles) drawPolygons(svg, p, tile, "fill=\"#9ecae1\" fill-opacity=\"0.7\" stroke=\"#3182bd\" stroke-width=\"0.8\"");
  drawGrid(svg, p, world, grid);
  for (const TileDiffEntry& e : diff) {
    if (e.before && (e.change == TileChange::Changed || e.change == TileChange::Removed)) {
      drawPolygons(svg, p, before.tiles[*e.before], "fill=\"none\" stroke=\"#7b1fa2\" stroke-dasharray=\"4 2\" stroke-width=\"1.2\"");
    }
  }
  for (const TileDiffEntry& e : diff) {
    if (e.change == TileChange::Unchanged) continue;
    drawRect(svg, p, tileRect(grid, recordOf(before, after, e)),
             std::string("fill=\"none\" stroke=\"") + styleOf(e.change).fill + "\" stroke-width=\"2.5\"");
  }
  drawLegend(svg, legendTop);
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace nav::cli
