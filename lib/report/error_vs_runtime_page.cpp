// reports/error-vs-runtime: the error of four observables against their run time (studies/error_vs_runtime).
#include <algorithm>

#include "lib/report/builder.hpp"
#include "lib/report/number_format.hpp"
#include "lib/report/study_pages.hpp"

namespace grainproof::report {

using nlohmann::json;

namespace {

// "N=48 double t_c/50 T=0.004 s strain=1.5e-06": one setting of the grid
std::string setting_label(const json& s) {
  return "N=" + std::to_string(s["N"].get<long long>()) + " " + s["precision"].get<std::string>() + " t_c/" +
         std::to_string(s["dt_div"].get<int>()) + " T=" + fmt("%g", s["period"].get<double>()) +
         " s strain=" + fmt("%.1e", s["strain"].get<double>());
}

// The row of the smallest time whose error is <= target (nullptr: none reaches it).
const json* cheapest(const json& rows, const std::string& key, double target) {
  const json* best = nullptr;
  for (const auto& r : rows)
    if (r["errors"][key].get<double>() <= target && (!best || r["seconds"][key].get<double>() < (*best)["seconds"][key].get<double>()))
      best = &r;
  return best;
}

std::string error_text(double x) { return x == 0 ? "0" : fmt("%.2e", x); }

void intro(ReportBuilder& r, const json& data) {
  const json& meta = data["meta"];
  const std::string scene = meta["scene"].get<std::string>();
  r.paragraph(
      "The periodic compression of the HCP (scene `" + scene + "`, eq. 119 on x+, Table 15 material, overlap " +
      fmt("%g", meta["overlap"].get<double>()) +
      " m), measured with `grainproof verify` by `studies/error_vs_runtime/error_vs_runtime.py` and written by `grainproof report`. "
      "Each observable against its exact prediction:");
  r.bullets(
      {"**C11**: the stress-strain slope `slope_11` (eq. 11, least squares over the loading half period) against "
       "the relaxed Cauchy tangent of the pre-stressed crystal, `theory('emt_prestressed/stress_strain_relaxed_voigt/0/0')`;",
       "**Bagi** (eq. 21) and **Satake** (eq. 56) strain `e_11` over all spheres against the imposed strain;",
       "**best-fit** (eqs. 30-33) against the exact `E (1 + S_11 lever_1)`, S the internal shift."});
  r.paragraph(
      "Time = the runner's stages that produce the observable (engine setup + dynamics, and for a strain its "
      "tessellation or fit); scene parsing and the exact theory are left out. dt = t_c/r (eq. 117) is shortened "
      "by less than half a step over the run so that the loading half period is a whole number of steps (the "
      "reference `strain_imposed` is the boundary motion at exactly the half period; a run that stops up to "
      "dt/2 short of it sees (pi tau/T)^2 less: 4e-7 at t_c/10, T = 4 ms). One axis is varied at a time "
      "around the base setting " +
      setting_label(meta["base"]) + ", plus combinations aimed at 1e-6.");
  r.paragraph("Grid `" + meta["grid"].get<std::string>() + "`: " + std::to_string(data["rows"].size()) + " settings in " +
              fmt("%.0f", meta["seconds"].get<double>()) + " s wall-clock on " + meta["machine"].get<std::string>() + "; load before: `" +
              meta["uptime_before"].get<std::string>() + "`, after: `" + meta["uptime_after"].get<std::string>() +
              "` (a shared 2-core machine: times are upper bounds on a quiet one).");
  r.figure("error-vs-runtime.png", "error against run time");
}

void recommendation(ReportBuilder& r, const json& data) {
  r.heading(1, "Recommendation");
  std::vector<std::vector<std::string>> rows;
  for (const auto& o : data["observables"]) {
    const std::string key = o["key"].get<std::string>();
    std::vector<std::string> row{key};
    for (double t : {1e-3, 1e-6}) {
      const json* c = cheapest(data["rows"], key, t);
      if (c)
        row.push_back(setting_label(*c)), row.push_back(fmt("%.3g", (*c)["seconds"][key].get<double>()));
      else
        row.push_back("not reached in this grid"), row.push_back("-");
    }
    rows.push_back(row);
  }
  r.table({"observable", "cheapest setting to 1e-3", "time (s)", "cheapest setting to 1e-6", "time (s)"}, rows);
  if (data.contains("discussion") && data["discussion"].is_string() && !data["discussion"].get<std::string>().empty())
    r.paragraph(data["discussion"].get<std::string>());
}

void observable_tables(ReportBuilder& r, const json& data) {
  for (const auto& o : data["observables"]) {
    const std::string key = o["key"].get<std::string>();
    r.heading(1, key + ": `" + o["observable"].get<std::string>() + "` against `" + o["reference"].get<std::string>() + "`");
    std::vector<const json*> sorted;
    for (const auto& row : data["rows"]) sorted.push_back(&row);
    std::stable_sort(sorted.begin(), sorted.end(),
                     [&](const json* a, const json* b) { return (*a)["seconds"][key].get<double>() < (*b)["seconds"][key].get<double>(); });
    std::vector<std::vector<std::string>> rows;
    for (const json* p : sorted) {
      const json& s = *p;
      rows.push_back({std::to_string(s["N"].get<long long>()), s["precision"].get<std::string>(),
                      "t_c/" + std::to_string(s["dt_div"].get<int>()), fmt("%g", s["period"].get<double>()),
                      fmt("%.1e", s["strain"].get<double>()), std::to_string(s["steps"].get<long long>()),
                      error_text(s["errors"][key].get<double>()), fmt("%.3g", s["seconds"][key].get<double>())});
    }
    r.table({"N", "precision", "dt", "period (s)", "strain", "steps", "relative error", "time (s)"}, rows);
  }
}

}  // namespace

Page error_vs_runtime_page(const json& data) {
  Page out;
  out.title = "Error against run time";
  ReportBuilder r(out.title);
  intro(r, data);
  recommendation(r, data);
  observable_tables(r, data);
  r.heading(1, "How to run");
  r.code(
      {"/usr/bin/python3 studies/error_vs_runtime/error_vs_runtime.py --grainproof build/release/lib/cli/grainproof            # this grid",
       "/usr/bin/python3 studies/error_vs_runtime/error_vs_runtime.py --grainproof build/release/lib/cli/grainproof --grid full  # the "
       "product",
       "build/release/lib/cli/grainproof report --results reports/data/verify.json --out reports                           # the page"});
  r.paragraph(
      "The full grid is the product N in {48, 384, 3000, 64000} x {double, quad, mpfr50} x t_c/{10, 20, 50, 100, 200} x "
      "period {0.001, 0.004, 0.016, 0.064} s x strain {1.5e-6, 1.5e-8} (480 settings; mpfr50 at N = 64000 and "
      "period 0.064 s alone is ~ 1e10 particle-steps, days on 2 cores): run it on a larger machine or restrict it.");
  out.markdown = r.markdown();
  out.latex = r.latex();
  return out;
}

}  // namespace grainproof::report
