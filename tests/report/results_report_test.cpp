// The validation report pages built from a fixed results document (tests/report/fixture_verify.json: the
// output of `grainproof verify --json` for table8_volume_fraction, fig32_energy_density_n48,
// fig32_energy_density_quad_n48, fig29_30_table10_relax_quick and emt_slopes_quick_x). Expected strings are
// taken from the fixture and from the theory document, never typed in.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "lib/report/results_report.hpp"
#include "theory/output/document.hpp"

namespace {

using nlohmann::json;
using namespace grainproof::report;

json fixture() {
  std::ifstream in(std::string(GRAINPROOF_SOURCE_DIR) + "/tests/report/fixture_verify.json");
  if (!in) throw std::runtime_error("tests/report/fixture_verify.json missing");
  return json::parse(in);
}
const json& theory() {
  static const json t = grainproof::theory::theory_document();
  return t;
}
json& case_named(json& results, const std::string& name) {
  for (auto& c : results)
    if (c["name"] == name) return c;
  throw std::runtime_error("fixture has no case " + name);
}
// The Markdown table row that contains `needle`.
std::string row_with(const std::string& md, const std::string& needle) {
  std::istringstream in(md);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("| ", 0) == 0 && line.find(needle) != std::string::npos) return line;
  return "";
}

TEST(ResultsReport, PagesAreTheReportFieldsOfTheCases) {
  const auto pages = result_pages(fixture());
  EXPECT_EQ(pages, (std::vector<std::string>{"emt-slopes", "energy-density", "relaxation", "table8"}));
}

TEST(ResultsReport, ErratumOfThePrintedValueIsMarkedWithItsReason) {
  // the theory's own verdict on the printed periodic volume fraction (Table 8) decides the mark
  std::string reason;
  for (const auto& c : theory()["thesis_checks"])
    if (c["quantity"] == "periodic_volume_fraction") {
      ASSERT_EQ(c["status"], "erratum");
      reason = c["reason"].get<std::string>();
    }
  ASSERT_FALSE(reason.empty());
  const auto page = results_page(fixture(), "table8", theory(), json::object());
  const std::string row = row_with(page.markdown, "periodic_n10");
  EXPECT_NE(row.find("(erratum)"), std::string::npos) << row;
  EXPECT_NE(page.markdown.find(reason), std::string::npos);
  // a printed value the theory does not check is not marked either way
  const auto energy = results_page(fixture(), "energy-density", theory(), json::object());
  EXPECT_EQ(row_with(energy.markdown, "`energy_density`").find("erratum"), std::string::npos);
}

TEST(ResultsReport, FailingCheckShowsAsFail) {
  json results = fixture();
  json& c = case_named(results, "table8_volume_fraction");
  const auto pass_page = results_page(results, "table8", theory(), json::object());
  EXPECT_EQ(row_with(pass_page.markdown, "periodic_n10").find("FAIL"), std::string::npos);
  for (auto& ck : c["checks"])
    if (ck["run"] == "periodic_n10") ck["pass"] = false;
  c["pass"] = false;
  const auto page = results_page(results, "table8", theory(), json::object());
  const std::string row = row_with(page.markdown, "periodic_n10");
  EXPECT_NE(row.find("| FAIL |"), std::string::npos) << row;
  EXPECT_EQ(row_with(page.markdown, "periodic_n12").find("FAIL"), std::string::npos);
  EXPECT_NE(page.markdown.find("0 of 1 cases passed"), std::string::npos);
  EXPECT_NE(page.markdown.find("(labels: quick, full): FAIL"), std::string::npos);
}

TEST(ResultsReport, QuadRunSitsBesideTheDoubleRunOfTheSameObservable) {
  json results = fixture();
  const auto& d = case_named(results, "fig32_energy_density_n48")["checks"][0];
  const auto& q = case_named(results, "fig32_energy_density_quad_n48")["checks"][0];
  ASSERT_EQ(d["observable"], q["observable"]);
  const auto page = results_page(results, "energy-density", theory(), json::object());
  const std::string row = row_with(page.markdown, d["simulated"].get<std::string>());
  EXPECT_NE(row.find(round_significant(q["simulated"].get<std::string>(), 21)), std::string::npos) << row;
  EXPECT_NE(row.find("| pass |"), std::string::npos) << row;
  // one failing precision names itself
  case_named(results, "fig32_energy_density_quad_n48")["checks"][0]["pass"] = false;
  const std::string failing =
      row_with(results_page(results, "energy-density", theory(), json::object()).markdown, d["simulated"].get<std::string>());
  EXPECT_NE(failing.find("| d pass, q FAIL |"), std::string::npos) << failing;
  EXPECT_NE(page.markdown.find("| grainproof (quad) |"), std::string::npos);
  // and the table without a quad run has no quad column
  EXPECT_EQ(results_page(results, "table8", theory(), json::object()).markdown.find("(quad)"), std::string::npos);
}

TEST(ResultsReport, FiguresAreReferencedOrExplained) {
  const json results = fixture();
  const json data = page_data(results, "relaxation", theory());
  ASSERT_EQ(data["figures"].size(), 1u);
  const std::string id = data["figures"][0]["id"];
  // the energy series of the relaxation reach the data file
  EXPECT_GT(data["figures"][0]["runs"][0]["E_kin"].size(), 2u);
  const auto drawn = results_page(results, "relaxation", theory(), json{{id, "drawn"}});
  EXPECT_NE(drawn.markdown.find("](figures/" + id + ".png)"), std::string::npos);
  EXPECT_NE(drawn.latex.find("\\includegraphics[width=0.7\\textwidth]{figures/" + id + ".png}"), std::string::npos);
  const auto missing = results_page(results, "relaxation", theory(), json{{id, "matplotlib is not available"}});
  EXPECT_EQ(missing.markdown.find("figures/" + id), std::string::npos);
  EXPECT_NE(missing.markdown.find("Figure not drawn (Energy decay during relaxation (Figs. 29-30): "), std::string::npos);
  EXPECT_NE(missing.markdown.find("no external load): matplotlib is not available."), std::string::npos);
}

TEST(ResultsReport, StressStrainFigureCarriesTheExactSlopes) {
  const json results = fixture();
  const json data = page_data(results, "emt-slopes", theory());
  ASSERT_EQ(data["figures"].size(), 1u);
  const json& f = data["figures"][0];
  ASSERT_EQ(f["components"].size(), 3u);
  // the fitted slope of the plotted samples agrees with the runner's slope (same least squares, double)
  const json& c = case_named(const_cast<json&>(results), "emt_slopes_quick_x");
  const double runner = std::stod(c["checks"][0]["simulated"].get<std::string>());
  ASSERT_EQ(c["checks"][0]["observable"], "slope_11");
  // the 200 samples of the loading half period are all in the data file (<= 201: not thinned), fitted by the
  // same least squares in double: only the order of summation differs. Stresses ~6e4 Pa vary by ~1e2 Pa over
  // the fit, so centering loses ~eps 6e4/1e2 ~ 1e-13 relative; 1e-9 leaves margin and fails for any other data
  ASSERT_EQ(f["strain"].size(), 200u);
  EXPECT_NEAR(f["components"][0]["fit_slope"].get<double>() / runner, 1.0, 1e-9);
  EXPECT_FALSE(f["components"][0]["theory"].empty());
}

TEST(ResultsReport, BadInputNamesTheProblem) {
  EXPECT_THROW(result_pages(json::object()), std::invalid_argument);
  try {
    result_pages(json::array({json{{"name", "x"}}}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("results[0]"), std::string::npos);
  }
  try {
    result_pages(json::array({json{{"name", "x"}, {"report", "../etc"}}}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'../etc'"), std::string::npos);
  }
}

TEST(ResultsReport, RoundsDecimalStringsToSignificantDigits) {
  EXPECT_EQ(round_significant("43.351477020734165807058393219677918", 21), "43.3514770207341658071");
  EXPECT_EQ(round_significant("5.0823535039739283494184963079793562e-67", 21), "5.08235350397392834942e-67");
  EXPECT_EQ(round_significant("-1.5583606046698517e-06", 21), "-1.5583606046698517e-06");  // fewer digits: kept
  EXPECT_EQ(round_significant("9.995e-07", 3), "1e-06");                                   // the carry moves the exponent
  EXPECT_EQ(round_significant("0.999999", 3), "1");
  EXPECT_EQ(round_significant("0.00125", 2), "0.0013");
  EXPECT_EQ(round_significant("123456", 3), "1.23e+05");
  EXPECT_EQ(round_significant("0", 21), "0");
  EXPECT_EQ(round_significant("nan", 5), "nan");
  EXPECT_EQ(round_significant("1.2.3", 5), "1.2.3");
}

TEST(ResultsReport, IndexListsEveryPage) {
  const auto idx = index_page({{"table8", "Table 8", 1, 1}, {"error-vs-runtime", "Error against run time"}});
  EXPECT_NE(idx.markdown.find("| [table8](table8.md) | Table 8 | 1 of 1 passed |"), std::string::npos);
  EXPECT_NE(idx.markdown.find("| [error-vs-runtime](error-vs-runtime.md) | Error against run time |  |"), std::string::npos);
  EXPECT_NE(idx.latex.find("error-vs-runtime.tex"), std::string::npos);
  EXPECT_EQ(markdown_title("text\n# The title\n\n# second\n"), "The title");
}

// `grainproof verify --engine lammps --json` (each entry LAMMPS' result, grainproof's under "grainproof"): the pages show
// grainproof's results as before with a LAMMPS column beside them, the LAMMPS verdict per check and per case, where the
// engines part, and a case LAMMPS cannot run with its reason. Built from the fixture: LAMMPS' entry is grainproof's with
// one simulated value changed (so the numbers are the fixture's, never typed in).
const json& case_named_const(const json& results, const std::string& name) {
  for (const auto& c : results)
    if (c["name"] == name) return c;
  throw std::runtime_error("fixture has no case " + name);
}
json lammps_results() {
  json out = json::array();
  for (const auto& c : fixture()) {
    json other = c;
    other["engine"] = "lammps";
    if (c["name"] == "fig32_energy_density_quad_n48") {
      other["not_run"] = "fig31_static_periodic: precision quad: LAMMPS computes in double only";
      other["checks"] = json::array();
      other["pass"] = false;
    }
    if (c["name"] == "emt_slopes_quick_x") {
      other["checks"][std::size_t{0}]["simulated"] = "123.5";
      other["checks"][std::size_t{0}]["pass"] = false;
      other["pass"] = false;
      other["parting"] = {{"parts", true}, {"text", "they part at check 1 (emt_slopes_x)"}, {"known_causes", json::array()}};
    }
    other["grainproof"] = c;
    out.push_back(other);
  }
  return out;
}

TEST(ResultsReport, LammpsColumnSitsBesideGrainproof) {
  const json results = lammps_results();
  EXPECT_EQ(result_pages(results), result_pages(fixture()));
  const auto slopes = results_page(results, "emt-slopes", theory(), json::object());
  EXPECT_NE(slopes.markdown.find("LAMMPS (double)"), std::string::npos);
  EXPECT_NE(slopes.markdown.find("LAMMPS status"), std::string::npos);
  // the changed check: LAMMPS' value beside grainproof's, LAMMPS' verdict FAIL while grainproof's stays pass
  const json fx = fixture();
  const json& first = case_named_const(fx, "emt_slopes_quick_x")["checks"][std::size_t{0}];
  const std::string row = row_with(slopes.markdown, "`" + first["observable"].get<std::string>() + "`");
  EXPECT_NE(row.find("123.5"), std::string::npos) << row;
  EXPECT_NE(row.find(round_significant(first["simulated"].get<std::string>(), 21)), std::string::npos) << row;
  EXPECT_EQ(row.substr(row.rfind("| ", row.size() - 3)), "| FAIL |") << row;
  EXPECT_NE(slopes.markdown.find("LAMMPS: FAIL"), std::string::npos);
  EXPECT_NE(slopes.markdown.find("they part at check 1 (emt_slopes_x)"), std::string::npos);
  // a case LAMMPS cannot run: listed with the reason, grainproof's result unchanged
  const auto energy = results_page(results, "energy-density", theory(), json::object());
  EXPECT_NE(energy.markdown.find("LAMMPS: not run: fig31_static_periodic: precision quad"), std::string::npos);
  EXPECT_NE(energy.markdown.find("| not run |"), std::string::npos);
  // the figures are grainproof's either way, and so is every entry read through grainproof_results (the index's counts)
  EXPECT_EQ(page_data(results, "emt-slopes", theory()), page_data(fixture(), "emt-slopes", theory()));
  const json ours = grainproof_results(results);
  ASSERT_EQ(ours.size(), fixture().size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    EXPECT_EQ(ours[i]["pass"], fixture()[i]["pass"]) << ours[i]["name"];
    EXPECT_EQ(ours[i]["lammps"]["engine"], "lammps");
  }
  EXPECT_EQ(grainproof_results(fixture()), fixture());
}

TEST(ResultsReport, PageWithoutLammpsResultsSaysWhy) {
  const auto page = results_page(fixture(), "table8", theory(), json::object());
  EXPECT_NE(page.markdown.find("Engines: grainproof only."), std::string::npos);
  EXPECT_EQ(page.markdown.find("LAMMPS (double)"), std::string::npos);
  // the page says what the results hold, the same words on every machine (whether lmp is installed or not)
  EXPECT_NE(page.markdown.find("These results hold no LAMMPS runs"), std::string::npos);
  EXPECT_EQ(page.markdown.find("installed here"), std::string::npos);
}

}  // namespace
