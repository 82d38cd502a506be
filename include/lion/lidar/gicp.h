#pragma once
/// Generalized-ICP (Segal, Haehnel, Thrun, RSS 2009) between two preprocessed clouds.
///
/// Cost, for source point p_i with nearest target point q_j (closer than
/// max_correspondence_distance after transformation):
///   r_i = T p_i - q_j,   M_i = (C_j^target + R C_i^source R^T)^-1,   e_i = r_i^T M_i r_i,
///   F(T) = 1/2 sum_i rho(e_i)   (rho: none e, Huber, Cauchy on sqrt(e_i)).
/// Gauss-Newton on the right perturbation T Exp(xi), xi = [phi; rho] (se3.h ordering),
/// with IRLS weights w_i = rho'(e_i) and M_i held fixed within an iteration (standard GICP):
///   H = sum w_i J_i^T M_i J_i,  b = sum w_i J_i^T M_i r_i,  J_i = R [-hat(p_i), I].
/// The sums run over fixed chunks of source points combined in chunk order, so results are
/// bit-identical for any thread count.
#include <cstddef>
#include <memory>
#include <vector>

#include "lion/config/estimator_config.h"
#include "lion/core/se3.h"
#include "lion/lidar/local_map.h"
#include "lion/lidar/preprocessed_cloud.h"

namespace lion {

/// One linearization of the cost at a pose.
struct GicpLinearization {
  Mat6 H = Mat6::Zero();   ///< Gauss-Newton Hessian of F, [rot; trans]
  Vec6 b = Vec6::Zero();   ///< gradient of F, [rot; trans]
  double error = 0.0;      ///< F(T)
  std::size_t num_inliers = 0;
};

struct GicpResult {
  Pose T_target_source = Pose::Identity();
  Mat6 H = Mat6::Zero();   ///< at the last linearization, [rot; trans] (right perturbation)
  Vec6 b = Vec6::Zero();
  double error = 0.0;      ///< F at the last linearization
  int iterations = 0;      ///< Gauss-Newton steps taken
  bool converged = false;  ///< the last step was below both epsilons
  std::size_t num_inliers = 0;
};

/// A source point and its nearest target point (within max_correspondence_distance).
struct GicpCorrespondence {
  std::size_t source = 0;
  std::size_t target = 0;
};

class Gicp {
 public:
  /// Validates the config (throws ConfigError).
  explicit Gicp(const GicpConfig& config);
  ~Gicp();
  Gicp(const Gicp&) = delete;
  Gicp& operator=(const Gicp&) = delete;

  /// Aligns source onto target starting from T_target_source_guess. Clouds with too few
  /// points or correspondences (< 6) return converged = false and the guess.
  GicpResult align(const PreprocessedCloud& target, const PreprocessedCloud& source,
                   const Pose& T_target_source_guess = Pose::Identity()) const;

  /// H, b, F and inliers at T_target_source (correspondences searched at that pose).
  GicpLinearization linearize(const PreprocessedCloud& target, const PreprocessedCloud& source,
                              const Pose& T_target_source) const;

  /// The same against the local map (scan-to-map): the target frame is W, the result is
  /// T_W_source. Map points and covariances are as LocalMap holds them.
  GicpResult align(const LocalMap& target, const PreprocessedCloud& source, const Pose& T_W_source_guess) const;
  GicpLinearization linearize(const LocalMap& target, const PreprocessedCloud& source, const Pose& T_W_source) const;
  /// The source points with a map point within max_correspondence_distance at T_W_source,
  /// in source order (e.g. for the observability of a scan-to-map match).
  std::vector<GicpCorrespondence> correspondences(const LocalMap& target, const PreprocessedCloud& source,
                                                  const Pose& T_W_source) const;

  const GicpConfig& config() const { return config_; }
  /// The nearest-neighbour radius of the next alignments [m] (> 0; an adaptive threshold
  /// sets it per scan; the config's value until then).
  void setMaxCorrespondenceDistance(double d);

 private:
  template <class Target>
  GicpLinearization linearizeAgainst(const Target& target, const PreprocessedCloud& source, const Pose& T) const;
  template <class Target>
  GicpResult alignTo(const Target& target, const PreprocessedCloud& source, const Pose& T_target_source_guess) const;

  GicpConfig config_;
  struct Arena;                  ///< TBB task arena, only when num_threads > 1
  std::unique_ptr<Arena> arena_;
};

}  // namespace lion
