// Transitional: run_scene moved to lib/sim/run_scene.hpp (the protocol layer, above io). Kept for the files that
// still include it here (tests/io/vtk_test.cpp, snapshot_reader_test.cpp, vtk_strain_test.cpp); remove it when
// they include lib/sim/run_scene.hpp (lib/io must not include lib/sim).
#pragma once

#include "lib/sim/run_scene.hpp"

namespace grainproof::io {
using sim::run_scene;
using sim::RunOptions;
using sim::RunResult;
}  // namespace grainproof::io
