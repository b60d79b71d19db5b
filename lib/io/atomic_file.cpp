#include "lib/io/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace grainproof::io {

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp + ": cannot open for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw std::runtime_error(tmp + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": rename from .part failed: " + ec.message());
}

GrowingFile::GrowingFile(std::string path) : path_(std::move(path)) {}

void GrowingFile::open_new() {
  std::filesystem::remove(path_);  // a stale complete file from an earlier run must not survive
  out_.open(path_ + ".part", std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error(path_ + ".part: cannot open for writing");
}

void GrowingFile::resume_at(std::uint64_t offset) {
  const std::string part = path_ + ".part";
  std::error_code ec;
  const auto size = std::filesystem::file_size(part, ec);
  if (ec || size < offset)
    throw std::runtime_error(part + ": missing or shorter than the checkpoint says (" + std::to_string(offset) + " bytes)");
  std::filesystem::resize_file(part, offset);
  out_.open(part, std::ios::binary | std::ios::app);
  if (!out_) throw std::runtime_error(part + ": cannot reopen");
}

std::uint64_t GrowingFile::flush_and_size() {
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ".part: write failed");
  return static_cast<std::uint64_t>(out_.tellp());
}

void GrowingFile::commit() {
  out_.flush();
  out_.close();
  std::error_code ec;
  std::filesystem::rename(path_ + ".part", path_, ec);
  if (ec) throw std::runtime_error(path_ + ": rename from .part failed: " + ec.message());
}

}  // namespace grainproof::io
