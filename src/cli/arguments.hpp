// A small command-line parser: positional arguments, options with values, repeated options, flags; every
// argument must be consumed (an unknown option is a usage error).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace floatdyn::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  Arguments(int argc, char** argv, int first, std::string command_line);

  const std::string& command_line() const { return command_line_; }
  std::string positional(const std::string& what);                 // the next non-option argument
  std::string option(const std::string& name, const std::string& fallback);  // "-o FILE"
  std::vector<std::string> repeated(const std::string& name);      // "--set a=1 --set b=2"
  bool flag(const std::string& name);
  bool has(const std::string& name) const;
  double number(const std::string& name, const std::string& what);  // required numeric option
  double positive(const std::string& name, const std::string& what);
  double non_negative(const std::string& name, const std::string& what);
  void finish() const;  // UsageError for anything not consumed

 private:
  std::vector<std::string> args_;
  std::vector<bool> used_;
  std::string command_line_;
};

}  // namespace floatdyn::cli
