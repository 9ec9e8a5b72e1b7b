// The smile predictors of `mien eval`: no motion, the paper's pipeline and its
// ablations, and the project's models (at happy = 1 and at their best degree).

#include <cmath>
#include <memory>

#include "mien/error.h"
#include "mien/evaluation.h"
#include "mien/face_frame.h"

namespace mien {
namespace {

/// How a pipeline variant builds the frame in which displacements are taken and applied.
using FrameOf = FaceFrame (*)(const Shape&, const Schema&);

FaceFrame paper_frame(const Shape& s, const Schema& schema) { return FaceFrame::of(s, schema); }

// Translation and scale but no rotation: theta = 0, origin one base straight below the
// eye midpoint in image terms (y down, so +base in y).
FaceFrame unrotated_frame(const Shape& s, const Schema& schema) {
  FaceFrame f = FaceFrame::of(s, schema);
  const Vec2 mid = 0.5 * (s[static_cast<std::size_t>(schema.frame_left())] +
                          s[static_cast<std::size_t>(schema.frame_right())]);
  f.theta = 0.0;
  f.origin = mid + Vec2(0.0, f.base);
  return f;
}

// Rotation and translation but no scale: coordinates stay in pixels.
FaceFrame unscaled_frame(const Shape& s, const Schema& schema) {
  FaceFrame f = FaceFrame::of(s, schema);
  f.base = 1.0;
  return f;
}

std::vector<double> displacement_in(FrameOf frame_of, const Shape& neutral, const Shape& expressive,
                                    const Schema& schema) {
  return displacement_in_frames(frame_of(neutral, schema), neutral, frame_of(expressive, schema), expressive);
}

Shape apply_in(FrameOf frame_of, const Shape& neutral, const std::vector<double>& d, const Schema& schema) {
  const FaceFrame f = frame_of(neutral, schema);
  Shape out;
  out.reserve(neutral.size());
  for (std::size_t i = 0; i < neutral.size(); ++i)
    out.push_back(f.from_normalized(f.to_normalized(neutral[i]) + Vec2(d[2 * i], d[2 * i + 1])));
  return out;
}

/// Mean of the displacements; with `standardize` each coordinate is divided by its
/// spread over the training set first and multiplied back after (the paper's order).
std::vector<double> mean_displacement(const std::vector<std::vector<double>>& ds, bool standardize) {
  if (ds.empty()) throw DataError("mean displacement: no training subjects");
  const std::size_t n = ds.front().size();
  std::vector<double> mean(n, 0.0), spread(n, 1.0);
  if (standardize) {
    for (std::size_t c = 0; c < n; ++c) {
      double m = 0.0, m2 = 0.0;
      for (const auto& d : ds) m += d[c];
      m /= static_cast<double>(ds.size());
      for (const auto& d : ds) m2 += (d[c] - m) * (d[c] - m);
      const double sd = std::sqrt(m2 / static_cast<double>(ds.size()));
      spread[c] = sd > 1e-12 ? sd : 1.0;  // guard a coordinate that never moves
    }
  }
  for (const auto& d : ds)
    for (std::size_t c = 0; c < n; ++c) mean[c] += d[c] / spread[c];
  for (std::size_t c = 0; c < n; ++c) mean[c] = mean[c] / static_cast<double>(ds.size()) * spread[c];
  return mean;
}

PredictorSpec mean_pipeline(std::string name, FrameOf frame_of, bool standardize) {
  PredictorSpec spec;
  spec.name = std::move(name);
  spec.train = [frame_of, standardize](const std::vector<SmilePair>& train) -> SmilePredictFn {
    const Schema& schema = Schema::fcp30();
    std::vector<std::vector<double>> ds;
    for (const auto& p : train) ds.push_back(displacement_in(frame_of, p.neutral, p.smile, schema));
    auto mean = mean_displacement(ds, standardize);
    return [frame_of, mean](const SmilePair& test) {
      return apply_in(frame_of, test.neutral, mean, Schema::fcp30());
    };
  };
  return spec;
}

EmotionVector happy(double t) {
  EmotionVector e{};
  e[0] = t;
  return e;
}

}  // namespace

PredictorSpec none_predictor() {
  PredictorSpec spec;
  spec.name = "none";
  spec.train = [](const std::vector<SmilePair>&) -> SmilePredictFn {
    return [](const SmilePair& test) { return test.neutral; };
  };
  return spec;
}

PredictorSpec paper_predictor() { return mean_pipeline("paper", paper_frame, true); }
PredictorSpec paper_no_rotation_predictor() { return mean_pipeline("paper-no-rotation", unrotated_frame, true); }
PredictorSpec paper_no_scale_predictor() { return mean_pipeline("paper-no-scale", unscaled_frame, true); }
PredictorSpec paper_no_standardize_predictor() { return mean_pipeline("paper-no-standardize", paper_frame, false); }

bool is_degree_model(const std::string& kind) { return kind == model_kind::rbn1 || kind == model_kind::additive; }

std::vector<TrainingSample> model_training_samples(const std::string& kind, const std::vector<SmilePair>& train,
                                                   const Schema& schema) {
  std::vector<std::vector<double>> ds;
  for (const auto& p : train) ds.push_back(normalized_displacement(p.neutral, p.smile, schema));
  if (is_degree_model(kind)) return measured_happy_degrees(ds, "measured", schema);
  TrainingSample s;
  s.emotion = happy(1.0);
  s.displacement = mean_displacement(ds, false);
  s.source = "mean smile of " + std::to_string(ds.size()) + " subjects";
  return {s};
}

namespace {

std::shared_ptr<const ExpressionModel> train_for(const std::string& kind, bool auto_sigma,
                                                 const std::vector<SmilePair>& train, const Schema& schema) {
  TrainOptions options;
  options.kind = kind;
  options.auto_sigma = auto_sigma && is_degree_model(kind) && kind != model_kind::additive;
  TrainResult r = train_model(model_training_samples(kind, train, schema), options, "mien eval");
  return std::shared_ptr<const ExpressionModel>(std::move(r.model));
}

}  // namespace

PredictorSpec model_predictor(const std::string& kind, bool auto_sigma, const Schema& schema) {
  PredictorSpec spec;
  spec.name = kind;
  spec.train = [kind, auto_sigma, &schema](const std::vector<SmilePair>& train) -> SmilePredictFn {
    auto model = train_for(kind, auto_sigma, train, schema);
    return [model, &schema](const SmilePair& test) { return model->synthesize(test.neutral, happy(1.0), schema); };
  };
  return spec;
}

PredictorSpec model_best_degree_predictor(const std::string& kind, bool auto_sigma, const Schema& schema) {
  PredictorSpec spec;
  spec.name = kind + "@best-degree";
  spec.oracle = true;
  spec.train = [kind, auto_sigma, &schema](const std::vector<SmilePair>& train) -> SmilePredictFn {
    auto model = train_for(kind, auto_sigma, train, schema);
    return [model, &schema](const SmilePair& test) {
      const double t = best_happy_degree(*model, test.neutral, test.smile, 0.0, 1.5, 300, schema);
      return model->synthesize(test.neutral, happy(t), schema);
    };
  };
  return spec;
}

double best_happy_degree(const ExpressionModel& model, const Shape& neutral, const Shape& real, double lo,
                         double hi, int steps, const Schema& schema) {
  auto cost = [&](double t) {
    const auto e = smile_frame_errors(model.synthesize(neutral, happy(t), schema), real, schema);
    double s = 0.0;
    for (double v : e) s += v;
    return s / static_cast<double>(e.size());
  };
  // A fine grid first (the error need not be unimodal in t for a wiggly network), then
  // golden-section search within the best grid point's two neighbouring cells.
  const double h = (hi - lo) / steps;
  double best_t = lo, best_c = cost(lo);
  for (int i = 1; i <= steps; ++i) {
    const double t = lo + h * i;
    const double c = cost(t);
    if (c < best_c) best_c = c, best_t = t;
  }
  double a = std::max(lo, best_t - h), b = std::min(hi, best_t + h);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double c1 = cost(x1), c2 = cost(x2);
  for (int it = 0; it < 40; ++it) {
    if (c1 < c2) {
      b = x2, x2 = x1, c2 = c1, x1 = b - g * (b - a), c1 = cost(x1);
    } else {
      a = x1, x1 = x2, c1 = c2, x2 = a + g * (b - a), c2 = cost(x2);
    }
  }
  const double t = 0.5 * (a + b);
  return cost(t) < best_c ? t : best_t;
}

}  // namespace mien
