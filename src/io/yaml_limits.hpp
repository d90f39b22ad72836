// Limits on a YAML input, checked before the text is built into nodes, so that no later walk over the
// document (key checks, merges, emission) can recurse without end or take unbounded time:
//   - the text: at most max_yaml_bytes, UTF-8 (an optional byte-order mark), no NUL bytes; an HDF5
//     file, UTF-16/32 text or other binary data is named as such;
//   - the structure: an alias may not refer to the node it is inside (`loop: &M {a: *M}`), collections
//     nest at most max_yaml_depth deep and the document has at most max_yaml_nodes nodes, both counted
//     with every alias expanded (an "alias bomb" of nine nested levels of ten is refused as it is read).
// Each violation is an InputError naming the source (a file, or "--set ...") and, for the structure,
// the line and column.
#pragma once

#include <cstddef>
#include <string>

namespace floatdyn {

inline constexpr std::size_t max_yaml_bytes = 4 * 1024 * 1024;
inline constexpr std::size_t max_yaml_depth = 64;
inline constexpr std::size_t max_yaml_nodes = 250'000;

// The encoding and size of text read from source.
void check_yaml_text(const std::string& text, const std::string& source);

// The aliases, nesting depth and expanded node count of the YAML in text (assumed to pass
// check_yaml_text); a YAML syntax error is left for the parser that builds the nodes to report.
void check_yaml_structure(const std::string& text, const std::string& source);

}  // namespace floatdyn
