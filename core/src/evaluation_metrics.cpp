// Smile-frame errors, their summary and the cross-validation folds (evaluation.h).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

#include "mien/error.h"
#include "mien/evaluation.h"
#include "mien/face_frame.h"

namespace mien {

std::vector<double> smile_frame_errors(const Shape& predicted_pixels, const Shape& real_pixels,
                                       const Schema& schema) {
  if (predicted_pixels.size() != schema.size() || real_pixels.size() != schema.size())
    throw DataError("smile errors: expected two shapes of " + std::to_string(schema.size()) +
                    " points, got " + std::to_string(predicted_pixels.size()) + " (predicted) and " +
                    std::to_string(real_pixels.size()) + " (real)");
  // Each smile in its own frame: the two photos' pixels are not comparable, frames are.
  const Shape p = FaceFrame::of(predicted_pixels, schema).to_normalized(predicted_pixels);
  const Shape r = FaceFrame::of(real_pixels, schema).to_normalized(real_pixels);
  std::vector<double> d(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) d[i] = std::hypot(p[i].x - r[i].x, p[i].y - r[i].y);
  return d;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) throw DataError("quantile of no values");
  std::sort(values.begin(), values.end());
  const double h = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

namespace {

double group_mean(const std::vector<std::vector<double>>& rows, const std::vector<int>& points) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& row : rows)
    for (int i : points) {
      sum += row.at(static_cast<std::size_t>(i));
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace

ErrorSummary summarize_errors(const std::vector<std::vector<double>>& per_subject, const Schema& schema) {
  ErrorSummary s;
  s.subjects = per_subject.size();
  if (per_subject.empty()) return s;
  std::vector<double> all;
  for (const auto& row : per_subject) {
    if (row.size() != schema.size())
      throw DataError("error summary: a subject has " + std::to_string(row.size()) + " distances, expected " +
                      std::to_string(schema.size()));
    all.insert(all.end(), row.begin(), row.end());
  }
  s.mean = std::accumulate(all.begin(), all.end(), 0.0) / static_cast<double>(all.size());
  s.median = quantile(all, 0.5);
  s.p95 = quantile(all, 0.95);
  s.mouth = group_mean(per_subject, schema.group("mouth"));
  s.brows = group_mean(per_subject, schema.group("brows"));
  s.eyes = group_mean(per_subject, schema.group("eyes"));
  return s;
}

std::string format_summary_line(const std::string& predictor, const ErrorSummary& s) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "predictor=%s subjects=%zu mean=%.4f median=%.4f p95=%.4f mouth=%.4f brows=%.4f eyes=%.4f",
                predictor.c_str(), s.subjects, s.mean, s.median, s.p95, s.mouth, s.brows, s.eyes);
  return buf;
}

std::vector<int> assign_folds_by_subject(const std::vector<SmilePair>& pairs, int k) {
  std::map<std::string, int> fold_of;  // sorted ids: the assignment does not depend on file order
  for (const auto& p : pairs) fold_of[p.subject] = 0;
  if (k < 2 || static_cast<std::size_t>(k) > fold_of.size())
    throw DataError("cross-validation: " + std::to_string(k) + " folds for " + std::to_string(fold_of.size()) +
                    " subjects (need 2 <= folds <= subjects)");
  int next = 0;
  for (auto& [id, fold] : fold_of) fold = next++ % k;
  std::vector<int> folds;
  folds.reserve(pairs.size());
  for (const auto& p : pairs) folds.push_back(fold_of.at(p.subject));
  return folds;
}

}  // namespace mien
