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
// sad, angry, fear, surprised, disgusted (authored): at degree 1.0 the APEX of the posed
//   expression, a sum of Action Unit point motions after Ekman & Friesen written below
//   in base units. Degrees scale the prototype by the measured smile's own degree
//   curve: c(d) = strength(happy degree d) / strength(happy degree 1.0).
// Normalized coordinates: x along the eye line towards image-right, y UP along the
// face, units of base (the inner-eye-corner distance). Points 12 and 14 define the
// frame and never move.
// Numbers only: no image of anyone is read or written.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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

/// One point's motion in an Action Unit at its apex, in base units (the inner eye
/// corner distance): `up` along the face (+ = raise), `in` towards the face's vertical
/// midline (+ = inward; mirrored for the other side). Points are named for the
/// image-left (".L") side or the midline; the ".R" partner gets the mirrored motion.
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

// The per-AU point motions at the apex of a posed expression, in base units (1 base is
// about 32 mm on an adult face, so 0.1 base ~ 3 mm). Directions are Ekman & Friesen's
// ("Unmasking the Face", 1975; FACS 2002); magnitudes are what the apex of a posed
// expression moves these landmarks (dlib-style FCP30) in photo sets such as the London
// smiles (whose strongest quintile moves the mouth corners 0.32 base) and the posed
// databases' apex frames:
// - AU1+2: a full brow raise lifts the brows 8-10 mm (~0.3 base), most in the middle
//   of the arch; AU5 shows the sclera above the iris, the upper lid rises 2-3 mm (0.09).
// - AU4: the inner brows come down ~9-10 mm and together ~4-5 mm each (0.30, 0.14),
//   at a steep angle: the outer ends do not move (a frown's brow crosses the top of the
//   upper lid only at its inner end).
// - AU26: a jaw dropped for surprise parts the lips ~18 mm: the lower lip goes down
//   0.55 base with the jaw, the mouth corners follow by ~40% and come inward (the
//   mouth becomes an upright oval).
// - AU10: the upper lip rises ~6 mm (0.18), AU15 pulls the corners down ~5 mm (0.15),
//   AU17 pushes the lower lip up ~3 mm (0.09) and the closed lips with it (the inner
//   lower lip never rises past the inner upper one: lips do not pass through each other), AU20 pulls the corners out ~6 mm (0.18),
//   AU23/24 thins the red of the lips by about half (0.07 from above, 0.11 from below).
const std::vector<ActionUnit>& action_units() {
  static const std::vector<ActionUnit> aus = {
      {1, "inner brow raiser",
       {{"brow.L.inner", 0.26, 0.02}, {"brow.L.inner_mid", 0.22, 0.0}, {"brow.L.mid", 0.12, 0.0},
        {"brow.L.outer_mid", 0.05, 0.0}}},
      {2, "outer brow raiser",
       {{"brow.L.outer", 0.22, 0.0}, {"brow.L.outer_mid", 0.24, 0.0}, {"brow.L.mid", 0.20, 0.0},
        {"brow.L.inner_mid", 0.06, 0.0}}},
      {4, "brow lowerer",
       {{"brow.L.inner", -0.30, 0.14}, {"brow.L.inner_mid", -0.22, 0.09}, {"brow.L.mid", -0.12, 0.03},
        {"brow.L.outer_mid", -0.04, 0.0}, {"brow.L.outer", 0.0, 0.0}}},
      {5, "upper lid raiser", {{"eye.L.top", 0.09, 0.0}}},
      {7, "lid tightener", {{"eye.L.bottom", 0.07, 0.0}, {"eye.L.top", -0.02, 0.0}}},
      {9, "nose wrinkler",
       {{"brow.L.inner", -0.13, 0.05}, {"brow.L.inner_mid", -0.09, 0.02}, {"brow.L.mid", -0.04, 0.0},
        {"eye.L.bottom", 0.06, 0.0}, {"eye.L.top", -0.03, 0.0}, {"lip.upper.L", 0.05, 0.0},
        {"lip.upper.mid", 0.04, 0.0}, {"lip.inner.upper", 0.04, 0.0}}},
      {10, "upper lip raiser",
       {{"lip.upper.L", 0.18, 0.0}, {"lip.upper.mid", 0.15, 0.0}, {"lip.inner.upper", 0.07, 0.0},
        {"lip.inner.L", 0.07, 0.0}, {"mouth.L.corner", 0.04, 0.0}}},
      {15, "lip corner depressor",
       {{"mouth.L.corner", -0.15, -0.02}, {"lip.inner.L", -0.10, -0.01}, {"lip.lower.L", -0.03, 0.0}}},
      {17, "chin raiser",
       {{"lip.lower.L", 0.07, 0.0}, {"lip.lower.mid", 0.09, 0.0}, {"lip.inner.lower", 0.05, 0.0},
        {"lip.inner.upper", 0.05, 0.0}, {"mouth.L.corner", 0.01, 0.0}}},
      {20, "lip stretcher",
       {{"mouth.L.corner", -0.06, -0.18}, {"lip.inner.L", -0.04, -0.15}, {"lip.upper.L", 0.0, -0.05},
        {"lip.lower.L", 0.0, -0.05}}},
      {23, "lip tightener (with AU24, presser)",
       {{"mouth.L.corner", -0.01, 0.05}, {"lip.inner.L", 0.0, 0.04}, {"lip.upper.L", -0.07, 0.02},
        {"lip.upper.mid", -0.07, 0.0}, {"lip.lower.L", 0.10, 0.02}, {"lip.lower.mid", 0.11, 0.0}}},
      {26, "jaw drop",
       {{"lip.lower.L", -0.52, 0.03}, {"lip.lower.mid", -0.55, 0.0}, {"lip.inner.lower", -0.53, 0.0},
        {"lip.inner.L", -0.24, 0.06}, {"mouth.L.corner", -0.22, 0.07}, {"lip.upper.mid", 0.02, 0.0},
        {"lip.inner.upper", 0.02, 0.0}}},
      {41, "lid droop", {{"eye.L.top", -0.04, 0.0}}},
  };
  return aus;
}

/// An authored emotion: AU numbers with intensities (1 = the apex motions above).
struct AuthoredEmotion {
  int index;  // in mien's emotion order
  std::vector<std::pair<int, double>> units;
};

/// "fear = 1.3 AU1 + 0.5 AU2 + ...": the prototype as written in the notes.
std::string formula(const AuthoredEmotion& e) {
  std::string f = std::string(mien::kEmotionNames[static_cast<std::size_t>(e.index)]) + " =";
  for (std::size_t k = 0; k < e.units.size(); ++k) {
    char term[48];
    const double w = e.units[k].second;
    if (w == 1.0) std::snprintf(term, sizeof term, "%s AU%d", k ? " +" : "", e.units[k].first);
    else std::snprintf(term, sizeof term, "%s %g AU%d", k ? " +" : "", w, e.units[k].first);
    f += term;
  }
  return f;
}

/// Tuning loops only: MIEN_AUTHORED="angry=4:1.3,5:0.7;fear=..." replaces those emotions'
/// units (the bundled set is made without it).
std::vector<AuthoredEmotion> with_overrides(std::vector<AuthoredEmotion> all) {
  const char* env = std::getenv("MIEN_AUTHORED");
  if (!env) return all;
  std::string spec = env;
  std::size_t at = 0;
  while (at < spec.size()) {
    std::size_t end = spec.find(';', at);
    if (end == std::string::npos) end = spec.size();
    const std::string item = spec.substr(at, end - at);
    at = end + 1;
    const auto eq = item.find('=');
    if (eq == std::string::npos) continue;
    const int index = mien::emotion_index(item.substr(0, eq));
    AuthoredEmotion e{index, {}};
    std::size_t p = eq + 1;
    while (p < item.size()) {
      std::size_t q = item.find(',', p);
      if (q == std::string::npos) q = item.size();
      const std::string unit = item.substr(p, q - p);
      const auto colon = unit.find(':');
      e.units.push_back({std::stoi(unit.substr(0, colon)), std::stod(unit.substr(colon + 1))});
      p = q + 1;
    }
    for (AuthoredEmotion& a : all)
      if (a.index == index) a = e;
  }
  return all;
}

const std::vector<AuthoredEmotion>& authored_emotions() {
  // Ekman & Friesen's prototypes at their apex. Where two units pull one point in
  // opposite directions (AU1 up, AU4 down on the inner brow) the intensities keep the
  // expression's signature: sad's inner brows still rise and draw together (oblique
  // brows); fear's brows rise at the inner ends and draw together (AU1 + AU4 with little
  // AU2: the arched, evenly raised brow is surprise's, and the observer read fear with
  // half of AU2 as surprise on 7 of 12 faces), over wide eyes, lips stretched and parted.
  // Angry and disgusted differ where Ekman & Friesen tell them apart: angry lowers the
  // brows hard (1.8 AU4: the model asks 0.58 base at the inner ends and 0.27 inward; the
  // brow floor, brow_floor.h, brings them down onto the lids and no further, and the
  // brow-gap limiter keeps them apart; sixth round, below) and presses the lips thin against a raised
  // chin under narrowed, tense eyes (AU7: the lower lids up, the upper lids a little down
  // under the lowered brows, held up by a slight glare, 0.3 AU5; a full glare, 0.6-0.7 AU5, read less angry to both recognisers)
  // (AU23 + AU17); disgusted raises the upper lip as a block (AU10: the Cupid's bow,
  // the centre and the inner lip line together, so it does not come to a point under
  // the nose), wrinkles the nose and lifts the lower lids (AU9), the corners a little
  // down, the brows only 0.23 lower. Both angry and fear pull the mouth corners down
  // (AU15): angry's pressed lips in a bitter, down-turned mouth, fear's stretched, open
  // mouth turned down (the grimace of horror); without it both read mostly as neutral
  // to both recognisers (assets/training/README.md). Fourth round (issue 8): angry's
  // eyes less squeezed (AU7 1.6 -> 1.2, with AU5 0.3: the glare) and a touch of AU9's procerus pull on the inner
  // brows, sad's and fear's inner brows higher and knit harder, fear's lips stretched wider,
  // disgust's nose wrinkle and upper lip raise stronger (1.8 AU9 + 1.8 AU10). Fifth
  // round: surprise's jaw drops further (1.4 AU26: the lower lip 0.77 base, 25 mm, a
  // jaw opened about half as wide as it goes), now that the jaw limiter (jaw_limit.h)
  // keeps fear + surprised's summed jaw under a jaw's reach (fear without AU7 read better
  // to both recognisers but fails the eye interior's test on London 143; README). Sixth
  // round: sad as a whole and fear's mouth (AU15, AU20) 1.3 times what they were: every
  // limiter and plausibility test still passes, and both recognisers read both better
  // (a downcast gaze in the eye layer, glabellar lines for AU1+4 and a deeper mentolabial
  // crease were tried first and read worse; README). Intensities
  // were set with the observer at 1, both recognisers (docs/evaluation.md section 7),
  // and kept where the fold limiter leaves a typical face alone and the texture's ink
  // still grows along every slider (assets/training/README.md). Sixth round: angry's
  // frown 1.2 -> 1.8 AU4, which the fold limiter had held on London 021 (the brows onto
  // the lids) until the brow floor (brow_floor.h) stopped the brows above the lids;
  // disgust's eyes narrowed a little more (0.5 AU7: the lower lids pushed up with the
  // cheeks, as in posed disgust, on top of AU9's own lift).
  static const std::vector<AuthoredEmotion> e = {
      {1, {{1, 2.34}, {4, 0.91}, {15, 2.08}, {17, 1.3}, {41, 1.69}}},
      {2, {{4, 1.8}, {5, 0.3}, {7, 1.2}, {9, 0.3}, {15, 1.0}, {17, 0.6}, {23, 1.2}}},
      {3, {{1, 1.8}, {2, 0.2}, {4, 1.1}, {5, 1.5}, {7, 0.3}, {15, 1.3}, {20, 2.08}, {26, 0.5}}},
      {4, {{1, 1.2}, {2, 1.2}, {5, 1.2}, {26, 1.4}}},
      {5, {{7, 0.5}, {9, 1.8}, {10, 1.8}, {15, 0.6}, {17, 0.6}}},
  };
  static const std::vector<AuthoredEmotion> used = with_overrides(e);
  return used;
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

/// Prototype displacement (2N values, base units) of an AU combination at its apex.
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
    const double top = strength.front();
    std::vector<double> all_strengths;
    for (const auto& s : smiles) all_strengths.push_back(mien::smile_strength(s, schema));

    mien::TrainingSet set;
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "mien's default training set: the paper's 30 samples (6 emotions x degrees 1.0, 0.9, 0.8, "
                  "0.7, 0.6) as normalized FCP30 displacements (x along the eye line, y up, units of base). "
                  "happy: MEASURED from %zu real smiles (degree 1.0 moves the mouth corners %.4f base); sad, angry, "
                  "fear, surprised, disgusted: AUTHORED from Ekman & Friesen's Action Units, degree 1.0 = the "
                  "apex of the posed expression, in base units. Made by tools/make_default_trainingset.cpp; see "
                  "assets/training/README.md.",
                  smiles.size(), top);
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
        const double curve = strength[k] / top;
        mien::DerivedSample d;
        d.emotion = EmotionVector{};
        d.emotion[static_cast<std::size_t>(e.index)] = degree;
        d.displacement.resize(proto.size());
        for (std::size_t c = 0; c < proto.size(); ++c) d.displacement[c] = proto[c] * curve;
        d.origin = "authored";
        std::snprintf(buf, sizeof buf,
                      "%s (Ekman & Friesen), apex AU motions in base units, degree %.1f scaled by the measured "
                      "smile degree curve c(%.1f) = %.4f",
                      formula(e).c_str(), degree, degree, curve);
        d.note = buf;
        set.samples.push_back(std::move(d));
      }
    }
    mien::write_training_set(out, set, false);

    std::printf("wrote %s: %zu samples (%zu measured from %zu London smiles, %zu authored)\n", out.string().c_str(),
                set.samples.size(), happy.size(), smiles.size(), set.samples.size() - happy.size());
    std::printf("smile strength over subjects: min %.4f median %.4f max %.4f base; degree 1.0: %.4f base\n",
                mien::quantile(all_strengths, 0.0), mien::quantile(all_strengths, 0.5),
                mien::quantile(all_strengths, 1.0), top);
    std::printf("degree curve c(d) = strength(d) / strength(1.0):");
    for (std::size_t k = 0; k < happy.size(); ++k)
      std::printf(" c(%.1f)=%.4f", happy[k].emotion[0], strength[k] / top);
    std::printf("\n");

    std::printf("largest point motion at degree 1.0 (base):");
    for (std::size_t e = 0; e < mien::kEmotionCount; ++e) {
      const auto& d = set.samples[5 * e].displacement;
      double m = 0.0;
      for (std::size_t i = 0; i + 1 < d.size(); i += 2) m = std::max(m, std::hypot(d[i], d[i + 1]));
      std::printf(" %s %.3f", std::string(mien::kEmotionNames[e]).c_str(), m);
    }
    std::printf("\n");

    if (argc == 5) {
      const std::filesystem::path dir = argv[4];
      const auto samples = mien::read_training_set(out, schema).training_samples(schema);
      for (const char* kind : {"rbn1", "rbn2"}) {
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
  } catch (const std::exception& e) {  // a malformed MIEN_AUTHORED (std::stoi, std::stod)
    std::fprintf(stderr, "make_default_trainingset: MIEN_AUTHORED: %s\n", e.what());
    return 1;
  }
  return 0;
}
