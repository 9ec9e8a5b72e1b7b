#pragma once
// The paper's RBN1 input layout, shared by the RBF and sigma-selection tests.
#include <Eigen/Dense>

namespace mien::test {

/// The paper's RBN1 inputs: 6 emotions x degrees 1.0 ... 0.6, plus mien's neutral
/// sample at the zero vector (31 x 6).
inline Eigen::MatrixXd rbn1_inputs() {
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(31, 6);
  int row = 0;
  for (int e = 0; e < 6; ++e)
    for (int d = 0; d < 5; ++d) x(row++, e) = 1.0 - 0.1 * d;
  return x;  // last row stays zero: the neutral face
}

}  // namespace mien::test
