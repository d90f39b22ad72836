#include "src/io/input_origins.hpp"

namespace floatdyn {

namespace {

// "a.b[2].c" -> "a.b[2]" -> "a.b" -> "a" -> "".
std::string parent_path(const std::string& path) {
  const std::size_t cut = path.find_last_of(".[");
  return cut == std::string::npos ? "" : path.substr(0, cut);
}

bool is_below(const std::string& path, const std::string& parent) {
  if (parent.empty()) return true;
  if (path.compare(0, parent.size(), parent) != 0) return false;
  return path.size() == parent.size() || path[parent.size()] == '.' || path[parent.size()] == '[';
}

}  // namespace

void InputOrigins::replace(const std::string& path, const std::string& source) {
  for (auto it = by_path_.lower_bound(path); it != by_path_.end() && it->first.compare(0, path.size(), path) == 0;)
    it = is_below(it->first, path) ? by_path_.erase(it) : std::next(it);
  by_path_[path] = source;
}

void InputOrigins::set_own(const std::string& path, const std::string& source) { by_path_[path] = source; }

void InputOrigins::keep(const std::string& path) { by_path_[path] = source_of(path); }

std::string InputOrigins::source_of(const std::string& path, const std::string& fallback) const {
  for (std::string p = path;; p = parent_path(p)) {
    if (const auto found = by_path_.find(p); found != by_path_.end()) return found->second;
    if (p.empty()) return fallback;
  }
}

}  // namespace floatdyn
