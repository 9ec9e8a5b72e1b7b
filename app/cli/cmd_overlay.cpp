// mien overlay: a face with its FCPs numbered and its face frame drawn, to check an
// annotation by eye (and to show the frame when teaching).
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/args.h"
#include "cli/cli.h"
#include "cli/common.h"
#include "mien/annotation.h"
#include "mien/draw.h"
#include "mien/face_frame.h"
#include "mien/image.h"
#include "mien/paths.h"
#include "mien/schema.h"

namespace mien::cli {

int cmd_overlay(const Args& args) {
  ArgParser p("overlay", "Draw a face's FCPs (numbered) and its face frame (base, theta, origin, axes) into a PNG.");
  p.option("face", "IMG", "face photo (default: the bundled face)")
      .option("fcp", "ANN", fcp_option_help(".json, .pts or .tem"))
      .option("scale", "K", "enlarge the photo K times before drawing, for legible labels (default 2)")
      .flag("names", "label points with their schema names instead of their numbers")
      .option("output", "OUT.png", "the PNG to write", "o");
  add_face_index_option(p);
  if (!p.parse(args)) return 0;
  const std::string out = p.required("output");
  require_extension(out, ".png", "--output");
  const int scale = p.int_value("scale", 2);
  if (scale < 1 || scale > 8) throw UsageError("--scale: expected 1 to 8");
  const FaceFiles files = face_files(p);
  refuse_outputs_over_inputs({{"--output", out}}, {{"--face", files.image}, {"--fcp", files.points}});

  const NeutralFace neutral = load_neutral_face(p, 3);
  const Image& face = neutral.image;
  const Shape& points = neutral.points;

  // Nearest-neighbour enlargement keeps the photo's pixels visible under the marks.
  Image canvas(face.width * scale, face.height * scale, 3);
  for (int y = 0; y < canvas.height; ++y)
    for (int x = 0; x < canvas.width; ++x)
      for (int c = 0; c < 3; ++c) canvas.at(x, y, c) = face.at(x / scale, y / scale, c);
  const double s = scale;
  auto px = [s](Vec2 v) { return v * s; };

  const Schema& schema = Schema::fcp30();
  const FaceFrame frame = FaceFrame::of(points, schema);
  const Vec2 origin = px(frame.origin);
  const Vec2 x_axis = px(frame.from_normalized(Vec2{1, 0})) - origin;
  const Vec2 y_axis = px(frame.from_normalized(Vec2{0, 1})) - origin;
  draw::line(canvas, origin, origin + x_axis, 2, draw::kRed);
  draw::line(canvas, origin, origin + y_axis, 2, draw::kGreen);
  draw::line(canvas, px(points[schema.frame_left()]), px(points[schema.frame_right()]), 1.5, draw::kYellow);
  draw::disc(canvas, origin, 3 * s / 2, draw::kYellow);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 c = px(points[i]);
    draw::disc(canvas, c, 2.5 + s / 2, draw::kBlack);
    draw::disc(canvas, c, 1.5 + s / 2, schema.point(i).group == "mouth" ? draw::kRed
                                       : schema.point(i).group == "eyes" ? draw::kBlue
                                                                         : draw::kGreen);
    const std::string label = p.has("names") ? schema.point(i).name : std::to_string(i);
    draw::text(canvas, c + Vec2{4, -10}, label, 1.0 + s / 4, draw::kWhite);
  }
  char caption[160];
  std::snprintf(caption, sizeof caption, "base %.1f px  theta %.2f deg  origin (%.1f, %.1f)", frame.base,
                frame.theta * 180.0 / M_PI, frame.origin.x, frame.origin.y);
  draw::rect(canvas, 0, 0, draw::text_width(caption, 2) + 8, 20, draw::Colour{0, 0, 0, 160});
  draw::text(canvas, Vec2{4, 3}, caption, 2, draw::kWhite);
  save_png(out, canvas);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace mien::cli
