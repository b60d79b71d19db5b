// The thesis data files, embedded at build time (theory/CMakeLists.txt) so the binary is self-contained.
#pragma once

namespace grainproof::theory {
const char* embedded_thesis_printed_json();  // verify/thesis-printed.json
const char* embedded_thesis_errata_json();   // theory/thesis-errata.json
}  // namespace grainproof::theory
