// Every value the thesis prints for the theory, checked against the exact theory: "confirmed" or "erratum".
//
// The printed values live in one data file, verify/thesis-printed.json (embedded into the binary at build
// time); the reasons for errata (and the tolerance of values the thesis obtained by fitting rounded data)
// are our analysis and live in theory/thesis-errata.json. The status is always computed, never stored.
#pragma once

#include <gmpxx.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace grainproof::theory {

// The embedded data files.
const nlohmann::json& thesis_printed_values();
const nlohmann::json& thesis_errata_notes();

// Compares every entry of `printed` whose quantity is a theory path (not "sim/...") with `theory` (the
// document of theory_document()). Each result: {"where", "what", "quantity", "printed", "exact", "status",
// "reason", "comparison"}; status is "confirmed", "erratum", or "unresolved" (the quantity path names nothing
// in the document -- a bug in the data file or in the theory, which the tests reject).
nlohmann::json check_thesis_values(const nlohmann::json& theory, const nlohmann::json& printed, const nlohmann::json& errata_notes);

// A parameter the thesis specifies (an entry with "role": "input", e.g. "sim/table15/sphere_radius"),
// exactly. Throws std::out_of_range naming the quantity if the data file has no such input.
mpq_class thesis_input(const std::string& quantity);

// The printed values of every entry with this quantity, in file order (e.g. an exact and a numerical column).
std::vector<nlohmann::json> thesis_printed(const std::string& quantity);

// Resolves a '/'-separated path (object keys and 0-based array indices) in `doc`; nullptr if absent.
const nlohmann::json* resolve_path(const nlohmann::json& doc, const std::string& path);

}  // namespace grainproof::theory
