// A progress bar with ETA on stderr for long runs: "label [=======>      ]  47%  1234/2600 steps  ETA 0:12".
// Drawn with '\r' only when enabled (stderr is a terminal and --quiet was not given); redrawn at most
// every 0.2 s; finish() erases it so that what follows starts on a clean line.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace grainproof::cli {

// True when stderr is a terminal (isatty(2)): a pipe, a file or ctest get no bar.
bool stderr_is_terminal();

class ProgressBar {
 public:
  ProgressBar(std::string label, std::string unit, bool enabled, std::FILE* out = stderr);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::int64_t done, std::int64_t total);  // cheap when nothing is to be drawn
  void finish();                                       // erases the bar (once)
  bool enabled() const { return enabled_; }

  // One bar line (no '\r'), for `elapsed` seconds spent on `done` of `total`: the ETA extrapolates the
  // rate so far linearly, "ETA --" before anything is done.
  static std::string render(const std::string& label, const std::string& unit, std::int64_t done, std::int64_t total, double elapsed,
                            int width = 30);
  static std::string clock(double seconds);  // 0:07, 12:34, 1:02:03

 private:
  std::string label_, unit_;
  bool enabled_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
  std::size_t last_len_ = 0;
};

}  // namespace grainproof::cli
