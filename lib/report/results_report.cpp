#include "lib/report/results_report.hpp"
#include "lib/report/run_label.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <map>
#include <regex>
#include <set>
#include <stdexcept>

#include "lib/report/builder.hpp"
#include "lib/report/results_json.hpp"
#include "lib/report/thesis_tables.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::report {

using nlohmann::json;
using namespace detail;  // NOLINT: the shared field readers

std::string round_significant(const std::string& text, std::size_t digits) {
  std::size_t i = 0;
  std::string sign, mant;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) sign = text[i] == '-' ? "-" : "", ++i;
  long point = -1, exp10 = 0;
  for (; i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.'); ++i) {
    if (text[i] == '.') {
      if (point >= 0) return text;
      point = static_cast<long>(mant.size());
    } else {
      mant += text[i];
    }
  }
  if (mant.empty()) return text;
  if (i < text.size()) {
    if (text[i] != 'e' && text[i] != 'E') return text;
    try {
      std::size_t used = 0;
      exp10 = std::stol(text.substr(i + 1), &used);
      if (i + 1 + used != text.size()) return text;
    } catch (const std::exception&) {
      return text;
    }
  }
  if (point < 0) point = static_cast<long>(mant.size());
  const std::size_t lead = mant.find_first_not_of('0');
  if (lead == std::string::npos) return sign + "0";
  long e = point - static_cast<long>(lead) - 1 + exp10;  // value = d.ddd x 10^e
  std::string d = mant.substr(lead);
  if (d.size() > digits) {
    const bool up = d[digits] >= '5';
    d.resize(digits);
    if (up) {
      std::size_t k = digits;
      while (k > 0 && d[k - 1] == '9') d[--k] = '0';
      if (k == 0)
        d.insert(d.begin(), '1'), d.pop_back(), ++e;
      else
        ++d[k - 1];
    }
  }
  while (d.size() > 1 && d.back() == '0') d.pop_back();
  std::string out;
  if (e < -5 || e >= static_cast<long>(digits)) {
    out = d.substr(0, 1) + (d.size() > 1 ? "." + d.substr(1) : "");
    char buf[16];
    std::snprintf(buf, sizeof buf, "e%c%02ld", e < 0 ? '-' : '+', std::labs(e));
    out += buf;
  } else if (e < 0) {
    out = "0." + std::string(static_cast<std::size_t>(-e - 1), '0') + d;
  } else {
    const auto ip = static_cast<std::size_t>(e + 1);
    if (d.size() <= ip)
      out = d + std::string(ip - d.size(), '0');
    else
      out = d.substr(0, ip) + "." + d.substr(ip);
  }
  return sign + out;
}

namespace {

// Page titles and what each page is about; a page not listed here gets a generic title.
struct PageInfo {
  const char* page;
  const char* title;
  const char* intro;
};
const PageInfo page_info[] = {
    {"table6", "Table 6, Figs. 26-27: wall-packing volume fraction against N",
     "The volume fraction of the wall-bounded HCP for every packing size of Table 6 against the exact counting of "
     "eqs. 138-141, beside the thesis' trend line (eq. 142) and the large-N limit (sec. 5.2.1)."},
    {"table8", "Table 8, Fig. 28: periodic volume fraction",
     "The volume fraction of the periodic HCP for every size of Table 8: independent of N, equal to the exact "
     "sphere volume over box volume; the thesis' 0.7451 is marked where the theory shows it is an erratum."},
    {"table23", "Table 23: strain definitions against the imposed strain",
     "Bagi (eq. 21), best-fit (eqs. 30-33) and Satake (eq. 56) strains of the compressed packings, over all spheres "
     "and over the thesis' center selection, against the imposed strain."},
    {"emt-slopes", "Elastic moduli from stress-strain slopes (sec. 5.2.4)",
     "The slope of each stress component against the imposed strain of a periodic or wall-bounded compression, "
     "against the exact relaxed and affine moduli of the prestressed HCP; for the wall packings each check's "
     "reason names the wall effect it allows for. The study of error against run time is on its own page "
     "(error-vs-runtime)."},
    {"relaxation", "Relaxation of the wall packings (Figs. 29-30, Table 10)",
     "Kinetic-energy decay and potential-energy drop while the wall packing relaxes, force balance, the virial "
     "of the wall forces and the overlaps after relaxation."},
    {"energy-density", "Static periodic packing: energies (Figs. 31-32, eqs. 144-146)",
     "The potential energy density of the static periodic HCP against the exact coefficient, and its kinetic "
     "energy at round-off level."},
    {"contact-networks", "Contact networks (Tables 9-12)",
     "Contacts, normals and overlaps of single spheres after relaxation or in the static periodic packing, "
     "against the exact normals of eqs. 66-67."},
    {"stability", "Time-step stability limit",
     "Runs just below and just above the Velocity Verlet stability limit: the first runs, the second is refused "
     "or stopped with a clear error."},
    {"table7", "Table 7: moving average of the volume fraction",
     "The volume fraction of a center cell shifted 11 times along x, y, z and the diagonal of the wall packing, "
     "against the exact sphere volume inside each cell."},
    {"table14", "Table 14, eqs. 148-151: EMT from a static snapshot of the wall packing",
     "The elastic modulus tensor of the relaxed wall packing from one snapshot, the whole box and center "
     "sub-cells, with and without the density correction, against the affine theory."},
    {"emt-static", "Eqs. 156-158: EMT from a static snapshot of the periodic packing",
     "The elastic modulus tensor of the static periodic HCP from one snapshot (eq. 74 and the TAV form of eq. "
     "147) against the affine theory."},
    {"leave-out", "Leave out what a scene does not need",
     "Cases that ask for one observable only run only the stages it needs; the stages they left out are timed "
     "once, so the saving is reported."},
    {"stiff-extreme", "Stiff and extreme cases",
     "Stiffness, overlap and precision at the extremes: results in scaled units unchanged where the physics says "
     "so."},
};
const PageInfo* info_of(const std::string& page) {
  for (const auto& p : page_info)
    if (page == p.page) return &p;
  return nullptr;
}
std::string page_title(const std::string& page) {
  const PageInfo* p = info_of(page);
  return p ? p->title : "Validation results: " + page;
}

// The quantities a thesis formula reads from verify/thesis-printed.json: printed('...').
std::vector<std::string> printed_quantities(const std::string& formula) {
  static const std::regex re(R"(printed\('([^']*)'\))");
  std::vector<std::string> out;
  for (std::sregex_iterator it(formula.begin(), formula.end(), re), end; it != end; ++it) out.push_back((*it)[1].str());
  return out;
}

// The errata among these quantities, from the theory document's thesis_checks: "where: reason" each.
std::vector<std::string> errata_of(const json& theory, const std::string& formula) {
  std::vector<std::string> out;
  const json& checks = field(theory, "thesis_checks");
  if (!checks.is_array()) return out;
  for (const auto& q : printed_quantities(formula))
    for (const auto& c : checks)
      if (str(c, "quantity") == q && str(c, "status") == "erratum") {
        const std::string s = str(c, "where") + " (" + q + "): " + str(c, "reason");
        if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
      }
  return out;
}
// Whether the theory checks one of these quantities and confirms it.
bool confirmed_by_theory(const json& theory, const std::string& formula) {
  const json& checks = field(theory, "thesis_checks");
  if (!checks.is_array()) return false;
  for (const auto& q : printed_quantities(formula))
    for (const auto& c : checks)
      if (str(c, "quantity") == q && str(c, "status") == "confirmed") return true;
  return false;
}

// A check definition of a case: the same observable, reference, tolerance and thesis formula over its runs.
std::string definition_key(const json& ck) {
  return str(ck, "observable") + "\x1f" + str(ck, "reference") + "\x1f" + str(ck, "expect") + "\x1f" + g(num(ck, "tolerance"), 17) +
         "\x1f" + str(ck, "thesis_formula");
}
// Numbering "C<case>.<definition>" of the checks of the cases of a page.
struct Numbering {
  std::vector<std::vector<std::string>> keys;  // per case: its definition keys in order
  std::string operator()(std::size_t ci, const json& ck) {
    auto& k = keys[ci];
    const std::string key = definition_key(ck);
    auto it = std::find(k.begin(), k.end(), key);
    if (it == k.end()) k.push_back(key), it = k.end() - 1;
    return "C" + std::to_string(ci + 1) + "." + std::to_string(it - k.begin() + 1);
  }
};

std::string tolerance_text(const json& ck) {
  return std::string(str(ck, "expect") == "differ" ? "> " : "<= ") + g(num(ck, "tolerance"), 3) +
         (str(ck, "tolerance_kind") == "absolute" ? " abs" : " rel");
}

std::string stages_text(const json& run) {
  std::string s;
  for (const auto& st : field(run, "stages")) {
    if (!s.empty()) s += "; ";
    s += str(st, "name") + " " + g(num(st, "seconds"), 3) + " s";
    const double steps = num(st, "steps", 0);
    if (steps > 0) s += " (" + g(steps, 12) + " steps)";
  }
  return s;
}

// significant digits of the numbers in a results table: all of a double (17), a quad run's 36 cut to 21 --
// enough to show its agreement beyond double; the deviation column carries the rest
constexpr std::size_t table_digits = 21;

}  // namespace

json grainproof_results(const json& results) { return with_engines(results); }

std::vector<std::string> result_pages(const json& results) {
  if (!results.is_array())
    throw std::invalid_argument("results: expected the JSON array of `grainproof verify --json`, got a " +
                                std::string(results.type_name()));
  std::set<std::string> pages;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const json& c = results[i];
    if (!c.is_object() || !c.contains("name") || !c.contains("report") || !c["report"].is_string())
      throw std::invalid_argument("results[" + std::to_string(i) + "]: a case result needs the fields name and report (string)");
    const std::string p = c["report"].get<std::string>();
    if (p.empty() || p.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-_") != std::string::npos)
      throw std::invalid_argument("results[" + std::to_string(i) + "].report = '" + p +
                                  "': a page name is lower-case letters, digits, '-' and '_'");
    pages.insert(p);
  }
  return {pages.begin(), pages.end()};
}

namespace {

// The figures of a page: drawn ones referenced, the others explained.
void figures_section(ReportBuilder& r, const json& data, const json& figures) {
  if (!data["figures"].empty()) {
    r.heading(1, "Figures");
    for (const auto& f : data["figures"]) {
      const std::string id = f["id"].get<std::string>(), title = f["title"].get<std::string>();
      const json& st = field(figures, id.c_str());
      if (st.is_string() && st.get<std::string>() == "drawn")
        r.figure("figures/" + id + ".png", title);
      else
        r.paragraph("Figure not drawn (" + title +
                    "): " + (st.is_string() ? st.get<std::string>() : std::string("reports/plot.py was not run")) + ".");
    }
  }
}

// the results table: one row per observable, reference, run and N, with the double and quad runs side by side
void results_table(ReportBuilder& r, const std::vector<const json*>& cases, const json& theory) {
  struct Row {
    std::string key;
    std::vector<std::string> refs;
    std::map<std::string, std::pair<const json*, const json*>> by_precision;  // precision -> (case, check)
    std::string lammps, lammps_status;                                        // the same check on LAMMPS
  };
  bool has_lammps = false;
  for (const json* c : cases) has_lammps = has_lammps || field(*c, "lammps").is_object();
  std::vector<Row> rows;
  Numbering number{std::vector<std::vector<std::string>>(cases.size())};
  bool has_quad = false, has_mpfr = false;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const json& checks = field(*cases[ci], "checks");
    for (std::size_t k = 0; k < checks.size(); ++k) {
      const json& ck = checks[k];
      const json& run = run_of(*cases[ci], ck);
      const std::string prec = precision_of(*cases[ci], ck);
      has_quad = has_quad || prec == "quad", has_mpfr = has_mpfr || prec == "mpfr50";
      const std::string key =
          str(ck, "observable") + "\x1f" + str(ck, "reference") + "\x1f" + str(ck, "run") + "\x1f" + g(num(run, "N"), 12);
      auto it = std::find_if(rows.begin(), rows.end(), [&](const Row& w) { return w.key == key && !w.by_precision.count(prec); });
      if (it == rows.end()) rows.push_back({key, {}, {}, {}, {}}), it = rows.end() - 1;
      it->refs.push_back(number(ci, ck));
      it->by_precision[prec] = {cases[ci], &ck};
      const json& other = field(*cases[ci], "lammps");
      if (!other.is_object()) continue;
      const json& oc = field(other, "checks");
      if (!str(other, "not_run").empty()) {
        it->lammps_status = "not run";
      } else if (oc.is_array() && k < oc.size()) {
        it->lammps = round_significant(str(oc[k], "simulated"), table_digits);
        it->lammps_status = field(oc[k], "pass").is_boolean() && oc[k]["pass"].get<bool>() ? "pass" : "FAIL";
      } else {
        it->lammps_status = "FAIL (no result)";
      }
    }
  }
  if (!rows.empty()) {
    r.heading(2, "Results");
    std::vector<std::string> header{"#", "run", "N", "observable", "thesis (printed)", "grainproof (double)"};
    if (has_quad) header.push_back("grainproof (quad)");
    if (has_mpfr) header.push_back("grainproof (mpfr50)");
    if (has_lammps) header.push_back("LAMMPS (double)");
    for (const char* h : {"reference (exact theory, prediction or bound)", "deviation from the reference", "tolerance", "status"})
      header.push_back(h);
    if (has_lammps) header.push_back("LAMMPS status");
    std::vector<std::vector<std::string>> table;
    const std::vector<std::string> precisions{"double", "quad", "mpfr50"};
    for (const Row& w : rows) {
      const json* first = nullptr;  // the highest precision present gives the reference's digits
      const json* firstcase = nullptr;
      std::string thesis, dev, status, tol;
      bool all_pass = true;
      std::set<std::string> tolerances;
      for (const auto& p : precisions) {
        auto it = w.by_precision.find(p);
        if (it == w.by_precision.end()) continue;
        const json& ck = *it->second.second;
        first = &ck, firstcase = it->second.first;
        const std::string tag = w.by_precision.size() > 1 ? p.substr(0, 1) + " " : "";  // d, q, m
        const bool ok = field(ck, "pass").is_boolean() && ck["pass"].get<bool>();
        dev += (dev.empty() ? "" : ", ") + tag + g(num(ck, "deviation"), 3);
        tol += (tol.empty() ? "" : ", ") + tag + g(num(ck, "tolerance"), 3);
        tolerances.insert(tolerance_text(ck));
        status += (status.empty() ? "" : ", ") + tag + (ok ? "pass" : "FAIL");
        all_pass = all_pass && ok;
        if (thesis.empty() && ck.contains("thesis")) {
          thesis = g(num(ck, "thesis"), 6) + (ck.contains("thesis_minus_simulated_pp") ? " %" : "");
          const auto errata = errata_of(theory, str(ck, "thesis_formula"));
          if (!errata.empty())
            thesis += " (erratum)";
          else if (confirmed_by_theory(theory, str(ck, "thesis_formula")))
            thesis += " (confirmed)";
        }
      }
      const json& run = run_of(*firstcase, *first);
      std::string refs;
      for (const auto& s : w.refs) refs += (refs.empty() ? "" : ", ") + s;
      std::vector<std::string> row{refs, sized_run_label(str(*first, "run"), num(run, "N")), g(num(run, "N"), 12),
                                   "`" + str(*first, "observable") + "`", thesis};
      for (const auto& p : precisions) {
        if ((p == "quad" && !has_quad) || (p == "mpfr50" && !has_mpfr)) continue;
        auto it = w.by_precision.find(p);
        row.push_back(it == w.by_precision.end() ? "" : round_significant(str(*it->second.second, "simulated"), table_digits));
      }
      if (has_lammps) row.push_back(w.lammps_status == "not run" ? "not run" : w.lammps);
      // what the reference is: the exact theory, a prediction (computed for this run, e.g. a selection's strain under the
      // run's own field) or a bound (a check that cannot be sharper); a record without the field predates it: exact
      const std::string kind = first->value("reference_kind", std::string("exact"));
      row.push_back(round_significant(str(*first, "exact_theory"), table_digits) + (kind == "exact" ? "" : " (" + kind + ")"));
      row.push_back(dev + (str(*first, "tolerance_kind") == "absolute" ? " abs" : " rel"));
      row.push_back(tolerances.size() > 1 ? std::string(str(*first, "expect") == "differ" ? "> " : "<= ") + tol +
                                                (str(*first, "tolerance_kind") == "absolute" ? " abs" : " rel")
                                          : tolerance_text(*first));
      row.push_back(all_pass ? "pass" : status);
      if (has_lammps) row.push_back(w.lammps_status);
      table.push_back(row);
    }
    r.table(header, table);
  }
}

// One case: what it is, its runs and stages, and the reason of every tolerance.
void case_section(ReportBuilder& r, const std::vector<const json*>& cases, std::size_t ci, const json& theory) {
  const json& c = *cases[ci];
  r.heading(2, "C" + std::to_string(ci + 1) + ". " + str(c, "title"));
  std::string labels;
  for (const auto& l : field(c, "labels")) labels += (labels.empty() ? "" : ", ") + l.get<std::string>();
  const bool pass = field(c, "pass").is_boolean() && c["pass"].get<bool>();
  std::vector<std::string> items{
      "case `" + str(c, "name") + "` (labels: " + labels + "): " + (pass ? "PASS" : "FAIL") + " in " + g(num(c, "seconds"), 3) + " s",
      "thesis: " + str(c, "where")};
  if (!str(c, "failure").empty()) items.push_back("failure: " + str(c, "failure"));
  if (const json& other = field(c, "lammps"); other.is_object()) {
    const bool opass = field(other, "pass").is_boolean() && other["pass"].get<bool>();
    std::string s = "LAMMPS: ";
    if (!str(other, "not_run").empty())
      s += "not run: " + str(other, "not_run");
    else
      s += std::string(opass ? "PASS" : "FAIL") + " in " + g(num(other, "seconds"), 3) + " s" +
           (str(other, "failure").empty() ? "" : "; failure: " + str(other, "failure"));
    const json& pt = field(other, "parting");
    if (field(pt, "parts").is_boolean() && pt["parts"].get<bool>())
      s += "; " + str(pt, "text");
    else if (str(other, "not_run").empty() && std::isfinite(num(pt, "largest_difference")) && !str(pt, "largest_at").empty())
      s += "; largest difference from grainproof " + g(num(pt, "largest_difference"), 3) + " (`" + str(pt, "largest_at") + "`)";
    items.push_back(s);
    if (str(other, "not_run").empty())
      for (const auto& cause : field(other, "known_differences"))
        items.push_back("known difference from grainproof: " + cause.get<std::string>());
  }
  r.bullets(items);
  std::vector<std::vector<std::string>> runs;
  std::vector<std::string> stages;  // as a list: too long for a table cell of the LaTeX rendering
  for (const auto& run : field(c, "runs")) {
    std::string saved;
    if (run.contains("saving_seconds")) saved = g(num(run, "saving_seconds"), 3) + " s (" + g(num(run, "saving_steps"), 12) + " steps)";
    runs.push_back({sized_run_label(str(run, "label"), num(run, "N")), str(run, "precision"), g(num(run, "N"), 12),
                    g(num(run, "steps"), 12), g(num(run, "dt"), 4), g(num(run, "seconds"), 3), saved,
                    str(run, "error").empty() ? "" : "yes"});
    std::string st = sized_run_label(str(run, "label"), num(run, "N")) + ": " + stages_text(run);
    if (!str(run, "error").empty()) st += ". Refused/stopped: " + str(run, "error");
    stages.push_back(st);
  }
  if (!runs.empty()) {
    r.table({"run", "precision", "N", "steps", "dt (s)", "time (s)", "left out (timed once)", "refused/stopped"}, runs);
    r.paragraph("Stages of each run (seconds):");
    r.bullets(stages);
  }
  std::vector<std::string> notes;
  std::set<std::string> seen;
  Numbering local{std::vector<std::vector<std::string>>(cases.size())};
  for (const auto& ck : field(c, "checks")) {
    const std::string id = local(ci, ck);
    if (!seen.insert(id).second) continue;
    std::string s = id + ": `" + str(ck, "observable") + "` against `" + str(ck, "reference") + "`, |deviation| " + tolerance_text(ck) +
                    ". " + str(ck, "reason");
    if (ck.contains("thesis")) {
      s += ". Thesis: `" + str(ck, "thesis_formula") + "`";
      if (std::isfinite(num(ck, "thesis_vs_simulated"))) s += ", relative to grainproof " + g(num(ck, "thesis_vs_simulated"), 3);
      if (std::isfinite(num(ck, "thesis_vs_theory"))) s += ", relative to the theory " + g(num(ck, "thesis_vs_theory"), 3);
      if (ck.contains("thesis_minus_simulated_pp"))
        s += " (a deviation in %; printed minus ours " + g(num(ck, "thesis_minus_simulated_pp"), 3) + " percentage points)";
      for (const auto& e : errata_of(theory, str(ck, "thesis_formula"))) s += ". Erratum of the thesis, " + e;
    }
    if (!str(ck, "note").empty()) s += ". " + str(ck, "note");
    notes.push_back(s);
  }
  if (!notes.empty()) {
    r.paragraph("Checks, their tolerances and why:");
    r.bullets(notes);
  }
}

}  // namespace

Page results_page(const json& results_in, const std::string& page, const json& theory, const json& figures) {
  const json results = with_engines(results_in);
  Page out;
  out.title = page_title(page);
  ReportBuilder r(out.title);
  const auto cases = cases_of(results, page);
  const PageInfo* info = info_of(page);
  int passed = 0;
  for (const json* c : cases) passed += field(*c, "pass").is_boolean() && (*c)["pass"].get<bool>();
  r.paragraph(std::string(info ? info->intro : "Results of the validation cases that name this page.") + " " + std::to_string(passed) +
              " of " + std::to_string(cases.size()) + " cases passed.");
  r.paragraph(
      "Generated by `grainproof report` from the results of `grainproof verify --json`. A check fails only when "
      "grainproof and its reference disagree beyond the tolerance. The reference is the exact theory, or a prediction "
      "(computed exactly for the run, e.g. a selection's strain under the run's own field, marked (prediction)), or a "
      "bound where no sharper check exists (marked (bound)); the thesis' printed value is shown beside it and "
      "never judged. A printed value the exact theory shows to be wrong is marked erratum, with the reason "
      "(theory/thesis-errata.json). Deviations are (grainproof - theory)/|theory| (rel) or grainproof - theory (abs), "
      "evaluated in the run's precision.");

  bool has_lammps = false;
  for (const json* c : cases) has_lammps = has_lammps || field(*c, "lammps").is_object();
  if (has_lammps) {
    r.paragraph(
        "Engines: the LAMMPS column is the same case run on LAMMPS (`grainproof verify --engine lammps`: the scene exported with "
        "`grainproof export lammps`, run with `mpirun -np N lmp`, its dumps imported) and judged by the same observables, exact "
        "references and tolerances as grainproof's own run. A case LAMMPS cannot run says why; where LAMMPS fails a case grainproof "
        "passes, the case says where they part and the known causes.");
  } else {  // from the results alone: the page does not depend on the machine that writes it
    r.paragraph(
        "Engines: grainproof only. These results hold no LAMMPS runs: `grainproof verify --engine lammps --json` (where LAMMPS is "
        "installed: `GRAINPROOF_WITH_LAMMPS=1 script/bootstrap`) gives them, side by side with grainproof's.");
  }
  // the thesis' tables in the thesis' layout first, then the figures, then every check in the appendix
  for (const auto& t : thesis_tables(results, page, theory, theory::thesis_printed_values())) render_thesis_table(r, t);
  figures_section(r, page_data(results, page, theory), figures);
  r.heading(1, "Appendix: the checks");
  r.paragraph("Every check of the cases of this page, as `grainproof verify` judged it; the tables above show the ones the thesis prints.");
  results_table(r, cases, theory);
  for (std::size_t ci = 0; ci < cases.size(); ++ci) case_section(r, cases, ci, theory);
  out.markdown = r.markdown();
  out.latex = r.latex();
  return out;
}

Page index_page(const std::vector<IndexEntry>& entries) {
  Page out;
  out.title = "grainproof reports";
  ReportBuilder md(out.title), tex(out.title);
  const std::string intro =
      "Every thesis table and figure reproduced by grainproof beside the exact theory. Regenerated from nothing by "
      "`script/run` (the full label) or `script/run --quick` (the quick label): `grainproof theory`, then "
      "`grainproof verify --json`, then `grainproof report`. Each page exists as Markdown (.md) and LaTeX (.tex).";
  md.paragraph(intro), tex.paragraph(intro);
  std::vector<std::vector<std::string>> rows_md, rows_tex;
  for (const auto& e : entries) {
    const std::string cases = e.cases < 0 ? "" : std::to_string(e.passed) + " of " + std::to_string(e.cases) + " passed";
    rows_md.push_back({"[" + e.name + "](" + e.name + ".md)", e.title, cases});
    rows_tex.push_back({e.name + ".tex", e.title, cases});
  }
  md.table({"page", "title", "cases"}, rows_md);
  tex.table({"page", "title", "cases"}, rows_tex);
  out.markdown = md.markdown();
  out.latex = tex.latex();
  return out;
}

std::string markdown_title(const std::string& text) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::string line = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (line.rfind("# ", 0) == 0) return line.substr(2);
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  return "";
}

}  // namespace grainproof::report
