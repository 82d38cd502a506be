#include "lion/backend/linear_prior.h"

#include <stdexcept>

#include "lion/backend/pose_manifold.h"

namespace lion {

LinearPriorFactor::LinearPriorFactor(std::vector<BlockShape> shapes, std::vector<Eigen::VectorXd> x0,
                                     Eigen::MatrixXd J, Eigen::VectorXd r0)
    : shapes_(std::move(shapes)), x0_(std::move(x0)), J_(std::move(J)), r0_(std::move(r0)) {
  if (shapes_.size() != x0_.size()) throw std::invalid_argument("LinearPriorFactor: shapes/x0 size mismatch");
  int cols = 0;
  for (std::size_t k = 0; k < shapes_.size(); ++k) {
    if (x0_[k].size() != shapes_[k].size) throw std::invalid_argument("LinearPriorFactor: x0 block size mismatch");
    offsets_.push_back(cols);
    cols += shapes_[k].tangentSize();
    mutable_parameter_block_sizes()->push_back(shapes_[k].size);
  }
  if (J_.cols() != cols || J_.rows() != r0_.size() || J_.rows() == 0) {
    throw std::invalid_argument("LinearPriorFactor: Jacobian / residual dimensions do not match the blocks");
  }
  set_num_residuals(static_cast<int>(J_.rows()));
}

bool LinearPriorFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const int rows = static_cast<int>(J_.rows());
  Eigen::VectorXd dx(J_.cols());
  PoseManifold manifold;
  for (std::size_t k = 0; k < shapes_.size(); ++k) {
    const BlockShape& s = shapes_[k];
    if (s.type == BlockType::kPose) {
      manifold.Minus(parameters[k], x0_[k].data(), dx.data() + offsets_[k]);
    } else {
      dx.segment(offsets_[k], s.size) = Eigen::Map<const Eigen::VectorXd>(parameters[k], s.size) - x0_[k];
    }
  }
  Eigen::Map<Eigen::VectorXd> r(residuals, rows);
  r = J_ * dx + r0_;
  if (jacobians == nullptr) return true;

  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  for (std::size_t k = 0; k < shapes_.size(); ++k) {
    if (jacobians[k] == nullptr) continue;
    const BlockShape& s = shapes_[k];
    if (s.type == BlockType::kPose) {
      // d (x boxplus delta boxminus x0) / d delta = blockdiag(Jr^-1(phi), I).
      const Eigen::Vector3d phi = dx.segment<3>(offsets_[k]);
      RowMat Jt = J_.middleCols(offsets_[k], 6);
      Jt.leftCols<3>() = Jt.leftCols<3>() * rightJacobianInvSO3(phi);
      poseTangentToAmbient(parameters[k], Jt.data(), rows, jacobians[k]);
    } else {
      Eigen::Map<RowMat> Jk(jacobians[k], rows, s.size);
      Jk = J_.middleCols(offsets_[k], s.size);
    }
  }
  return true;
}

}  // namespace lion
