// Which figures belong to which validation page (results_figures.cpp writes their data, reports/plot.py draws
// them; results_report.hpp's page_data is the data file). Internal to lib/report and its tests.
#pragma once

#include <string>
#include <vector>

namespace grainproof::report {

// The kinds of figure a page gets, in page order ("energy-decay", "energies", "volume-fraction",
// "wall-volume-fraction" (Figs. 26, 27 and the wall deficit against 1/n), "stress-strain", "table14-moduli",
// "table23-bars"); empty for a page that has none (contact-networks, emt-static, table7, ...).
std::vector<std::string> figure_kinds_of_page(const std::string& page);

}  // namespace grainproof::report
