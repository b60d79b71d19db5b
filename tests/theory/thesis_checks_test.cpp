// The automatic check of the thesis' printed values, and the completeness of `grainproof theory --json`.
#include <gtest/gtest.h>

#include <set>

#include "theory/output/document.hpp"
#include "theory/output/thesis_checks.hpp"

using namespace grainproof::theory;
using nlohmann::json;

namespace {
const json& document() {
  static const json doc = theory_document();  // ~10 s: the exact tessellations of 10 subdivisions
  return doc;
}

json num(const std::string& exact, double value, const std::string& decimal) {
  return {{"exact", exact}, {"value", value}, {"decimal", decimal}};
}

json check_one(const json& theory, json entry, const json& notes = json::object()) {
  json printed{{"entries", json::array({entry})}};
  return check_thesis_values(theory, printed, notes).at(0);
}
}  // namespace

TEST(ThesisChecks, ExactFormsAreComparedExactly) {
  const json theory{{"x", num("sqrt(3)/6", 0.28867513459481287, "0.288675134594812882254574390251")}};
  EXPECT_EQ(check_one(theory, {{"where", "eq. 1"}, {"quantity", "x"}, {"printed", "1/(2*sqrt(3))"}})["status"], "confirmed");
  EXPECT_EQ(check_one(theory, {{"where", "eq. 1"}, {"quantity", "x"}, {"printed", "1/(2*sqrt(2))"}})["status"], "erratum");
}

TEST(ThesisChecks, PrintedDecimalsAgreeWithinOneUnitOfTheirLastDigit) {
  const json theory{{"x", num("sqrt(3)/6", 0.28867513459481287, "0.288675134594812882254574390251")}};
  auto status = [&](const std::string& p) {
    return check_one(theory, {{"where", "eq. 1"}, {"quantity", "x"}, {"printed", p}})["status"].get<std::string>();
  };
  EXPECT_EQ(status("0.28868"), "confirmed");  // rounded
  EXPECT_EQ(status("0.28867"), "confirmed");  // truncated
  EXPECT_EQ(status("0.28869"), "erratum");    // a wrong last digit
  EXPECT_EQ(status("0.2887"), "confirmed");
  EXPECT_EQ(status("0.289"), "confirmed");
  EXPECT_EQ(status("0.291"), "erratum");
}

TEST(ThesisChecks, VectorsMembersSetsAndUnknownPaths) {
  const json theory{
      {"v", json::array({num("1", 1, "1"), num("0", 0, "0")})},
      {"list", json::array({json::array({num("1", 1, "1"), num("0", 0, "0")}), json::array({num("0", 0, "0"), num("1", 1, "1")})})},
      {"names", json::array({"1-2-3-8", "1-3-4-8"})}};
  EXPECT_EQ(check_one(theory, {{"where", "eq. 2"}, {"quantity", "v"}, {"printed", {"1", nullptr}}})["status"], "confirmed");
  const auto bad = check_one(theory, {{"where", "eq. 2"}, {"quantity", "v"}, {"printed", {"1", "1"}}});
  EXPECT_EQ(bad["status"], "erratum");
  EXPECT_NE(bad["reason"].get<std::string>().find("[1]"), std::string::npos);  // names the differing component
  EXPECT_EQ(check_one(theory, {{"where", "T"}, {"quantity", "list"}, {"printed", {"0", "1"}}, {"match", "member"}})["status"], "confirmed");
  EXPECT_EQ(check_one(theory, {{"where", "T"}, {"quantity", "list"}, {"printed", {"1", "1"}}, {"match", "member"}})["status"], "erratum");
  EXPECT_EQ(check_one(theory, {{"where", "T"}, {"quantity", "names"}, {"printed", {"1-3-4-8", "1-2-3-8"}}, {"kind", "label"}})["status"],
            "confirmed");
  EXPECT_EQ(check_one(theory, {{"where", "T"}, {"quantity", "nothing/here"}, {"printed", "1"}})["status"], "unresolved");
  EXPECT_EQ(check_one(theory, {{"where", "T"}, {"quantity", "v"}, {"printed", {"1", "0", "0"}}})["status"], "unresolved");
}

TEST(ThesisChecks, ToleranceAndReasonsComeFromTheNotes) {
  const json theory{{"x", num("-80113785/1000000", -80.113785, "-80.113785")}};
  const json notes{{"eq. 142", {{"tolerance", {{"relative", "1e-4"}}}, {"reason", "fitted from rounded data"}}}};
  const auto r = check_one(theory, {{"where", "eq. 142"}, {"quantity", "x"}, {"printed", "-80.112"}}, notes);
  EXPECT_EQ(r["status"], "confirmed");
  EXPECT_EQ(r["comparison"], "tolerance");
  EXPECT_EQ(check_one(theory, {{"where", "eq. 142"}, {"quantity", "x"}, {"printed", "-80.112"}})["status"], "erratum");
}

TEST(TheoryDocument, HasEveryKeyTheIssueAsksFor) {
  for (const char* key : {"normals_A", "normals_B", "fabric_voigt", "emt_affine_voigt", "emt_relaxed_voigt", "emt_prestressed",
                          "internal_shift", "unit_cell_volume", "volume_fraction", "energy_density_coefficient", "voronoi_face_areas_A",
                          "contact_volumes_A", "dual_branch_A", "complementary_area", "space_cell_volume", "wall_counts", "thesis_checks"})
    EXPECT_TRUE(document().contains(key)) << key;
  EXPECT_EQ(document()["normals_A"].size(), 12u);
  EXPECT_EQ(document()["internal_shift"].size(), 3u);
  EXPECT_EQ(document()["internal_shift"][0].size(), 6u);
  EXPECT_EQ(document()["complementary_area"].size(), 15u);  // the 14 edges of Table 18 and 6-10 (after eq. 170)
}

TEST(TheoryDocument, EveryPrintedValueIsResolvedAndEveryErratumExplained) {
  std::set<std::string> used_notes;
  const auto& notes = thesis_errata_notes();
  int errata = 0;
  for (const auto& c : document()["thesis_checks"]) {
    const std::string where = c["where"], quantity = c["quantity"], status = c["status"];
    EXPECT_NE(status, "unresolved") << where << " " << quantity << ": " << c["reason"];
    if (status == "erratum" || c.value("comparison", "") == "tolerance") {
      ++errata;
      const std::string specific = where + " @ " + quantity;
      const bool explained = notes.contains(specific) || notes.contains(where);
      EXPECT_TRUE(explained) << "erratum without a recorded reason: " << where << " " << quantity;
      used_notes.insert(notes.contains(specific) ? specific : where);
    }
  }
  EXPECT_GT(errata, 0);
  for (const auto& [key, note] : notes.items()) EXPECT_TRUE(used_notes.count(key)) << "stale note (no erratum left): " << key;
}

TEST(TheoryDocument, HandWorkedStrainsWithExactVectorsReturnTheImposedStrain) {
  // Table 19's x-displacements are exactly affine (1e-6 = -eps_xx l for the 1-2 edge), so with the exact d and h
  // vectors eq. 21 and eq. 56 must return eps_xx exactly; with the printed Table 18 (d 9-10) they must not.
  const auto& h = document()["hand_worked"];
  const auto imposed = h["imposed_strain_xx"]["exact"];
  EXPECT_EQ(h["bagi_eq173"]["with_exact_vectors"][0][0]["exact"], imposed);
  EXPECT_EQ(h["satake_eq199"]["with_exact_vectors"][0][0]["exact"], imposed);
  EXPECT_EQ(h["bagi_eq173"]["with_exact_vectors"][0][1]["exact"], "0");
  EXPECT_NE(h["bagi_eq173"]["with_printed_vectors"][0][0]["exact"], imposed);
  EXPECT_NE(h["satake_eq199"]["with_printed_vectors"][0][0]["exact"], imposed);
}
