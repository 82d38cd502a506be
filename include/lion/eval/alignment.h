#pragma once
/// Rigid alignment of point sets: SE(3) Umeyama (no scale) and its 2D counterpart.
#include <vector>

#include "lion/core/se3.h"

namespace lion {

/// T_dst_src minimizing sum ||dst_i - T src_i||^2 over rigid transforms (Umeyama 1991,
/// with_scaling = false, as evo's `-a`). Throws EvalError for fewer than 3 points or
/// different sizes. Degenerate (collinear) sets give one of the minimizers.
Pose alignUmeyamaSE3(const std::vector<Vec3>& src, const std::vector<Vec3>& dst);

/// The same in the horizontal plane: a rotation about z (yaw) and an x-y translation,
/// fitted to the x-y coordinates only (z untouched: the result has zero z translation).
/// Throws EvalError for fewer than 2 points or different sizes.
Pose alignRigid2D(const std::vector<Vec3>& src, const std::vector<Vec3>& dst);

}  // namespace lion
