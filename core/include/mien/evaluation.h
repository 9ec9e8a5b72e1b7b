#pragma once
// Smile transfer on real faces: how well does a predictor turn a person's neutral FCPs
// into that person's real smile? (docs/evaluation.md has the results and the method)
//
// A predictor is trained on OTHER subjects' (neutral, smile) pairs and then, for a test
// subject, maps the neutral shape (pixels of the neutral photo) to a predicted smile
// shape (pixels, same photo). The error is measured point by point with each smile in
// its OWN face frame: the real smile in the smile photo's frame, the predicted smile in
// the frame its own inner eye corners define. The two photos are different pictures
// (the head moves between them), so their pixels are not comparable; their face frames
// are. Distances are therefore in units of base.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mien/face_set.h"
#include "mien/model.h"
#include "mien/schema.h"
#include "mien/training_set.h"
#include "mien/types.h"

namespace mien {

/// One subject of a face set: the neutral and the smiling shape, both pixels of their
/// own photo, schema order.
struct SmilePair {
  std::string subject;
  Shape neutral;
  Shape smile;
};

/// The (neutral, smile) pairs of one annotation source of a face set (London: "dlib"),
/// in the set's subject order. DataError when the set has no such pair.
std::vector<SmilePair> smile_pairs(const FaceSet& set, const std::string& source = "dlib",
                                   const std::string& expression = "smile");

// ---------------------------------------------------------------------------------------
// Metrics

/// Per-point distances (schema.size() values, base units) between a predicted and a
/// real smile, each normalized in its own face frame. DataError when a shape has the
/// wrong size or a degenerate frame.
std::vector<double> smile_frame_errors(const Shape& predicted_pixels, const Shape& real_pixels,
                                       const Schema& schema = Schema::fcp30());

/// The figures of one predictor line (all in base units).
struct ErrorSummary {
  std::size_t subjects = 0;
  double mean = 0.0;    ///< over all points and subjects
  double median = 0.0;  ///< over all per-point distances
  double p95 = 0.0;     ///< 95th percentile (linear interpolation between order statistics)
  double mouth = 0.0;   ///< mean over the schema's "mouth" group (FCP30: 18-29)
  double brows = 0.0;   ///< mean over "brows" (0-9)
  double eyes = 0.0;    ///< mean over "eyes" (10-17)
};

/// Summarizes per-subject per-point errors (each row schema.size() distances). An empty
/// input gives subjects = 0 and zeros.
ErrorSummary summarize_errors(const std::vector<std::vector<double>>& per_subject,
                              const Schema& schema = Schema::fcp30());

/// Quantile q in [0, 1] of unsorted values, linear between order statistics (R type 7).
/// DataError for no values.
double quantile(std::vector<double> values, double q);

/// "predictor=<name> subjects=<n> mean=<x> median=<x> p95=<x> mouth=<x> brows=<x> eyes=<x>"
/// with four decimals.
std::string format_summary_line(const std::string& predictor, const ErrorSummary& s);

// ---------------------------------------------------------------------------------------
// Folds

/// Cross-validation folds by subject: the sorted distinct subject ids are dealt round
/// robin into k folds, and every pair gets its subject's fold (so no subject is ever in
/// both the training and the test part). Returns one fold index in [0, k) per pair.
/// DataError when k < 2 or k exceeds the number of distinct subjects.
std::vector<int> assign_folds_by_subject(const std::vector<SmilePair>& pairs, int k);

// ---------------------------------------------------------------------------------------
// Predictors

/// Predicts a test subject's smile (pixels of the neutral photo). It receives the whole
/// test pair; only predictors flagged `oracle` (the `<model>@best-degree` reach) may look
/// at pair.smile, and they say so in their name.
using SmilePredictFn = std::function<Shape(const SmilePair& test)>;

struct PredictorSpec {
  std::string name;
  /// Trains on the training pairs (never the test subject) and returns the prediction.
  std::function<SmilePredictFn(const std::vector<SmilePair>& train)> train;
  bool oracle = false;
};

/// `none`: the neutral face itself.
PredictorSpec none_predictor();
/// `paper`: normalize each training pair in its own frame, standardize, average the
/// displacements, de-standardize, apply with the test neutral's frame (eqs. 5-8).
PredictorSpec paper_predictor();
/// `paper-no-rotation`: frames keep translation and scale but not rotation (theta = 0).
PredictorSpec paper_no_rotation_predictor();
/// `paper-no-scale`: rotated frames but displacements in pixels (no division by base).
PredictorSpec paper_no_scale_predictor();
/// `paper-no-standardize`: the mean displacement averaged on raw rather than
/// standardized displacements. For a mean (and any exactly interpolating network with
/// one sample per input) standardization cancels, so this equals `paper` to rounding.
PredictorSpec paper_no_standardize_predictor();

/// Samples a model of `kind` is trained on from training pairs: for degree models
/// (rbn1, additive) the five measured happy degrees; for single-sample models happy = 1
/// with the mean smile.
std::vector<TrainingSample> model_training_samples(const std::string& kind,
                                                   const std::vector<SmilePair>& train,
                                                   const Schema& schema = Schema::fcp30());
/// True for kinds trained on several degrees per emotion ("rbn1", "additive").
bool is_degree_model(const std::string& kind);

/// A project model evaluated at happy = 1 (name = kind). The RBF kinds train at the
/// paper's sigma (like the bundled models) unless `auto_sigma`, which picks it by
/// leave-one-out for the degree models (a one-sample model has nothing to leave out).
PredictorSpec model_predictor(const std::string& kind, bool auto_sigma = false,
                              const Schema& schema = Schema::fcp30());
/// `<kind>@best-degree`: per test subject the happy degree in [0, 1.5] whose synthesized
/// smile has the smallest mean error against the real smile (oracle: a reach measure).
PredictorSpec model_best_degree_predictor(const std::string& kind, bool auto_sigma = false,
                                          const Schema& schema = Schema::fcp30());

/// The happy degree in [lo, hi] minimizing the mean smile-frame error of
/// model.synthesize(neutral, happy = t) against `real`: a grid of `steps` intervals, then
/// golden-section refinement in the best grid cell's neighbourhood.
double best_happy_degree(const ExpressionModel& model, const Shape& neutral, const Shape& real,
                         double lo = 0.0, double hi = 1.5, int steps = 300,
                         const Schema& schema = Schema::fcp30());

// ---------------------------------------------------------------------------------------
// Measured degrees

/// Smile strength of a normalized displacement: mean length of the two mouth corners'
/// displacement ("mouth.L.corner", "mouth.R.corner"), base units.
double smile_strength(const std::vector<double>& displacement, const Schema& schema = Schema::fcp30());

/// The paper's five happy degrees from measured smiles: the displacements are ranked by
/// smile strength and dealt into five quantile groups of (nearly) equal size; the
/// strongest group's mean displacement is happy = 1.0, the next 0.9, ... the weakest
/// 0.6. DataError for fewer than five displacements. `source` prefixes sample sources.
std::vector<TrainingSample> measured_happy_degrees(const std::vector<std::vector<double>>& displacements,
                                                   const std::string& source = "measured",
                                                   const Schema& schema = Schema::fcp30());

// ---------------------------------------------------------------------------------------
// Subject-adaptive prediction

/// Features of a neutral face (normalized units) that might tell how a person smiles:
/// mouth width, mouth height, lip opening, corner height relative to the lip centre,
/// eye-to-mouth distance.
std::vector<double> neutral_features(const Shape& neutral_pixels, const Schema& schema = Schema::fcp30());
std::vector<std::string> neutral_feature_names();

/// `paper-adaptive`: the paper's mean displacement scaled per subject by a factor
/// ridge-regressed from neutral_features (standardized), the ridge strength chosen by
/// inner leave-one-out CV on the training subjects over a fixed grid.
PredictorSpec adaptive_predictor(const Schema& schema = Schema::fcp30());

/// `paper-regressed`: per displacement coordinate c, d_c = mean_c + k * b_c * (n_c - nbar_c)
/// where n is the test neutral's normalized coordinate, b_c the least-squares slope over
/// the training subjects and the shrink k in {0, .25, .5, .75, 1} chosen by 5-fold CV
/// inside the training subjects (nested; k = 0 is the paper's pipeline).
PredictorSpec regressed_predictor(const Schema& schema = Schema::fcp30());

// ---------------------------------------------------------------------------------------
// Runs

struct PredictorResult {
  std::string name;
  ErrorSummary summary;
  std::vector<std::vector<double>> per_subject;  ///< in the order of the test pairs
  std::vector<std::string> subjects;
};

/// K-fold cross-validation by subject: every pair is tested once, by predictors trained
/// on the other folds.
std::vector<PredictorResult> evaluate_cross_validation(const std::vector<SmilePair>& pairs,
                                                       const std::vector<PredictorSpec>& predictors,
                                                       int folds, const Schema& schema = Schema::fcp30());

/// Fixed split. DataError when a subject id is in both sets.
std::vector<PredictorResult> evaluate_split(const std::vector<SmilePair>& train,
                                            const std::vector<SmilePair>& test,
                                            const std::vector<PredictorSpec>& predictors,
                                            const Schema& schema = Schema::fcp30());

/// The standard predictor list: none, paper and its ablations, paper-adaptive,
/// paper-regressed, then per
/// model kind `<kind>` and `<kind>@best-degree`.
std::vector<PredictorSpec> standard_predictors(const std::vector<std::string>& model_kinds,
                                               bool auto_sigma = false,
                                               const Schema& schema = Schema::fcp30());

/// A readable table of results (one row per predictor).
std::string format_results_table(const std::vector<PredictorResult>& results);

}  // namespace mien
