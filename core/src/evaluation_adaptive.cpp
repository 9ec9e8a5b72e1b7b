// A subject-adaptive step beyond the paper: scale the mean smile per person by a factor
// predicted from the neutral face (evaluation.h, docs/evaluation.md).

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "mien/error.h"
#include "mien/evaluation.h"
#include "mien/face_frame.h"

namespace mien {

std::vector<std::string> neutral_feature_names() {
  return {"mouth_width", "mouth_height", "lip_opening", "corner_lift", "mouth_drop", "upper_lip", "lower_lip"};
}

std::vector<double> neutral_features(const Shape& neutral_pixels, const Schema& schema) {
  const Shape n = FaceFrame::of(neutral_pixels, schema).to_normalized(neutral_pixels);
  auto at = [&](const char* name) {
    const int i = schema.index_of(name);
    if (i < 0) throw DataError(std::string("neutral features: the schema has no point ") + name);
    return n[static_cast<std::size_t>(i)];
  };
  const Vec2 lc = at("mouth.L.corner"), rc = at("mouth.R.corner");
  const Vec2 um = at("lip.upper.mid"), lm = at("lip.lower.mid");
  const Vec2 iu = at("lip.inner.upper"), il = at("lip.inner.lower");
  const double corners_y = 0.5 * (lc.y + rc.y);
  const double centre_y = 0.5 * (iu.y + il.y);
  return {
      std::hypot(rc.x - lc.x, rc.y - lc.y),  // mouth width
      um.y - lm.y,                // outer mouth height
      iu.y - il.y,                // lip opening
      corners_y - centre_y,       // corners above (+) or below the lip centre
      -0.5 * (um.y + lm.y),       // how far the mouth sits below the frame origin
      um.y - iu.y,                // upper lip thickness
      il.y - lm.y,                // lower lip thickness
  };
}

namespace {

struct Ridge {
  Eigen::VectorXd mean, scale, beta;
  double intercept = 0.0;
  double predict(const std::vector<double>& x) const {
    double y = intercept;
    for (Eigen::Index j = 0; j < beta.size(); ++j) y += beta(j) * (x[static_cast<std::size_t>(j)] - mean(j)) / scale(j);
    return y;
  }
};

/// Standardized features, unpenalized intercept. Also returns the closed-form
/// leave-one-out squared error (hat-matrix shortcut) for the ridge strength.
Ridge fit_ridge(const std::vector<std::vector<double>>& X, const std::vector<double>& y, double lambda,
                double* loo_sse) {
  const auto n = static_cast<Eigen::Index>(X.size());
  const auto p = static_cast<Eigen::Index>(X.front().size());
  Ridge r;
  r.mean = Eigen::VectorXd::Zero(p);
  r.scale = Eigen::VectorXd::Ones(p);
  for (Eigen::Index j = 0; j < p; ++j) {
    double m = 0.0, m2 = 0.0;
    for (const auto& x : X) m += x[static_cast<std::size_t>(j)];
    m /= static_cast<double>(n);
    for (const auto& x : X) m2 += (x[static_cast<std::size_t>(j)] - m) * (x[static_cast<std::size_t>(j)] - m);
    r.mean(j) = m;
    const double sd = std::sqrt(m2 / static_cast<double>(n));
    r.scale(j) = sd > 1e-12 ? sd : 1.0;
  }
  Eigen::MatrixXd Z(n, p);
  Eigen::VectorXd Y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < p; ++j)
      Z(i, j) = (X[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] - r.mean(j)) / r.scale(j);
    Y(i) = y[static_cast<std::size_t>(i)];
  }
  r.intercept = Y.mean();
  const Eigen::VectorXd Yc = Y.array() - r.intercept;
  const Eigen::MatrixXd G = Z.transpose() * Z + lambda * Eigen::MatrixXd::Identity(p, p);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(G);
  r.beta = ldlt.solve(Z.transpose() * Yc);
  if (loo_sse) {
    // Hat matrix of the centred fit plus the intercept's 1/n.
    const Eigen::MatrixXd H = Z * ldlt.solve(Z.transpose());
    double sse = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double resid = Y(i) - (r.intercept + Z.row(i).dot(r.beta));
      const double h = H(i, i) + 1.0 / static_cast<double>(n);
      sse += std::pow(resid / (1.0 - h), 2);
    }
    *loo_sse = sse;
  }
  return r;
}

}  // namespace

PredictorSpec adaptive_predictor(const Schema& schema) {
  PredictorSpec spec;
  spec.name = "paper-adaptive";
  spec.train = [&schema](const std::vector<SmilePair>& train) -> SmilePredictFn {
    if (train.size() < 3) throw DataError("paper-adaptive: need at least 3 training subjects");
    std::vector<std::vector<double>> ds, X;
    for (const auto& p : train) {
      ds.push_back(normalized_displacement(p.neutral, p.smile, schema));
      X.push_back(neutral_features(p.neutral, schema));
    }
    std::vector<double> mean(ds.front().size(), 0.0);
    for (const auto& d : ds)
      for (std::size_t c = 0; c < d.size(); ++c) mean[c] += d[c] / static_cast<double>(ds.size());
    double mm = 0.0;
    for (double v : mean) mm += v * v;
    // Target: each person's least-squares scale of the mean smile.
    std::vector<double> y;
    for (const auto& d : ds) {
      double dm = 0.0;
      for (std::size_t c = 0; c < d.size(); ++c) dm += d[c] * mean[c];
      y.push_back(dm / mm);
    }
    // Ridge strength by inner leave-one-out on the training subjects only (nested CV);
    // a huge lambda is the paper's pipeline (scale = mean scale = 1).
    double best_lambda = 1e9, best_sse = std::numeric_limits<double>::infinity();
    for (double lambda : {1e9, 1e3, 300.0, 100.0, 30.0, 10.0, 3.0, 1.0}) {
      double sse = 0.0;
      fit_ridge(X, y, lambda, &sse);
      if (sse < best_sse) best_sse = sse, best_lambda = lambda;
    }
    const Ridge ridge = fit_ridge(X, y, best_lambda, nullptr);
    return [ridge, mean, &schema](const SmilePair& test) {
      const double s = ridge.predict(neutral_features(test.neutral, schema));
      std::vector<double> d(mean);
      for (double& v : d) v *= s;
      return apply_normalized_displacement(test.neutral, d, schema);
    };
  };
  return spec;
}

namespace {

/// Per coordinate c: d_c = mean_c + b_c (n_c - nbar_c), n = the neutral's normalized
/// coordinates; b_c the least-squares slope over the training subjects.
struct CoordinateRegression {
  std::vector<double> mean, neutral_mean, slope;

  static CoordinateRegression fit(const std::vector<SmilePair>& train, const Schema& schema) {
    CoordinateRegression r;
    std::vector<std::vector<double>> ds, ns;
    for (const auto& p : train) {
      ds.push_back(normalized_displacement(p.neutral, p.smile, schema));
      ns.push_back(flatten(FaceFrame::of(p.neutral, schema).to_normalized(p.neutral)));
    }
    const std::size_t n = ds.size(), m = ds.front().size();
    r.mean.assign(m, 0.0), r.neutral_mean.assign(m, 0.0), r.slope.assign(m, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t c = 0; c < m; ++c) {
        r.mean[c] += ds[i][c] / static_cast<double>(n);
        r.neutral_mean[c] += ns[i][c] / static_cast<double>(n);
      }
    for (std::size_t c = 0; c < m; ++c) {
      double cov = 0.0, var = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        cov += (ds[i][c] - r.mean[c]) * (ns[i][c] - r.neutral_mean[c]);
        var += (ns[i][c] - r.neutral_mean[c]) * (ns[i][c] - r.neutral_mean[c]);
      }
      r.slope[c] = var > 1e-18 ? cov / var : 0.0;
    }
    return r;
  }

  Shape predict(const Shape& neutral, double shrink, const Schema& schema) const {
    const auto n = flatten(FaceFrame::of(neutral, schema).to_normalized(neutral));
    std::vector<double> d(mean.size());
    for (std::size_t c = 0; c < d.size(); ++c) d[c] = mean[c] + shrink * slope[c] * (n[c] - neutral_mean[c]);
    return apply_normalized_displacement(neutral, d, schema);
  }
};

double mean_error(const Shape& predicted, const Shape& real, const Schema& schema) {
  double s = 0.0;
  const auto e = smile_frame_errors(predicted, real, schema);
  for (double v : e) s += v;
  return s / static_cast<double>(e.size());
}

}  // namespace

PredictorSpec regressed_predictor(const Schema& schema) {
  PredictorSpec spec;
  spec.name = "paper-regressed";
  spec.train = [&schema](const std::vector<SmilePair>& train) -> SmilePredictFn {
    if (train.size() < 10) throw DataError("paper-regressed: need at least 10 training subjects");
    // Nested CV: the shrink factor is chosen by 5-fold CV inside the training subjects.
    constexpr int kInner = 5;
    const std::vector<double> grid = {0.0, 0.25, 0.5, 0.75, 1.0};
    std::vector<double> cost(grid.size(), 0.0);
    const auto folds = assign_folds_by_subject(train, kInner);
    for (int f = 0; f < kInner; ++f) {
      std::vector<SmilePair> in, out;
      for (std::size_t i = 0; i < train.size(); ++i) (folds[i] == f ? out : in).push_back(train[i]);
      const auto fit = CoordinateRegression::fit(in, schema);
      for (const auto& t : out)
        for (std::size_t g = 0; g < grid.size(); ++g) cost[g] += mean_error(fit.predict(t.neutral, grid[g], schema), t.smile, schema);
    }
    const std::size_t best = static_cast<std::size_t>(std::min_element(cost.begin(), cost.end()) - cost.begin());
    const double shrink = grid[best];
    const auto fit = CoordinateRegression::fit(train, schema);
    return [fit, shrink, &schema](const SmilePair& test) { return fit.predict(test.neutral, shrink, schema); };
  };
  return spec;
}

}  // namespace mien
