#pragma once
// FNV-1a 64 (Fowler, Noll, Vo): the hash of run ids and of final states.
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>

namespace hydro::verification {

class Fnv1a {
 public:
  void add(std::span<const unsigned char> bytes) {
    for (unsigned char b : bytes) {
      h_ ^= b;
      h_ *= 1099511628211ull;  // the 64-bit FNV prime
    }
  }
  void add(std::string_view text) {
    add({reinterpret_cast<const unsigned char*>(text.data()), text.size()});
  }
  /// The hash as 16 hex digits.
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = 14695981039346656037ull;  // the 64-bit FNV offset basis
};

}  // namespace hydro::verification
