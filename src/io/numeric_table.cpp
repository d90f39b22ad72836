#include "src/io/numeric_table.hpp"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <utility>

#include "src/io/input_error.hpp"

namespace floatdyn {

std::vector<NumericRow> read_numeric_rows(const std::string& path, const std::string& expected) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the file for reading");
  std::vector<NumericRow> rows;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::size_t hash = text.find('#');
    if (hash != std::string::npos) text.erase(hash);
    NumericRow row{line, {}, {}};
    std::size_t i = 0;
    while (i < text.size()) {
      if (std::isspace(static_cast<unsigned char>(text[i]))) {
        ++i;
        continue;
      }
      std::size_t end = i;
      while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
      const std::string token = text.substr(i, end - i);
      // from_chars takes no leading '+'; skip one unless a sign follows it.
      const bool plus = token.front() == '+';
      const char* first = token.data() + (plus ? 1 : 0);
      double value = 0.0;
      const auto [stop, error] = std::from_chars(first, token.data() + token.size(), value);
      if (error != std::errc() || stop != token.data() + token.size() || (plus && (*first == '-' || *first == '+')))
        throw InputError(path, line, static_cast<int>(i) + 1, "expected " + expected + ", got '" + token + "'");
      row.values.push_back(value);
      row.columns.push_back(static_cast<int>(i) + 1);
      i = end;
    }
    if (!row.values.empty()) rows.push_back(std::move(row));
  }
  return rows;
}

std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

}  // namespace floatdyn
