#include "src/cli/commands.hpp"

#include <iostream>

namespace floatdyn::cli {

int run_command_line(int, char**) {
  std::cerr << "usage: floatdyn <run|statics|catenary> ...\n";
  return 2;
}

}  // namespace floatdyn::cli
