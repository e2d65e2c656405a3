#pragma once
/// @file progress.h
/// A one-line progress bar on stderr ("tiles 12/40 [=====     ] 30%  elapsed 1.2 s  ETA 2.8 s"),
/// redrawn in place with '\r'. Drawn only when enabled (navbake enables it when stderr is a
/// terminal and --quiet is not given), so logs and pipes never see it.
///
/// Threading: update() may be called from any thread but not concurrently (bakeLevel serializes
/// its progress calls); finish() on the thread that owns the bar after the bake returned.

#include <chrono>
#include <cstdint>

namespace nav::cli {

/// Progress of the tiles of one bake.
class ProgressBar {
 public:
  /// A bar that draws only when `enabled`.
  explicit ProgressBar(bool enabled);
  /// Records that `done` of `total` tiles are finished; redraws at most every 100 ms and on the last tile.
  void update(int32_t done, int32_t total);
  /// Ends the line if anything was drawn.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool drawn_ = false;
  Clock::time_point start_;
  Clock::time_point lastDraw_;
};

/// True when stderr is a terminal.
bool stderrIsTerminal();

}  // namespace nav::cli
