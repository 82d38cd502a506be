// The scenario worlds constrain translation as the paper's places do: kappa of
// A_tt = sum n n^T over the surface normals a VLP-16 sweep sees (mesh normals, an
// estimator-independent geometric check; docs/experiments/2026-12-13-observability.md has the estimator's values).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "common/mesh_normal_kappa.h"
#include "world_test_helpers.h"

namespace lion::sim {
namespace {

double sweepKappa(const World& w, float x, float y) { return lion::test::meshNormalKappa(w, x, y); }

TEST(WorldObservability, ArchCoalMineShaftIsDegenerateIntersectionIsNot) {
  const auto w = World::build(test::specFromYaml(R"(
kind: tiles
tiles:
  rows: [". . . . . . .", "D0 S0 S0 S0 X0 S0 D2", ". . . . . . ."]
  origin: [0, 20]
  tile_size: 20
  tunnel_width: 5.5
  tunnel_height: 2.5
  arch_radius: 0.3
)"),
                              1);
  const double shaft = sweepKappa(*w, 40.0f, 0.0f), crossing = sweepKappa(*w, 80.0f, 0.0f);
  EXPECT_GT(shaft, 10.0);
  EXPECT_LT(crossing, 5.0);
  EXPECT_GT(shaft, 5.0 * crossing);
}

TEST(WorldObservability, JplCorridorPlainMiddleIsDegenerateEndsAreNot) {
  const auto w = World::build(test::specFromYaml("kind: office\n"), 1);  // the default office is jpl-corridor
  const double end = sweepKappa(*w, 4.0f, 0.0f), middle = sweepKappa(*w, 38.0f, 0.0f);
  EXPECT_LT(end, 3.0);
  EXPECT_GT(middle, 13.0);
}

}  // namespace
}  // namespace lion::sim
