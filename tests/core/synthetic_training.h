#pragma once
// Seeded synthetic training samples for the large-set tests and benchmarks: m distinct
// emotion vectors uniform in [0, 1]^6 (every slider active, so rbn1 uses them all and the
// additive model treats them as mixtures), displacements a smooth function of the
// emotion (60 values, like FCP30), so the systems are the real kind of system at scale.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mien/training_set.h"

namespace mien::test {

inline std::vector<TrainingSample> synthetic_training_samples(std::size_t m, unsigned seed = 12) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<TrainingSample> out(m);
  for (std::size_t i = 0; i < m; ++i) {
    TrainingSample& s = out[i];
    for (double& e : s.emotion) e = u(rng);
    s.displacement.resize(60);
    for (std::size_t k = 0; k < 60; ++k) {
      const double a = s.emotion[k % 6], b = s.emotion[(k / 6) % 6];
      s.displacement[k] = 0.05 * std::sin(1.0 + 0.3 * static_cast<double>(k) + 2.0 * a) * b;
    }
    s.source = "synthetic[" + std::to_string(i) + "]";
    s.origin = "authored";
  }
  return out;
}

}  // namespace mien::test
