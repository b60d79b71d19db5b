// Binary encoding of checkpoints (the engine's and the run directory's), exact for every precision: plain
// bytes of a trivially copyable type (double, float128, counters), all digits of an MPFR number.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>

namespace grainproof::dem::serialize {

template <class T>
void write_scalar(std::ostream& os, const T& x) {
  if constexpr (std::is_trivially_copyable_v<T>) {
    os.write(reinterpret_cast<const char*>(&x), sizeof(T));
  } else {
    const std::string s = x.str(0, std::ios_base::scientific);  // all digits: exact round trip (MPFR)
    const std::uint32_t len = static_cast<std::uint32_t>(s.size());
    os.write(reinterpret_cast<const char*>(&len), sizeof len);
    os.write(s.data(), len);
  }
}
template <class T>
void read_scalar(std::istream& is, T& x) {
  if constexpr (std::is_trivially_copyable_v<T>) {
    is.read(reinterpret_cast<char*>(&x), sizeof(T));
  } else {
    std::uint32_t len = 0;
    is.read(reinterpret_cast<char*>(&len), sizeof len);
    std::string s(len, '\0');
    is.read(s.data(), len);
    x = T(s);
  }
}
template <class T>
void write_pod(std::ostream& os, const T& x) {
  static_assert(std::is_trivially_copyable_v<T>);
  os.write(reinterpret_cast<const char*>(&x), sizeof(T));
}
template <class T>
void read_pod(std::istream& is, T& x) {
  static_assert(std::is_trivially_copyable_v<T>);
  is.read(reinterpret_cast<char*>(&x), sizeof(T));
}

}  // namespace grainproof::dem::serialize
