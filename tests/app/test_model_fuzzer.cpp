// A fuzzer of model files: fixed-seed mutants of the decks in validation/cases, each through `floatdyn
// statics`, `check` and a very short `run`, every invocation with a time limit. What each exit status must
// come with (the contract of docs and src/io/input_error.hpp):
//   0  the mutant is a valid model: nothing on stdout reads nan or inf, and a run's file has status "complete";
//   2  the mutant is refused as input: exactly one line on stderr, naming the mutant's file (or "--set", when
//      the mutant broke the path of the run's own --set), and no output file, not even a temporary one;
//   1  the computation failed on a model that passed every input check (a Newton solve that does not
//      converge on a physically absurd but well-formed model cannot always be foreseen): allowed, but with
//      exactly one line on stderr and a file, if any, whose status says "failed";
//   and on every path: no internal text (C++ library names, exception texts) reaches the user.
// Anything else fails: death by a signal (a crash, an abort), a time-out (a hang), another exit status.
// Failures are grouped into classes (command, what went wrong, the message with numbers and quoted text
// blanked); the test prints one example mutant per class.
//
// A mutant that hangs one command is not run through the commands after it (each would wait out its limit).
// FLOATDYN_FUZZ_MUTANTS (default 300), FLOATDYN_FUZZ_SEED (default 20240611) and FLOATDYN_FUZZ_TIME_SCALE
// (multiplies the per-invocation limits, e.g. 5 for a sanitizer build) tune it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

#include "src/io/hdf5_file.hpp"

namespace floatdyn {
namespace {

namespace fs = std::filesystem;

const std::string binary = FLOATDYN_BINARY;
const fs::path cases = fs::path(FLOATDYN_SOURCE_DIR) / "validation" / "cases";

double environment_number(const char* name, double fallback) {
  const char* text = std::getenv(name);
  return text ? std::atof(text) : fallback;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---------------------------------------------------------------------------------------------------
// Mutations of a deck's text

struct Mutant {
  std::string deck;       // the deck it came from
  std::string operation;  // what was done, for the report
  std::string text;
};

using Random = std::mt19937_64;

size_t pick(Random& random, size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(random); }

template <typename T>
const T& pick_from(Random& random, const std::vector<T>& items) {
  return items[pick(random, items.size())];
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

size_t indentation(const std::string& line) { return line.find_first_not_of(' '); }

bool is_content(const std::string& line) {
  const size_t i = indentation(line);
  return i != std::string::npos && line[i] != '#';
}

// Lines "  key: ..." (or "- key: ..."), outside comments.
const std::regex key_line(R"(^(\s*(?:- )?)([A-Za-z_][A-Za-z0-9_]*):(\s*)([^#]*?)(\s*#.*)?$)");
const std::regex number_token(R"((^|[\s\[,:])(-?[0-9]+(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?)(?=[\s,\]]|$))");

std::vector<size_t> lines_matching(const std::vector<std::string>& lines, const std::regex& pattern) {
  std::vector<size_t> out;
  for (size_t i = 0; i < lines.size(); ++i)
    if (is_content(lines[i]) && std::regex_search(lines[i], pattern)) out.push_back(i);
  return out;
}

// The lines below `at` indented deeper than it (its block), as a count.
size_t block_size(const std::vector<std::string>& lines, size_t at) {
  const size_t own = indentation(lines[at]);
  size_t n = 0;
  for (size_t i = at + 1; i < lines.size(); ++i) {
    if (!is_content(lines[i])) {
      ++n;
      continue;
    }
    if (indentation(lines[i]) <= own) break;
    ++n;
  }
  return n;
}

std::string code_part(const std::string& line) {
  const size_t hash = line.find(" #");
  return hash == std::string::npos ? line : line.substr(0, hash);
}

// A line whose value is a number or a flow collection ("d: 6.5", "rA: [0, 0, -20]", "- 3"), not free text
// such as a name (whose digits would print back as "inf" and look like a computed result).
bool numeric_value(const std::string& line) {
  const std::string code = code_part(line);
  size_t at = code.find(": ");
  at = at == std::string::npos ? code.find("- ") : at;
  if (at == std::string::npos) return false;
  const size_t value = code.find_first_not_of(' ', at + 2);
  return value != std::string::npos && std::string("-0123456789.[{").find(code[value]) != std::string::npos;
}

using Mutation = std::function<bool(std::vector<std::string>&, Random&, std::string&)>;

bool replace_number(std::vector<std::string>& lines, Random& random, std::string& what) {
  static const std::vector<std::string> hostile = {"0",     "-1",   "1e300", "-1e300", ".nan", ".inf",
                                                   "-.inf", "nan",  "inf",   "1e-300", "-1e-300",
                                                   "99999999999999999999", "2147483648", "-2147483649", "1e-12"};
  std::vector<size_t> candidates;
  for (const size_t i : lines_matching(lines, number_token))
    if (numeric_value(lines[i])) candidates.push_back(i);
  if (candidates.empty()) return false;
  const size_t at = pick_from(random, candidates);
  const std::string code = code_part(lines[at]);
  std::vector<std::smatch> found;
  for (auto it = std::sregex_iterator(code.begin(), code.end(), number_token); it != std::sregex_iterator(); ++it)
    found.push_back(*it);
  if (found.empty()) return false;
  const std::smatch& m = found[pick(random, found.size())];
  const std::string with = pick_from(random, hostile);
  const size_t position = static_cast<size_t>(m.position(2));
  what = "number " + m.str(2) + " -> " + with + " on line " + std::to_string(at + 1);
  lines[at] = code.substr(0, position) + with + code.substr(position + static_cast<size_t>(m.length(2)));
  return true;
}

bool delete_key(std::vector<std::string>& lines, Random& random, std::string& what) {
  const std::vector<size_t> keys = lines_matching(lines, key_line);
  if (keys.empty()) return false;
  const size_t at = pick_from(random, keys);
  what = "deleted \"" + code_part(lines[at]) + "\" and its block (line " + std::to_string(at + 1) + ")";
  std::string& line = lines[at];
  const bool list_item = line.find("- ") == indentation(line);
  const size_t n = block_size(lines, at);
  if (list_item) {  // keep the item itself: "- key: v" -> "- {}" would change more than one key
    line = std::string(indentation(line), ' ') + "- {}";
    return true;
  }
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(at), lines.begin() + static_cast<std::ptrdiff_t>(at + 1 + n));
  return true;
}

bool rename_key(std::vector<std::string>& lines, Random& random, std::string& what) {
  const std::vector<size_t> keys = lines_matching(lines, key_line);
  if (keys.empty()) return false;
  const size_t at = pick_from(random, keys);
  std::smatch m;
  std::regex_search(lines[at], m, key_line);
  static const std::vector<std::string> renames = {"_x", "s", "", "Key"};
  std::string key = m.str(2);
  const std::string suffix = pick_from(random, renames);
  std::string renamed = suffix.empty() ? key.substr(0, key.size() - 1) + "q" : key + suffix;
  what = "renamed key " + key + " -> " + renamed + " (line " + std::to_string(at + 1) + ")";
  lines[at] = m.str(1) + renamed + ":" + m.str(3) + m.str(4);
  return true;
}

bool duplicate_key(std::vector<std::string>& lines, Random& random, std::string& what) {
  const std::vector<size_t> keys = lines_matching(lines, key_line);
  if (keys.empty()) return false;
  const size_t at = pick_from(random, keys);
  std::string copy = lines[at];
  const size_t dash = copy.find("- ");
  if (dash == indentation(copy)) copy.replace(dash, 2, "  ");  // the same key again in the same item
  what = "duplicated \"" + code_part(copy) + "\" (line " + std::to_string(at + 1) + ")";
  const size_t n = block_size(lines, at);
  std::vector<std::string> block(lines.begin() + static_cast<std::ptrdiff_t>(at + 1),
                                 lines.begin() + static_cast<std::ptrdiff_t>(at + 1 + n));
  block.insert(block.begin(), copy);
  lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at + 1 + n), block.begin(), block.end());
  return true;
}

bool change_type(std::vector<std::string>& lines, Random& random, std::string& what) {
  const std::vector<size_t> keys = lines_matching(lines, key_line);
  if (keys.empty()) return false;
  const size_t at = pick_from(random, keys);
  std::smatch m;
  std::regex_search(lines[at], m, key_line);
  const std::string value = m.str(4);
  static const std::vector<std::string> scalars = {"3", "text", "true", "null", "''"};
  static const std::vector<std::string> lists = {"[1, 2]", "[]", "[[1], {a: 1}]", "[text]"};
  static const std::vector<std::string> maps = {"{a: 1}", "{}", "{x: [1]}"};
  std::string with;
  if (value.empty()) {  // a block map or list below: make it a scalar or a flow list
    with = pick(random, 2) ? pick_from(random, scalars) : pick_from(random, lists);
    const size_t n = block_size(lines, at);
    lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(at + 1), lines.begin() + static_cast<std::ptrdiff_t>(at + 1 + n));
  } else if (value.front() == '[') {
    with = pick(random, 2) ? pick_from(random, scalars) : pick_from(random, maps);
  } else if (value.front() == '{') {
    with = pick(random, 2) ? pick_from(random, scalars) : pick_from(random, lists);
  } else {
    with = pick(random, 2) ? pick_from(random, lists) : pick_from(random, maps);
  }
  what = "value of " + m.str(2) + " (line " + std::to_string(at + 1) + ") \"" + value + "\" -> " + with;
  lines[at] = m.str(1) + m.str(2) + ": " + with;
  return true;
}

bool lengthen_string(std::vector<std::string>& lines, Random& random, std::string& what) {
  std::vector<size_t> texts;
  for (const size_t i : lines_matching(lines, key_line)) {
    std::smatch m;
    std::regex_search(lines[i], m, key_line);
    const std::string v = m.str(4);
    if (!v.empty() && std::isalpha(static_cast<unsigned char>(v.front())) && v != "true" && v != "false") texts.push_back(i);
  }
  if (texts.empty()) return false;
  const size_t at = pick_from(random, texts);
  std::smatch m;
  std::regex_search(lines[at], m, key_line);
  std::string long_text;
  const size_t length = pick(random, 2) ? 300 : 100000;
  while (long_text.size() < length) long_text += m.str(4);
  what = "value of " + m.str(2) + " (line " + std::to_string(at + 1) + ") repeated to " + std::to_string(long_text.size()) + " characters";
  lines[at] = m.str(1) + m.str(2) + ": " + long_text;
  return true;
}

bool shorten_list(std::vector<std::string>& lines, Random& random, std::string& what) {
  const std::vector<size_t> candidates = lines_matching(lines, std::regex(R"(:\s*\[[^\]]*\])"));
  if (candidates.empty()) return false;
  const size_t at = pick_from(random, candidates);
  std::string line = code_part(lines[at]);
  const size_t open = line.find('['), close = line.find(']', open);
  const bool empty = pick(random, 2);
  if (empty) {
    line = line.substr(0, open) + "[]" + line.substr(close + 1);
  } else {
    const size_t last = line.rfind(',', close);
    if (last == std::string::npos || last < open) return false;
    line = line.substr(0, last) + line.substr(close);
  }
  what = std::string(empty ? "emptied" : "truncated") + " the list on line " + std::to_string(at + 1) + ": " + line;
  lines[at] = line;
  return true;
}

bool empty_block_list(std::vector<std::string>& lines, Random& random, std::string& what) {
  std::vector<size_t> parents;
  for (const size_t i : lines_matching(lines, key_line)) {
    std::smatch m;
    std::regex_search(lines[i], m, key_line);
    if (m.str(4).empty() && i + 1 < lines.size() && lines[i + 1].find("- ") == indentation(lines[i + 1])) parents.push_back(i);
  }
  if (parents.empty()) return false;
  const size_t at = pick_from(random, parents);
  const size_t n = block_size(lines, at);
  what = "emptied the block list \"" + code_part(lines[at]) + "\" (line " + std::to_string(at + 1) + ")";
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(at + 1), lines.begin() + static_cast<std::ptrdiff_t>(at + 1 + n));
  lines[at] = code_part(lines[at]) + " []";
  return true;
}

bool damage_syntax(std::vector<std::string>& lines, Random& random, std::string& what) {
  std::vector<size_t> content;
  for (size_t i = 0; i < lines.size(); ++i)
    if (is_content(lines[i])) content.push_back(i);
  const size_t at = pick_from(random, content);
  std::string& line = lines[at];
  static const std::vector<std::string> inserts = {"[", "]", "{", "}", ":", "\t", "\"", "'", "&", "*", "%", "- ",
                                                   "!!binary ", "? ", "|", ">", "@", "`", std::string(1, '\0')};
  const size_t where = pick(random, line.size() + 1);
  switch (pick(random, 4)) {
    case 0: {
      const std::string piece = pick_from(random, inserts);
      line.insert(where, piece);
      what = "inserted a syntax character into line " + std::to_string(at + 1);
      return true;
    }
    case 1:
      if (line.empty()) return false;
      line.erase(std::min(where, line.size() - 1), 1);
      what = "deleted a character of line " + std::to_string(at + 1);
      return true;
    case 2:
      line = (indentation(line) >= 1 ? line.substr(1) : " " + line);
      what = "shifted the indentation of line " + std::to_string(at + 1);
      return true;
    default:
      lines.resize(at);
      what = "truncated the file before line " + std::to_string(at + 1);
      return true;
  }
}

bool alias_trick(std::vector<std::string>& lines, Random& random, std::string& what) {
  switch (pick(random, 5)) {
    case 0:
      lines.push_back("loop: &M {a: *M}");
      what = "appended a recursive map alias";
      return true;
    case 1:
      lines.push_back("loop: &L [1, *L]");
      what = "appended a recursive list alias";
      return true;
    case 2: {
      std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
      for (int i = 1; i < 9; ++i)
        bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) + ", *a" +
                std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" +
                std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" +
                std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + "]\n";
      lines.push_back(bomb);
      what = "appended an alias bomb (nine levels, 10^9 leaves)";
      return true;
    }
    case 3: {
      const std::vector<size_t> numbers = lines_matching(lines, number_token);
      if (numbers.empty()) return false;
      const size_t at = pick_from(random, numbers);
      lines[at] = std::regex_replace(code_part(lines[at]), number_token, "$1*undefined", std::regex_constants::format_first_only);
      what = "an undefined alias on line " + std::to_string(at + 1);
      return true;
    }
    default: {  // anchor one key's value and alias it as another key's value
      const std::vector<size_t> keys = lines_matching(lines, key_line);
      if (keys.size() < 2) return false;
      size_t a = pick_from(random, keys), b = pick_from(random, keys);
      if (a > b) std::swap(a, b);
      if (a == b) return false;
      std::smatch ma, mb;
      const std::string la = lines[a], lb = lines[b];
      std::regex_search(la, ma, key_line);
      std::regex_search(lb, mb, key_line);
      lines[a] = ma.str(1) + ma.str(2) + ": &shared " + ma.str(4);
      if (ma.str(4).empty()) lines[a] = ma.str(1) + ma.str(2) + ": &shared";
      lines[b] = mb.str(1) + mb.str(2) + ": *shared";
      const size_t n = mb.str(4).empty() ? block_size(lines, b) : 0;
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(b + 1), lines.begin() + static_cast<std::ptrdiff_t>(b + 1 + n));
      what = "the value of " + ma.str(2) + " (line " + std::to_string(a + 1) + ") aliased as that of " + mb.str(2) +
             " (line " + std::to_string(b + 1) + ")";
      return true;
    }
  }
}

bool whole_file(std::vector<std::string>& lines, Random& random, std::string& what) {
  switch (pick(random, 6)) {
    case 0: lines.clear(); what = "an empty file"; return true;
    case 1: lines = {"# only a comment"}; what = "a comment-only file"; return true;
    case 2: lines = {"- 1", "- 2"}; what = "a list as the whole file"; return true;
    case 3: lines = {"42"}; what = "a scalar as the whole file"; return true;
    case 4: {
      const std::string text = join_lines(lines);
      std::string utf16 = "\xFF\xFE";
      for (const char c : text) utf16 += std::string{c, '\0'};
      lines = {utf16};
      what = "the deck as UTF-16";
      return true;
    }
    default: {
      for (std::string& l : lines)
        if (l.rfind("extends:", 0) == 0) {
          static const std::vector<std::string> targets = {"''", "mutant.yaml", "missing.yaml", "[a, b]", "/"};
          const std::string to = pick_from(random, targets);
          what = "extends -> " + to;
          l = "extends: " + to;
          return true;
        }
      return false;
    }
  }
}

Mutant mutate(const std::string& deck, const std::string& text, Random& random) {
  static const std::vector<std::pair<Mutation, int>> mutations = {
      {replace_number, 30}, {delete_key, 10}, {rename_key, 8},      {duplicate_key, 8},   {change_type, 12},
      {lengthen_string, 4}, {shorten_list, 6}, {empty_block_list, 4}, {damage_syntax, 8}, {alias_trick, 6},
      {whole_file, 4}};
  std::vector<int> weights;
  for (const auto& m : mutations) weights.push_back(m.second);
  std::discrete_distribution<size_t> choose(weights.begin(), weights.end());
  for (;;) {
    std::vector<std::string> lines = split_lines(text);
    std::string what;
    if (mutations[choose(random)].first(lines, random, what)) return {deck, what, join_lines(lines)};
  }
}

// ---------------------------------------------------------------------------------------------------
// Running floatdyn on a mutant

struct Outcome {
  bool hung = false;
  int signal = 0;   // killed by
  int status = -1;  // exit status
  std::string out, err;
  double seconds = 0.0;
};

Outcome run_floatdyn(const std::vector<std::string>& arguments, const fs::path& dir, double limit_seconds) {
  const fs::path out = dir / "stdout", err = dir / "stderr";
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child == 0) {
    std::vector<char*> argv{const_cast<char*>(binary.c_str())};
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) _exit(126);
    if (chdir(dir.c_str()) != 0) _exit(126);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  Outcome o;
  int raw = 0;
  for (;;) {
    const pid_t done = waitpid(child, &raw, WNOHANG);
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done == child) break;
    if (o.seconds > limit_seconds) {
      kill(child, SIGKILL);
      waitpid(child, &raw, 0);
      o.hung = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (!o.hung && WIFSIGNALED(raw)) o.signal = WTERMSIG(raw);
  if (!o.hung && WIFEXITED(raw)) o.status = WEXITSTATUS(raw);
  o.out = slurp(out);
  o.err = slurp(err);
  return o;
}

// The message with the mutant's path, numbers and quoted text blanked: the same defect on other values.
std::string message_shape(std::string message, const std::string& mutant_path) {
  for (size_t at; (at = message.find(mutant_path)) != std::string::npos;) message.replace(at, mutant_path.size(), "FILE");
  const std::string folder = fs::path(mutant_path).parent_path().string() + "/";
  for (size_t at; (at = message.find(folder)) != std::string::npos;) message.replace(at, folder.size(), "DIR/");
  message = std::regex_replace(message, std::regex(R"("[^"]*")"), "\"...\"");
  message = std::regex_replace(message, std::regex(R"(-?[0-9][0-9.eE+-]*|-?nan|-?inf)"), "N");
  message = std::regex_replace(message, std::regex(R"([a-z]+[0-9]*\.node[N]*\.)"), "node.");
  if (message.size() > 110) message = message.substr(0, 110) + "...";
  if (!message.empty() && message.back() == '\n') message.pop_back();
  return message;
}

bool internal_text(const std::string& err) {
  static const std::vector<std::string> markers = {"std::", "bad_alloc", "stod", "stoi", "basic_string", "_M_",
                                                   "LineProblem", "ResultFile::", "what():", "Assertion"};
  return std::any_of(markers.begin(), markers.end(), [&](const std::string& m) { return err.find(m) != std::string::npos; });
}

bool reads_nan_or_inf(const std::string& out) {
  static const std::regex pattern(R"((^|[^A-Za-z_])-?(nan|inf)([^A-Za-z_]|$))", std::regex::icase);
  return std::regex_search(out, pattern);
}

// Lines on stderr other than warnings (a warning, e.g. past the breaking limit, may precede the one error line).
long error_lines(const std::string& err) {
  long lines = 0;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("floatdyn: warning:", 0) != 0) ++lines;
  return lines;
}

bool partial_file_left(const fs::path& dir) {
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".partial") != std::string::npos) return true;
  return false;
}

// "" if the outcome keeps the contract, else the failure class.
std::string judge(const std::string& command, const Outcome& o, const fs::path& mutant, const fs::path& output) {
  const long lines = error_lines(o.err);
  const std::string shape = message_shape(o.err, mutant.string());
  if (o.hung) return command + ": hang (no answer in the time limit)";
  if (o.signal) return command + ": killed by signal " + std::to_string(o.signal) + ": " + shape;
  if (o.status != 0 && o.status != 1 && o.status != 2) return command + ": exit " + std::to_string(o.status) + ": " + shape;
  if (internal_text(o.err)) return command + ": internal text reaches the user: " + shape;
  if (o.status == 0) {
    if (reads_nan_or_inf(o.out)) return command + ": exit 0 with nan or inf in the output";
    if (command == "run") {
      std::string status;
      try {
        status = read_string_attribute(output.string(), "/", "status");
      } catch (const std::exception&) {
        status = "(unreadable)";
      }
      if (status != "complete") return "run: exit 0 but the file's status is " + status;
    }
    return "";
  }
  if (lines != 1) return command + ": exit " + std::to_string(o.status) + " with " + std::to_string(lines) + " lines on stderr";
  if (o.status == 2) {
    const bool names_file = o.err.find(mutant.string()) != std::string::npos ||
                            o.err.find(mutant.filename().string()) != std::string::npos ||
                            (command == "run" && o.err.find("--set") != std::string::npos);
    if (!names_file) return command + ": exit 2 not naming the file: " + shape;
    if (fs::exists(output) || partial_file_left(mutant.parent_path())) return command + ": exit 2 left an output file";
    return "";
  }
  if (fs::exists(output)) {
    std::string status;
    try {
      status = read_string_attribute(output.string(), "/", "status");
    } catch (const std::exception&) {
    }
    if (status.rfind("failed", 0) != 0) return "run: exit 1 leaving a file of status \"" + status + "\"";
  }
  return "";
}

// The interval of the run's two output rows (s): a multiple of every deck's time step.
std::string run_interval(const std::string& deck, const std::string& text) {
  if (deck == "oc4-semi-1to50.yaml") return "0.035";
  if (deck == "mirai-1to50.yaml" || text.find("extends: mirai-1to50.yaml") != std::string::npos) return "0.01";
  return "0.25";
}

struct FailureClass {
  int count = 0;
  Mutant example;
  std::string command;
  std::string err;
};

TEST(ModelFuzzer, EveryMutantGetsAResultOrOneInputErrorLine) {
  const int mutants = static_cast<int>(environment_number("FLOATDYN_FUZZ_MUTANTS", 300));
  const auto seed = static_cast<std::uint64_t>(environment_number("FLOATDYN_FUZZ_SEED", 20240611));
  const double time_scale = environment_number("FLOATDYN_FUZZ_TIME_SCALE", 1.0);
  std::string pattern = (fs::temp_directory_path() / "floatdyn-fuzz-XXXXXX").string();
  ASSERT_NE(mkdtemp(pattern.data()), nullptr);
  const fs::path dir = pattern;
  fs::copy(cases, dir / "cases");
  fs::copy(cases.parent_path() / "data", dir / "data", fs::copy_options::recursive);  // the decks' MoorDyn and RAFT files
  std::vector<std::pair<std::string, std::string>> decks;
  for (const fs::directory_entry& e : fs::directory_iterator(cases))
    if (e.path().extension() == ".yaml") decks.emplace_back(e.path().filename().string(), slurp(e.path()));
  std::sort(decks.begin(), decks.end());
  ASSERT_FALSE(decks.empty());

  Random random(seed);
  const fs::path mutant_path = dir / "cases" / "mutant.yaml";
  const fs::path output = dir / "cases" / "mutant.h5";
  std::map<std::string, FailureClass> failures;
  std::map<std::string, int> exits;
  for (int i = 0; i < mutants; ++i) {
    const auto& [deck, text] = decks[pick(random, decks.size())];
    const Mutant m = mutate(deck, text, random);
    std::ofstream(mutant_path, std::ios::binary) << m.text;
    const std::string interval = run_interval(deck, m.text);
    const std::string duration = std::to_string(2 * std::stod(interval));
    const std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
        {"statics", {"statics", mutant_path.string()}},
        {"check", {"check", mutant_path.string()}},
        {"run", {"run", mutant_path.string(), "--quiet", "-o", output.string(), "--set",
                 "simulation.output_dt=" + interval, "--set", "simulation.duration=" + duration}}};
    for (const auto& [name, arguments] : commands) {
      fs::remove(output);
      const Outcome o = run_floatdyn(arguments, dir, (name == "run" ? 10.0 : 5.0) * time_scale);
      ++exits[name + " " + (o.hung ? "hang" : o.signal ? "signal" : std::to_string(o.status))];
      const std::string failure = judge(name, o, mutant_path, output);
      if (failure.empty()) continue;
      FailureClass& c = failures[failure];
      if (c.count++ == 0) c = {1, m, name, o.err.substr(0, 300)};
      if (o.hung) break;  // the same reader would hang the other commands too: spare their time limits
    }
  }
  std::ostringstream report;
  report << mutants << " mutants (seed " << seed << "); outcomes:";
  for (const auto& [k, n] : exits) report << " [" << k << "] " << n;
  report << "\n" << failures.size() << " failure classes:\n";
  for (const auto& [name, c] : failures)
    report << "* " << name << " (" << c.count << "x)\n    example: " << c.example.deck << ": " << c.example.operation
           << "\n    stderr: " << c.err << (c.err.empty() || c.err.back() != '\n' ? "\n" : "");
  std::cout << report.str();
  EXPECT_TRUE(failures.empty()) << failures.size() << " failure classes, listed above";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace floatdyn
