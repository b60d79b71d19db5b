// Shared by the fuzz targets: the input as text, and the one rule every target checks. A reader given
// any bytes either returns or throws the exception its header documents (std::runtime_error for the file
// readers, std::invalid_argument for the scene parser); anything else -- a crash, a sanitizer report, a
// leak, a hang, another exception escaping -- is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace grainproof::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

}  // namespace grainproof::fuzz
