// floatdyn command-line entry point.
#include "src/cli/commands.hpp"
#include "src/io/hdf5_file.hpp"

int main(int argc, char** argv) {
  floatdyn::hdf5::silence_errors();  // every HDF5 failure is reported by the command, in one line
  return floatdyn::cli::run_command_line(argc, argv);
}
