#pragma once
/// A linear Gaussian prior on a set of parameter blocks, fixed at a linearization point
/// x0 (first-estimate Jacobians, as VINS-Mono / OKVIS marginalization priors):
///   r(x) = J (x boxminus x0) + r0
/// where boxminus is PoseManifold::Minus for pose blocks and subtraction for vectors. The
/// Jacobian of boxminus itself is exact (Jr^-1 of the rotation difference), so the factor's
/// derivative matches a numerical one. Used for the initial-state prior, the extrinsic
/// prior and the marginalization prior.
#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <vector>

namespace lion {

enum class BlockType { kPose, kVector };

/// Ambient and tangent sizes of a block (vector blocks: both = size).
struct BlockShape {
  BlockType type = BlockType::kVector;
  int size = 0;  ///< ambient size (7 for poses)
  int tangentSize() const { return type == BlockType::kPose ? 6 : size; }
};

class LinearPriorFactor final : public ceres::CostFunction {
 public:
  /// x0[k] holds shapes[k].size values; J has sum of tangent sizes columns.
  LinearPriorFactor(std::vector<BlockShape> shapes, std::vector<Eigen::VectorXd> x0, Eigen::MatrixXd J,
                    Eigen::VectorXd r0);

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

  const std::vector<BlockShape>& shapes() const { return shapes_; }
  const Eigen::MatrixXd& jacobian() const { return J_; }
  const Eigen::VectorXd& residualAtLinearization() const { return r0_; }

 private:
  std::vector<BlockShape> shapes_;
  std::vector<Eigen::VectorXd> x0_;
  std::vector<int> offsets_;  ///< tangent column offset of each block in J
  Eigen::MatrixXd J_;
  Eigen::VectorXd r0_;
};

}  // namespace lion
