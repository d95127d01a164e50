// Eigen aliases used by every numeric file. Batches are rows: a matrix of N items with
// F features is N x F, column-major (Eigen's default), so a dense layer is Y = X * W.
#pragma once

#include <Eigen/Core>

namespace gancnmp {

template <class S> using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <class S> using Vec = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S> using RowVec = Eigen::Matrix<S, 1, Eigen::Dynamic>;

}  // namespace gancnmp
