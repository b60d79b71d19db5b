// The rendering of an analysis result (lib/analysis/pipeline.hpp) for `grainproof analyze`: the JSON object
// (strain.<name>, rotations, vtk, stress, emt, contacts, volume_fraction, moving_average; analysis_json.hpp
// for each block) and the text report, in the order the pipeline computes. Rendering only: every number
// comes from the result.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "lib/analysis/pipeline.hpp"

namespace grainproof::explain {

// What the report names but the computation does not know: the file the per-particle strains went to and
// the volume-fraction box as the user wrote it.
struct ReportLabels {
  std::string vtk_file;
  std::string volume_fraction_box;
};

// The JSON blocks of the result, plus "selection".
nlohmann::json analysis_json(const analysis::AnalysisRequest& request, const analysis::AnalysisResult& result, const ReportLabels& labels);

// The text report of the result (each block starts with a blank line).
std::string analysis_text(const analysis::AnalysisRequest& request, const analysis::AnalysisResult& result, const ReportLabels& labels);

// "    [  m00  m01  m02]" rows of a 3x3 matrix, as the text report prints them.
std::string matrix_text(const math::Mat3<double>& m);

}  // namespace grainproof::explain
