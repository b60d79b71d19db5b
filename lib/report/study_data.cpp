// Reading the studies' data under reports/data/<page>/ (studies/README.md) and writing their pages.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "lib/report/study_pages.hpp"
#include "theory/output/packing_document.hpp"

namespace grainproof::report {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::invalid_argument(p.string() + ": cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json read_json(const fs::path& p) {
  try {
    return json::parse(read_text(p));
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(p.string() + ": not JSON: " + e.what());
  }
}

// log.serial (the LAMMPS log of one process), own/summary.json (grainproof right after), timing.txt (uptime lines)
SerialPair serial_pair(const fs::path& dir) {
  SerialPair s;
  std::smatch m;
  const std::string log = read_text(dir / "log.serial");
  static const std::regex loop(R"((^|\n)Loop time of ([\d.eE+-]+) on 1 procs)");
  if (!std::regex_search(log, m, loop))
    throw std::invalid_argument((dir / "log.serial").string() + ": no 'Loop time of ... on 1 procs' line");
  s.lammps_loop_s = std::stod(m[2].str());
  s.grainproof_wall_s = read_json(dir / "own" / "summary.json").at("wall_seconds").get<double>();
  std::istringstream lines(read_text(dir / "timing.txt"));
  static const std::regex load(R"(load average: ([\d.]+))");
  for (std::string line; std::getline(lines, line);)
    if (std::regex_search(line, m, load)) s.loads.push_back(std::stod(m[1].str()));
  return s;
}

std::optional<Page> lammps_page(const fs::path& dir) {
  if (!fs::exists(dir / "round_trip.json")) return std::nullopt;
  std::optional<SerialPair> serial;
  if (fs::exists(dir / "serial" / "log.serial")) serial = serial_pair(dir / "serial");
  std::vector<json> walls;
  for (const char* f : {"walls_quick.json", "walls.json"})  // the quick wall run first, then the thesis' size
    if (fs::exists(dir / f)) walls.push_back(read_json(dir / f));
  return lammps_crosscheck_page(read_json(dir / "round_trip.json"), serial, walls);
}

// measurements.json of the study, and discussion.md: the paragraph that reads them (written by hand, kept with the data)
std::optional<Page> error_page(const fs::path& dir) {
  if (!fs::exists(dir / "measurements.json")) return std::nullopt;
  json data = read_json(dir / "measurements.json");
  if (fs::exists(dir / "discussion.md")) {
    std::string text = read_text(dir / "discussion.md");
    const auto b = text.find_first_not_of(" \t\r\n"), e = text.find_last_not_of(" \t\r\n");
    data["discussion"] = b == std::string::npos ? std::string() : text.substr(b, e - b + 1);
  }
  return error_vs_runtime_page(data);
}

std::optional<Page> scale_page(const fs::path& dir, const json& theory) {
  if (!fs::exists(dir / "study.json")) return std::nullopt;
  const json study = read_json(dir / "study.json");
  std::vector<ScaleRun> runs;
  for (const char* axis : {"x", "y", "z"})
    for (const auto& z : study.at("sizes")) {
      const theory::PackingSize s{z[0].get<int>(), z[1].get<int>(), z[2].get<int>()};
      const long long N = theory::wall_packing(s, theory::decimal_rational(study.at("radius").get<double>()),
                                               theory::decimal_rational(study.at("overlap").get<double>()))
                              .spheres;  // eq. (141): the run's directory is W_<N>_<axis>
      const fs::path run = dir / ("W_" + std::to_string(N) + "_" + axis);
      if (fs::exists(run / "timing.json")) runs.push_back({axis, read_json(run / "summary.json"), read_json(run / "timing.json")});
    }
  if (runs.empty()) return std::nullopt;
  const json statics = fs::exists(dir / "static.json") ? read_json(dir / "static.json") : json();
  return scale_walls_page(runs, study, statics, theory);
}

}  // namespace

std::vector<NamedPage> study_pages(const std::string& data_dir, const json& theory) {
  const fs::path data(data_dir);
  std::vector<NamedPage> out;
  if (auto p = error_page(data / "error-vs-runtime")) out.push_back({"error-vs-runtime", *p});
  if (auto p = lammps_page(data / "lammps-crosscheck")) out.push_back({"lammps-crosscheck", *p});
  if (auto p = scale_page(data / "scale-walls", theory)) out.push_back({"scale-walls", *p});
  return out;
}

}  // namespace grainproof::report
