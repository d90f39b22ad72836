// Readable names for parameterised tests: the gtest name suffix from a case's own description, and the
// value GoogleTest prints for it (instead of the raw bytes of the struct).
#pragma once

#include <cctype>
#include <string>

namespace floatdyn::testing {

// "heave plate, H 0.2 m" -> "heave_plate_H_0_2_m": letters and digits kept, every other run of characters
// one underscore (gtest names allow only [A-Za-z0-9_]).
inline std::string test_name(const std::string& description) {
  std::string out;
  for (const char c : description) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += c;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "unnamed" : out;
}

}  // namespace floatdyn::testing
