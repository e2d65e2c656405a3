/// @file progress.cpp
/// The stderr progress bar: tiles done of total, elapsed time and a linear ETA.

#include "progress.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace nav::cli {

namespace {

constexpr int kBarWidthChars = 24;
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

std::string barText(int32_t done, int32_t total) {
  const int filled = total > 0 ? static_cast<int>(int64_t(done) * kBarWidthChars / total) : kBarWidthChars;
  return std::string(filled, '=') + std::string(kBarWidthChars - filled, ' ');
}

}  // namespace

ProgressBar::ProgressBar(bool enabled) : enabled_(enabled), start_(Clock::now()), lastDraw_(start_) {}

void ProgressBar::update(int32_t done, int32_t total) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (done < total && drawn_ && now - lastDraw_ < kRedrawInterval) return;
  lastDraw_ = now;
  const double elapsedS = std::chrono::duration<double>(now - start_).count();
  const double etaS = done > 0 ? elapsedS * (total - done) / done : 0.0;
  const int percent = total > 0 ? static_cast<int>(int64_t(done) * 100 / total) : 100;
  std::fprintf(stderr, "\rtiles %d/%d [%s] %3d%%  elapsed %.1f s  ETA %.1f s ", done, total,
               barText(done, total).c_str(), percent, elapsedS, etaS);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!drawn_) return;
  std::fputc('\n', stderr);
  drawn_ = false;
}

bool stderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

}  // namespace nav::cli
