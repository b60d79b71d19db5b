// reports/scale-walls, second half: size dependence, why the axes differ, and the cost on one machine.
#include <algorithm>
#include <cmath>

#include "lib/report/builder.hpp"
#include "lib/report/number_format.hpp"
#include "lib/report/scale_walls_model.hpp"
#include "lib/report/scale_walls_sections.hpp"

namespace grainproof::report::scale {

namespace {
std::string pct(double x) { return percent(x, 2); }
std::string two_text(const SizeFit& f) { return f.two ? fmt("%+.4f", (*f.two)[0]) + " " + fmt("%+.3f", (*f.two)[1]) + "/n" : "-"; }
std::string three_text(const SizeFit& f) {
  return f.three ? fmt("%+.4f", (*f.three)[0]) + " " + fmt("%+.3f", (*f.three)[1]) + "/n " + fmt("%+.2f", (*f.three)[2]) + "/n^2" : "-";
}

void size_limits(ReportBuilder& r, const Data& d) {
  std::map<std::string, SizeFit> sf;
  for (const auto& ax : all_axes)
    if (d.srows.at(ax).size() >= 3) sf[ax] = size_fits(n_dev(d.srows.at(ax)));
  if (sf.empty()) return;
  std::vector<std::string> lim, dem_sizes, dem_runs;
  double spread = 0;
  const int nd = d.st.sizes.back()[0];
  for (const auto& [ax, f] : sf) {
    lim.push_back(ax + " " + pct((*f.three)[0]) + " (" + pct((*f.two)[0]) + ")");
    spread = std::max(spread, std::abs((*f.two)[0] - (*f.three)[0]));
    std::vector<StaticRow> small;
    for (const auto& v : d.srows.at(ax))
      if (v.n <= nd) small.push_back(v);
    const SizeFit g = size_fits(n_dev(small));
    if (g.three) dem_sizes.push_back(ax + " " + pct((*g.three)[0]));
  }
  for (const auto& ax : d.axes)
    if (d.fits.count(ax) && d.fits.at(ax).three)
      dem_runs.push_back(ax + " " + pct((*d.fits.at(ax).three)[0]) + " (n <= " + std::to_string(d.rows.at(ax).back().n) + ")");
  r.paragraph(
      "Its limits n -> infinity, three-point (two-point): " + join(lim, ", ") +
      ": the wall packings tend to the theory's C_aa, to within the " + fmt("%.1f", 100 * spread) +
      " % by which the two fits differ (the C/n^2 term is not small at n ~ 50). Fitted at the DEM sizes only (n <= " + std::to_string(nd) +
      "), the static values give " + join(dem_sizes, ", ") + " (three-point; the DEM runs: " + join(dem_runs, ", ") +
      "): the extrapolated limits move toward the theory as bigger packings "
      "enter, as they do when the theory is the limit and the fits' higher orders are still at work.");
}
}  // namespace

void size_section(ReportBuilder& r, const Data& d) {
  r.heading(1, "Size dependence, per axis");
  r.paragraph(
      "A boundary layer of fixed thickness gives dev ~ A/n (+ C/n^2 from the edges), n spheres a row "
      "(the packings here have p = q = n/2, so n/L_a is the same for every size and axis).");
  std::vector<std::vector<std::string>> t;
  auto add = [&](const std::string& ax, const std::string& label, const std::vector<std::pair<int, double>>& nd) {
    if (nd.empty()) return;
    const SizeFit f = size_fits(nd);
    std::vector<std::string> ns;
    for (const auto& [n, dev] : nd) ns.push_back(std::to_string(n));
    t.push_back({ax, label + " (n = " + join(ns, ", ") + ")", pct(nd.back().second) + " (n = " + std::to_string(nd.back().first) + ")",
                 two_text(f), f.two ? percent((*f.two)[0], 1) : "-", three_text(f), f.three ? percent((*f.three)[0], 1) : "-"});
  };
  for (const auto& ax : d.axes) {
    add(ax, "DEM", n_dev(d.rows.at(ax)));
    add(ax, "static", n_dev(d.srows.at(ax)));
  }
  r.table({"axis", "data", "dev at the biggest n", "two biggest: dev = B + A/n", "B (n -> infinity)",
           "three biggest: B + A/n + C/n^2 (exact)", "B"},
          t);
  if (d.fits.count("x") && d.fits.at("x").two) {
    const auto [B, A] = *d.fits.at("x").two;
    std::string s = "By the two-point law of x, a packing of 50,000 spheres (n ~ 37, the thesis' wish) would still be " +
                    fmt("%+.0f", 100 * (B + A / 37)) + " % off in C11.";
    if (!d.srows.at("x").empty()) {
      const StaticRow& last = d.srows.at("x").back();
      const double N = last.j.at("N").get<double>();
      s += " The static solve reaches n = " + std::to_string(last.n) + " (N = " + std::to_string(last.j.at("N").get<long long>()) + ")";
      if (last.j.contains("size_cpu_s")) s += " in " + fmt("%.0f", last.j["size_cpu_s"].get<double>()) + " s of CPU for the three axes";
      s += ", where the DEM runs would take " + fmt("%.0f", dem_hours(N, d.big) * 60) + " min of one core per axis (last section).";
    }
    r.paragraph(s);
  }
  size_limits(r, d);
}

}  // namespace grainproof::report::scale
