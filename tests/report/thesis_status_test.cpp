// reports/data/thesis-status.json: every printed number of the thesis judged (lib/report/thesis_status.hpp), from the
// embedded verify/thesis-printed.json, the exact theory and the committed results (reports/data/verify.json). Expected
// values come from the exact theory or the data files, never typed in; the negative controls spoil a copy of the file.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "lib/report/thesis_status.hpp"
#include "theory/exact/expr.hpp"
#include "theory/output/document.hpp"
#include "theory/output/thesis_checks.hpp"

namespace {

using nlohmann::json;
using namespace grainproof;

json read(const std::string& rel) {
  std::ifstream in(std::string(GRAINPROOF_SOURCE_DIR) + "/" + rel, std::ios::binary);
  if (!in) throw std::runtime_error(rel + " missing");
  return json::parse(in);
}
const json& theory_doc() {
  static const json t = theory::theory_document();
  return t;
}
const json& results() {
  static const json r = report::grainproof_results(read("reports/data/verify.json"));
  return r;
}
const json& printed() { return theory::thesis_printed_values(); }
const json& records() {
  static const json r = report::thesis_status(printed(), theory_doc(), theory::thesis_errata_notes(), results());
  return r;
}
// The index of the first entry with this where and quantity (throws if none: the data file changed).
std::size_t entry(const json& p, const std::string& where, const std::string& quantity) {
  const json& es = p.at("entries");
  for (std::size_t i = 0; i < es.size(); ++i)
    if (es[i]["where"] == where && es[i]["quantity"] == quantity) return i;
  throw std::runtime_error("no entry " + where + " @ " + quantity);
}
json judged_with(const json& spoilt) { return report::thesis_status(spoilt, theory_doc(), theory::thesis_errata_notes(), results()); }

bool no_null_or_nan(const json& v) {
  if (v.is_null()) return false;
  if (v.is_number_float()) return std::isfinite(v.get<double>());
  if (v.is_array()) {
    for (const auto& e : v)
      if (!no_null_or_nan(e)) return false;
  }
  return true;
}

TEST(ThesisStatus, OneRecordPerPrintedEntryInFileOrder) {
  const json& es = printed().at("entries");
  ASSERT_EQ(records().size(), es.size());
  for (std::size_t i = 0; i < es.size(); ++i) {
    EXPECT_EQ(records()[i]["where"], es[i]["where"]) << i;
    EXPECT_EQ(records()[i]["quantity"], es[i]["quantity"]) << i;
    // as printed, with "not printed" where the file has null (the part of a triangular matrix the thesis leaves blank)
    std::string want = es[i]["printed"].dump(), got = records()[i]["printed"].dump();
    for (std::size_t k; (k = want.find("null")) != std::string::npos;) want.replace(k, 4, "\"not printed\"");
    EXPECT_EQ(got, want) << i;
    EXPECT_EQ(got.find("null"), std::string::npos) << i;
    std::set<std::string> keys;
    for (const auto& [k, v] : records()[i].items()) keys.insert(k);
    EXPECT_EQ(keys, (std::set<std::string>{"where", "quantity", "printed", "ours", "status", "reason"})) << i;
  }
}

TEST(ThesisStatus, VocabularyReasonsAndNoNullOrNan) {
  const std::set<std::string> vocabulary{"confirmed", "reproduced", "erratum", "differs", "input"};
  for (const auto& r : records()) {
    EXPECT_TRUE(vocabulary.count(r["status"].get<std::string>())) << r.dump();
    EXPECT_FALSE(r["reason"].get<std::string>().empty()) << r.dump();
    EXPECT_TRUE(no_null_or_nan(r["ours"])) << r.dump();
  }
  // every input entry of the file is an input or, when its own numbers contradict it, an erratum
  const json& es = printed().at("entries");
  for (std::size_t i = 0; i < es.size(); ++i)
    if (es[i].value("role", "") == "input") EXPECT_TRUE(records()[i]["status"] == "input" || records()[i]["status"] == "erratum") << i;
  const auto n = report::thesis_status_counts(records());
  int total = 0;
  for (const auto& [s, c] : n) total += c;
  EXPECT_EQ(total, static_cast<int>(records().size()));
  EXPECT_EQ(n.size(), vocabulary.size());
}

TEST(ThesisStatus, ExactValueConfirmed) {
  // eq. 64: h = sqrt(2/3) l; ours is the exact theory's normals_A/6/2
  const std::size_t i = entry(printed(), "eq. 64", "normals_A/6/2");
  const json& r = records()[printed()["entries"][i + 1]["printed"] == "sqrt(2/3)" ? i + 1 : i];
  EXPECT_EQ(r["status"], "confirmed");
  EXPECT_DOUBLE_EQ(r["ours"].get<double>(), exact::parse_exact_expression("sqrt(2)/sqrt(3)").to_double());
}

TEST(ThesisStatus, KnownErratumRecomputed) {
  // eq. 103 (theory/thesis-errata.json): entry (1,1) of n n for contact 1-8 is n_1^2, recomputed from the exact normal
  const std::size_t i = entry(printed(), "eq. 103", "energy/dyadic/1-8");
  const json& r = records()[i];
  EXPECT_EQ(r["status"], "erratum");
  EXPECT_NE(r["reason"].get<std::string>().find("1/4"), std::string::npos);
  const double n1 = theory_doc()["normals_A"][6][0]["value"].get<double>();
  EXPECT_DOUBLE_EQ(r["ours"][0][0].get<double>(), n1 * n1);
  EXPECT_NE(r["printed"][0][0], "1/4");  // the printed value is the wrong one
}

TEST(ThesisStatus, WrongPrintedValueIsNotConfirmed) {
  // negative control: sqrt(2/3) = 0.816497 printed as 0.8167 (the 4th digit off by 2)
  json spoilt = printed();
  const std::size_t i = entry(spoilt, "eq. 65", "normals_A/6");
  spoilt["entries"][i]["printed"][2] = "0.8167";
  const json r = judged_with(spoilt);
  EXPECT_EQ(records()[i]["status"], "confirmed");
  EXPECT_EQ(r[i]["status"], "erratum");
  // and a simulation value: the energy density of eq. 144, 43.35 in the thesis and in our run, spoilt to 43.45
  const std::size_t j = entry(spoilt, "eq. 144", "sim/eq144/energy_density") + 1;
  ASSERT_EQ(spoilt["entries"][j]["printed"], "43.35");
  EXPECT_EQ(records()[j]["status"], "reproduced");
  spoilt["entries"][j]["printed"] = "43.45";
  EXPECT_EQ(judged_with(spoilt)[j]["status"], "differs");
}

TEST(ThesisStatus, CrossCheckCatchesSpoiltAverageAndPercentage) {
  // Table 7's z column: the printed average agrees with the mean of its 11 shifts; a spoilt average is an erratum
  json spoilt = printed();
  const std::size_t i = entry(spoilt, "Table 7, average, z-axis", "sim/table7/average/z");
  EXPECT_NE(records()[i]["status"], "erratum");
  spoilt["entries"][i]["printed"] = "0.760";
  // Table 10: the printed decrease of the mean overlap from 1e-6 (36.8 %), spoilt to 30.0
  const std::size_t j = entry(spoilt, "sec. 5.2.2", "sim/table10/w900/decrease");
  EXPECT_NE(records()[j]["status"], "erratum");
  spoilt["entries"][j]["printed"] = "30.0";
  const json r = judged_with(spoilt);
  EXPECT_EQ(r[i]["status"], "erratum");
  EXPECT_NE(r[i]["reason"].get<std::string>().find("the mean of the 11 printed shifts"), std::string::npos) << r[i]["reason"];
  EXPECT_EQ(r[j]["status"], "erratum");
  EXPECT_NE(r[j]["reason"].get<std::string>().find("100 (1 - printed mean / initial overlap)"), std::string::npos) << r[j]["reason"];
}

TEST(ThesisStatus, QuickRunsNeverJudgeAValueOfAnotherSize) {
  // only the quick Table 7 case (180 spheres): the thesis' 1584-sphere value is not judged by it
  json quick = json::array();
  for (const auto& c : results())
    if (c["name"] == "table7_moving_average_quick") quick.push_back(c);
  ASSERT_EQ(quick.size(), 1u);
  const json r = report::thesis_status(printed(), theory_doc(), theory::thesis_errata_notes(), quick);
  const std::size_t i = entry(printed(), "Table 7, shift no. 6, x-axis", "sim/table7/6/x");
  EXPECT_EQ(r[i]["ours"], "not computed");
  EXPECT_EQ(r[i]["status"], "differs");
  EXPECT_TRUE(records()[i]["ours"].is_number());  // the full run (1584 spheres) does judge it
}

TEST(ThesisStatus, PageListsCountsAndEveryErratumAndDiffers) {
  const auto page = report::thesis_status_page(records());
  const auto n = report::thesis_status_counts(records());
  EXPECT_NE(page.markdown.find("| erratum | " + std::to_string(n.at("erratum")) + " |"), std::string::npos);
  for (const auto& r : records())
    if (r["status"] == "erratum" || r["status"] == "differs")
      EXPECT_NE(page.markdown.find(r["quantity"].get<std::string>()), std::string::npos);
  EXPECT_NE(page.latex.find("\\begin{document}"), std::string::npos);
}

TEST(ThesisStatus, CommittedFileIsCurrent) {
  std::ifstream in(std::string(GRAINPROOF_SOURCE_DIR) + "/reports/data/thesis-status.json", std::ios::binary);
  ASSERT_TRUE(in) << "reports/data/thesis-status.json missing: run grainproof report";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), records().dump(1) + "\n") << "reports/data/thesis-status.json is stale: run `grainproof report` (script/run)";
}

TEST(ThesisStatus, MalformedPrintedFileIsRefused) {
  EXPECT_THROW(judged_with(json::object()), std::invalid_argument);
  json bad = printed();
  bad["entries"][0].erase("quantity");
  try {
    judged_with(bad);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("entry 1"), std::string::npos) << e.what();
  }
}

}  // namespace
