#include <gtest/gtest.h>

#include "src/io/input_origins.hpp"

namespace floatdyn {
namespace {

TEST(InputOrigins, APathTakesItsNearestRecordedParentsSource) {
  InputOrigins origins("base.yaml");
  origins.replace("platform.members", "model.yaml");
  EXPECT_EQ(origins.source_of("platform.members[2].d[1]"), "model.yaml");
  EXPECT_EQ(origins.source_of("platform.members"), "model.yaml");
  EXPECT_EQ(origins.source_of("platform.membersX"), "base.yaml");  // a sibling key, not below
  EXPECT_EQ(origins.source_of("platform"), "base.yaml");
  EXPECT_EQ(InputOrigins().source_of("a.b", "fallback.yaml"), "fallback.yaml");
}

TEST(InputOrigins, ReplaceDropsTheRecordsBelowAndKeepKeepsAChildsSource) {
  InputOrigins origins("base.yaml");
  origins.replace("environment.waves.height", "--set environment.waves.height=2");
  origins.keep("environment.depth");
  origins.set_own("environment", "model.yaml");
  EXPECT_EQ(origins.source_of("environment.depth"), "base.yaml");
  EXPECT_EQ(origins.source_of("environment.rho"), "model.yaml");
  EXPECT_EQ(origins.source_of("environment.waves.height"), "--set environment.waves.height=2");
  origins.replace("environment", "--set environment={depth: 3}");
  EXPECT_EQ(origins.source_of("environment.depth"), "--set environment={depth: 3}");
  EXPECT_EQ(origins.source_of("environment.waves.height"), "--set environment={depth: 3}");
}

}  // namespace
}  // namespace floatdyn
