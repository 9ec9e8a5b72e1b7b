// Derived mesh points (derived_points.h): where they sit on the neutral face and the fixed
// rule that moves them with the FCPs.

#include "mien/derived_points.h"

#include <cmath>

#include "mien/error.h"
#include "mien/face_frame.h"

namespace mien {
namespace {

/// One derived point, written for the image-left side (".L" names) or the midline; the
/// ".R" partner mirrors it. `from` is the FCP it is placed from, `offset` the mean
/// offset (normalized: + out = away from the midline, + up) from that FCP's dlib
/// position to the Face Research Lab template point of the same spot over the 69 London
/// neutral faces, left and right averaged (FRL point numbers in the comments; the dlib
/// FCP30 rows of data/london/fcp30.csv and data/london/tem, each face in its own frame).
struct Recipe {
  const char* name;
  const char* kind;
  const char* from;
  double out, up;
  struct Term {
    const char* fcp;
    double share;
    MotionPart part;
    const char* ref = nullptr;  // MotionPart::up_beyond's reference
  };
  std::vector<Term> terms;
};

// Motion shares, by what moves the skin there (Ekman & Friesen's AU descriptions; the
// shares are a choice, checked by eye on the London faces and by the plausibility test):
// - the chin rides on the jaw: it takes nearly all of the lower lip's drop (AU26/27; the
//   lower lip sits on the lower incisors, the chin a little further from the hinge but
//   the lip also parts on its own, AU25) and half of its rise (AU17 pushes the chin boss
//   up with the lower lip); the jaw's sides, nearer the hinge, take less of the drop;
// - the nasolabial region between the mouth corner and the nose wing moves with the
//   corner (AU12 pulls it up and out, AU15/AU20 down and out): half of the corner's
//   motion next to it, a quarter higher up, where the upper lip's rise (AU10) lifts it;
// - the nose wings and the nose base rise with the upper lip (AU9/AU10 lift the alae;
//   the philtrum shortens rather than the whole upper lip rising to a point), but only
//   with the part of its rise beyond the mouth corner's own: a smile (AU12) lifts the
//   upper lip with the corners and leaves the nose where it is. Measured (observer, all
//   69 London subjects, happy = 1, main 5ff61b4): with the nose taking the smile's lip
//   rise, human (FER-2013) called 41% of the smiles happy, 52% without; face-api 91 / 88;
//   disgust, whose corners do not rise, moves the nose as before (face-api 58 / 58);
// - the cheeks rise with the mouth corners (AU12 bunches the cheek up, with AU6) and a
//   little with the upper lip (AU10/AU9 lift the infraorbital cheek), but do not drop
//   when the corners go down (the cheek's fat does not follow AU15).
const std::vector<Recipe>& recipes() {
  using P = MotionPart;
  static const std::vector<Recipe> r = {
      // FRL 129: chin tip, 1.02 below the lower lip's bottom.
      {"chin", "chin", "lip.lower.mid", 0.0, -1.02, {{"lip.lower.mid", 0.95, P::down}, {"lip.lower.mid", 0.5, P::up}}},
      // FRL 128/130: the chin's sides.
      {"chin.L", "chin", "lip.lower.L", 0.415, -0.92, {{"lip.lower.L", 0.9, P::down}, {"lip.lower.L", 0.45, P::up}}},
      // FRL 127/131: the jaw line below the mouth corners.
      {"jaw.L", "jaw", "mouth.L.corner", 0.43, -0.84, {{"lip.lower.L", 0.6, P::down}}},
      // FRL 160/163: the nasolabial fold's lower end, beside the mouth corner.
      {"nasolabial.L", "nasolabial", "mouth.L.corner", 0.255, 0.19, {{"mouth.L.corner", 0.5, P::all}}},
      // FRL 159/162: the fold's middle.
      {"nasolabial.L.upper", "nasolabial", "mouth.L.corner", 0.14, 0.48,
       {{"mouth.L.corner", 0.25, P::all}, {"lip.upper.L", 0.4, P::up}}},
      // FRL 62/67: the nose wing, above the Cupid's bow peak.
      {"nose.L", "nose", "lip.upper.L", 0.31, 0.685,
       {{"lip.upper.L", 0.35, P::up_beyond, "mouth.L.corner"}, {"mouth.L.corner", 0.1, P::all}}},
      // FRL 166/169: the cheek below the lower lid, beside the nose.
      {"cheek.L", "cheek", "eye.L.bottom", 0.195, -0.735,
       {{"mouth.L.corner", 0.35, P::up}, {"lip.upper.L", 0.3, P::up}}},
      // FRL 165/168: the cheek further out, over the cheekbone.
      {"cheek.L.outer", "cheek", "eye.L.bottom", 0.56, -0.625,
       {{"mouth.L.corner", 0.25, P::up}, {"lip.upper.L", 0.15, P::up}}},
      // FRL 55: the nose base above the philtrum, 0.48 above the upper lip's top.
      {"nose.base", "nose", "lip.upper.mid", 0.0, 0.48,
       {{"lip.upper.mid", 0.125, P::up_beyond, "mouth.L.corner"}, {"lip.upper.mid", 0.125, P::up_beyond, "mouth.R.corner"}}},
  };
  return r;
}

std::string mirrored(const std::string& name) {
  std::string m = name;
  if (const auto pos = m.find(".L"); pos != std::string::npos) m[pos + 1] = 'R';
  return m;
}

int index_of(const Schema& schema, const std::string& name) {
  const int i = schema.index_of(name);
  if (i < 0) throw DataError("derived points: the schema has no point '" + name + "'");
  return i;
}

}  // namespace

Vec2 derived_down_direction(const Shape& neutral, const Schema& schema) {
  const FaceFrame frame = FaceFrame::of(neutral, schema);
  return glm::normalize(frame.from_normalized({0.0, -1.0}) - frame.from_normalized({0.0, 0.0}));
}

std::vector<DerivedPoint> place_derived_points(const Shape& neutral, const Schema& schema) {
  if (neutral.size() != schema.size() || schema.size() != Schema::fcp30().size()) return {};
  const FaceFrame frame = FaceFrame::of(neutral, schema);  // DataError for a degenerate frame
  std::vector<DerivedPoint> out;
  const auto add = [&](const Recipe& r, bool right) {
    const std::string name = right ? mirrored(r.name) : r.name;
    const int from = index_of(schema, right ? mirrored(r.from) : r.from);
    // "out" is -x on the image-left side, +x on the right; midline points have out = 0.
    const double x = (right ? 1.0 : -1.0) * r.out;
    const Vec2 anchor = frame.to_normalized(neutral[static_cast<std::size_t>(from)]);
    DerivedPoint p;
    p.name = name;
    p.kind = r.kind;
    p.neutral = frame.from_normalized(anchor + Vec2{x, r.up});
    for (const Recipe::Term& t : r.terms)
      p.terms.push_back({index_of(schema, right ? mirrored(t.fcp) : t.fcp), t.share, t.part,
                         t.ref ? index_of(schema, right ? mirrored(t.ref) : t.ref) : -1});
    out.push_back(std::move(p));
  };
  const std::vector<Recipe>& all = recipes();
  add(all.front(), false);  // the chin
  for (bool right : {false, true})
    for (std::size_t k = 1; k + 1 < all.size(); ++k) add(all[k], right);
  add(all.back(), false);  // the nose base
  return out;
}

Vec2 derived_motion(const DerivedPoint& point, const std::vector<Vec2>& moves, Vec2 down) {
  Vec2 d{0.0, 0.0};
  for (const DerivedTerm& t : point.terms) {
    const Vec2 m = moves[static_cast<std::size_t>(t.fcp)];
    switch (t.part) {
      case MotionPart::all: d += t.share * m; break;
      case MotionPart::down: d += t.share * std::max(0.0, glm::dot(m, down)) * down; break;
      case MotionPart::up: d += t.share * std::min(0.0, glm::dot(m, down)) * down; break;
      case MotionPart::up_beyond: {
        const double rise = std::max(0.0, -glm::dot(m, down));
        const double ref_rise = t.ref < 0 ? 0.0 : std::max(0.0, -glm::dot(moves[static_cast<std::size_t>(t.ref)], down));
        d -= t.share * std::max(0.0, rise - ref_rise) * down;
        break;
      }
    }
  }
  return d;
}

std::vector<Vec2> move_derived_points(const std::vector<DerivedPoint>& derived, const Shape& neutral,
                                      const Shape& points, Vec2 down) {
  std::vector<Vec2> moves(neutral.size());
  for (std::size_t i = 0; i < neutral.size() && i < points.size(); ++i) moves[i] = points[i] - neutral[i];
  std::vector<Vec2> out;
  out.reserve(derived.size());
  for (const DerivedPoint& p : derived) out.push_back(p.neutral + derived_motion(p, moves, down));
  return out;
}

}  // namespace mien
