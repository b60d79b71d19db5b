// The progress bar (lib/cli/progress.hpp): the line it draws, the ETA it extrapolates, and that it draws
// nothing when disabled (the non-terminal / --quiet case; tests/cli/check_progress.py checks the executable).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "lib/cli/progress.hpp"

namespace {

using grainproof::cli::ProgressBar;

TEST(Progress, RenderShowsFractionCountsAndLinearEta) {
  // 250 of 1000 steps in 10 s: 750 more at the same rate take 30 s.
  EXPECT_EQ(ProgressBar::render("run", "steps", 250, 1000, 10.0, 8), "run [==>     ]  25%  250/1000 steps  ETA 0:30");
  EXPECT_EQ(ProgressBar::render("run", "steps", 0, 1000, 3.0, 4), "run [>   ]   0%  0/1000 steps  ETA --");
  EXPECT_EQ(ProgressBar::render("run", "cases", 3, 3, 61.0, 4), "run [====] 100%  3/3 cases  ETA 0:00");
}

TEST(Progress, ClockFormats) {
  EXPECT_EQ(ProgressBar::clock(7.4), "0:07");
  EXPECT_EQ(ProgressBar::clock(754), "12:34");
  EXPECT_EQ(ProgressBar::clock(3723), "1:02:03");
  EXPECT_EQ(ProgressBar::clock(-5), "0:00");
}

std::string drawn(bool enabled) {
  std::FILE* f = std::tmpfile();
  {
    ProgressBar bar("run", "steps", enabled, f);
    bar.update(1, 10);
    bar.update(10, 10);
  }  // the destructor erases the bar
  std::string out;
  std::rewind(f);
  for (int c; (c = std::fgetc(f)) != EOF;) out += static_cast<char>(c);
  std::fclose(f);
  return out;
}

TEST(Progress, DisabledDrawsNothingEnabledDrawsAndErases) {
  EXPECT_EQ(drawn(false), "");
  const std::string on = drawn(true);
  EXPECT_NE(on.find("\rrun ["), std::string::npos) << on;
  EXPECT_NE(on.find("10/10 steps"), std::string::npos) << on;  // the last update is drawn although < 0.2 s later
  EXPECT_EQ(on.back(), '\r');                                  // erased: what follows starts at column 0
}

}  // namespace
