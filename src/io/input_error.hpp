// One problem in the user's input, reported as one line that names the file, the place and what was
// expected:  "model.yaml: mooring.lines[0].length: expected a positive number (length, m), got -3"
//        or  "model.yaml:12:5: YAML syntax error: ..."
#pragma once

#include <stdexcept>
#include <string>

namespace floatdyn {

class InputError : public std::runtime_error {
 public:
  // "<file>: <key_path>: <expected>"; an empty key path is left out.
  InputError(const std::string& file, const std::string& key_path, const std::string& expected)
      : std::runtime_error(one_line(key_path.empty() ? file + ": " + expected
                                                     : file + ": " + key_path + ": " + expected)),
        file_(file),
        key_path_(key_path) {}

  // "<file>:<line>:<column>: <message>", line and column 1-based; the key path is empty.
  InputError(const std::string& file, int line, int column, const std::string& message)
      : std::runtime_error(one_line(file + ":" + std::to_string(line) + ":" + std::to_string(column) +
                                    ": " + message)),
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
