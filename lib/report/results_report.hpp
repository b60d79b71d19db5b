// The validation reports (reports/<page>.md, .tex): the results of `grainproof verify --json` grouped by
// each case's `report` page, every check as one row -- thesis printed value | grainproof (double) |
// grainproof (quad) | exact theory | deviation | status -- with the thesis' errata marked from the
// theory document's thesis_checks. The figures are drawn by reports/plot.py from the data file of each page
// (reports/data/<page>.json); the pages only reference them, or say why one was not drawn.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace grainproof::report {

// The results of `grainproof verify --engine lammps --json` (each entry the other engine's result with grainproof's under
// "grainproof") as grainproof's entries with the other engine's under its name ("lammps"); a plain `verify --json`
// document unchanged. The functions below take either; a caller that reads the entries itself (the index's pass
// counts) should read them through this.
nlohmann::json grainproof_results(const nlohmann::json& results);

// The report pages named by the cases of a results document (an array of case results), sorted.
// Throws std::invalid_argument naming the entry when the document is not such an array.
std::vector<std::string> result_pages(const nlohmann::json& results);

// The data file of a page: {"page", "figures": [{"id", "kind", "title", ...series}]} for reports/plot.py.
nlohmann::json page_data(const nlohmann::json& results, const std::string& page, const nlohmann::json& theory);

// One page rendered in both formats. `figures` maps a figure id to "drawn" or to why it was not drawn.
struct Page {
  std::string title, markdown, latex;
};
Page results_page(const nlohmann::json& results, const std::string& page, const nlohmann::json& theory, const nlohmann::json& figures);

// The index of reports/: one entry per page file (name without .md), its title and, for the pages of
// the results, how many cases passed.
struct IndexEntry {
  std::string name, title;
  int cases = -1, passed = -1;  // -1: a page written by another tool
};
Page index_page(const std::vector<IndexEntry>& entries);

// A decimal string ("43.3514770207341658070583932", "5.08e-67", "-0.5") rounded to `digits` significant
// digits (half up), in %g style ("1e-06", "1.23e+05", "0.00125"); anything else is returned unchanged.
std::string round_significant(const std::string& decimal, std::size_t digits);

// The first "# " line of a Markdown file's text, without the "# " (empty if none).
std::string markdown_title(const std::string& text);

}  // namespace grainproof::report
