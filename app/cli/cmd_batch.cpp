// mien batch: many faces x many expressions, for stimulus sets. Rows come from a CSV or
// JSON manifest, or from every photo of a folder crossed with a list of emotion
// vectors; they run on all cores (batch_runner.h), a bad row fails alone, and the run
// ends with a summary and exit 1 if any row failed.
#include <cstdio>
#include <filesystem>

#include "cli/args.h"
#include "cli/batch_runner.h"
#include "cli/cli.h"
#include "cli/common.h"
#include "cli/json_output.h"
#include "cli/progress.h"
#include "mien/batch_manifest.h"
#include "mien/error.h"
#include "mien/model.h"
#include "mien/paths.h"

namespace fs = std::filesystem;

namespace mien::cli {

int cmd_batch(const Args& args) {
  ArgParser p("batch",
              "Synthesize many faces x many expressions on all cores: rows from a manifest, or every photo of a "
              "folder crossed with a list of emotion vectors.");
  p.positionals("MANIFEST", 0, 1,
                "a .csv (header: face,annotation,emotion,output; or one column per emotion name) or a .json "
                "manifest ([{\"face\", \"annotation\", \"emotion\", \"output\"}, ...]); paths relative to it")
      .option("faces", "DIR", "instead of a manifest: every .png/.jpg in DIR (its FCPs from <stem>.fcp.json, .json, "
                              ".pts or .tem beside it, else placed automatically by dlib)")
      .option("emotions", "LIST", "with --faces: emotion vectors separated by ';', e.g. 'happy=1;sad=1;neutral'")
      .option("out", "DIR", "with --faces: where to write <face>_<emotion>.png (created if needed)", "o")
      .option("model", "MODEL", "model file (default: " + std::string(kDefaultModel) + " in the asset directory)")
      .option("jobs", "N", "worker threads (default: one per core)")
      .option("warp", "triangles|smooth", warp_option_help())
      .option("progress", "MODE", "auto (a bar on a terminal, lines otherwise; default), bar, lines or none");
  add_face_index_option(p);
  add_json_flag(p);
  p.epilog("Examples:\n  mien batch --faces photos/ --emotions 'happy=1;sad=1;surprised=0.5' --out stimuli/\n"
           "  mien batch manifest.csv --json > report.json\n"
           "Outputs are written atomically; a failed row leaves no file and does not stop the others.\n"
           "Exit codes: 0 every row written, 1 one or more rows failed, 2 bad usage.");
  if (!p.parse(args)) return 0;

  const bool from_folder = p.has("faces");
  if (from_folder && !p.positional().empty()) throw UsageError("give either a MANIFEST or --faces DIR, not both");
  if (!from_folder && p.positional().empty())
    throw UsageError("nothing to do: give a MANIFEST, or --faces DIR --emotions LIST --out DIR");
  if (!from_folder && (p.has("emotions") || p.has("out")))
    throw UsageError("--emotions and --out go with --faces (a manifest names each row's emotion and output)");
  const ProgressMode progress_mode = parse_progress_mode(p.value_or("progress", "auto"));
  const int jobs = p.int_value("jobs", 0);
  if (jobs < 0 || jobs > 256) throw UsageError("--jobs: expected 1 to 256 (or leave it out for one per core)");

  std::vector<BatchRow> rows;
  if (from_folder) {
    const auto emotions = parse_emotion_list(p.required("emotions"));
    const fs::path out_dir = p.required("out");
    rows = cross_product_rows(list_face_photos(*p.value("faces")), emotions, out_dir);
  } else {
    rows = read_batch_manifest(p.positional()[0]);
  }
  for (const auto& r : rows)
    if (r.output.extension() != ".png")
      throw UsageError(r.where + ": output " + r.output.string() + ": expected a .png file (the extension picks the format)");

  const std::string model_path = p.value_or("model", asset_path(kDefaultModel).string());
  const auto model = load_model(model_path);

  BatchOptions options;
  options.threads = jobs;
  options.face_index = face_index_option(p);
  options.synthesis = synthesis_options(p);
  Progress progress(progress_mode, "batch", rows.size());
  const BatchReport report = run_batch(rows, *model, options, [&](std::size_t i, const BatchRowResult& r, std::size_t done) {
    progress.step(done, r.ok ? rows[i].output.string() : rows[i].where, r.error);
  });
  progress.finish();

  const double rate = report.seconds > 0 ? static_cast<double>(report.written) / report.seconds : 0.0;
  if (p.has("json")) {
    Json list = Json::array();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = report.rows[i];
      Json row{{"row", i + 1},
               {"where", rows[i].where},
               {"face", rows[i].face.string()},
               {"annotation", rows[i].annotation ? Json(rows[i].annotation->string()) : Json(nullptr)},
               {"emotion", emotion_json(rows[i].emotion)},
               {"output", rows[i].output.string()},
               {"ok", r.ok},
               {"error", r.ok ? Json(nullptr) : Json(r.error)},
               {"fcp_source", r.auto_placed ? "dlib" : "file"}};
      if (r.ok) {
        row["width"] = r.width;
        row["height"] = r.height;
        row["largest_move_px"] = r.largest_move_px;
        row["foldovers"] = r.foldovers;
        row["seconds"] = r.seconds;
      }
      list.push_back(std::move(row));
    }
    print_json(Json{{"command", "batch"},
                    {"model", model_path},
                    {"rows", std::move(list)},
                    {"total", rows.size()},
                    {"written", report.written},
                    {"failed", report.failed},
                    {"faces", report.faces},
                    {"threads", report.threads},
                    {"seconds", report.seconds},
                    {"faces_per_second", rate}});
  } else {
    std::printf("batch: %zu of %zu written, %zu failed, %zu face(s), %.2f s on %d thread(s): %.2f faces/s\n",
                report.written, rows.size(), report.failed, report.faces, report.seconds, report.threads, rate);
    if (report.failed) {
      std::printf("failed rows:\n");
      for (std::size_t i = 0; i < rows.size(); ++i)
        if (!report.rows[i].ok) std::printf("  %s: %s\n", rows[i].where.c_str(), report.rows[i].error.c_str());
    }
  }
  return report.failed ? 1 : 0;
}

}  // namespace mien::cli
