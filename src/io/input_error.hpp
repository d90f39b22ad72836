// One problem in the user's input, reported as one line that names the file, the place and what was
// expected:  "model.yaml: mooring.lines[0].length: expected a positive number (length, m), got -3"
//        or  "model.yaml:12:5: YAML syntax error: ..."
// Echoed input is shortened: a word (a run without spaces) of the key path or the expectation longer than
// echo_limit characters keeps its start and end around "...", and so does a part beyond 4 echo_limit.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace floatdyn {

inline constexpr std::size_t echo_limit = 80;

// text with its middle replaced by "..." if it is longer than limit characters.
inline std::string clipped_text(const std::string& text, std::size_t limit) {
  if (text.size() <= limit) return text;
  const std::size_t head = (limit - 3) / 2;
  return text.substr(0, head) + "..." + text.substr(text.size() - (limit - 3 - head));
}

// text as an error message echoes it: every word clipped to echo_limit, the whole to 4 echo_limit.
inline std::string echoed(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t space = text.find(' ', i);
    const std::size_t end = space == std::string::npos ? text.size() : space;
    out += clipped_text(text.substr(i, end - i), echo_limit);
    if (end < text.size()) out += ' ';
    i = end + 1;
  }
  return clipped_text(out, 4 * echo_limit);
}

class InputError : public std::runtime_error {
 public:
  // "<file>: <key_path>: <expected>"; an empty key path is left out.
  InputError(const std::string& file, const std::string& key_path, const std::string& expected)
      : std::runtime_error(one_line(clipped_text(file, 4 * echo_limit) + ": " +
                                    (key_path.empty() ? "" : echoed(key_path) + ": ") + echoed(expected))),
        file_(file),
        key_path_(key_path) {}

  // "<file>:<line>:<column>: <message>", line and column 1-based; the key path is empty.
  InputError(const std::string& file, int line, int column, const std::string& message)
      : std::runtime_error(one_line(clipped_text(file, 4 * echo_limit) + ":" + std::to_string(line) + ":" +
                                    std::to_string(column) + ": " + echoed(message))),
        file_(file) {}

  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }

 private:
  static std::string one_line(std::string message) {
    for (char& c : message)
      if (c == '\n' || c == '\r') c = ' ';
    return message;
  }

  std::string file_;
  std::string key_path_;
};

}  // namespace floatdyn
