// Makes assets/training/default.json, the bundled default training set (and, with
// --models, the bundled RBN1/RBN2 models trained from it with the paper's sigmas).
//
//   make_default_trainingset LONDON_DIR OUT.json [--models MODEL_DIR]
//
// happy (measured): the 69 London subjects' dlib smiles (LONDON_DIR/fcp30.csv), each
//   normalized in its own face frame, displacement = smile - neutral. Ranked by smile
//   strength (mean length of the two mouth-corner displacements) and dealt into five
//   quantile groups; the strongest group's mean displacement is happy = 1.0, the next
//   0.9, ... the weakest 0.6 (measured_happy_degrees in evaluation.h, shared with
//   `mien eval`, so both use the same degrees).
// sad, angry, fear, surprised, disgusted (authored): sums of Action Unit point motions
//   after Ekman & Friesen, written below as per-point motions in units of U, where
//   U = the measured mouth-corner motion of the degree-1.0 smile (AU12's strength),
//   so an authored full-strength expression moves about as much as the strongest
//   real smiles. Degrees scale the prototype by the measured smile's own degree curve:
//   c(d) = strength(happy degree d) / strength(happy degree 1.0).
// Normalized coordinates: x along the eye line towards image-right, y UP along the
// face, units of base (the inner-eye-corner distance). Points 12 and 14 define the
// frame and never move.
// Numbers only: no image of anyone is read or written.

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "mien/error.h"
#include "mien/evaluation.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/model.h"
#include "mien/schema.h"
#include "mien/training_set.h"

namespace {

using mien::EmotionVector;

/// One point's motion in an Action Unit, in units of U: `up` along the face (+ = raise),
/// `in` towards the face's vertical midline (+ = inward; mirrored for the other side).
/// Points are named for the image-left (".L") side or the midline; the ".R" partner
/// gets the mirrored motion.
struct PointMotion {
  const char* point;
  double up;
  double in;
};

struct ActionUnit {
  int number;
  const char* name;
  std::vector<PointMotion> motions;
};

// The per-AU point motions (units of U). Magnitudes are our reading of Ekman &
// Friesen's descriptions ("Unmasking the Face", 1975; FACS), proportioned to each
// other: a brow raise moves the brow about as far as a smile moves a mouth corner,
// a jaw drop moves the lower lip further than anything else.
const std::vector<ActionUnit>& action_units() {
  static const std::vector<ActionUnit> aus = {
      {1, "inner brow raiser",
       {{"brow.L.inner", 0.80, 0.05}, {"brow.L.inner_mid", 0.60, 0.0}, {"brow.L.mid", 0.25, 0.0},
        {"brow.L.outer_mid", 0.10, 0.0}}},
      {2, "outer brow raiser",
       {{"brow.L.outer", 0.80, 0.0}, {"brow.L.outer_mid", 0.70, 0.0}, {"brow.L.mid", 0.45, 0.0},
        {"brow.L.inner_mid", 0.15, 0.0}}},
      {4, "brow lowerer",
       {{"brow.L.inner", -0.50, 0.25}, {"brow.L.inner_mid", -0.45, 0.15}, {"brow.L.mid", -0.30, 0.05},
        {"brow.L.outer_mid", -0.15, 0.0}, {"brow.L.outer", -0.05, 0.0}}},
      {5, "upper lid raiser", {{"eye.L.top", 0.35, 0.0}}},
      {7, "lid tightener", {{"eye.L.bottom", 0.25, 0.0}, {"eye.L.top", -0.10, 0.0}}},
      {9, "nose wrinkler",
       {{"brow.L.inner", -0.35, 0.15}, {"brow.L.inner_mid", -0.25, 0.05}, {"eye.L.bottom", 0.15, 0.0},
        {"lip.upper.L", 0.30, 0.0}, {"lip.upper.mid", 0.30, 0.0}, {"lip.inner.upper", 0.25, 0.0},
        {"mouth.L.corner", 0.10, 0.0}}},
      {15, "lip corner depressor",
       {{"mouth.L.corner", -0.60, -0.10}, {"lip.inner.L", -0.30, -0.05}, {"lip.lower.L", -0.10, 0.0},
        {"lip.upper.L", -0.05, 0.0}}},
      {16, "lower lip depressor",
       {{"lip.lower.L", -0.40, -0.05}, {"lip.lower.mid", -0.45, 0.0}, {"lip.inner.lower", -0.35, 0.0}}},
      {20, "lip stretcher",
       {{"mouth.L.corner", -0.10, -0.60}, {"lip.inner.L", -0.05, -0.40}, {"lip.upper.L", 0.0, -0.20},
        {"lip.lower.L", 0.0, -0.20}}},
      {23, "lip tightener",
       {{"mouth.L.corner", 0.0, 0.30}, {"lip.inner.L", 0.0, 0.20}, {"lip.upper.L", -0.05, 0.10},
        {"lip.lower.L", 0.05, 0.10}, {"lip.upper.mid", -0.05, 0.0}, {"lip.lower.mid", 0.05, 0.0}}},
      {26, "jaw drop",
       {{"lip.lower.L", -1.40, 0.0}, {"lip.lower.mid", -1.50, 0.0}, {"lip.inner.lower", -1.40, 0.0},
        {"lip.inner.L", -0.50, 0.05}, {"mouth.L.corner", -0.40, 0.10}}},
  };
  return aus;
}

/// An authored emotion: AU numbers with FACS-style intensities (1 = the table above).
struct AuthoredEmotion {
  int index;  // in mien's emotion order
  std::vector<std::pair<int, double>> units;
  const char* formula;
};

const std::vector<AuthoredEmotion>& authored_emotions() {
  // Ekman & Friesen's prototypes. Where two units pull one point in opposite directions
  // (AU1 up, AU4 down on the inner brow) the weaker intensity keeps the expression's
  // signature: sad's inner brows still rise, fear's brows rise and draw together.
  static const std::vector<AuthoredEmotion> e = {
      {1, {{1, 1.0}, {4, 0.5}, {15, 1.0}}, "sad = AU1 + 0.5 AU4 + AU15"},
      {2, {{4, 1.0}, {5, 0.6}, {7, 1.0}, {23, 1.0}}, "angry = AU4 + 0.6 AU5 + AU7 + AU23"},
      {3, {{1, 1.0}, {2, 0.6}, {4, 0.5}, {5, 1.0}, {7, 0.5}, {20, 1.0}, {26, 0.6}},
       "fear = AU1 + 0.6 AU2 + 0.5 AU4 + AU5 + 0.5 AU7 + AU20 + 0.6 AU26"},
      {4, {{1, 1.0}, {2, 1.0}, {5, 1.0}, {26, 1.0}}, "surprised = AU1 + AU2 + AU5 + AU26"},
      {5, {{9, 1.0}, {15, 0.6}, {16, 0.6}}, "disgusted = AU9 + 0.6 AU15 + 0.6 AU16"},
  };
  return e;
}

std::string mirror_name(const std::string& name) {
  std::string m = name;
  const auto pos = m.find(".L");
  if (pos != std::string::npos) m[pos + 1] = 'R';
  return m;
}

/// Side of a point: +1 image-left (".L"), -1 image-right (".R"), 0 midline. "Inward"
/// is then +x on the left and -x on the right.
double inward_sign(const std::string& name) {
  if (name.find(".L") != std::string::npos) return 1.0;
  if (name.find(".R") != std::string::npos) return -1.0;
  return 0.0;
}

/// Prototype displacement (2N values, units of U) of an AU combination.
std::vector<double> prototype(const AuthoredEmotion& emotion, const mien::Schema& schema) {
  std::vector<double> d(2 * schema.size(), 0.0);
  for (const auto& [number, intensity] : emotion.units) {
    const ActionUnit* au = nullptr;
    for (const ActionUnit& a : action_units())
      if (a.number == number) au = &a;
    if (!au) throw mien::DataError("no AU" + std::to_string(number) + " in the table");
    for (const PointMotion& m : au->motions) {
      std::vector<std::string> names = {m.point};
      if (mirror_name(m.point) != m.point) names.push_back(mirror_name(m.point));
      for (const std::string& name : names) {
        const int i = schema.index_of(name);
        if (i < 0) throw mien::DataError("AU" + std::to_string(number) + ": unknown point " + name);
        if (i == schema.frame_left() || i == schema.frame_right())
          throw mien::DataError("AU" + std::to_string(number) + " moves a face-frame point (" + name + ")");
        d[2 * static_cast<std::size_t>(i)] += intensity * m.in * inward_sign(name);
        d[2 * static_cast<std::size_t>(i) + 1] += intensity * m.up;
      }
    }
  }
  return d;
}

int usage() {
  std::fprintf(stderr, "usage: make_default_trainingset LONDON_DIR OUT.json [--models MODEL_DIR]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 5) return usage();
  if (argc == 5 && std::string(argv[3]) != "--models") return usage();
  const std::filesystem::path london = argv[1];
  const std::filesystem::path out = argv[2];
  try {
    const mien::Schema& schema = mien::Schema::fcp30();
    const mien::FaceSet faces = mien::FaceSet::load(london, schema);
    std::vector<std::vector<double>> smiles;
    for (const mien::FacePair& p : faces.pairs("dlib", "smile", "neutral"))
      smiles.push_back(mien::normalized_displacement(p.neutral->points, p.expressive->points, schema));
    const auto happy = mien::measured_happy_degrees(smiles, "London dlib smiles", schema);

    std::vector<double> strength;  // of each degree's mean displacement, 1.0 first
    for (const auto& s : happy) strength.push_back(mien::smile_strength(s.displacement, schema));
    const double unit = strength.front();
    std::vector<double> all_strengths;
    for (const auto& s : smiles) all_strengths.push_back(mien::smile_strength(s, schema));

    mien::TrainingSet set;
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "mien's default training set: the paper's 30 samples (6 emotions x degrees 1.0, 0.9, 0.8, "
                  "0.7, 0.6) as normalized FCP30 displacements (x along the eye line, y up, units of base). "
                  "happy: MEASURED from %zu real smiles; sad, angry, fear, surprised, disgusted: AUTHORED from "
                  "Ekman & Friesen's Action Units, calibrated so that U = %.4f base (the degree-1.0 smile's "
                  "mouth-corner motion). Made by tools/make_default_trainingset.cpp; see "
                  "assets/training/README.md.",
                  smiles.size(), unit);
    set.description = buf;
    set.provenance =
        "happy samples: figures derived from the Face Research Lab London Set by Lisa DeBruine and Benedict "
        "Jones (2017), Version 5, figshare, doi:10.6084/m9.figshare.5047666.v5, licensed CC BY 4.0 "
        "(https://creativecommons.org/licenses/by/4.0/); we use the dlib FCP30 landmarks of its neutral and "
        "smiling front photos (fcp30.csv, 69 subjects), numbers only, no photo. Other emotions: authored "
        "prototypes after P. Ekman and W. V. Friesen, Unmasking the Face (1975).";

    for (const auto& s : happy) {
      mien::DerivedSample d;
      d.emotion = s.emotion;
      d.displacement = s.displacement;
      d.origin = "measured";
      std::snprintf(buf, sizeof buf,
                    "%s; mean normalized displacement (smile - neutral, each face in its own frame) of the "
                    "group; corner strength of the mean %.4f base",
                    s.source.c_str(), mien::smile_strength(s.displacement, schema));
      d.note = buf;
      set.samples.push_back(std::move(d));
    }
    for (const AuthoredEmotion& e : authored_emotions()) {
      const std::vector<double> proto = prototype(e, schema);
      for (std::size_t k = 0; k < happy.size(); ++k) {
        const double degree = happy[k].emotion[0];
        const double curve = strength[k] / unit;
        mien::DerivedSample d;
        d.emotion = EmotionVector{};
        d.emotion[static_cast<std::size_t>(e.index)] = degree;
        d.displacement.resize(proto.size());
        for (std::size_t c = 0; c < proto.size(); ++c) d.displacement[c] = proto[c] * unit * curve;
        d.origin = "authored";
        std::snprintf(buf, sizeof buf,
                      "%s (Ekman & Friesen), per-point AU motions x U = %.4f base, degree %.1f scaled by the "
                      "measured smile degree curve c(%.1f) = %.4f",
                      e.formula, unit, degree, degree, curve);
        d.note = buf;
        set.samples.push_back(std::move(d));
      }
    }
    mien::write_training_set(out, set, false);

    std::printf("wrote %s: %zu samples (%zu measured from %zu London smiles, %zu authored)\n", out.string().c_str(),
                set.samples.size(), happy.size(), smiles.size(), set.samples.size() - happy.size());
    std::printf("smile strength over subjects: min %.4f median %.4f max %.4f base; U = %.4f base\n",
                mien::quantile(all_strengths, 0.0), mien::quantile(all_strengths, 0.5),
                mien::quantile(all_strengths, 1.0), unit);
    std::printf("degree curve c(d) = strength(d) / strength(1.0):");
    for (std::size_t k = 0; k < happy.size(); ++k)
      std::printf(" c(%.1f)=%.4f", happy[k].emotion[0], strength[k] / unit);
    std::printf("\n");

    if (argc == 5) {
      const std::filesystem::path dir = argv[4];
      const auto samples = mien::read_training_set(out, schema).training_samples(schema);
      for (const char* kind : {mien::model_kind::rbn1, mien::model_kind::rbn2}) {
        mien::TrainOptions options;
        options.kind = kind;
        const auto r = mien::train_model(samples, options, "assets/training/default.json");
        const auto path = dir / (std::string(kind) + ".json");
        mien::save_model(path, *r.model);
        std::printf("wrote %s: sigma %g, %zu samples + neutral, cond %.3g, max training error %.3g base\n",
                    path.string().c_str(), r.report.sigma, r.samples, r.report.condition_number,
                    r.report.max_training_error);
      }
    }
  } catch (const mien::Error& e) {
    std::fprintf(stderr, "make_default_trainingset: %s\n", e.what());
    return 1;
  }
  return 0;
}
