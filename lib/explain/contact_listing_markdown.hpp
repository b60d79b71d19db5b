// The contact listing of one sphere (lib/analysis/contact_listing.hpp) as a Markdown table, in the layout
// of the thesis' Tables 9/11/12 plus Table 10's overlap.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "lib/analysis/contact_listing.hpp"

namespace grainproof::explain {

// Markdown table "Contact | n1 | n2 | n3 | overlap | force" (Tables 9/11/12 plus Table 10's overlap).
template <class T>
std::string contact_listing_markdown(const std::vector<analysis::ContactRow<T>>& rows) {
  std::string out = "| Contact | n1 | n2 | n3 | overlap | force |\n|---|---|---|---|---|---|\n";
  char buf[256];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "| %ld %ld | %.12g | %.12g | %.12g | %.4e | %.4e |\n", r.other_id, r.this_id,
                  analysis::as_double(r.normal[0]), analysis::as_double(r.normal[1]), analysis::as_double(r.normal[2]),
                  analysis::as_double(r.overlap), analysis::as_double(r.force));
    out += buf;
  }
  return out;
}

}  // namespace grainproof::explain
