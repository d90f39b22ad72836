#include "src/cli/arguments.hpp"

#include <cmath>
#include <cstdlib>

#include "src/io/input_error.hpp"

namespace floatdyn::cli {

Arguments::Arguments(int argc, char** argv, int first, std::string command_line)
    : command_line_(std::move(command_line)) {
  for (int i = first; i < argc; ++i) args_.emplace_back(argv[i]);
  used_.assign(args_.size(), false);
}

std::string Arguments::positional(const std::string& what) {
  for (size_t i = 0; i < args_.size(); ++i) {
    if (used_[i]) continue;
    if (args_[i].size() > 1 && args_[i][0] == '-') {
      ++i;  // skip an option and (possibly) its value; flags are consumed before positionals are read
      continue;
    }
    used_[i] = true;
    return args_[i];
  }
  throw UsageError("missing argument " + what);
}

std::string Arguments::option(const std::string& name, const std::string& fallback) {
  for (size_t i = 0; i < args_.size(); ++i) {
    if (used_[i] || args_[i] != name) continue;
    if (i + 1 >= args_.size()) throw UsageError("option " + name + " needs a value");
    used_[i] = used_[i + 1] = true;
    return args_[i + 1];
  }
  return fallback;
}

std::vector<std::string> Arguments::repeated(const std::string& name) {
  std::vector<std::string> out;
  for (size_t i = 0; i < args_.size(); ++i) {
    if (used_[i] || args_[i] != name) continue;
    if (i + 1 >= args_.size()) throw UsageError("option " + name + " needs a value");
    used_[i] = used_[i + 1] = true;
    out.push_back(args_[i + 1]);
  }
  return out;
}

bool Arguments::flag(const std::string& name) {
  for (size_t i = 0; i < args_.size(); ++i)
    if (!used_[i] && args_[i] == name) {
      used_[i] = true;
      return true;
    }
  return false;
}

bool Arguments::has(const std::string& name) const {
  for (size_t i = 0; i < args_.size(); ++i)
    if (!used_[i] && args_[i] == name) return true;
  return false;
}

double Arguments::number(const std::string& name, const std::string& what) {
  const std::string text = option(name, "");
  if (text.empty()) throw InputError("command line", name, "expected a number (" + what + ")");
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(value))
    throw InputError("command line", name, "expected a finite number (" + what + "), got \"" + text + "\"");
  return value;
}

double Arguments::positive(const std::string& name, const std::string& what) {
  const double value = number(name, what);
  if (!(value > 0.0))
    throw InputError("command line", name, "expected a positive number (" + what + "), got " + std::to_string(value));
  return value;
}

double Arguments::non_negative(const std::string& name, const std::string& what) {
  const double value = number(name, what);
  if (!(value >= 0.0))
    throw InputError("command line", name,
                     "expected a non-negative number (" + what + "), got " + std::to_string(value));
  return value;
}

void Arguments::finish() const {
  for (size_t i = 0; i < args_.size(); ++i)
    if (!used_[i]) throw UsageError("unexpected argument \"" + args_[i] + "\" (see floatdyn help)");
}

}  // namespace floatdyn::cli
