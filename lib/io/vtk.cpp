#include "lib/io/vtk.hpp"

#include <ostream>
#include <stdexcept>

#include <fmt/format.h>

namespace grainproof::io {

namespace {

constexpr int kVtkVertex = 1;  // VTK cell type of a point (PolyData lines carry no type)

std::string num(double x) { return fmt::format("{:.17g}", x); }

void check(const VtkField& f, std::size_t count, const char* what) {
  if (f.components < 1) throw std::invalid_argument(fmt::format("VTK field \"{}\": components = {}: must be >= 1", f.name, f.components));
  if (f.values.size() != count * static_cast<std::size_t>(f.components))
    throw std::invalid_argument(fmt::format("VTK field \"{}\": {} values for {} {} x {} components: must match", f.name, f.values.size(),
                                            count, what, f.components));
  if (f.name.empty()) throw std::invalid_argument("VTK field: an empty name");
}

void array(std::string& out, const VtkField& f) {
  out += fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n          ",
                     f.integer ? "Int64" : "Float64", xml_escape(f.name), f.components);
  for (std::size_t k = 0; k < f.values.size(); ++k) {
    if (k) out += (k % static_cast<std::size_t>(f.components) == 0) ? "\n          " : " ";
    out += f.integer ? fmt::format("{}", static_cast<long long>(f.values[k])) : num(f.values[k]);
  }
  out += "\n        </DataArray>\n";
}

void points(std::string& out, const std::vector<std::array<double, 3>>& pts) {
  out += "      <Points>\n        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : pts) out += "          " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
  out += "        </DataArray>\n      </Points>\n";
}

void int_array(std::string& out, const char* name, std::size_t n, auto value) {
  out += fmt::format("        <DataArray type=\"Int64\" Name=\"{}\" format=\"ascii\">\n          ", name);
  for (std::size_t k = 0; k < n; ++k) out += (k ? " " : "") + fmt::format("{}", value(k));
  out += "\n        </DataArray>\n";
}

void header(std::string& out, const char* type) {
  out += "<?xml version=\"1.0\"?>\n";
  out += fmt::format("<VTKFile type=\"{}\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <{}>\n", type, type);
}

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void write_vtu(std::ostream& os, const VtkParticles& p) {
  const std::size_t n = p.points.size();
  for (const auto& f : p.point_data) check(f, n, "points");
  std::string out;
  header(out, "UnstructuredGrid");
  out += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);
  points(out, p.points);
  out += "      <Cells>\n";
  int_array(out, "connectivity", n, [](std::size_t k) { return k; });
  int_array(out, "offsets", n, [](std::size_t k) { return k + 1; });
  out += "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n          ";
  for (std::size_t k = 0; k < n; ++k) out += (k ? " " : "") + std::to_string(kVtkVertex);
  out += "\n        </DataArray>\n      </Cells>\n";
  out += "      <PointData>\n";
  for (const auto& f : p.point_data) array(out, f);
  out += "      </PointData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  os << out;
}

void write_vtp(std::ostream& os, const VtkLines& c) {
  const std::size_t n = c.lines.size();
  for (const auto& f : c.cell_data) check(f, n, "lines");
  for (std::size_t k = 0; k < n; ++k)
    for (auto e : c.lines[k])
      if (e < 0 || static_cast<std::size_t>(e) >= c.points.size())
        throw std::invalid_argument(fmt::format("VTK line {}: point index {}: must be in [0, {})", k, e, c.points.size()));
  std::string out;
  header(out, "PolyData");
  out +=
      fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                  c.points.size(), n);
  points(out, c.points);
  out += "      <Lines>\n";
  int_array(out, "connectivity", 2 * n, [&](std::size_t k) { return c.lines[k / 2][k % 2]; });
  int_array(out, "offsets", n, [](std::size_t k) { return 2 * (k + 1); });
  out += "      </Lines>\n      <CellData>\n";
  for (const auto& f : c.cell_data) array(out, f);
  out += "      </CellData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  os << out;
}

void write_pvd(std::ostream& os, const std::vector<PvdEntry>& entries) {
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& e : entries)
    out += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"{}\" file=\"{}\"/>\n", num(e.time), e.part, xml_escape(e.file));
  out += "  </Collection>\n</VTKFile>\n";
  os << out;
}

}  // namespace grainproof::io
