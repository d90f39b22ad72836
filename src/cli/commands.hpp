// The floatdyn subcommands (run, statics, catenary, check, ...).
#pragma once

namespace floatdyn::cli {

// Parses argv, runs the subcommand, returns the process exit status (0 ok, 1 runtime failure,
// 2 bad input or usage).
int run_command_line(int argc, char** argv);

}  // namespace floatdyn::cli
