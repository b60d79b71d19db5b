// The thesis' tables in the thesis' own layout, at the head of each validation page: the rows and columns as the
// thesis prints them, each cell a block of four values -- the thesis' printed value, grainproof's, the exact or
// predicted value the case checks grainproof against, and grainproof's deviation from it -- in the thesis' units and
// sign convention. The values come from the results (`grainproof verify --json`), the theory document and
// verify/thesis-printed.json, never typed in: a cell names the printed quantity it shows and finds the check whose
// `thesis` formula reads it (or an observable of a named case). A value of ours that the results do not hold is a
// footnote saying why, never an empty cell. Internal to lib/report (results_report.cpp renders the tables).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/report/builder.hpp"

namespace grainproof::report {

// One cell: the four values as printed on the page (5 significant digits for ours), or a footnote where one is
// missing (`ours` empty: `note` says why; `exact` empty: `exact_note` says why).
struct ThesisCell {
  std::string thesis;  // the printed value as the thesis prints it ("1.04", "5.9355783e-07")
  std::string ours, exact, deviation;
  std::string note, exact_note;  // why ours / the exact value is missing
  std::string thesis_note;       // why the thesis prints nothing here (a blank lower triangle)
  bool failed = false;           // the check behind the cell fails its tolerance
  // the record the values came from (tests compare them with it): case name and observable, or empty
  std::string case_name, observable;
  double ours_value = 0, exact_value = 0;
};

struct ThesisTable {
  std::string caption;               // "Table 23: ..." as the thesis titles it
  std::string units;                 // units and the sign convention where ours differs from the thesis'
  std::string corner;                // the header of the row-label column, as printed
  std::string exact_name = "exact";  // what the third row of a cell is: "exact", "predicted", ...
  std::vector<std::string> columns, rows;
  std::vector<std::vector<ThesisCell>> cells;  // rows x columns
};

// The thesis' tables of a validation page (table7, table14, table23, contact-networks, relaxation, emt-static,
// emt-slopes); none for another page. `printed` is the document of verify/thesis-printed.json.
std::vector<ThesisTable> thesis_tables(const nlohmann::json& results, const std::string& page, const nlohmann::json& theory,
                                       const nlohmann::json& printed);

// The table as blocks of four rows per thesis row (thesis, grainproof, exact, deviation), its units line above and
// its footnotes below; in LaTeX a rule between the blocks.
void render_thesis_table(ReportBuilder& r, const ThesisTable& t);

}  // namespace grainproof::report
