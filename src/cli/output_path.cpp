#include "src/cli/output_path.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <yaml-cpp/yaml.h>

#include "src/io/input_error.hpp"

namespace floatdyn::cli {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& expected) { throw InputError("command line", "-o", expected); }

// The folder the file will be created in: that of the file a symbolic link points to, as ResultFile writes.
fs::path folder_of(const std::string& output) {
  std::error_code error;
  fs::path target = fs::weakly_canonical(fs::absolute(output, error), error);
  if (error) target = fs::absolute(output);
  return target.parent_path();
}

// Creates and removes a file in folder: the most direct test that the output can be written there.
void require_creatable(const std::string& output) {
  const fs::path folder = folder_of(output);
  std::string probe = (folder / ".floatdyn-probe-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0)
    refuse("cannot create \"" + output + "\": " + std::strerror(errno) + " (folder \"" + folder.string() + "\")");
  ::close(fd);
  ::unlink(probe.c_str());
}

// The chain model -> base -> base of base ..., as far as each file names a base (the reader has read them all).
std::vector<std::string> extends_chain(const std::string& model_path) {
  constexpr int longest_chain = 16;
  std::vector<std::string> chain{model_path};
  for (int depth = 0; depth < longest_chain; ++depth) {
    YAML::Node root;
    try {
      root = YAML::LoadFile(chain.back());
    } catch (const YAML::Exception&) {
      break;
    }
    if (!root.IsMap() || !root["extends"] || !root["extends"].IsScalar()) break;
    chain.push_back((fs::path(chain.back()).parent_path() / root["extends"].Scalar()).string());
  }
  return chain;
}

// Every scalar of the document, at most `budget` nodes visited (aliases may share nodes many times).
std::vector<std::string> scalars_of(const YAML::Node& root, long budget) {
  std::vector<std::string> out;
  std::vector<YAML::Node> pending{root};
  while (!pending.empty() && budget-- > 0) {
    const YAML::Node node = pending.back();
    pending.pop_back();
    if (node.IsScalar()) out.push_back(node.Scalar());
    if (node.IsSequence())
      for (const YAML::Node& item : node) pending.push_back(item);
    if (node.IsMap())
      for (const auto& entry : node) pending.push_back(entry.second);
  }
  return out;
}

}  // namespace

void check_output_path(const std::string& output, const std::vector<std::string>& inputs) {
  if (output.empty()) refuse("expected the path of the output file");
  std::error_code error;
  const fs::file_status status = fs::status(output, error);
  if (fs::is_directory(status)) refuse("expected a file, got the directory \"" + output + "\"");
  if (fs::exists(status) && !fs::is_regular_file(status))
    refuse("expected a regular file, got \"" + output + "\" (a device, pipe or socket)");
  if (fs::exists(status))
    for (const std::string& input : inputs)
      if (fs::equivalent(output, input, error))
        refuse("\"" + output + "\" is an input of this command" + (input == output ? "" : " (" + input + ")") +
               "; writing it would destroy it: choose another output file");
  require_creatable(output);
}

std::vector<std::string> model_input_files(const std::string& model_path, const std::string& effective_text) {
  constexpr long visited_nodes = 100000;
  constexpr std::size_t longest_path = 4096;
  std::vector<std::string> files = extends_chain(model_path);
  std::vector<fs::path> folders;
  for (const std::string& f : files) folders.push_back(fs::path(f).parent_path());
  YAML::Node document;
  try {
    document = YAML::Load(effective_text);
  } catch (const YAML::Exception&) {
    return files;
  }
  for (const std::string& text : scalars_of(document, visited_nodes)) {
    if (text.empty() || text.size() > longest_path) continue;
    for (const fs::path& folder : folders) {
      const fs::path candidate = fs::path(text).is_absolute() ? fs::path(text) : folder / text;
      std::error_code error;
      if (fs::is_regular_file(candidate, error)) files.push_back(candidate.string());
    }
  }
  return files;
}

}  // namespace floatdyn::cli
