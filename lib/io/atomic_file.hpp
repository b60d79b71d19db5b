// Atomic output: a file is written as <path>.part and renamed to <path> only when complete, so that a
// crash never leaves a truncated file that looks complete (rename is atomic on POSIX file systems).
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

namespace grainproof::io {

// Writes `content` to path atomically.
void write_file_atomically(const std::string& path, const std::string& content);

// A file that grows during a run (a time series): appended to <path>.part, renamed on commit().
// resume_at(offset) reopens an existing .part and cuts it to `offset` bytes (checkpoint restart).
class GrowingFile {
 public:
  explicit GrowingFile(std::string path);
  void open_new();
  void resume_at(std::uint64_t offset);
  std::ofstream& stream() { return out_; }
  std::uint64_t flush_and_size();  // flushes and returns the bytes written so far
  void commit();                   // close and rename <path>.part -> <path>
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace grainproof::io
