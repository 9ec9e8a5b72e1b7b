// Measured degrees of happy: the paper's five labels 1.0 ... 0.6 given to real smiles
// ranked by strength, instead of the paper's hand ordering (evaluation.h).

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mien/error.h"
#include "mien/evaluation.h"

namespace mien {

double smile_strength(const std::vector<double>& d, const Schema& schema) {
  const int l = schema.index_of("mouth.L.corner");
  const int r = schema.index_of("mouth.R.corner");
  if (l < 0 || r < 0) throw DataError("smile strength: the schema has no mouth.L.corner / mouth.R.corner");
  if (d.size() != 2 * schema.size())
    throw DataError("smile strength: expected " + std::to_string(2 * schema.size()) + " values, got " +
                    std::to_string(d.size()));
  auto len = [&](int i) { return std::hypot(d[2 * static_cast<std::size_t>(i)], d[2 * static_cast<std::size_t>(i) + 1]); };
  return 0.5 * (len(l) + len(r));
}

std::vector<TrainingSample> measured_happy_degrees(const std::vector<std::vector<double>>& displacements,
                                                   const std::string& source, const Schema& schema) {
  constexpr int kDegrees = 5;
  const std::size_t n = displacements.size();
  if (n < kDegrees)
    throw DataError("measured degrees: " + std::to_string(n) + " smiles, need at least " +
                    std::to_string(kDegrees));
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> strength(n);
  for (std::size_t i = 0; i < n; ++i) strength[i] = smile_strength(displacements[i], schema);
  // Strongest first; ties broken by index so the result does not depend on sort stability.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return strength[a] != strength[b] ? strength[a] > strength[b] : a < b;
  });
  std::vector<TrainingSample> out;
  for (int g = 0; g < kDegrees; ++g) {
    // Group g holds ranks [n*g/5, n*(g+1)/5): sizes differ by at most one.
    const std::size_t begin = n * static_cast<std::size_t>(g) / kDegrees;
    const std::size_t end = n * static_cast<std::size_t>(g + 1) / kDegrees;
    TrainingSample s;
    s.emotion[0] = 1.0 - 0.1 * g;
    s.displacement.assign(displacements.front().size(), 0.0);
    double lo = 1e300, hi = 0.0;
    for (std::size_t k = begin; k < end; ++k) {
      const auto& d = displacements[order[k]];
      for (std::size_t c = 0; c < d.size(); ++c) s.displacement[c] += d[c];
      lo = std::min(lo, strength[order[k]]);
      hi = std::max(hi, strength[order[k]]);
    }
    for (double& v : s.displacement) v /= static_cast<double>(end - begin);
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: happy quantile group %d/5, %zu smiles, strength %.3f-%.3f base",
                  source.c_str(), g + 1, end - begin, lo, hi);
    s.source = buf;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace mien
