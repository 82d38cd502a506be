// lion align TARGET SOURCE [--voxel V] [--init T.txt] [--config FILE]: GICP between two
// point cloud files (PLY / PCD). Prints the 4x4 T_target_source, iterations, inliers,
// convergence and time; writes nothing.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "cli_checks.h"
#include "command.h"
#include "lion/config/lion_config.h"
#include "lion/io/point_cloud_file.h"
#include "lion/lidar/gicp.h"
#include "lion/lidar/preprocess.h"

namespace {

struct AlignOptions {
  std::string target, source, init_file, config_file;
  double voxel = 0.0;  // 0: from the config
};

/// Reads a 4x4 rigid transform (16 numbers, row-major); throws CommandFailure.
lion::Pose readTransform(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw lion::cli::CommandFailure("cannot open initial guess '" + path + "'");
  lion::Mat4 M;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      if (!(in >> M(r, c)) || !std::isfinite(M(r, c))) {
        throw lion::cli::CommandFailure(path + ": expected 16 finite numbers (a 4x4 matrix, row by row)");
      }
    }
  }
  const lion::Mat3 R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - lion::Mat3::Identity()).norm() > 1e-3 || R.determinant() < 0.0 ||
      (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
    throw lion::cli::CommandFailure(path + ": not a rigid transform (rotation not orthonormal or last row not 0 0 0 1)");
  }
  return lion::makePose(lion::orthonormalize(R), M.topRightCorner<3, 1>());
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

lion::cli::CommandRegistrar reg(40, [](CLI::App& app) {
  auto opts = std::make_shared<AlignOptions>();
  auto* sub = app.add_subcommand("align", "Align two point clouds (PLY/PCD) with GICP and print T_target_source");
  sub->add_option("TARGET", opts->target, "Target cloud (.ply or .pcd)")->required()->check(CLI::ExistingFile);
  sub->add_option("SOURCE", opts->source, "Source cloud (.ply or .pcd)")->required()->check(CLI::ExistingFile);
  sub->add_option("--voxel", opts->voxel, "Voxel size [m] (default: preprocess.voxel_size)")
      ->default_str("")
      ->check(lion::cli::finiteRange(0.01, 10.0));
  sub->add_option("--init", opts->init_file, "Initial T_target_source: a 4x4 matrix text file")->check(CLI::ExistingFile);
  sub->add_option("--config", opts->config_file, "YAML config (preprocess, gicp and lidar range sections)")
      ->check(CLI::ExistingFile);
  sub->callback([opts] {
    lion::LionConfig config = opts->config_file.empty() ? lion::LionConfig{} : lion::loadConfigFile(opts->config_file);
    if (opts->voxel > 0.0) config.preprocess.voxel_size = opts->voxel;
    const lion::Pose guess = opts->init_file.empty() ? lion::Pose::Identity() : readTransform(opts->init_file);
    const lion::LidarScan target_scan = lion::readPointCloudFile(opts->target);
    const lion::LidarScan source_scan = lion::readPointCloudFile(opts->source);
    const lion::RangeLimits range{config.lidar.min_range, config.lidar.max_range};

    const auto t0 = std::chrono::steady_clock::now();
    const lion::PreprocessResult target = lion::preprocessScan(target_scan, config.preprocess, range);
    const lion::PreprocessResult source = lion::preprocessScan(source_scan, config.preprocess, range);
    const double ms_pre = msSince(t0);
    const lion::Gicp gicp(config.gicp);
    const auto t1 = std::chrono::steady_clock::now();
    const lion::GicpResult r = gicp.align(*target.cloud, *source.cloud, guess);
    const double ms_gicp = msSince(t1);

    const lion::Mat4 M = r.T_target_source.matrix();
    std::printf("T_target_source:\n");
    for (int i = 0; i < 4; ++i) std::printf("  %12.9f %12.9f %12.9f %12.9f\n", M(i, 0), M(i, 1), M(i, 2), M(i, 3));
    std::printf("iterations: %d\n", r.iterations);
    std::printf("inliers: %zu / %zu\n", r.num_inliers, source.cloud->size());
    std::printf("converged: %s\n", r.converged ? "true" : "false");
    std::printf("error: %.6g\n", r.error);
    std::printf("points: target %zu -> %zu, source %zu -> %zu (voxel %.3g m)\n", target_scan.points.size(),
                target.cloud->size(), source_scan.points.size(), source.cloud->size(), config.preprocess.voxel_size);
    std::printf("time_ms: %.3f (preprocess both %.3f, gicp %.3f)\n", ms_pre + ms_gicp, ms_pre, ms_gicp);
    if (!r.converged) throw lion::cli::CommandFailure("GICP did not converge", 3);
  });
});
}  // namespace
