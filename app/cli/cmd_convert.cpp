// mien convert: between mien .json, iBUG .pts and WebMorph .tem. The extension of
// each path picks its format.
#include <cstdio>
#include <filesystem>

#include "cli/args.h"
#include "cli/cli.h"
#include "mien/paths.h"
#include "mien/annotation.h"
#include "mien/error.h"

namespace mien::cli {

int cmd_convert(const Args& args) {
  ArgParser p("convert", "Convert a landmark file to another format (the extensions pick the formats).");
  p.positionals("IN OUT", 2, 2, "input and output files: .json, .pts or .tem")
      .flag("fcp30", "map a 68-point (iBUG) or 189-point (FRL) input to the 30 FCPs before writing")
      .epilog(
          "A .json output is always an FCP30 annotation, so 68- and 189-point inputs are mapped to it.\n"
          "Examples: mien convert face.pts face.json      (68 iBUG points -> 30 FCPs)\n"
          "          mien convert face.tem face.pts --fcp30");
  if (!p.parse(args)) return 0;
  const std::filesystem::path in = p.positional()[0];
  const std::filesystem::path out = p.positional()[1];
  const std::string ext = out.extension().string();
  if (ext != ".json" && ext != ".pts" && ext != ".tem")
    throw UsageError("output " + out.string() + ": unknown format '" + ext + "' (use .json, .pts or .tem)");

  refuse_outputs_over_inputs({{"the output", out}}, {{"the input", in}});
  PointSet points = read_point_file(in);
  const bool to_fcp30 = p.has("fcp30") || ext == ".json";
  if (to_fcp30 && points.layout != PointLayout::fcp30) {
    if (points.layout == PointLayout::other)
      throw FileError(in.string(), "has " + std::to_string(points.points.size()) +
                                       " points: only 30 (FCP30), 68 (iBUG) or 189 (FRL) can become FCP30");
    points.points = map_to_fcp30(points.points, points.layout);
    points.layout = PointLayout::fcp30;
    points.tem_lines.clear();  // the line definitions belonged to the old layout
  }
  if (ext == ".json") {
    Annotation a;
    a.points = points.points;
    write_annotation(out, a);
  } else {
    write_point_file(out, points.points, ext == ".tem" ? points.tem_lines : std::string{});
  }
  std::printf("wrote %s (%zu points)\n", out.c_str(), points.points.size());
  return 0;
}

}  // namespace mien::cli
