// VTK XML files for ParaView (https://docs.vtk.org/en/latest/design_documents/VTKFileFormats.html), written by a
// small writer instead of libvtk (libvtk9-dev pulls ~190 Debian packages, ~95 MB download incl. a JDK, MPI/HDF5/GDAL):
//   .vtu  UnstructuredGrid: one VTK_VERTEX cell per sphere center, point data per sphere (radius, velocity, ...)
//   .vtp  PolyData: one line per contact between its two end points, cell data per contact (overlap, force, ...)
//   .pvd  Collection: the time series, one DataSet per output time (open the .pvd in ParaView).
// ASCII, every number with 17 significant digits (a double round-trips exactly).
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace grainproof::io {

// One data array: `components` numbers per point (per cell); 1 scalar, 3 vector, 9 tensor (row-major).
struct VtkField {
  std::string name;
  int components = 1;
  std::vector<double> values;  // size = count * components
  bool integer = false;        // written as Int64 (ids)
};

struct VtkParticles {
  std::vector<std::array<double, 3>> points;
  std::vector<VtkField> point_data;
};

struct VtkLines {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::int64_t, 2>> lines;  // indices into points
  std::vector<VtkField> cell_data;                 // one tuple per line
};

// Throw std::invalid_argument naming the field when its size does not match the points (lines).
void write_vtu(std::ostream& os, const VtkParticles& p);
void write_vtp(std::ostream& os, const VtkLines& c);

// A .pvd series: (time, file name relative to the .pvd) per output time; `part` 0 for particles, 1 for contacts.
struct PvdEntry {
  double time = 0;
  int part = 0;
  std::string file;
};
void write_pvd(std::ostream& os, const std::vector<PvdEntry>& entries);

// Escapes &, <, >, " for an XML attribute value.
std::string xml_escape(const std::string& s);

}  // namespace grainproof::io
