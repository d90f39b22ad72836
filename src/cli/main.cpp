// floatdyn command-line entry point.
#include "src/cli/commands.hpp"

int main(int argc, char** argv) { return floatdyn::cli::run_command_line(argc, argv); }
