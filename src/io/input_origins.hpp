// Where each part of a merged input document came from: the model file, a base file that it extends,
// or a --set assignment, so that an error names the source of the offending value. Parts are named by
// key path ("platform.members[2].d"); a path with no record of its own has the origin of its nearest
// recorded parent ("platform.members[2]", "platform.members", "platform", "").
//
// Sample use:
//   InputOrigins origins("base.yaml");        // the whole document came from base.yaml
//   origins.keep("name");                      // name stays base.yaml's when "" changes below
//   origins.set_own("", "model.yaml");         // the top-level map is model.yaml's, laid over base.yaml
//   origins.replace("environment.depth", "--set environment.depth=-5");
//   origins.source_of("environment.depth");    // "--set environment.depth=-5"
#pragma once

#include <map>
#include <string>

namespace floatdyn {

class InputOrigins {
 public:
  InputOrigins() = default;
  explicit InputOrigins(const std::string& document_source) { by_path_[""] = document_source; }

  // The value at path and everything below it came from source (records below path are dropped).
  void replace(const std::string& path, const std::string& source);
  // The node at path itself (a map laid over another) came from source; records below it stay.
  void set_own(const std::string& path, const std::string& source);
  // Records the origin path has now, so that a later set_own of a parent leaves it unchanged.
  void keep(const std::string& path);

  // The source of the value at path (that of its nearest recorded parent); fallback if none is recorded.
  std::string source_of(const std::string& path, const std::string& fallback = "") const;

 private:
  std::map<std::string, std::string> by_path_;
};

}  // namespace floatdyn
