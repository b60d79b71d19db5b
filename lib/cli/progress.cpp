#include "lib/cli/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace grainproof::cli {

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(std::string label, std::string unit, bool enabled, std::FILE* out)
    : label_(std::move(label)), unit_(std::move(unit)), enabled_(enabled), out_(out), start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

std::string ProgressBar::clock(double s) {
  const auto t = static_cast<long long>(std::llround(std::max(0.0, s)));
  if (t >= 3600) return fmt::format("{}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60);
  return fmt::format("{}:{:02d}", t / 60, t % 60);
}

std::string ProgressBar::render(const std::string& label, const std::string& unit, std::int64_t done, std::int64_t total, double elapsed,
                                int width) {
  const double f = total > 0 ? std::clamp(static_cast<double>(done) / static_cast<double>(total), 0.0, 1.0) : 0.0;
  const int fill = static_cast<int>(f * width);
  std::string bar(static_cast<std::size_t>(fill), '=');
  if (fill < width) bar += '>', bar += std::string(static_cast<std::size_t>(width - fill - 1), ' ');
  const std::string eta = done > 0 && total >= done ? clock(elapsed * static_cast<double>(total - done) / static_cast<double>(done)) : "--";
  return fmt::format("{} [{}] {:3d}%  {}/{} {}  ETA {}", label, bar, static_cast<int>(f * 100), done, total, unit, eta);
}

void ProgressBar::update(std::int64_t done, std::int64_t total) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(200) && done < total) return;
  last_draw_ = now;
  const std::string line = render(label_, unit_, done, total, std::chrono::duration<double>(now - start_).count());
  const std::size_t pad = last_len_ > line.size() ? last_len_ - line.size() : 0;
  std::fprintf(out_, "\r%s%s", line.c_str(), std::string(pad, ' ').c_str());
  std::fflush(out_);
  last_len_ = line.size();
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!enabled_ || !drawn_) return;
  std::fprintf(out_, "\r%s\r", std::string(last_len_, ' ').c_str());
  std::fflush(out_);
  drawn_ = false;
}

}  // namespace grainproof::cli
