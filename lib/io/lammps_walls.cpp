#include "lib/io/lammps_walls.hpp"

#include <cmath>
#include <fstream>
#include <istream>
#include <stdexcept>

#include <fmt/format.h>

#include "lib/io/text_fields.hpp"

namespace grainproof::io {

namespace {
constexpr const char* kHeader = "# grainproof walls:";
constexpr const char* kColumns[14] = {"step", "time",  "xlo",   "xhi",   "ylo",   "yhi",   "zlo",
                                      "zhi",  "F_xlo", "F_xhi", "F_ylo", "F_yhi", "F_zlo", "F_zhi"};
}  // namespace

std::vector<LammpsWallRecord> read_lammps_walls(std::istream& is, const std::string& name) {
  std::vector<LammpsWallRecord> out;
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& what, const std::string& value, const std::string& rule) {
    throw std::runtime_error(fmt::format("{}:{}: {} = \"{}\": {}", name, line_no, what, value.substr(0, 120), rule));
  };
  if (!std::getline(is, line)) throw std::runtime_error(name + ": empty file (expected the header \"" + kHeader + " step time ...\")");
  line_no = 1;
  if (line.rfind(kHeader, 0) != 0)
    fail("header", line, std::string("must start with \"") + kHeader + "\" (a wall file of grainproof export lammps)");
  while (std::getline(is, line)) {
    ++line_no;
    const auto f = text::split(line);
    if (f.empty() || f[0][0] == '#') continue;
    if (f.size() != 14)
      fail("line", line, fmt::format("expected 14 numbers (step time xlo xhi ylo yhi zlo zhi and six wall forces), found {}", f.size()));
    LammpsWallRecord r;
    r.line = line_no;
    if (!text::to_long(f[0], r.step) || r.step < 0) fail("step", f[0], "must be an integer >= 0 (the dump's TIMESTEP)");
    double v[14];
    for (std::size_t k = 1; k < 14; ++k)
      if (!text::to_double(f[k], v[k]) || !std::isfinite(v[k])) fail(kColumns[k], f[k], "must be a finite number");
    r.time = v[1];
    if (r.time < 0) fail("time", f[1], "must be >= 0 (s)");
    for (std::size_t w = 0; w < 6; ++w) {
      r.position[w] = v[2 + w];
      r.force[w] = v[8 + w];
    }
    for (std::size_t k = 0; k < 3; ++k)
      if (!(r.position[2 * k] < r.position[2 * k + 1]))
        fail(kColumns[3 + 2 * k], f[3 + 2 * k],
             fmt::format("must be above {} = {} (the walls enclose the spheres)", kColumns[2 + 2 * k], f[2 + 2 * k]));
    if (!out.empty()) {
      const auto& p = out.back();
      if (r.step <= p.step) fail("step", f[0], fmt::format("must increase (line {} has step {})", p.line, p.step));
      if (!(r.time > p.time)) fail("time", f[1], fmt::format("must increase with the step (line {} has time {})", p.line, p.time));
    }
    out.push_back(r);
  }
  if (out.empty()) throw std::runtime_error(name + ": no wall line after the header (one line per dump snapshot expected)");
  return out;
}

std::vector<LammpsWallRecord> read_lammps_walls_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return read_lammps_walls(in, path);
}

}  // namespace grainproof::io
