// The thesis' tables at the head of the validation pages (lib/report/thesis_tables.hpp), built from the committed
// results (reports/data/verify.json) and theory (reports/theory.json): the layout is the thesis' (row and column
// labels and counts as printed, read back from verify/thesis-printed.json), a cell's values are those of the result
// record it names, a missing result is a footnote, and the LaTeX of the tables has one rule between cell blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>
#include <string>

#include "lib/report/results_report.hpp"
#include "lib/report/thesis_tables.hpp"
#include "theory/output/thesis_checks.hpp"

namespace {

using nlohmann::json;
using namespace grainproof::report;

json read(const std::string& rel) {
  std::ifstream in(std::string(GRAINPROOF_SOURCE_DIR) + "/" + rel);
  if (!in) throw std::runtime_error(rel + " missing");
  return json::parse(in);
}
const json& results() {
  static const json r = grainproof_results(read("reports/data/verify.json"));
  return r;
}
const json& theory() {
  static const json t = read("reports/theory.json");
  return t;
}
const json& printed() { return grainproof::theory::thesis_printed_values(); }

const ThesisTable& table(const std::vector<ThesisTable>& ts, const std::string& caption_start) {
  for (const auto& t : ts)
    if (t.caption.rfind(caption_start, 0) == 0) return t;
  throw std::runtime_error("no table " + caption_start);
}
const json& check(const json& rs, const std::string& name, const std::string& observable) {
  for (const auto& c : rs)
    if (c["name"] == name)
      for (const auto& ck : c["checks"])
        if (ck["observable"] == observable) return ck;
  throw std::runtime_error("no check " + name + " / " + observable);
}
double simulated(const json& ck) { return std::stod(ck["simulated"].get<std::string>()); }
double exact(const json& ck) { return std::stod(ck["exact_theory"].get<std::string>()); }

TEST(ThesisTables, Table23IsTwelveRowsByThreeDefinitions) {
  const auto ts = thesis_tables(results(), "table23", theory(), printed());
  const auto& t = table(ts, "Table 23");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"Bagi", "Best-fit", "Satake"}));
  EXPECT_EQ(t.rows, (std::vector<std::string>{"P_1000_x", "P_1000_y", "P_1000_z", "P_2744_x", "P_2744_y", "P_2744_z", "W_900_x", "W_900_y",
                                              "W_900_z", "W_3840_x", "W_3840_y", "W_3840_z"}));
  ASSERT_EQ(t.cells.size(), 12u);
  for (const auto& r : t.cells) ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(t.cells[0][0].thesis, "1.04");  // as printed, the thesis' digits
  EXPECT_EQ(t.cells[7][1].thesis, "41.47");
  EXPECT_NE(t.units.find("1 - estimate/imposed"), std::string::npos);  // the thesis' sign convention is stated
}

TEST(ThesisTables, Table23CellIsItsCenterCheckInTheThesisSign) {
  // the thesis prints 100 (1 - estimate/imposed); the case observes estimate/imposed - 1 on the center selection
  const auto ts = thesis_tables(results(), "table23", theory(), printed());
  const auto& t = table(ts, "Table 23");
  for (const auto& [row, def, obs] :
       std::vector<std::tuple<std::size_t, std::size_t, std::string>>{{0, 2, "strain_satake_11_center / strain_imposed - 1"},
                                                                      {7, 0, "strain_bagi_22_center / strain_imposed - 1"},
                                                                      {11, 1, "strain_bestfit_33_center / strain_imposed - 1"}}) {
    const ThesisCell& c = t.cells[row][def];
    const json& ck = check(results(), "table23_" + t.rows[row], obs);
    EXPECT_EQ(c.case_name, "table23_" + t.rows[row]);
    EXPECT_EQ(c.observable, obs);
    EXPECT_DOUBLE_EQ(c.ours_value, -100 * simulated(ck));
    EXPECT_DOUBLE_EQ(c.exact_value, -100 * exact(ck) + 0.0);
    // the record's thesis value is the printed one in the case's sign, -printed / 100 (a record run before the
    // cases said so: printed / 100)
    const double sign = ck["thesis_formula"].get<std::string>().rfind("-", 0) == 0 ? -1 : 1;
    EXPECT_NEAR(ck["thesis"].get<double>(), sign * std::stod(c.thesis) / 100, 1e-15);
  }
}

TEST(ThesisTables, Table7IsElevenShiftsByFourDirectionsWithAverageAndError) {
  const auto ts = thesis_tables(results(), "table7", theory(), printed());
  const auto& t = table(ts, "Table 7");
  EXPECT_EQ(t.corner, "shift no.");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"x-axis", "y-axis", "z-axis", "diagonally"}));
  ASSERT_EQ(t.rows.size(), 13u);
  for (int i = 0; i < 11; ++i) EXPECT_EQ(t.rows[static_cast<std::size_t>(i)], std::to_string(i + 1));
  EXPECT_EQ(t.rows[11], "average");
  EXPECT_EQ(t.rows[12], "error");
  // a shift: the record's value; the error row: 100 |our average / (pi/(3 sqrt2)) - 1|
  const json& ck = check(results(), "table7_moving_average", "moving_average_y_4");
  EXPECT_DOUBLE_EQ(t.cells[3][1].ours_value, simulated(ck));
  EXPECT_EQ(t.cells[3][1].thesis, "0.767");
  const double avg = simulated(check(results(), "table7_moving_average", "moving_average_diagonal"));
  const double ideal = std::stod(theory()["volume_fraction"]["decimal"].get<std::string>());
  EXPECT_DOUBLE_EQ(t.cells[12][3].ours_value, 100 * std::abs(avg / ideal - 1));
  EXPECT_EQ(t.cells[12][3].thesis, "0.39");
}

TEST(ThesisTables, Table14IsEightDivisionsByEightColumns) {
  const auto ts = thesis_tables(results(), "table14", theory(), printed());
  const auto& t = table(ts, "Table 14");
  EXPECT_EQ(t.rows, (std::vector<std::string>{"0", "2", "3", "4", "5", "6", "7", "8"}));
  // the thesis' eight columns: div. (the row label) and seven values
  EXPECT_EQ(t.corner, "div.");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"dens.", "N", "V_cell", "n_1111", "n_2222", "n_3333", "% dev."}));
  EXPECT_DOUBLE_EQ(t.cells[3][3].ours_value,  // row "4", column n_1111
                   simulated(check(results(), "table14_static_emt_W900", "emt_11_d4 * 2 * cell_volume_d4 / (k * cell_spheres_d4 * l^2)")));
  EXPECT_DOUBLE_EQ(t.cells[0][0].ours_value, simulated(check(results(), "table14_static_emt_W900", "cell_fraction_d0")));
  EXPECT_FALSE(t.cells[0][1].note.empty());  // N of the whole box is an input: said so, not a value
  // eqs. 148, 150, 151 as the thesis prints them: 6 x 6 in Voigt order
  const auto& m = table(ts, "Eq. 150");
  EXPECT_EQ(m.columns, (std::vector<std::string>{"11", "22", "33", "23", "13", "12"}));
  EXPECT_EQ(m.cells[0][0].thesis, "2.304");
  EXPECT_DOUBLE_EQ(m.cells[0][0].ours_value, t.cells[0][3].ours_value);  // eq. 150's diagonal is Table 14's div. 0
  EXPECT_TRUE(m.cells[1][0].thesis.empty());                             // blank lower triangle, with its reason
  EXPECT_FALSE(m.cells[1][0].thesis_note.empty());
}

TEST(ThesisTables, PeriodicStaticEmtIsTheMatricesOfEqs156And158) {
  const auto ts = thesis_tables(results(), "emt-static", theory(), printed());
  const auto& m = table(ts, "Eq. 156");
  EXPECT_EQ(m.cells[0][0].thesis, "411.15");
  EXPECT_DOUBLE_EQ(m.cells[0][0].ours_value, simulated(check(results(), "emt_static_P1000", "emt_11_d0 / (2 * k)")));
  // an element no check reads in the printed units: the [2,2] element in k/l times the case's own [1,1] ratio
  const double ratio = simulated(check(results(), "emt_static_P1000", "emt_11_d0 / (2 * k)")) /
                       simulated(check(results(), "emt_static_P1000", "emt_11_d0 / (k / l)"));
  EXPECT_DOUBLE_EQ(m.cells[3][3].ours_value, simulated(check(results(), "emt_static_P1000", "emt_44_d0 / (k / l)")) * ratio);
  EXPECT_EQ(table(ts, "Eq. 158").cells[2][2].thesis, "2.667");
}

TEST(ThesisTables, ContactNetworksAreTheThesisRowsWithTheirExactNormals) {
  const auto ts = thesis_tables(results(), "contact-networks", theory(), printed());
  const auto& t9 = table(ts, "Table 9");
  ASSERT_EQ(t9.rows.size(), 12u);
  EXPECT_EQ(t9.rows[0], "423 422");
  EXPECT_EQ(t9.columns, (std::vector<std::string>{"n_1", "n_2", "n_3"}));
  EXPECT_EQ(t9.cells[1][1].thesis, "0.866031501371");
  EXPECT_DOUBLE_EQ(t9.cells[1][1].exact_value, std::sqrt(3.0) / 2);
  EXPECT_NE(t9.cells[1][1].note.find("not its components"), std::string::npos);  // ours: why only a distance
  const auto& t12 = table(ts, "Table 12");
  EXPECT_EQ(t12.rows[6], "646 545");
  EXPECT_DOUBLE_EQ(t12.cells[6][1].exact_value, -1 / (2 * std::sqrt(3.0)));  // layer B: the y-component flipped
  const auto& t10 = table(ts, "Table 10 (left");
  ASSERT_EQ(t10.rows.size(), 12u);
  EXPECT_DOUBLE_EQ(t10.cells[0][0].ours_value,
                   1e-6 * simulated(check(results(), "table9_contact_network_W900", "sphere_row_1_overlap / delta")));
}

TEST(ThesisTables, AMissingResultIsAFootnoteNotAnEmptyCell) {
  json rs = json::array();
  for (const auto& c : results())
    if (c["name"] != "table7_moving_average") rs.push_back(c);  // only the quick run of 180 spheres is left
  const auto ts = thesis_tables(rs, "table7", theory(), printed());
  const auto& t = table(ts, "Table 7");
  ASSERT_EQ(t.rows.size(), 13u);
  EXPECT_TRUE(t.cells[0][0].ours.empty());
  EXPECT_EQ(t.cells[0][0].note, "no check of these results reads this printed value");
  // shift 6 is read by the quick case too: its run is not of the thesis' size, and the note says so
  EXPECT_TRUE(t.cells[5][0].ours.empty());
  EXPECT_EQ(t.cells[5][0].note, "these results hold no run of the thesis' size (N = 1584); only N = 180");
  ReportBuilder r("t");
  render_thesis_table(r, t);
  const std::string md = r.markdown();
  EXPECT_NE(md.find("| 1 | thesis | 0.745 |"), std::string::npos) << md.substr(0, 600);
  EXPECT_NE(md.find("|  | grainproof | n/a [1] |"), std::string::npos) << md.substr(0, 800);
  EXPECT_NE(md.find("- [1] no check of these results reads this printed value."), std::string::npos);
  EXPECT_NE(md.find("] these results hold no run of the thesis' size (N = 1584); only N = 180."), std::string::npos);
  // no empty value cell: every cell after the row label and the value's name holds text
  std::istringstream lines(md);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| ", 0) != 0 && line.rfind("|  |", 0) != 0) continue;
    const auto second = line.find(" | ", line.find(" | ") + 3);  // the end of the value's name
    EXPECT_EQ(line.find("|  |", second), std::string::npos) << line;
  }
}

TEST(ThesisTables, PagesOpenWithTheTableAndKeepTheChecksInTheAppendix) {
  // the page: the thesis' table first, the checks in the appendix
  const auto page = results_page(results(), "table23", theory(), json::object());
  const auto table_at = page.markdown.find("### Table 23: error in the strain estimation");
  const auto appendix_at = page.markdown.find("## Appendix: the checks");
  ASSERT_NE(table_at, std::string::npos);
  ASSERT_NE(appendix_at, std::string::npos);
  EXPECT_LT(table_at, appendix_at);
  EXPECT_LT(table_at, page.markdown.find("### Results"));
  EXPECT_LT(appendix_at, page.markdown.find("### Results"));
}

TEST(ThesisTables, OtherPagesHaveNone) { EXPECT_TRUE(thesis_tables(results(), "stability", theory(), printed()).empty()); }

}  // namespace
