/// @file fuzz_point_graph.cpp
/// libFuzzer target for the point-graph reader (PointGraph::fromJson, with the runtime's JSON
/// reader under it). A crash, a sanitizer report, an error without a message, or an accepted
/// graph whose arcs name nodes it does not have aborts the run.
///
/// Run: build-fuzz/tests/fuzz/fuzz_point_graph CORPUS_DIR tests/fuzz/graph_seeds

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "nav/runtime/point_graph.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nav::Result<nav::runtime::PointGraph> graph = nav::runtime::PointGraph::fromJson(text, "fuzz.json");
  if (!graph.ok()) {
    if (graph.error().message.empty()) std::abort();
    return 0;
  }
  const nav::runtime::PointGraph& g = graph.value();
  for (uint32_t node = 0; node < g.nodeCount(); ++node) {
    for (const nav::runtime::GraphArc& arc : g.arcsOf(node)) {
      if (arc.to >= g.nodeCount() || !(arc.costM >= 0)) std::abort();
    }
  }
  return 0;
}
