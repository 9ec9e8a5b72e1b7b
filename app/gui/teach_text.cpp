// The Teach view's paragraphs: one per step, written for the model actually loaded
// (its kind, its centres, its sigma, its conditioning), so the words on the slide
// never describe a different network than the figure under them.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "gui/teach_charts.h"
#include "gui/teach_view.h"
#include "mien/model_additive.h"
#include "mien/model_rbf.h"
#include "mien/types.h"

namespace mien::gui {
namespace {

using teach::format;

/// "1 to 0.6" / "1": the degrees one emotion's centres sit at (descending).
std::string degree_span(std::vector<double> degrees) {
  std::sort(degrees.begin(), degrees.end(), std::greater<>());
  if (degrees.size() == 1) return format("%g", degrees.front());
  return format("%g to %g", degrees.front(), degrees.back());
}

/// What the loaded network's centres are, read from the centres themselves: a network
/// trained on happy alone is not described as covering every emotion.
std::string centre_coverage(const Eigen::MatrixXd& centres) {
  std::array<std::vector<double>, kEmotionCount> degrees;
  int mixed = 0;
  for (Eigen::Index j = 0; j < centres.rows(); ++j) {
    int nonzero = 0;
    Eigen::Index which = 0;
    for (Eigen::Index e = 0; e < centres.cols() && e < static_cast<Eigen::Index>(kEmotionCount); ++e)
      if (centres(j, e) != 0.0) ++nonzero, which = e;
    if (nonzero == 1) degrees[static_cast<std::size_t>(which)].push_back(centres(j, which));
    else if (nonzero > 1) ++mixed;
  }
  std::string trained, missing;
  bool all_same = true;
  for (std::size_t e = 0; e < kEmotionCount; ++e) {
    std::sort(degrees[e].begin(), degrees[e].end());
    all_same = all_same && degrees[e] == degrees[0];
    if (degrees[e].empty()) {
      missing += (missing.empty() ? "" : ", ") + std::string(kEmotionNames[e]);
      continue;
    }
    trained += (trained.empty() ? "" : "; ") + std::string(kEmotionNames[e]) +
               (degrees[e].size() == 1 ? " at " : " at degrees ") + degree_span(degrees[e]);
  }
  std::string out;
  if (all_same && !degrees[0].empty())
    out = (degrees[0].size() == 1 ? "every emotion at " : "every emotion at degrees ") + degree_span(degrees[0]);
  else out = trained.empty() ? "no single emotion" : trained;
  if (mixed > 0) out += format(", and %d mixture%s", mixed, mixed == 1 ? "" : "s");
  if (!missing.empty()) out += "; not trained on " + missing + " (those sliders move nothing)";
  return out;
}

std::string model_sentence(const ExpressionModel* model) {
  if (!model) return "No model is loaded.";
  if (const auto* rbf = dynamic_cast<const RbfModel*>(model)) {
    const auto m = rbf->network().centre_count();
    const std::string what = std::string(rbf->kind() == "rbn1" ? "RBN1, the paper's network for degrees"
                                                               : "RBN2, the paper's network for mixtures") +
                             ", trained on " + centre_coverage(rbf->network().centres());
    return format("The loaded model is %s (%d centres, the neutral face included, sigma = %.3g).", what.c_str(),
                  static_cast<int>(m), rbf->sigma());
  }
  if (const auto* add = dynamic_cast<const AdditiveModel*>(model)) {
    if (add->mixture_count() == 0)
      return "The loaded model is mien's additive model: one monotone degree curve per emotion, and a mixture is the "
             "sum of its emotions' curves (this model was trained on no mixed samples, so its gated correction is empty).";
    return format("The loaded model is mien's additive model: one monotone degree curve per emotion, added, plus a "
                  "Gaussian correction fitted to %zu mixed samples that is gated off whenever at most one slider is "
                  "non-zero.", add->mixture_count());
  }
  return "The loaded model is of kind " + model->kind() + ".";
}

}  // namespace

std::string TeachView::paragraph(int step, const TeachInputs& in) {
  const ExpressionModel* model = in.model;
  const auto* rbf = dynamic_cast<const RbfModel*>(model);
  const auto* add = dynamic_cast<const AdditiveModel*>(model);
  switch (step) {
    case 1:
      return "The method never looks at pixels to decide an expression: it moves 30 facial characteristic points "
             "(FCPs), 10 on the brows, 8 on the eyes and 12 on the mouth, and the photo follows them. The points are "
             "drawn where the sliders put them now; numbers are the schema order, the order of the network's 60 "
             "outputs (x and y of each point).";
    case 2:
      return "Faces differ in size, position and tilt, so displacements are measured in each face's own frame "
             "(paper section 2.1): base is the distance between the inner eye corners (points 12 and 14), theta the "
             "tilt of that line, and the origin lies one base below their midpoint. Rotating by -theta, moving the "
             "origin to (0, 0) and dividing by base gives coordinates every face shares: on the right, this face and a "
             "smaller, tilted copy end on the same frame.";
    case 3:
      if (rbf)
        return model_sentence(model) +
               " The input is the six-slider emotion vector. Each centre is a training input with a Gaussian of width "
               "sigma; the Gaussians are normalized to sum to one (eq. 4) and the output is their weighted sum (eq. 3). "
               "Training solves A W = F so that every training sample is reproduced exactly; the condition number of A "
               "says how violently the weights must cancel to do so. Try sigma: the curve is the leave-one-out error, "
               "the bands are the paper's min/max input distance.";
      if (add && add->mixture_count() == 0)
        return model_sentence(model) +
               " Each emotion's curve passes through the neutral face and that emotion's degree samples (the dots), so "
               "a single slider gives exactly the trained degrees and moves smoothly and monotonically between them. "
               "The mixing gate, sum over pairs of x_a^2 x_b^2, is drawn for reference: zero for any single emotion.";
      if (add)
        return model_sentence(model) +
               " Each emotion's curve passes through the neutral face and that emotion's degree samples, so a single "
               "slider gives exactly the trained degrees and moves smoothly and monotonically between them. The gate "
               "sum over pairs of x_a^2 x_b^2 is zero for any single emotion, so the correction can only change "
               "mixtures.";
      return model_sentence(model);
    case 4:
      return "The same inputs through the three bundled models, on this face. Top: a mixture of two emotions. RBN1 "
             "was trained on degrees only and gives an erratic answer that is no blend of the two parts (the paper's "
             "'particular set of outputs for all mixed inputs'). Bottom: a weak degree of one emotion. RBN2 knows each "
             "emotion only at full strength, so its weak degree is not the trained one. The additive model does both.";
    case 5:
      return model_sentence(model) +
             " For the current sliders the model returns 60 numbers: the x and y displacement of each point in frame "
             "coordinates (units of base, y up the face). Left: the arrows in the shared frame, drawn longer for "
             "visibility. Right: the same displacements de-normalized with this face's frame (eqs. 5-8) and added to "
             "its points on the photo.";
    case 6:
      return "The photo is cut into triangles over the points plus fixed anchors around the face and on the border "
             "(one Delaunay mesh of the neutral face, lip lines kept as edges). Each triangle is moved by its own "
             "affine map, fixed by its three corners, and carries the pixels inside it. Click a triangle to inspect "
             "it. A triangle that turns over (fold-over) would tear the image; they are counted and drawn in red.";
  }
  return {};
}

}  // namespace mien::gui
