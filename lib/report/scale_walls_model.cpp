#include "lib/report/scale_walls_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lib/math/line_fit.hpp"
#include "theory/output/packing_document.hpp"

namespace grainproof::report::scale {

using nlohmann::json;

Study study_of(const json& j) {
  Study s{j.at("period").get<double>(),     j.at("amplitude").get<double>(), j.at("radius").get<double>(),
          j.at("overlap").get<double>(),    j.at("stiffness").get<double>(), j.at("density").get<double>(),
          j.at("stiff_wall").get<double>(), j.at("samples").get<int>(),      {}};
  for (const auto& z : j.at("sizes")) s.sizes.push_back({z[0].get<int>(), z[1].get<int>(), z[2].get<int>()});
  return s;
}

Row analyse(const ScaleRun& run, const Study& st, double theory_caa) {
  const json &s = run.summary, &tm = run.timing, &ser = s.at("series");
  Row r;
  r.axis = run.axis;
  r.ia = run.axis == "x" ? 0 : run.axis == "y" ? 1 : 2;
  const double t0 = s.at("relaxed_at").get<double>();
  std::vector<double> xs, ys;
  std::optional<double> L0;
  const std::size_t m = std::min({ser.at("time").size(), ser.at("box").size(), ser.at("stress").size()});
  for (std::size_t k = 0; k < m; ++k) {
    const double t = ser["time"][k].get<double>(), tau = t - t0;
    const json& sk = ser["stress"][k];
    if (tau < -1e-12) {
      Stress p;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) p[a][b] = sk[a][b].get<double>();
      r.pre = {t, p};
      continue;
    }
    if (tau > st.period / 2 + 1e-9) continue;
    const json& box = ser["box"][k];
    const double L = box["high"][r.ia].get<double>() - box["low"][r.ia].get<double>();
    if (!L0) L0 = L;
    xs.push_back((L - *L0) / *L0);               // eps_aa (negative: compression)
    ys.push_back(sk[r.ia][r.ia].get<double>());  // sigma_aa, tension positive (eq. 11)
  }
  const auto f = math::fit_line(xs, ys);
  const double l = st.branch(), K = st.stiffness;
  r.caa = f.slope;
  r.caa_kl = f.slope * l / K;
  r.se_kl = f.slope_stderr * l / K;
  r.dev = r.caa_kl / theory_caa - 1;
  r.N = s.at("N").get<long long>();
  r.steps = s.at("steps").get<long long>();
  r.n = tm.at("n").get<int>(), r.p = tm.at("p").get<int>(), r.q = tm.at("q").get<int>();
  r.wall_s = tm.at("wall_s").get<double>(), r.cpu_s = tm.at("cpu_s").get<double>();
  const double rss_kb = tm.at("max_rss_kb").get<double>(), N = static_cast<double>(r.N), steps = static_cast<double>(r.steps);
  r.rss_mb = rss_kb / 1024;
  r.pss = N * steps / r.wall_s;
  r.pss_cpu = N * steps / r.cpu_s;
  r.bytes_per_sphere = rss_kb * 1024 / N;
  r.load = tm.at("load_before")[0].get<double>(), r.load_after = tm.at("load_after")[0].get<double>();
  // E_kin at the end of the relaxation against the elastic work of the loading, sigma eps V / 2
  for (std::size_t k = 0; k < ser.at("kinetic_energy").size() && k < ser["time"].size(); ++k)
    if (ser["time"][k].get<double>() >= t0 - 1e-12) {
      r.ek_relax = ser["kinetic_energy"][k].get<double>();
      break;
    }
  r.work = std::abs(r.caa * (xs.back() * xs.back()) / 2 * s.at("volume").get<double>());
  r.L = *L0;
  r.phi = s.at("volume_fraction").get<double>();
  return r;
}

Statics load_static(const json& statics, const json& relaxed) {
  Statics out;
  if (!statics.is_array()) return out;
  for (const auto& j : statics) {
    StaticRow s{j, j.at("axis").get<std::string>(), j.at("n").get<int>(), j.at("wall_k_over_k").get<double>(), j.at("caa_kl").get<double>(),
                0};
    const int i = s.axis == "x" ? 0 : s.axis == "y" ? 1 : 2;
    s.dev = s.caa_kl / relaxed[i][i]["value"].get<double>() - 1;
    out.insert_or_assign({s.axis, s.n, s.wall_k_over_k}, s);
  }
  return out;
}

namespace {
double det3(const std::array<std::array<double, 3>, 3>& m) {
  return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
          m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]));
}
}  // namespace

SizeFit size_fits(const std::vector<std::pair<int, double>>& rows) {
  SizeFit out;
  const std::size_t m = rows.size();
  if (m >= 2) {
    const auto &r1 = rows[m - 2], &r2 = rows[m - 1];
    const double A = (r2.second - r1.second) / (1.0 / r2.first - 1.0 / r1.first);
    out.two = std::array<double, 2>{r2.second - A / r2.first, A};
  }
  if (m >= 3) {  // exactly determined: Cramer's rule on the three biggest
    std::array<std::array<double, 3>, 3> M;
    std::array<double, 3> y, sol;
    for (std::size_t i = 0; i < 3; ++i) {
      const double n = rows[m - 3 + i].first;
      M[i] = {1.0, 1.0 / n, 1.0 / std::pow(n, 2)};
      y[i] = rows[m - 3 + i].second;
    }
    const double D = det3(M);
    for (std::size_t c = 0; c < 3; ++c) {
      auto Mc = M;
      for (std::size_t i = 0; i < 3; ++i) Mc[i][c] = y[i];
      sol[c] = det3(Mc) / D;
    }
    out.three = sol;
  }
  return out;
}

Transit quasi_static(const Study& st, double L, double c_kl, double phi) {
  // elastic transit of L against the eq. 119 half period: c = sqrt(C/(rho phi)), round trips 2L/c in T/2,
  // inertial correction (omega L/c)^2/12 of the volume-averaged stress
  const double c = std::sqrt(c_kl * st.stiffness / st.branch() / (st.density * phi));
  const double pi = std::acos(-1.0);
  return {c, st.period / 2 / (2 * L / c), std::pow(2 * pi / st.period * L / c, 2) / 12};
}

std::array<double, 3> wall_lengths(const Study& st, int n, int p, int q) {
  const auto v = theory::wall_box(theory::PackingSize{n, p, q}, st.radius, st.overlap);
  return {v[0], v[1], v[2]};
}

std::array<long long, 6> wall_contacts(int n, int p, int q) {
  const auto c = theory::wall_contact_counts(theory::PackingSize{n, p, q});
  return {c[0], c[1], c[2], c[3], c[4], c[5]};
}

double wall_series_model(const Study& st, int n, int p, int q, int ia, double c_kl, double wall_k_over_k) {
  // 1-D estimate of C_aa(walls)/C_aa - 1: the lattice between the outermost center planes, L_a - 2(a - delta), in
  // series with the N_w wall contacts of the a- and a+ walls (springs k_w over the wall area A each)
  const auto L = wall_lengths(st, n, p, q);
  const auto cnt = wall_contacts(n, p, q);
  const double area = L[(ia + 1) % 3] * L[(ia + 2) % 3], kw = wall_k_over_k * st.stiffness, C = c_kl * st.stiffness / st.branch();
  const double compliance = (L[ia] - 2 * (st.radius - st.overlap)) / C + area / (kw * static_cast<double>(cnt[2 * ia])) +
                            area / (kw * static_cast<double>(cnt[2 * ia + 1]));
  return L[ia] / compliance / C - 1;
}

double dem_hours(double N, const Row& big) {
  // one core's hours at the CPU rate of `big`: steps ~ n ~ N^(1/3), particle-steps ~ N^(4/3)
  return N * static_cast<double>(big.steps) * std::pow(N / static_cast<double>(big.N), 1.0 / 3) / big.pss_cpu / 3600;
}

std::vector<std::pair<int, double>> n_dev(const std::vector<Row>& rows) {
  std::vector<std::pair<int, double>> out;
  for (const auto& r : rows) out.push_back({r.n, r.dev});
  return out;
}
std::vector<std::pair<int, double>> n_dev(const std::vector<StaticRow>& rows) {
  std::vector<std::pair<int, double>> out;
  for (const auto& r : rows) out.push_back({r.n, r.dev});
  return out;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

}  // namespace grainproof::report::scale

namespace grainproof::report::scale {

Data collect(const std::vector<ScaleRun>& runs, const json& study, const json& statics, const json& theory) {
  Data d;
  d.st = study_of(study);
  const json& th = theory.at("emt_prestressed");
  d.rel = th.at("stress_strain_relaxed_voigt");
  d.aff = th.at("stress_strain_affine_voigt");
  for (const auto& ax : all_axes)  // axes outer, sizes inner (the order of the runs given is kept per axis)
    for (const auto& run : runs)
      if (run.axis == ax) d.rows[ax].push_back(analyse(run, d.st, d.rel_ii(index_of(ax))));
  for (const auto& ax : all_axes)
    if (d.rows.count(ax)) {
      d.axes.push_back(ax);
      for (const auto& r : d.rows[ax]) d.all.push_back(r);
    }
  if (d.all.empty()) throw std::invalid_argument("scale study: no finished run");
  d.big = d.all[0];
  for (const auto& r : d.all)
    if (r.N > d.big.N || (r.N == d.big.N && r.pss_cpu > d.big.pss_cpu)) d.big = r;
  d.statics = load_static(statics, d.rel);
  for (const auto& ax : all_axes) {
    auto& v = d.srows[ax];
    for (const auto& [k, s] : d.statics)
      if (std::get<0>(k) == ax && std::get<2>(k) == 1.0) v.push_back(s);
    std::stable_sort(v.begin(), v.end(), [](const StaticRow& a, const StaticRow& b) { return a.n < b.n; });
  }
  for (const auto& ax : d.axes) d.fits[ax] = size_fits(n_dev(d.rows[ax]));
  return d;
}

}  // namespace grainproof::report::scale
