// The figures of the validation pages (issue 15 item 2), on the committed results (reports/data/verify.json): each
// page gets exactly the figures that belong to it, the data files hold the values of the result records they name
// under "source", and no legend or caption carries a case name. Expected values are read from the results, the
// printed thesis values (verify/thesis-printed.json) and the theory, never typed in; the lists of figures per page
// are the specification of issue 15 and are typed here on purpose.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "lib/report/results_figures.hpp"
#include "lib/report/results_report.hpp"
#include "theory/output/document.hpp"
#include "theory/output/thesis_checks.hpp"

namespace {

using nlohmann::json;
using namespace grainproof::report;

const json& results() {
  static const json r = [] {
    std::ifstream in(std::string(GRAINPROOF_SOURCE_DIR) + "/reports/data/verify.json");
    if (!in) throw std::runtime_error("reports/data/verify.json missing");
    return json::parse(in);
  }();
  return r;
}
const json& theory() {
  static const json t = grainproof::theory::theory_document();
  return t;
}
const json& case_named(const std::string& name) {
  for (const auto& c : results())
    if (c["name"] == name) return c;
  throw std::runtime_error("reports/data/verify.json has no case " + name);
}
const json& check_of(const json& source) {
  for (const auto& ck : case_named(source["case"].get<std::string>())["checks"])
    if (ck["observable"] == source["observable"] && (!source.contains("reference") || ck["reference"] == source["reference"])) return ck;
  throw std::runtime_error("case " + source["case"].get<std::string>() + " has no check " + source["observable"].get<std::string>());
}
double number(const json& v) { return v.is_string() ? std::stod(v.get<std::string>()) : v.get<double>(); }
double printed(const std::string& quantity) { return std::stod(grainproof::theory::thesis_printed(quantity).at(0).get<std::string>()); }
std::vector<std::string> ids(const json& data) {
  std::vector<std::string> out;
  for (const auto& f : data["figures"]) out.push_back(f["id"].get<std::string>());
  return out;
}
const json& figure(const std::string& page, const std::string& id) {
  static std::map<std::string, json> cache;
  if (!cache.count(page)) cache[page] = page_data(results(), page, theory());
  for (const auto& f : cache[page]["figures"])
    if (f["id"] == id) return f;
  throw std::runtime_error("page " + page + " has no figure " + id);
}

TEST(ResultsFigures, EachPageHasExactlyTheFiguresThatBelongToIt) {
  const std::map<std::string, std::vector<std::string>> expected{
      {"contact-networks", {}},
      {"emt-static", {}},
      {"energy-density", {"energy-density-energies"}},
      {"leave-out", {"leave-out-volume-fraction"}},
      {"relaxation", {"relaxation-energy-decay"}},
      {"stability", {"stability-energies"}},
      {"table14", {"table14-moduli-vs-subcell"}},
      {"table23", {"table23-strain-errors"}},
      {"table6", {"table6-fig26-volume-fraction", "table6-fig27-eta-N", "table6-wall-deficit"}},
      {"table7", {}},
      {"table8", {"table8-volume-fraction"}},
  };
  for (const auto& page : result_pages(results())) {
    const auto got = ids(page_data(results(), page, theory()));
    if (page == "emt-slopes" || page == "stiff-extreme") {  // one stress-strain figure per loaded run that judges a slope
      ASSERT_FALSE(got.empty()) << page;
      for (const auto& id : got) EXPECT_EQ(id.rfind(page + "-stress-strain-", 0), 0u) << id;
      continue;
    }
    ASSERT_TRUE(expected.count(page)) << "a page the test does not know: " << page;
    EXPECT_EQ(got, expected.at(page)) << page;
  }
  // the energy decay of the relaxation belongs to the relaxation page only (issue 15: not on these four)
  for (const std::string page : {"table14", "table23", "contact-networks", "emt-slopes"})
    for (const auto& id : ids(page_data(results(), page, theory()))) EXPECT_EQ(id.find("energ"), std::string::npos) << page << ": " << id;
  // and the page references what its data file holds
  const auto page = results_page(results(), "table23", theory(), json{{"table23-strain-errors", "drawn"}});
  EXPECT_NE(page.markdown.find("](figures/table23-strain-errors.png)"), std::string::npos);
  EXPECT_EQ(page.markdown.find("energy-decay"), std::string::npos);
}

TEST(ResultsFigures, Table23BarsAreTheRecordsInTheThesisSign) {
  const json& f = figure("table23", "table23-strain-errors");
  // the thesis' 12 rows in its order: P 1000, P 2744, W 900, W 3840, each x, y, z; a quick run is no row
  std::vector<std::string> rows;
  for (const auto& g : f["groups"]) rows.push_back(g["label"].get<std::string>());
  std::vector<std::string> thesis_rows;
  for (const std::string b : {"P 1000", "P 2744", "W 900", "W 3840"})
    for (const std::string a : {"x", "y", "z"}) thesis_rows.push_back(b + ", " + a);
  EXPECT_EQ(rows, thesis_rows);
  std::size_t bars = 0;
  for (const auto& g : f["groups"]) {
    ASSERT_EQ(g["bars"].size(), 3u) << g["label"];
    EXPECT_EQ(g["bars"][0]["definition"], "Bagi (eq. 21)");
    EXPECT_EQ(g["bars"][1]["definition"], "best-fit (eqs. 30-33)");
    EXPECT_EQ(g["bars"][2]["definition"], "Satake (eq. 56)");
    for (const auto& b : g["bars"]) {
      const json& ck = check_of(b["source"]);
      const std::string obs = ck["observable"];
      // the centre selection of the thesis, checked as estimate/imposed - 1: the thesis prints 1 - estimate/imposed
      ASSERT_NE(obs.find("_center / strain_imposed - 1"), std::string::npos) << obs;
      EXPECT_EQ(b["grainproof"].get<double>(), -100.0 * number(ck["simulated"])) << obs;
      if (ck["reference"] == "0")
        EXPECT_TRUE(b["exact"].is_null()) << "a bare 0 is no prediction: " << obs;
      else
        EXPECT_EQ(b["exact"].get<double>(), -100.0 * number(ck["exact_theory"])) << obs;
      // the thesis bar is the printed percentage itself, and the record's thesis value is the same number
      const std::string q = b["source"]["thesis_quantity"];
      EXPECT_EQ(b["thesis"].get<double>(), printed(q));
      const double sign = ck["thesis_formula"].get<std::string>().rfind("-", 0) == 0 ? -1.0 : 1.0;
      // printed / 100 in double, times 100: a few ulp of a value <= 42
      EXPECT_NEAR(b["thesis"].get<double>(), sign * 100.0 * ck["thesis"].get<double>(), 1e-12) << q;
      ++bars;
    }
  }
  EXPECT_EQ(bars, 36u);
}

TEST(ResultsFigures, Table14ModuliAreTheRecordsPerDivision) {
  const json& f = figure("table14", "table14-moduli-vs-subcell");
  for (const std::string k : {"n1111", "n2222", "n3333"}) {
    const json& pts = f["components"].at(k);
    std::vector<int> div;
    for (const auto& p : pts) {
      div.push_back(p["divisions"].get<int>());
      const json& ck = check_of(p["source"]);
      EXPECT_EQ(p["grainproof"].get<double>(), number(ck["simulated"]));
      EXPECT_EQ(p["exact"].get<double>(), number(ck["exact_theory"]));
      // Table 14 prints every n_iiii: the thesis point is the printed value
      const std::string q = "sim/table14/" + std::to_string(div.back()) + "/" + k;
      EXPECT_EQ(p["thesis"].get<double>(), printed(q)) << q;
      EXPECT_EQ(p["source"]["case"], "table14_static_emt_W900");  // the 900-sphere packing of Table 14, not the quick run
    }
    // the thesis' 8 rows: 0 (the whole packing) and 2..8 divisions per axis
    EXPECT_EQ(div, (std::vector<int>{0, 2, 3, 4, 5, 6, 7, 8})) << k;
  }
  // from 2 divisions on, the sub-cell sees no wall: the exact value is the lattice's fabric (eq. 79)
  EXPECT_EQ(f["components"]["n3333"][1]["exact"].get<double>(), theory()["fabric_voigt"][2][2]["value"].get<double>());
}

TEST(ResultsFigures, WallFiguresAreTheRecordsAndTheTheory) {
  const double periodic = theory()["periodic_volume_fraction"]["value"];
  const json& d = figure("table6", "table6-wall-deficit");
  ASSERT_EQ(d["points"].size(), theory()["wall_counts"].size());  // every row of Table 6
  for (std::size_t i = 0; i < d["points"].size(); ++i) {
    const json& p = d["points"][i];
    const json& w = theory()["wall_counts"][i];
    const json* found = nullptr;  // the check of that run and observable (a case may check several observables a run)
    for (const auto& c : case_named(p["source"]["case"].get<std::string>())["checks"])
      if (c["observable"] == "volume_fraction" && c.value("run_index", 0.0) == p["source"]["run_index"].get<double>()) found = &c;
    ASSERT_NE(found, nullptr);
    const json& ck = *found;
    EXPECT_EQ(p["N"], w["N"]);
    EXPECT_EQ(p["inv_n"].get<double>(), 1.0 / w["n"].get<double>());
    EXPECT_EQ(p["deficit_simulated"].get<double>(), periodic - number(ck["simulated"]));
    EXPECT_EQ(p["deficit_exact"].get<double>(), periodic - number(ck["exact_theory"]));
    const double eq142 = printed("wall_fit_eq142/slope") + printed("wall_fit_eq142/intercept") / w["N"].get<double>();
    EXPECT_EQ(p["deficit_thesis_eq142"].get<double>(), periodic - eq142);  // eq. 142 at this N, its printed coefficients
  }
  // the deficit falls with 1/n and the exact counting reaches the periodic limit (the line ends at 0)
  EXPECT_LT(d["points"].back()["deficit_exact"].get<double>(), d["points"][0]["deficit_exact"].get<double>());
  EXPECT_EQ(theory()["wall_volume_fraction_limit"]["value"].get<double>(), periodic);
  const json& f27 = figure("table6", "table6-fig27-eta-N");
  EXPECT_EQ(f27["thesis_line"]["slope"].get<double>(), printed("wall_fit_eq142/slope"));
  EXPECT_EQ(f27["thesis_line"]["intercept"].get<double>(), printed("wall_fit_eq142/intercept"));
  EXPECT_EQ(f27["exact_line"]["slope"].get<double>(), theory()["wall_fit_eq142"]["slope"]["value"].get<double>());
  for (const auto& p : f27["points"]) {
    const json* ck = nullptr;  // the check of that run and observable
    for (const auto& c : case_named(p["source"]["case"])["checks"])
      if (c["observable"] == p["source"]["observable"] && c.value("run_index", 0.0) == p["source"]["run_index"].get<double>()) ck = &c;
    ASSERT_NE(ck, nullptr);
    EXPECT_EQ(p["eta_N_exact"].get<double>(), number((*ck)["exact_theory"]) * p["N"].get<double>());
  }
}

TEST(ResultsFigures, StressStrainHasTheRelaxedAndTheAffineLines) {
  const json data = page_data(results(), "emt-slopes", theory());
  bool p1000 = false;
  for (const auto& f : data["figures"]) {
    const json& c = case_named(f["source"]["case"].get<std::string>());
    if (c["name"] != "emt_slopes_P1000_x") continue;
    p1000 = true;
    EXPECT_NE(f["title"].get<std::string>().find("P 1000, x"), std::string::npos);
    std::set<std::string> labels;
    for (const auto& t : f["components"][0]["theory"]) {
      labels.insert(t["label"].get<std::string>());
      EXPECT_EQ(t["slope"].get<double>(), number(check_of(t["source"])["exact_theory"]));
    }
    EXPECT_EQ(labels, (std::set<std::string>{"relaxed EMT (sec. 5.2.4)", "affine EMT (eq. 79)"}));
  }
  EXPECT_TRUE(p1000);
  // a wall run checks its slope in k/l: the line is drawn in Pa with k/l = fitted slope / checked value
  for (const auto& f : data["figures"]) {
    if (f["source"]["case"] != "emt_slopes_W900_x") continue;
    const json& t = f["components"][0]["theory"].at(0);
    const json& ck = check_of(t["source"]);
    const double kl = f["components"][0]["fit_slope"].get<double>() / number(ck["simulated"]);
    EXPECT_EQ(t["slope"].get<double>(), number(ck["exact_theory"]) * kl);
    // the same k/l from another component's fit and check: the fit and the runner's least squares agree to ~1e-13
    // (order of summation), so 1e-9 fails only when the scale is not k/l
    const json& t2 = f["components"][1]["theory"].at(0);
    const double kl2 = f["components"][1]["fit_slope"].get<double>() / number(check_of(t2["source"])["simulated"]);
    EXPECT_NEAR(kl / kl2, 1.0, 1e-9);
  }
}

// every string a reader sees (titles, legends, tick labels), not the provenance under "source"
void visible_strings(const json& j, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() != "source" && it.key() != "id" && it.key() != "kind") visible_strings(it.value(), out);
  } else if (j.is_array()) {
    for (const auto& v : j) visible_strings(v, out);
  } else if (j.is_string()) {
    out.push_back(j.get<std::string>());
  }
}

TEST(ResultsFigures, LegendsCarryNoCaseNames) {
  std::set<std::string> names;
  for (const auto& c : results()) names.insert(c["name"].get<std::string>());
  std::size_t n = 0;
  for (const auto& page : result_pages(results())) {
    std::vector<std::string> seen;
    visible_strings(page_data(results(), page, theory())["figures"], seen);
    for (const auto& s : seen) {
      ++n;
      for (const auto& name : names) EXPECT_EQ(s.find(name), std::string::npos) << page << ": '" << s << "' names case " << name;
      EXPECT_EQ(s.find("_quick"), std::string::npos) << s;
    }
  }
  EXPECT_GT(n, 100u);
  // a 48-sphere quick run is named with its real size, never as the thesis' packing
  for (const auto& f : page_data(results(), "emt-slopes", theory())["figures"])
    if (f["source"]["case"] == "emt_slopes_quick_x") {
      EXPECT_NE(f["title"].get<std::string>().find("P 48, x"), std::string::npos) << f["title"];
      EXPECT_EQ(f["title"].get<std::string>().find("1000"), std::string::npos) << f["title"];
    }
}

}  // namespace
