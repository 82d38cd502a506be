#include <gtest/gtest.h>

#include "world_test_helpers.h"

namespace lion::sim {
namespace {

TEST(WorldSpec, DefaultsValidate) {
  WorldSpec spec;
  EXPECT_NO_THROW(validateConfig(spec));
}

TEST(WorldSpec, ReadsYamlAndRejectsUnknownKeys) {
  const WorldSpec s = test::specFromYaml("kind: mine\nmine: {entries: 2, crosscuts: 4}\n");
  EXPECT_EQ(s.kind, "mine");
  EXPECT_EQ(s.mine.entries, 2);
  EXPECT_EQ(s.mine.crosscuts, 4);
  EXPECT_THROW(test::specFromYaml("kind: mine\nmine: {entrys: 2}\n"), ConfigError);
  EXPECT_THROW(test::specFromYaml("kind: cave\n"), ConfigError);
  EXPECT_THROW(test::specFromYaml("cell_size: -1\n"), ConfigError);
  EXPECT_THROW(test::specFromYaml("kind: office\ncell_size: 1.0\n"), ConfigError);  // 2 m corridor, 1 m cells
}

TEST(WorldSpec, RejectsBadTilesAndSegments) {
  try {
    test::specFromYaml("tiles: {rows: [\"S0 Q1\"]}\n");
    FAIL() << "bad tile token accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("Q1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(test::specFromYaml("tiles: {rows: [\". .\"]}\n"), ConfigError);
  EXPECT_THROW(test::specFromYaml("tiles: {tunnel_width: 30, tile_size: 20}\n"), ConfigError);
  EXPECT_THROW(test::specFromYaml("office: {segments: [\"plain\"]}\n"), ConfigError);
  EXPECT_THROW(test::specFromYaml("office: {segments: [\"plain -3\"]}\n"), ConfigError);
  EXPECT_THROW(test::specFromYaml("office: {segments: [\"uturn\"]}\n"), ConfigError);
  EXPECT_THROW(test::specFromYaml("office: {segments: []}\n"), ConfigError);
}

TEST(WorldSpec, TileOpeningsRotate) {
  const auto g = parseTileRows({"S0 S1 B0 B1 T2 D3 X0 ."});
  ASSERT_EQ(g.size(), 1u);
  ASSERT_EQ(g[0].size(), 8u);
  EXPECT_EQ(g[0][0].openings(), 0b0101u);  // E W
  EXPECT_EQ(g[0][1].openings(), 0b1010u);  // N S
  EXPECT_EQ(g[0][2].openings(), 0b0011u);  // E N
  EXPECT_EQ(g[0][3].openings(), 0b0110u);  // N W
  EXPECT_EQ(g[0][4].openings(), 0b1101u);  // W S E
  EXPECT_EQ(g[0][5].openings(), 0b1000u);  // S
  EXPECT_EQ(g[0][6].openings(), 0b1111u);
  EXPECT_EQ(g[0][7].openings(), 0u);
}

TEST(WorldSpec, BadMeshIsRejected) {
  TriangleMesh m;
  EXPECT_THROW(World::fromMesh(m), std::invalid_argument);
  m.vertices = {Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY()};
  m.triangles = {Eigen::Vector3i(0, 1, 3)};
  EXPECT_THROW(World::fromMesh(m), std::invalid_argument);
}

}  // namespace
}  // namespace lion::sim
