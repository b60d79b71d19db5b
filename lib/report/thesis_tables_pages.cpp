// Which thesis tables open which page, and where each cell's values come from. The rows and columns are read from
// the printed quantities (verify/thesis-printed.json, in file order), never typed in; only their headers are.
#include <cmath>
#include <functional>
#include <regex>
#include <tuple>
#include <algorithm>

#include "lib/report/results_json.hpp"
#include "lib/report/thesis_tables.hpp"
#include "lib/report/thesis_tables_detail.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::report {

namespace {

using namespace tables_detail;  // NOLINT: the cell finders
using nlohmann::json;

// The rows of a printed table: the keys <row> of the quantities <prefix><row><suffix> in file order, for which
// <prefix><row><suffix-or-/col> exists.
std::vector<std::string> printed_rows(const TableContext& cx, const std::string& prefix, const std::vector<std::string>& tails) {
  std::vector<std::string> rows;
  for (const auto& e : cx.entries) {
    const std::string q = e.value("quantity", "");
    if (q.rfind(prefix, 0) != 0) continue;
    for (const auto& tail : tails)
      if (q.size() > prefix.size() + tail.size() && q.compare(q.size() - tail.size(), tail.size(), tail) == 0) {
        const std::string row = q.substr(prefix.size(), q.size() - prefix.size() - tail.size());
        if (row.find('/') == std::string::npos && std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
      }
  }
  return rows;
}

using CellFn = std::function<ThesisCell(const std::string& row, std::size_t col)>;

ThesisTable grid(std::string caption, std::string units, std::string corner, std::vector<std::string> rows,
                 std::vector<std::string> columns, const CellFn& cell, std::function<std::string(const std::string&)> label = nullptr) {
  ThesisTable t;
  t.caption = std::move(caption), t.units = std::move(units), t.corner = std::move(corner), t.columns = std::move(columns);
  for (const auto& r : rows) {
    t.rows.push_back(label ? label(r) : r);
    std::vector<ThesisCell> cells;
    for (std::size_t j = 0; j < t.columns.size(); ++j) cells.push_back(cell(r, j));
    t.cells.push_back(std::move(cells));
  }
  return t;
}

std::string spaced_pair(const std::string& key) {  // "423-422" -> "423 422", as the thesis prints the contact
  std::string s = key;
  std::replace(s.begin(), s.end(), '-', ' ');
  return s;
}

// --- Table 7 -----------------------------------------------------------------------------------------------------
ThesisTable table7(const TableContext& cx) {
  constexpr long size = 1584;  // sec. 5.2.1: n = 12, p = 6, q = 6
  const std::vector<std::string> keys{"x", "y", "z", "diagonal"};
  const auto ideal = cx.theory_value("volume_fraction");
  const CellFn cell = [&](const std::string& row, std::size_t j) {
    const std::string path = "sim/table7/" + row + "/" + keys[j];
    if (row != "error") return cx.cell_of_printed(path, size);
    // the error row: 100 |average / (pi/(3 sqrt2)) - 1| of the average above it (the thesis' 0.7405, eq. 90)
    ThesisCell c = cx.printed_cell(path);
    const ThesisCell avg = cx.cell_of_printed("sim/table7/average/" + keys[j], size);
    if (avg.ours.empty() || !ideal) {
      c.note = avg.note.empty() ? "no exact volume fraction in the theory document" : avg.note;
      return c;
    }
    c.case_name = avg.case_name, c.observable = avg.observable, c.failed = avg.failed;
    c.ours_value = 100 * std::abs(avg.ours_value / *ideal - 1), c.ours = fmt6(c.ours_value);
    if (!avg.exact.empty()) {
      c.exact_value = 100 * std::abs(avg.exact_value / *ideal - 1), c.exact = fmt6(c.exact_value);
      c.deviation = fmt3(c.ours_value - c.exact_value);
    }
    return c;
  };
  ThesisTable t =
      grid("Table 7: volume fraction of the center sub-cell, moving-average method (1584-sphere wall packing)",
           "Volume fractions (dimensionless); the error row in %, 100 |average / 0.7405 - 1| (0.7405 = pi/(3 sqrt2), eq. 90) for the "
           "thesis and for ours alike. The third value of a cell is the reference each shift is checked against: the exact volume "
           "fraction of the periodic HCP with the overlaps (a center cell far from the walls), for the error row that reference's "
           "error. Deviation: grainproof - reference.",
           "shift no.", printed_rows(cx, "sim/table7/", {"/x"}), {"x-axis", "y-axis", "z-axis", "diagonally"}, cell);
  t.exact_name = "reference";
  return t;
}

// --- Table 14 and eqs. 148, 150, 151 ---------------------------------------------------------------------------------
ThesisTable table14(const TableContext& cx) {
  constexpr long size = 900;  // Table 13
  const std::string name = "table14_static_emt_W900";
  const std::vector<std::string> keys{"density", "N", "V_cell", "n1111", "n2222", "n3333", "max_deviation"};
  const CellFn cell = [&](const std::string& row, std::size_t j) {
    const std::string path = "sim/table14/" + row + "/" + keys[j];
    if (row != "0") return cx.cell_of_printed(path, size);
    // div. 0 is the whole box: the case's observables of division 0
    if (keys[j] == "density") return cx.cell_of_observable(path, name, size, "cell_fraction_d0");
    if (keys[j] == "max_deviation") return cx.cell_of_observable(path, name, size, "emt_corrected_deviation_d0", 100);
    if (keys[j] == "N" || keys[j] == "V_cell") {
      ThesisCell c = cx.printed_cell(path);
      c.note = keys[j] == "N" ? "the whole box holds every sphere: N is the case's input (900), not a measurement"
                              : "case " + name + " records no volume of division 0 (the whole box)";
      return c;
    }
    return cx.cell_of_printed(path, size);
  };
  return grid("Table 14: properties of the center sub-cell for several numbers of divisions per axis (900-sphere wall packing)",
              "dens.: volume fraction; N: spheres in the cell (fractional: a sphere counts with the part of its volume inside); "
              "V_cell in m^3; n_iiii: the diagonal of the average n n n n of one contact (comparable to eq. 150, no density "
              "correction), dimensionless; % dev.: the largest deviation of the single-sphere EMT from the theory in %, ours with "
              "the density correction (the case's emt_corrected_deviation). Exact: what the case checks each value against "
              "(the lattice fraction, the cell volume V0/(div+1)^3, the count from the measured fraction, eq. 79's entries). "
              "Deviation: grainproof - exact.",
              "div.", printed_rows(cx, "sim/table14/", {"/density"}), {"dens.", "N", "V_cell", "n_1111", "n_2222", "n_3333", "% dev."},
              cell);
}

// A 6 x 6 Voigt matrix of the thesis (order 11, 22, 33, 23, 13, 12; the lower triangle blank as printed).
ThesisTable voigt_matrix(const TableContext& cx, const std::string& quantity, std::string caption, std::string units,
                         const std::function<ThesisCell(std::size_t, std::size_t, ThesisCell)>& ours) {
  static const std::vector<std::string> voigt{"11", "22", "33", "23", "13", "12"};
  ThesisTable t;
  t.caption = std::move(caption), t.units = std::move(units), t.corner = "Voigt", t.columns = voigt;
  for (std::size_t i = 0; i < 6; ++i) {
    t.rows.push_back(voigt[i]);
    std::vector<ThesisCell> row;
    for (std::size_t j = 0; j < 6; ++j) {
      const std::string path = quantity + "/" + std::to_string(i) + "/" + std::to_string(j);
      ThesisCell c = cx.printed_cell(path);
      if (j < i) {  // blank in the thesis: the matrix is symmetric
        c.thesis_note = c.note = c.exact_note = "blank in the thesis (a symmetric matrix): see element [" + voigt[j] + "," + voigt[i] + "]";
      } else {
        c = ours(i, j, std::move(c));
      }
      row.push_back(std::move(c));
    }
    t.cells.push_back(std::move(row));
  }
  return t;
}

std::vector<ThesisTable> wall_static_emt(const TableContext& cx) {
  constexpr long size = 900;
  const std::string name = "table14_static_emt_W900";
  std::vector<ThesisTable> out;
  const auto diagonal = [&](const std::string& quantity, bool exact_from_fabric) {
    return [&cx, quantity, exact_from_fabric, name](std::size_t i, std::size_t j, ThesisCell c) {
      if (quantity == "sim/eq150" && i == j && i < 3) {  // eq. 150's diagonal is Table 14's div. 0
        ThesisCell d = cx.cell_of_printed("sim/table14/0/n" + std::string(4, static_cast<char>('1' + i)), size);
        d.thesis = c.thesis, d.thesis_note = c.thesis_note;
        return d;
      }
      c.note = quantity == "sim/eq150" ? "case " + name + " records only the diagonal n_1111, n_2222, n_3333 of the whole box"
                                       : "case " + name + " records no element of this matrix";
      if (exact_from_fabric)
        if (const auto v = cx.theory_value("fabric_voigt/" + std::to_string(i) + "/" + std::to_string(j)))
          c.exact_value = *v, c.exact = fmt6(*v);
      if (c.exact.empty()) c.exact_note = "the thesis compares this matrix with no exact one";
      return c;
    };
  };
  out.push_back(voigt_matrix(cx, "sim/eq148", "Eq. 148: the EMT C*/k of the 900-sphere wall packing from a static snapshot (TAV file)",
                             "C*_abcd = C_abcd / k (eq. 147) in 1/m; Voigt order 11, 22, 33, 23, 13, 12.", diagonal("sim/eq148", false)));
  ThesisTable t150 = voigt_matrix(cx, "sim/eq150", "Eq. 150: n n n n per contact from eq. 148 via eq. 149",
                                  "Dimensionless; Voigt order 11, 22, 33, 23, 13, 12. Exact: eq. 79 (the sum over the 12 contacts of "
                                  "a sphere of the ideal HCP), with which the thesis compares it; the diagonal of ours is Table 14's "
                                  "div. 0, checked against eq. 79 times the contact deficit of the wall packing.",
                                  diagonal("sim/eq150", true));
  out.push_back(t150);
  out.push_back(voigt_matrix(cx, "sim/eq151", "Eq. 151: eq. 150 with the density correction 0.7405/0.6408",
                             "Dimensionless; Voigt order 11, 22, 33, 23, 13, 12. Exact: eq. 79, as the thesis compares it.",
                             diagonal("sim/eq151", true)));
  return out;
}

// --- Eqs. 156, 158: the static periodic packing ----------------------------------------------------------------------
std::vector<ThesisTable> periodic_static_emt(const TableContext& cx) {
  constexpr long size = 1000;  // Table 15
  const std::string name = "emt_static_P1000";
  std::vector<ThesisTable> out;
  const auto from_ratio = [&cx, name](const std::string& quantity, const std::string& scale_observable, const std::string& exact_path) {
    return [&cx, name, quantity, scale_observable, exact_path](std::size_t i, std::size_t j, ThesisCell c) {
      const std::string path = quantity + "/" + std::to_string(i) + "/" + std::to_string(j);
      ThesisCell d = cx.cell_of_printed(path, size);
      if (!d.ours.empty()) return d;
      // every element in the printed units by the case's own ratio of its [1,1] element in both units
      const json* caze = cx.find_case(name, size);
      const json* unit = caze ? find_check(*caze, "emt_11_d0 / (k / l)") : nullptr;
      const json* scaled = caze ? find_check(*caze, scale_observable) : nullptr;
      const std::string obs = "emt_" + std::to_string(std::min(i, j) + 1) + std::to_string(std::max(i, j) + 1) + "_d0 / (k / l)";
      const json* ck = caze ? find_check(*caze, obs) : nullptr;
      const auto u = unit ? number_of(*unit, "simulated") : std::nullopt, s = scaled ? number_of(*scaled, "simulated") : std::nullopt;
      const auto ue = unit ? number_of(*unit, "exact_theory") : std::nullopt,
                 se = scaled ? number_of(*scaled, "exact_theory") : std::nullopt;
      const auto v = ck ? number_of(*ck, "simulated") : std::nullopt;
      std::optional<double> exact;
      if (ue && se && *ue != 0)
        if (const auto t = cx.theory_value(exact_path + "/" + std::to_string(i) + "/" + std::to_string(j))) exact = *t * *se / *ue;
      if (!caze) {
        c.note = "these results hold no run of case " + name + " at the thesis' size (" + size_text(size) + ")";
      } else if (!v || !u || !s || *u == 0) {
        c.note = "case " + name + " records no `" + obs + "`";
      } else {
        set_values(c, *caze, *ck, *v * *s / *u, exact, "no exact element");
        return c;
      }
      if (exact) c.exact_value = *exact, c.exact = fmt6(*exact);
      return c;
    };
  };
  out.push_back(voigt_matrix(cx, "sim/eq156", "Eq. 156: the EMT C*/k of the 1000-sphere periodic packing from a static snapshot",
                             "C*_abcd = C_abcd / k (eq. 147, the TAV file's convention) in 1/m; Voigt order 11, 22, 33, 23, 13, 12. "
                             "Ours: the measured EMT (eq. 74) in units of k/l times the case's ratio of its [1,1] element in both "
                             "units; exact: the affine EMT of the ideal HCP (eq. 74) in the same units.",
                             from_ratio("sim/eq156", "emt_11_d0 / (2 * k)", "emt_affine_voigt")));
  out.push_back(voigt_matrix(cx, "sim/eq158", "Eq. 158: n n n n per contact from eq. 156 via eq. 157",
                             "Dimensionless; Voigt order 11, 22, 33, 23, 13, 12. Exact: the affine EMT (eq. 74) in these units, "
                             "which is eq. 79.",
                             from_ratio("sim/eq158", "emt_11_d0 * 2 * cell_volume_d0 / (k * N * l^2)", "emt_affine_voigt")));
  return out;
}

// --- Eqs. 152, 155 and the periodic slopes: the EMT from several snapshots (sec. 5.2.4) -----------------------------
ThesisTable slopes(const TableContext& cx, const std::string& packing, long size, const std::string& caption, const std::string& units,
                   const std::string& observable_unit) {
  const std::vector<std::string> dirs{"x", "y", "z"};
  ThesisTable t;
  t.caption = caption, t.units = units, t.corner = "stress \\ compression", t.columns = {"x", "y", "z"};
  t.exact_name = "relaxed (exact)";
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string ii = std::string(2, static_cast<char>('1' + i));
    t.rows.push_back("sigma_" + ii);
    std::vector<ThesisCell> row;
    for (std::size_t j = 0; j < 3; ++j) {
      ThesisCell c = cx.cell_of_observable("", "emt_slopes_" + packing + "_" + dirs[j], size, "slope_" + ii + observable_unit);
      c.thesis_note = "the thesis' matrix is an image the text conversion does not hold";
      row.push_back(std::move(c));
    }
    t.cells.push_back(std::move(row));
  }
  return t;
}

// --- Tables 9, 11, 12: contact networks; Table 10: overlaps -----------------------------------------------------------
ThesisTable normals_table(const TableContext& cx, const std::string& prefix, const std::string& caption, long /*size*/,
                          const std::function<std::string(const std::string& compare_to)>& measured) {
  const CellFn cell = [&](const std::string& row, std::size_t k) {
    const std::string q = prefix + row + "/n";
    ThesisCell c = cx.printed_cell(q + "/" + std::to_string(k));
    const std::string to = cx.entry(q).value("compare_to", "");
    if (const auto v = to.empty() ? std::nullopt : cx.theory_value(to + "/" + std::to_string(k)))
      c.exact_value = *v, c.exact = fmt6(*v);
    else
      c.exact_note = "the printed file names no exact normal for this contact";
    c.note = measured(to);
    return c;
  };
  ThesisTable t = grid(caption,
                       "Components of the unit normal (dimensionless), in the thesis' row order (the other sphere, then the "
                       "sphere). Exact: the normal of eqs. 66-67 that the printed file pairs with the row.",
                       "Contact", printed_rows(cx, prefix, {"/n"}), {"n_1", "n_2", "n_3"}, cell, spaced_pair);
  return t;
}

std::vector<ThesisTable> contact_networks(const TableContext& cx) {
  std::vector<ThesisTable> out;
  // Table 9: the relaxed wall packing records each row's squared distance from its exact normal
  const json* t9 = cx.find_case("table9_contact_network_W900", 900);
  out.push_back(normals_table(cx, "sim/table9/", "Table 9: contact network of sphere no. 422, 900-sphere wall packing after relaxation",
                              900, [&](const std::string& to) -> std::string {
                                if (!t9) return "these results hold no run of case table9_contact_network_W900 at N = 900";
                                for (const auto& ck : detail::field(*t9, "checks"))
                                  if (detail::str(ck, "observable").find("theory('" + to + "/0')") != std::string::npos)
                                    if (const auto d = number_of(ck, "simulated"))
                                      return "case table9_contact_network_W900 records the distance |n - n_exact| = " +
                                             fmt3(std::sqrt(*d)) + " of this contact's normal, not its components";
                                return "case table9_contact_network_W900 records no distance for this contact";
                              }));
  // Tables 11, 12: the static periodic packing records the largest squared error of the sphere's normals
  const json* p = cx.find_case("tables11_12_contact_network_P1000", 1000);
  const auto sphere_error = [&](int layer_b) -> std::string {
    if (!p) return "these results hold no run of case tables11_12_contact_network_P1000 at N = 1000";
    const json& cks = detail::field(*p, "checks");
    for (std::size_t k = 0; k + 1 < cks.size(); ++k)
      if (detail::str(cks[k], "observable") == "sphere_layer_B" && number_of(cks[k], "simulated") == layer_b)
        if (const auto e = number_of(cks[k + 1], "simulated"))
          return "case tables11_12_contact_network_P1000 records the largest squared distance " + fmt3(*e) +
                 " of this sphere's normals from the exact ones, not the components";
    return "case tables11_12_contact_network_P1000 records no error for this sphere";
  };
  out.push_back(normals_table(cx, "sim/table11/", "Table 11: contact network of sphere no. 445 (layer A), 1000-sphere periodic packing",
                              1000, [&](const std::string&) { return sphere_error(0); }));
  out.push_back(normals_table(cx, "sim/table12/", "Table 12: contact network of sphere no. 545 (layer B), 1000-sphere periodic packing",
                              1000, [&](const std::string&) { return sphere_error(1); }));
  // Table 10: overlaps after relaxation, left (900 spheres) and right (3840 spheres)
  for (const auto& [key, n, what] :
       std::vector<std::tuple<std::string, long, std::string>>{{"w900", 900, "left: sphere no. 422 of the 900-sphere wall packing"},
                                                               {"w3840", 3840, "right: sphere no. 1466 of the 3840-sphere wall packing"}}) {
    const std::string prefix = "sim/table10/" + key + "/";
    const long size = n;  // a copy: the cell lambda captures it
    std::vector<std::string> rows;
    for (const auto& r : printed_rows(cx, prefix, {""}))
      if (r.find('-') != std::string::npos) rows.push_back(r);
    ThesisTable t = grid(
        "Table 10 (" + what + "): overlaps after relaxation",
        "Overlap in m. Exact: the initial overlap delta = 1e-6 m that an undisturbed lattice keeps (the case's reference; "
        "the relaxation changes it near the walls). Deviation: grainproof - exact.",
        "Contact", rows, {"overlap"},
        [&cx, prefix, size](const std::string& row, std::size_t) { return cx.cell_of_printed(prefix + row, size); }, spaced_pair);
    out.push_back(std::move(t));
  }
  return out;
}

// --- Table 23 and Table 19 ---------------------------------------------------------------------------------------------
ThesisTable table23(const TableContext& cx) {
  const std::vector<std::string> defs{"bagi", "bestfit", "satake"};
  static const std::regex size_of(R"(^[PW]_(\d+)_[xyz]$)");
  ThesisTable t =
      grid("Table 23: error in the strain estimation of the three definitions",
           "In %, in the thesis' sign: 1 - estimate/imposed (sec. 5.3.4; its P_1000_x row against eqs. 175, 190, 199 shows the sign). "
           "The cases' observables are estimate/imposed - 1 of the diagonal element of the compression direction on the thesis' center "
           "selection of spheres (sec. 5.3.2); they are shown here times -100. Exact or predicted: what the case checks the estimate "
           "against, in the same units (on the periodic rows the prediction for the center selection under the run's own field: "
           "its internal shift times the selection's lever, eqs. 21, 33, 56; the wall rows' from the measured slopes and the wall "
           "effect). Deviation: grainproof - exact, in percentage points.",
           "description HCP", printed_rows(cx, "sim/table23/", {"/bagi"}), {"Bagi", "Best-fit", "Satake"},
           [&](const std::string& row, std::size_t j) {
             std::smatch m;
             const long size = std::regex_match(row, m, size_of) ? std::stol(m[1]) : 0;
             return cx.cell_of_printed("sim/table23/" + row + "/" + defs[j], size, "_center");
           });
  t.exact_name = "exact/predicted";
  return t;
}

ThesisTable table19(const TableContext& cx) {
  const json* pred = theory::resolve_path(cx.theory, "table19_prediction/delta_u");
  const CellFn cell = [&](const std::string& edge, std::size_t k) {
    ThesisCell c = cx.printed_cell("sim/table19/" + edge + "/du/" + std::to_string(k));
    c.note = "no case records the displacements of the thesis' sphere pairs";
    if (pred && pred->is_array())
      for (const auto& r : *pred)
        if (r.value("edge", "") == edge && r.contains("delta_u") && k < r["delta_u"].size())
          if (const auto v = number_of(r["delta_u"][k], "decimal")) c.exact_value = *v, c.exact = fmt6(*v);
    if (c.exact.empty()) c.exact_note = "the theory document has no prediction for this pair";
    return c;
  };
  ThesisTable t = grid("Table 19: the relative displacement of neighbouring nodes (P_1000_x, t = 0.2)",
                       "Delta u^{mn} = u^m - u^n in m (the right wall moved inwards by 1e-5 m). Predicted: the relative displacement "
                       "of the pair under the imposed uniform field with the exact internal shift of the pre-stressed HCP "
                       "(theory table19_prediction).",
                       "vector (sim. spheres)", printed_rows(cx, "sim/table19/", {"/du"}), {"Delta u_1", "Delta u_2", "Delta u_3"}, cell,
                       [&](const std::string& edge) {
                         const json p = cx.printed_at("sim/table19/" + edge + "/pair");
                         return "Delta u^{" + edge + "}" + (p.is_string() ? " (" + p.get<std::string>() + ")" : "");
                       });
  t.exact_name = "predicted";
  return t;
}

}  // namespace

std::vector<ThesisTable> thesis_tables(const json& results, const std::string& page, const json& theory, const json& printed) {
  const TableContext cx(results, theory, printed);
  std::vector<ThesisTable> out;
  if (page == "table7") out.push_back(table7(cx));
  if (page == "table14") {
    out.push_back(table14(cx));
    for (auto& t : wall_static_emt(cx)) out.push_back(std::move(t));
  }
  if (page == "table23") out.push_back(table23(cx)), out.push_back(table19(cx));
  if (page == "contact-networks") out = contact_networks(cx);
  if (page == "emt-static") out = periodic_static_emt(cx);
  if (page == "emt-slopes") {
    out.push_back(slopes(cx, "W900", 900, "Eq. 152: the EMT from several snapshots, 900-sphere wall packing (Table 13)",
                         "The slope of each stress component against the imposed strain of the compression in x, y, z, in k/l "
                         "(the thesis' eq. 152 holds the first three entries of each column). Relaxed (exact): the relaxed modulus "
                         "of the pre-stressed ideal HCP, which a wall packing misses by its wall effect (the checks' reasons).",
                         " / (k / l)"));
    out.push_back(slopes(cx, "W3840", 3840, "Eq. 155: the EMT from several snapshots, 3840-sphere wall packing",
                         "As eq. 152, in k/l, for the 3840-sphere wall packing.", " / (k / l)"));
    out.push_back(slopes(cx, "P1000", 1000, "The EMT from several snapshots, 1000-sphere periodic packing (Table 15, sec. 5.2.4)",
                         "As eq. 152, in Pa (the slope of the stress against the strain), for the periodic packing.", ""));
  }
  return out;
}

}  // namespace grainproof::report
