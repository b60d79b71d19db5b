// The sections of reports/scale-walls after the runs table (scale_walls_sections.cpp, scale_walls_axes.cpp).
#pragma once

#include "lib/report/builder.hpp"
#include "lib/report/scale_walls_model.hpp"

namespace grainproof::report::scale {

void size_section(ReportBuilder& r, const Data& d);  // dev against 1/n per axis, DEM and static
void axes_section(ReportBuilder& r, const Data& d);  // which walls the layers touch; the 1-D wall model
void cost_section(ReportBuilder& r, const Data& d);  // how far one machine goes; when to switch to LAMMPS

}  // namespace grainproof::report::scale
