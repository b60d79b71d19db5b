#include "lib/validation/case.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

namespace grainproof::validation {

namespace {

struct Ctx {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& rule) const {
    throw std::invalid_argument(file + ": " + key + (value.empty() ? "" : " = " + value) + ": " + rule);
  }
};

std::string show(const toml::node& n) {
  std::ostringstream os;
  if (auto s = n.as_string())
    os << '"' << s->get() << '"';
  else if (n.is_table())
    os << "{...}";
  else if (n.is_array())
    os << "[...]";
  else if (auto f = n.as_floating_point())
    os << f->get();
  else if (auto i = n.as_integer())
    os << i->get();
  else if (auto b = n.as_boolean())
    os << (b->get() ? "true" : "false");
  else
    os << "?";
  return os.str();
}

void check_keys(const Ctx& cx, const toml::table& t, const std::string& where, const std::set<std::string>& allowed) {
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      cx.fail(where + key, show(v), "unknown key (allowed: " + list + ")");
    }
  }
}

std::string str(const Ctx& cx, const toml::table& t, const std::string& where, const char* key, bool required, std::string fallback = {}) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) cx.fail(where + key, "", "is required");
    return fallback;
  }
  if (!n->as_string()) cx.fail(where + key, show(*n), "must be a string");
  return n->as_string()->get();
}

double num(const Ctx& cx, const toml::table& t, const std::string& where, const char* key, double fallback, bool positive) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  double v;
  if (auto f = n->as_floating_point())
    v = f->get();
  else if (auto i = n->as_integer())
    v = static_cast<double>(i->get());
  else
    cx.fail(where + key, show(*n), "must be a number");
  if (positive && !(v > 0)) cx.fail(where + key, show(*n), "must be > 0");
  return v;
}

bool flag(const Ctx& cx, const toml::table& t, const std::string& where, const char* key, bool fallback) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  if (!n->as_boolean()) cx.fail(where + key, show(*n), "must be true or false");
  return n->as_boolean()->get();
}

nlohmann::json to_json(const Ctx& cx, const std::string& key, const toml::node& n) {
  if (auto s = n.as_string()) return s->get();
  if (auto f = n.as_floating_point()) return f->get();
  if (auto i = n.as_integer()) return i->get();
  if (auto b = n.as_boolean()) return b->get();
  cx.fail(key, show(n), "an override must be a string, a number or a boolean");
}

toml::table parse_toml(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": TOML syntax error: " << e.description();
    throw std::invalid_argument(os.str());
  }
}

// name, title, where, report, labels
void read_header(const Ctx& cx, const toml::table& root, const std::string& path, Case& c) {
  c.name = str(cx, root, "", "name", true);
  const std::string stem = std::filesystem::path(path).stem().string();
  if (c.name != stem) cx.fail("name", '"' + c.name + '"', "must equal the file name \"" + stem + "\"");
  c.title = str(cx, root, "", "title", true);
  c.where = str(cx, root, "", "where", true);
  c.report = str(cx, root, "", "report", false, "other");
  if (c.report.empty() || c.report.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") != std::string::npos)
    cx.fail("report", '"' + c.report + '"', "must be a report page name of lower-case letters, digits and '-' (e.g. \"table23\")");
  const toml::array* labels = root["labels"].as_array();
  if (!labels || labels->empty()) cx.fail("labels", "", "is required: a list of \"quick\" and/or \"full\"");
  for (const auto& l : *labels) {
    if (!l.as_string() || (l.as_string()->get() != "quick" && l.as_string()->get() != "full"))
      cx.fail("labels", show(l), "each label must be \"quick\" or \"full\"");
    c.labels.push_back(l.as_string()->get());
  }
}

// [[run]]: the scenes
void read_runs(const Ctx& cx, const toml::table& root, Case& c) {
  const toml::array* runs = root["run"].as_array();
  if (!runs || runs->empty()) cx.fail("run", "", "is required: [[run]] tables with scene = \"scenes/...toml\"");
  for (std::size_t i = 0; i < runs->size(); ++i) {
    const toml::table* r = (*runs)[i].as_table();
    const std::string w = "run[" + std::to_string(i) + "].";
    if (!r) cx.fail(w, "", "must be a table");
    CaseRun cr;
    cr.scene = str(cx, *r, w, "scene", true);
    for (const auto& [k, v] : *r) {
      if (k.str() == "scene") continue;
      if (!v.as_integer()) cx.fail(w + std::string(k.str()), show(v), "a run variable must be an integer (e.g. row = 3)");
      cr.vars.emplace_back(std::string(k.str()), v.as_integer()->get());
    }
    c.runs.push_back(std::move(cr));
  }
}

// [setup.override]
void read_overrides(const Ctx& cx, const toml::node& o, Case& c) {
  if (!o.as_table()) cx.fail("setup.override", show(o), "must be a table of \"table.key\" = value");
  for (const auto& [k, v] : *o.as_table()) {
    const std::string key(k.str());
    if (key.find('.') == std::string::npos)
      cx.fail("setup.override." + key, show(v), "must name a scene key as \"table.key\", e.g. \"packing.n\"");
    c.overrides[key] = to_json(cx, "setup.override." + key, v);
  }
}

// [setup.sweep]
void read_sweep(const Ctx& cx, const toml::node& sw, Case& c) {
  const toml::table* t = sw.as_table();
  if (!t) cx.fail("setup.sweep", show(sw), "must be a table {key, values, time_scale}");
  check_keys(cx, *t, "setup.sweep.", {"key", "values", "time_scale"});
  c.sweep_key = str(cx, *t, "setup.sweep.", "key", true);
  const toml::array* vals = (*t)["values"].as_array();
  if (!vals || vals->empty()) cx.fail("setup.sweep.values", "", "is required: a list of numbers");
  for (const auto& v : *vals) {
    if (auto f = v.as_floating_point())
      c.sweep_values.push_back(f->get());
    else if (auto i = v.as_integer())
      c.sweep_values.push_back(static_cast<double>(i->get()));
    else
      cx.fail("setup.sweep.values", show(v), "must be numbers");
  }
  const std::string ts = str(cx, *t, "setup.sweep.", "time_scale", false, "none");
  if (ts != "none" && ts != "stiffness") cx.fail("setup.sweep.time_scale", '"' + ts + '"', "must be \"none\" or \"stiffness\"");
  c.time_scale_with_stiffness = ts == "stiffness";
  if (c.time_scale_with_stiffness && c.sweep_key != "material.stiffness")
    cx.fail("setup.sweep.time_scale", "\"stiffness\"", "needs setup.sweep.key = \"material.stiffness\"");
}

// [setup]
void read_setup(const Ctx& cx, const toml::node& sn, Case& c) {
  const toml::table* s = sn.as_table();
  if (!s) cx.fail("setup", show(sn), "must be a table");
  check_keys(cx, *s, "setup.",
             {"override", "sweep", "dynamics", "measure_saving", "measure_tessellation_saving", "dt_factor", "dt_limit", "samples",
              "expect_error"});
  if (const toml::node* o = s->get("override")) read_overrides(cx, *o, c);
  if (const toml::node* sw = s->get("sweep")) read_sweep(cx, *sw, c);
  c.dynamics = flag(cx, *s, "setup.", "dynamics", true);
  c.measure_saving = flag(cx, *s, "setup.", "measure_saving", false);
  if (c.measure_saving && c.dynamics) cx.fail("setup.measure_saving", "true", "needs setup.dynamics = false");
  c.measure_tessellation_saving = flag(cx, *s, "setup.", "measure_tessellation_saving", false);
  if (c.measure_tessellation_saving && !c.dynamics)
    cx.fail("setup.measure_tessellation_saving", "true",
            "needs setup.dynamics = true (it times the tessellations of a strain between two states)");
  c.dt_factor = num(cx, *s, "setup.", "dt_factor", 0.0, true);
  c.dt_limit = str(cx, *s, "setup.", "dt_limit", false, "engine");
  if (c.dt_limit != "engine" && c.dt_limit != "two_body")
    cx.fail("setup.dt_limit", '"' + c.dt_limit + '"', "must be \"engine\" or \"two_body\"");
  const double samples = num(cx, *s, "setup.", "samples", 101, true);
  if (samples < 2 || samples != static_cast<int>(samples) || samples > 100000)
    cx.fail("setup.samples", std::to_string(samples), "must be an integer in 2..100000");
  c.samples = static_cast<int>(samples);
  c.expect_error = str(cx, *s, "setup.", "expect_error", false);
}

// one [[check]] table; w is "check[i]."
Check read_check(const Ctx& cx, const toml::table& t, const std::string& w) {
  check_keys(cx, t, w,
             {"observable", "reference", "reference_kind", "expect", "tolerance", "tolerance_kind", "reason", "thesis", "thesis_kind",
              "sweep_spread"});
  Check ck;
  ck.observable = str(cx, t, w, "observable", true);
  ck.reference = str(cx, t, w, "reference", true);
  ck.reference_kind = str(cx, t, w, "reference_kind", false, "exact");
  if (ck.reference_kind != "exact" && ck.reference_kind != "prediction" && ck.reference_kind != "bound")
    cx.fail(w + "reference_kind", '"' + ck.reference_kind + '"', "must be \"exact\", \"prediction\" or \"bound\"");
  ck.expect = str(cx, t, w, "expect", false, "agree");
  if (ck.expect != "agree" && ck.expect != "differ") cx.fail(w + "expect", '"' + ck.expect + '"', "must be \"agree\" or \"differ\"");
  if (!t.get("tolerance")) cx.fail(w + "tolerance", "", "is required");
  ck.tolerance = num(cx, t, w, "tolerance", 0.0, true);
  const std::string kind = str(cx, t, w, "tolerance_kind", false, "relative");
  if (kind != "relative" && kind != "absolute") cx.fail(w + "tolerance_kind", '"' + kind + '"', "must be \"relative\" or \"absolute\"");
  ck.relative = kind == "relative";
  ck.reason = str(cx, t, w, "reason", true);
  if (ck.reason.size() < 10) cx.fail(w + "reason", '"' + ck.reason + '"', "must say why the tolerance is what it is");
  ck.thesis = str(cx, t, w, "thesis", false);
  const std::string tk = str(cx, t, w, "thesis_kind", false, "value");
  if (tk != "value" && tk != "percent_deviation") cx.fail(w + "thesis_kind", '"' + tk + '"', "must be \"value\" or \"percent_deviation\"");
  ck.thesis_is_percent_deviation = tk == "percent_deviation";
  ck.sweep_spread = num(cx, t, w, "sweep_spread", -1.0, true);
  return ck;
}

// [[check]]
void read_checks(const Ctx& cx, const toml::array* checks, Case& c) {
  if (!checks || checks->empty()) cx.fail("check", "", "is required: [[check]] tables (observable, reference, tolerance, reason)");
  for (std::size_t i = 0; i < checks->size(); ++i) {
    const toml::table* t = (*checks)[i].as_table();
    const std::string w = "check[" + std::to_string(i) + "].";
    if (!t) cx.fail(w, "", "must be a table");
    c.checks.push_back(read_check(cx, *t, w));
  }
}

}  // namespace

Case load_case(const std::string& path) {
  Ctx cx{path};
  const toml::table root = parse_toml(path);
  check_keys(cx, root, "", {"name", "title", "where", "report", "labels", "setup", "run", "check"});
  Case c;
  c.path = path;
  read_header(cx, root, path, c);
  read_runs(cx, root, c);
  if (const toml::node* sn = root.get("setup")) read_setup(cx, *sn, c);
  const toml::array* checks = root["check"].as_array();
  if (!c.expect_error.empty()) {
    if (checks) cx.fail("check", "", "a case with setup.expect_error has no [[check]]: the run must fail");
    return c;
  }
  read_checks(cx, checks, c);
  return c;
}

std::vector<Case> load_cases(const std::string& dir) {
  std::vector<std::string> files;
  if (!std::filesystem::is_directory(dir)) throw std::invalid_argument("--cases = " + dir + ": not a directory");
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<Case> cases;
  for (const auto& f : files) cases.push_back(load_case(f));
  return cases;
}

}  // namespace grainproof::validation
