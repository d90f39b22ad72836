// RAFT design files (src/io/raft_file.hpp, `platform: {raft_file: ...}`): RAFT's OC4 DeepCwind design
// (validation/data/raft/) against the published platform of Robertson et al. 2014 (MODEL §6): displaced volume
// 13,917 m^3, mass with ballast 1.3473e7 kg, centre of gravity z = -13.46 m, inertias 6.827e9 (roll, pitch) and
// 1.226e10 kg m^2 (yaw) about it; and bad designs refused naming the file and the key.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "src/io/raft_file.hpp"
#include "src/system/model_builder.hpp"
#include "tests/support/validation_deck.hpp"

namespace floatdyn {
namespace {

namespace fs = std::filesystem;

const std::string source_dir = FLOATDYN_SOURCE_DIR;
const std::string design = source_dir + "/validation/data/raft/OC4semi.yaml";

TEST(RaftFile, Oc4DesignMassMatchesPublishedPlatform) {
  const RaftPlatform raft = read_raft_file(design);
  const MassProperties p = combine(raft.masses);
  std::cout << "RAFT OC4: mass " << p.mass << " kg (shell " << raft.shell_mass << ", ballast " << raft.ballast_mass
            << "), CoG " << p.centre_of_gravity.transpose() << " m, inertia about CoG " << p.inertia_about_cog.diagonal().transpose()
            << " kg m^2\n";
  EXPECT_NEAR(p.mass / 1.3473e7, 1.0, 1e-2);
  EXPECT_NEAR(p.centre_of_gravity.x(), 0.0, 1e-9);
  EXPECT_NEAR(p.centre_of_gravity.y(), 0.0, 1e-9);
  EXPECT_NEAR(p.centre_of_gravity.z() / -13.46, 1.0, 1e-2);
}

TEST(RaftFile, Oc4DesignDisplacedVolumeMatchesPublished) {
  const BuiltModel m = build_model(validation_deck("oc4-semi-raft.yaml"), SeaCondition::still_water);
  const double volume = m.hydrodynamics->submerged_volume(
      0.0, BodyMotion<double>::from_coordinates(Vector6::Zero(), Vector6::Zero(), Vector6::Zero()));
  std::cout << "RAFT OC4: displaced volume " << volume << " m^3\n";
  EXPECT_NEAR(volume / 13917.0, 1.0, 1e-2);
}

// A scratch folder with a model on a mutated copy of the design, checked through the floatdyn executable.
class RaftCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "floatdyn-raft-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  // design.yaml: RAFT's design with the first `what` after `after` replaced by `with`; model.yaml: the OC4 case on it.
  fs::path mutant(const std::string& after, const std::string& what, const std::string& with,
                  const std::string& platform_extra = "  members: []\n") const {
    std::string text = slurp(design);
    const std::size_t at = text.find(what, text.find(after));
    EXPECT_NE(at, std::string::npos) << what;
    if (at != std::string::npos) text.replace(at, what.size(), with);
    std::ofstream(dir_ / "design.yaml") << text;
    std::ofstream(dir_ / "model.yaml") << "extends: " << source_dir << "/validation/cases/oc4-semi.yaml\n"
                                       << "platform:\n  raft_file: design.yaml\n  rigid_masses: []\n" << platform_extra;
    return dir_ / "model.yaml";
  }

  // `floatdyn check` refuses the model: exit 2, one line "floatdyn: <source>: <key>: ..." holding `part`.
  void expect_refused(const fs::path& model, const std::string& source_and_key, const std::string& part) const {
    const std::string line = "timeout 20 " + std::string(FLOATDYN_BINARY) + " check " + model.string() + " >" +
                             (dir_ / "stdout").string() + " 2>" + (dir_ / "stderr").string();
    const int raw = std::system(line.c_str());
    const std::string err = slurp(dir_ / "stderr");
    EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 2) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.rfind("floatdyn: " + source_and_key, 0), 0u) << err;
    EXPECT_NE(err.find(part), std::string::npos) << err;
    EXPECT_TRUE(slurp(dir_ / "stdout").empty());
  }

  fs::path dir_;
};

TEST_F(RaftCommand, BadDesignsAreRefusedNamingTheKey) {
  const std::string d = (dir_ / "design.yaml").string();
  expect_refused(mutant("name      :  main_column", "shape     :  circ", "# no shape"), d + ": platform.members[0].shape: ",
                 "expected");
  expect_refused(mutant("name      :  offset_column", "shape     :  circ", "shape     :  rect"),
                 d + ": platform.members[1].shape: ", "floatdyn's members are circular");
  expect_refused(mutant("name      :  offset_column", "l_fill    :  [5.0418", "l_fill    :  [7.0"),
                 d + ": platform.members[1].l_fill: ", "up to its length 6");
  expect_refused(mutant("name      :  main_column", "rho_shell :", "rho_shel :"), d + ": platform.members[0].rho_shel: ",
                 "rho_shell");
  expect_refused(mutant("platform:", "members:", "members:", "  members: [{name: x}]\n"),
                 (dir_ / "model.yaml").string() + ": platform.members: ", "expected either raft_file or platform.members");
}

}  // namespace
}  // namespace floatdyn
