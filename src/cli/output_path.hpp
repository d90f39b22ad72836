// The -o file of a command, checked before any work is done: it must not be one of the command's inputs
// (compared by filesystem identity, so another spelling, a symbolic or a hard link of an input is caught),
// must not be a directory or another non-regular file, and its folder must let a file be created. An
// unrelated existing file is allowed: it is replaced, as HDF5 tools do, but only once the new file has
// started (ResultFile writes under a temporary name and renames it onto the path in start()).
#pragma once

#include <string>
#include <vector>

namespace floatdyn::cli {

// InputError ("command line: -o: ...", naming the path) when `output` cannot be the output of a command
// that reads `inputs`.
void check_output_path(const std::string& output, const std::vector<std::string>& inputs);

// The files a model reads: the model file, every base it `extends` (followed through the chain), and every
// file that a text value of the effective document names (tables, records, WAMIT files), resolved as the
// reader does, relative to the model's folder, and relative to each base's folder.
std::vector<std::string> model_input_files(const std::string& model_path, const std::string& effective_text);

}  // namespace floatdyn::cli
