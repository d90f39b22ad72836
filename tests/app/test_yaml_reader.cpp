#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "tests/support/input_files.hpp"
#include "src/io/yaml_reader.hpp"

namespace floatdyn {
namespace {

const char* const model_text = R"(environment:
  depth: 200
  dpeth: 300
  current: [0.1, 0.2, 0.0]
platform:
  name: "OC4"
  cog: [0, -8]
  members:
    - {d: [6.5, 6.5], Cd: 0.56}
    - {d: [12, 12], Cd: 0.61}
    - {d: [24, -6.5], Cd: 0.68}
mooring:
  lines:
    - {type: chain, length: 835.5}
    - {type: chain, lenght: 835.5}
simulation:
  dt: 0.1
  steps: 1200
  integrator: newmark
  adaptive: false
)";

YamlReader model() { return YamlReader::from_string(model_text, "model.yaml"); }

// The one-line message of the InputError that f throws; a test failure if it throws nothing else.
using testing::message_of;

TEST(YamlReader, ReadsValuesOfEveryType) {
  const YamlReader reader = model();
  const InputNode root = reader.root();
  EXPECT_EQ(root.child("environment").positive("depth", "water depth, m"), 200.0);
  EXPECT_EQ(root.child("platform").text("name"), "OC4");
  EXPECT_EQ(root.child("simulation").integer("steps"), 1200);
  EXPECT_FALSE(root.child("simulation").boolean("adaptive"));
  EXPECT_EQ(root.child("simulation").choice("integrator", {"newmark", "hht", "ida"}), "newmark");
  EXPECT_EQ(root.child("environment").vector3("current"), Eigen::Vector3d(0.1, 0.2, 0.0));
  const std::vector<InputNode> members = root.child("platform").sequence("members");
  ASSERT_EQ(members.size(), 3u);
  EXPECT_EQ(members[1].path(), "platform.members[1]");
  EXPECT_EQ(members[1].numbers("d", 2), (std::vector<double>{12.0, 12.0}));
  EXPECT_EQ(members[2].number("Cd"), 0.68);
  EXPECT_EQ(root.child("simulation").number("t_end", 600.0), 600.0);
  EXPECT_FALSE(root.optional_child("wind").has_value());
}

TEST(YamlReader, MissingKeyNamesPathAndExpectation) {
  const YamlReader reader = model();
  EXPECT_EQ(message_of([&] { reader.root().child("environment").positive("gravity", "g, m/s^2"); }),
            "model.yaml: environment.gravity: missing required key, expected a positive number (g, m/s^2)");
  EXPECT_EQ(message_of([&] { reader.root().child("wind"); }),
            "model.yaml: wind: missing required key, expected a map");
}

TEST(YamlReader, WrongTypeShowsWhatWasWritten) {
  const YamlReader reader = YamlReader::from_string(
      "a: abc\nb: 1.0e3x\nc: true\nd: [1, 2]\ne: ~\nf: \"3.5\"\ng: 3.5\nh: yes\ni: +1e3\nj:\n", "in.yaml");
  const InputNode root = reader.root();
  EXPECT_EQ(message_of([&] { root.number("a"); }), "in.yaml: a: expected a number, got \"abc\"");
  EXPECT_EQ(message_of([&] { root.number("b"); }), "in.yaml: b: expected a number, got \"1.0e3x\"");
  EXPECT_EQ(message_of([&] { root.number("c"); }), "in.yaml: c: expected a number, got \"true\"");
  EXPECT_EQ(message_of([&] { root.number("d"); }), "in.yaml: d: expected a number, got a sequence");
  EXPECT_EQ(message_of([&] { root.number("e", 1.0); }), "in.yaml: e: expected a number, got null");
  EXPECT_EQ(message_of([&] { root.number("j"); }), "in.yaml: j: expected a number, got null");
  EXPECT_EQ(message_of([&] { root.number("f"); }),
            "in.yaml: f: expected a number, got \"3.5\" (quoted text)");
  EXPECT_EQ(message_of([&] { root.integer("g"); }), "in.yaml: g: expected an integer, got 3.5");
  EXPECT_EQ(message_of([&] { root.boolean("h"); }), "in.yaml: h: expected true or false, got \"yes\"");
  EXPECT_EQ(message_of([&] { root.text("d"); }), "in.yaml: d: expected text, got a sequence");
  EXPECT_EQ(message_of([&] { root.child("g"); }), "in.yaml: g: expected a map, got 3.5");
  EXPECT_EQ(root.number("i"), 1000.0);
  EXPECT_EQ(root.text("f"), "3.5");
}

TEST(YamlReader, NonPositiveValueInASequence) {
  const YamlReader reader = YamlReader::from_string(model_text, "validation/cases/oc4.yaml");
  const InputNode member = reader.root().child("platform").sequence("members")[2];
  EXPECT_EQ(message_of([&] { member.positives("d", "diameter, m"); }),
            "validation/cases/oc4.yaml: platform.members[2].d[1]: expected a positive number "
            "(diameter, m), got -6.5");
  EXPECT_EQ(reader.root().child("platform").sequence("members")[1].positives("d", "diameter, m"),
            (std::vector<double>{12.0, 12.0}));
}

TEST(YamlReader, NonNegativeAndPositiveBounds) {
  const YamlReader reader = YamlReader::from_string("zero: 0\nneg: -1e-9\n", "b.yaml");
  const InputNode root = reader.root();
  EXPECT_EQ(root.non_negative("zero", "draft, m"), 0.0);
  EXPECT_EQ(message_of([&] { root.positive("zero", "mass, kg"); }),
            "b.yaml: zero: expected a positive number (mass, kg), got 0");
  EXPECT_EQ(message_of([&] { root.non_negative("neg", 1.0, "draft, m"); }),
            "b.yaml: neg: expected a non-negative number (draft, m), got -1e-9");
}

TEST(YamlReader, ChoiceSuggestsTheNearestAllowedValue) {
  const YamlReader reader = YamlReader::from_string("integrator: nwmark\n", "s.yaml");
  EXPECT_EQ(message_of([&] { reader.root().choice("integrator", {"newmark", "hht", "ida"}); }),
            "s.yaml: integrator: expected one of [newmark, hht, ida], got \"nwmark\" (did you mean "
            "\"newmark\"?)");
}

TEST(YamlReader, UnknownKeyInAMapSuggestsTheNearestKnownKey) {
  const YamlReader reader = model();
  const InputNode environment = reader.root().child("environment");
  environment.number("depth");
  environment.numbers("current");
  EXPECT_EQ(message_of([&] { environment.reject_unknown_keys(); }),
            "model.yaml: environment.dpeth: unknown key (did you mean \"depth\"?)");
}

TEST(YamlReader, UnknownKeyWithoutANearOneListsTheKnownKeys) {
  const YamlReader reader = YamlReader::from_string("depth: 1\nzzzzzz: 2\n", "u.yaml");
  reader.root().number("depth");
  EXPECT_EQ(message_of([&] { reader.root().reject_unknown_keys(); }),
            "u.yaml: zzzzzz: unknown key (known here: depth)");
}

TEST(YamlReader, HasDoesNotCountAsReading) {
  const YamlReader reader = YamlReader::from_string("depth: 1\n", "h.yaml");
  EXPECT_TRUE(reader.root().has("depth"));
  EXPECT_EQ(message_of([&] { reader.reject_unknown_keys(); }), "h.yaml: depth: unknown key");
}

// Reads everything in model_text except mooring.lines[1].length (misspelt "lenght" in the file).
void read_model(const YamlReader& reader) {
  const InputNode root = reader.root();
  const InputNode environment = root.child("environment");
  environment.number("depth");
  environment.number("dpeth");
  environment.vector3("current");
  const InputNode platform = root.child("platform");
  platform.text("name");
  platform.numbers("cog");
  for (const InputNode& member : platform.sequence("members")) {
    member.numbers("d");
    member.number("Cd");
  }
  for (const InputNode& line : root.child("mooring").sequence("lines")) {
    line.choice("type", {"chain"});
    line.positive("length", 1.0, "length, m");
  }
  const InputNode simulation = root.child("simulation");
  simulation.number("dt");
  simulation.integer("steps");
  simulation.text("integrator");
  simulation.boolean("adaptive");
}

TEST(YamlReader, NestedUnknownKeyIsFoundAfterReading) {
  const YamlReader reader = model();
  read_model(reader);
  EXPECT_EQ(message_of([&] { reader.reject_unknown_keys(); }),
            "model.yaml: mooring.lines[1].lenght: unknown key (did you mean \"length\"?)");
}

TEST(YamlReader, UnreadSectionIsReportedAsOneKey) {
  const YamlReader reader = model();
  const InputNode environment = reader.root().child("environment");
  environment.number("depth");
  environment.number("dpeth");
  environment.numbers("current");
  EXPECT_EQ(message_of([&] { reader.reject_unknown_keys(); }),
            "model.yaml: platform: unknown key (known here: environment)");
}

TEST(YamlReader, SyntaxErrorGivesLineAndColumn) {
  const std::string text = "environment:\n  depth: 200\n  waves: @regular\n";
  EXPECT_EQ(message_of([&] { YamlReader::from_string(text, "model.yaml"); }),
            "model.yaml:3:10: YAML syntax error: unknown token");
}

TEST(YamlReader, DuplicateKeyIsAnError) {
  EXPECT_EQ(message_of([] { YamlReader::from_string("a:\n  b: 1\n  b: 2\n", "d.yaml"); }),
            "d.yaml: a.b: duplicate key");
}

TEST(YamlReader, AliasesOfCompleteNodesAreRead) {
  const YamlReader reader = YamlReader::from_string("a: &x [1, 2]\nb: *x\nc: {d: *x}\n", "a.yaml");
  EXPECT_EQ(reader.root().numbers("b"), (std::vector<double>{1, 2}));
  EXPECT_EQ(reader.root().child("c").numbers("d"), (std::vector<double>{1, 2}));
}

TEST(YamlReader, RecursiveAliasesAreRefusedWithTheirPlace) {
  EXPECT_EQ(message_of([] { YamlReader::from_string("x: 1\nloop: &M {a: *M}\n", "m.yaml"); }),
            "m.yaml:2:14: loop.a: the alias *M refers to a node that contains it (a recursive alias); expected "
            "aliases of complete nodes");
  EXPECT_EQ(message_of([] { YamlReader::from_string("loop: &L [1, [2, *L]]\n", "m.yaml"); }),
            "m.yaml:1:18: loop[1][1]: the alias *L refers to a node that contains it (a recursive alias); expected "
            "aliases of complete nodes");
}

TEST(YamlReader, NodeCountAndDepthAreCountedWithAliasesExpanded) {
  // l0..l4 hold 123461 nodes in all, within max_yaml_nodes (250000); l5 adds ten times 111111.
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 6; ++level) {
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) text += (i ? ", *l" : "*l") + std::to_string(level - 1);
    text += "]\n";
  }
  const std::size_t fifth = text.find("l5:");
  EXPECT_NO_THROW(YamlReader::from_string(text.substr(0, fifth), "ok.yaml"));
  // Nodes before l5: the root map, six keys, 11 + 111 + ... + 111111 in l0..l4; l5's second alias passes 250000.
  EXPECT_EQ(message_of([&] { YamlReader::from_string(text, "bomb.yaml"); }),
            "bomb.yaml:6:15: l5[1]: expected at most 250000 nodes with aliases expanded, got more (an alias bomb?)");
  // The top-level map is the first of the 64 levels.
  EXPECT_NO_THROW(YamlReader::from_string("a: " + std::string(63, '[') + std::string(63, ']'), "deep.yaml"));
  const std::string deep =
      message_of([] { YamlReader::from_string("a: " + std::string(64, '[') + std::string(64, ']'), "deep.yaml"); });
  EXPECT_EQ(deep.rfind("deep.yaml:1:67: a[0][0][0]", 0), 0u) << deep;  // the long path is clipped
  EXPECT_NE(deep.find("[0]: expected collections nested at most 64 deep with aliases expanded, got deeper"),
            std::string::npos) << deep;
}

TEST(YamlReader, TextThatIsNotUtf8IsRefused) {
  EXPECT_EQ(message_of([] { YamlReader::from_string(std::string("a: 1\nb: x\0y\n", 12), "n.yaml"); }),
            "n.yaml:2:5: expected YAML text, got a NUL byte (a binary file?)");
  EXPECT_EQ(message_of([] { YamlReader::from_string("a: 1\nb: \xc3\x28\n", "l.yaml"); }),
            "l.yaml:2:4: expected UTF-8 text, got a byte that is not UTF-8 (save the file as UTF-8)");
  EXPECT_EQ(message_of([] { YamlReader::from_string("\xfe\xff\0a", "b.yaml"); }),
            "b.yaml: expected YAML text, got UTF-16 text (save the file as UTF-8)");
  EXPECT_EQ(YamlReader::from_string("\xef\xbb\xbfname: caf\xc3\xa9\n", "u.yaml").root().text("name"), "caf\xc3\xa9");
}

TEST(YamlReader, SetValuesObeyTheSameLimits) {
  YamlReader reader = model();
  EXPECT_EQ(message_of([&] { reader.set("simulation.dt=&A [*A]"); }),
            "--set simulation.dt=&A [*A]:1:5: [0]: the alias *A refers to a node that contains it (a recursive "
            "alias); expected aliases of complete nodes");
}

TEST(YamlReader, FromFileReadsAndNamesTheFile) {
  const std::string path = ::testing::TempDir() + "floatdyn_yaml_reader_test.yaml";
  {
    std::ofstream out(path);
    out << "environment:\n  depth: -3\n";
  }
  const YamlReader reader = YamlReader::from_file(path);
  EXPECT_EQ(reader.text(), "environment:\n  depth: -3\n");
  EXPECT_EQ(message_of([&] { reader.root().child("environment").positive("depth", "water depth, m"); }),
            path + ": environment.depth: expected a positive number (water depth, m), got -3");
  std::filesystem::remove(path);
  EXPECT_EQ(message_of([&] { YamlReader::from_file(path); }), path + ": no such file");
}

TEST(YamlReader, WrongSequenceLength) {
  const YamlReader reader = model();
  EXPECT_EQ(message_of([&] { reader.root().child("platform").vector3("cog"); }),
            "model.yaml: platform.cog: expected 3 numbers, got 2");
  EXPECT_EQ(message_of([&] { reader.root().child("platform").numbers("name"); }),
            "model.yaml: platform.name: expected a sequence of numbers, got \"OC4\"");
}

TEST(YamlReader, SetOverridesAndAddsValuesThatAreReadBack) {
  YamlReader reader = model();
  reader.set("environment.depth=320");
  reader.set("platform.members[0].Cd=0.7");
  reader.set("environment.current=[1, 2, 3]");
  reader.set("simulation.t_end=600");
  const InputNode root = reader.root();
  EXPECT_EQ(root.child("environment").number("depth"), 320.0);
  EXPECT_EQ(root.child("platform").sequence("members")[0].number("Cd"), 0.7);
  EXPECT_EQ(root.child("platform").sequence("members")[1].number("Cd"), 0.61);
  EXPECT_EQ(root.child("environment").vector3("current"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(root.child("simulation").number("t_end"), 600.0);
  EXPECT_EQ(reader.text(), model_text);

  const YamlReader replay = YamlReader::from_string(reader.effective_text(), "effective.yaml");
  EXPECT_EQ(replay.root().child("environment").number("depth"), 320.0);
  EXPECT_EQ(replay.root().child("platform").sequence("members")[0].number("Cd"), 0.7);
  EXPECT_EQ(replay.root().child("environment").vector3("current"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(replay.root().child("simulation").number("t_end"), 600.0);
  EXPECT_EQ(replay.root().child("platform").text("name"), "OC4");
  EXPECT_EQ(message_of([&] { replay.root().child("platform").number("name"); }),
            "effective.yaml: platform.name: expected a number, got \"OC4\"");
}

TEST(YamlReader, SetOnAMissingPathNamesTheSetOption) {
  YamlReader reader = model();
  EXPECT_EQ(message_of([&] { reader.set("environmnt.depth=3"); }),
            "--set environmnt.depth=3: environmnt: not found in model.yaml (did you mean \"environment\"?)");
  EXPECT_EQ(message_of([&] { reader.set("platform.members[5].Cd=1"); }),
            "--set platform.members[5].Cd=1: platform.members[5]: not found in model.yaml (platform.members has 3 items)");
  EXPECT_EQ(message_of([&] { reader.set("environment.depth.x=1"); }),
            "--set environment.depth.x=1: environment.depth.x: not found in model.yaml (environment.depth is not a map)");
  EXPECT_EQ(message_of([&] { reader.set("environment.depth"); }),
            "--set environment.depth: expected key.path=value, e.g. simulation.dt=0.05");
  EXPECT_EQ(message_of([&] { reader.set("a..b=1"); }),
            "--set a..b=1: expected key.path=value, e.g. simulation.dt=0.05");
  EXPECT_EQ(reader.root().child("environment").number("depth"), 200.0);
}

TEST(YamlReader, SetKeyThatNothingReadsIsCaughtLater) {
  YamlReader reader = model();
  reader.set("simulation.dtt=0.05");
  read_model(reader);
  reader.root().child("mooring").sequence("lines")[1].number("lenght");
  EXPECT_EQ(message_of([&] { reader.reject_unknown_keys(); }),
            "--set simulation.dtt=0.05: simulation.dtt: unknown key (did you mean \"dt\"?)");
}

TEST(YamlReader, AssigningNodesDoesNotChangeTheDocument) {
  const YamlReader reader = model();
  InputNode node = reader.root().child("environment");
  node = reader.root().child("simulation");
  EXPECT_EQ(node.number("dt"), 0.1);
  EXPECT_EQ(reader.root().child("environment").number("depth"), 200.0);
}

}  // namespace
}  // namespace floatdyn
