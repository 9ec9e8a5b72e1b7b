// mien train: trains an expression model from a training set and writes the model file;
// with automatic sigma, prints (and can plot) the leave-one-out error against sigma.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>

#include "cli/args.h"
#include "cli/common.h"
#include "cli/progress.h"
#include "cli/train_progress.h"
#include "cli/cli.h"
#include "mien/paths.h"
#include "mien/draw.h"
#include "mien/error.h"
#include "mien/image.h"
#include "mien/model.h"
#include "mien/sigma_selection.h"
#include "mien/training_set.h"

namespace mien::cli {
namespace {

std::string format_number(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

/// The LOO table as a teaching plot: x = sigma (log scale), y = RMS LOO error (base),
/// the chosen sigma in red, the paper's sigma (when in range) as a grey line, sigmas
/// whose system is numerically singular as crosses on the top edge.
Image sigma_plot(const SigmaSearch& search, const std::string& title, std::optional<double> paper) {
  const int w = 720, h = 450, left = 80, right = 44, top = 54, bottom = 62;
  Image img(w, h, 3, 255);
  const double x0 = std::log(search.table.front().sigma), x1 = std::log(search.table.back().sigma);
  double ymax = 0.0;
  for (const SigmaScore& s : search.table)
    if (s.usable) ymax = std::max(ymax, s.loo_rms);
  ymax = ymax > 0.0 ? ymax * 1.08 : 1.0;
  const double pw = w - left - right, ph = h - top - bottom;
  auto px = [&](double sigma) { return left + (x1 > x0 ? (std::log(sigma) - x0) / (x1 - x0) : 0.5) * pw; };
  auto py = [&](double err) { return top + ph - err / ymax * ph; };
  const draw::Colour grey{150, 150, 150, 255}, light{225, 225, 225, 255};

  // Grid, ticks and labels.
  for (int k = 0; k <= 5; ++k) {
    const double e = ymax * k / 5.0;
    draw::line(img, {left, py(e)}, {left + pw, py(e)}, 1.0, light);
    const std::string label = format_number("%.3g", e);
    draw::text(img, {left - 8 - draw::text_width(label, 1.5), py(e) - 6}, label, 1.5, draw::kBlack);
  }
  const std::size_t step = std::max<std::size_t>(1, search.table.size() / 6);
  for (std::size_t i = 0; i < search.table.size(); i += step) {
    const double x = px(search.table[i].sigma);
    draw::line(img, {x, top + ph}, {x, top + ph + 6}, 1.0, draw::kBlack);
    const std::string label = format_number("%.3g", search.table[i].sigma);
    draw::text(img, {x - draw::text_width(label, 1.5) / 2, top + ph + 10}, label, 1.5, draw::kBlack);
  }
  draw::line(img, {left, top}, {left, top + ph}, 1.5, draw::kBlack);
  draw::line(img, {left, top + ph}, {left + pw, top + ph}, 1.5, draw::kBlack);
  if (paper && *paper >= search.table.front().sigma && *paper <= search.table.back().sigma) {
    draw::line(img, {px(*paper), top}, {px(*paper), top + ph}, 1.0, grey);
    draw::text(img, {px(*paper) + 4, top + 4}, "paper", 1.5, grey);
  }

  // The curve.
  const SigmaScore* prev = nullptr;
  for (const SigmaScore& s : search.table) {
    if (!s.usable) {
      const double x = px(s.sigma);
      draw::line(img, {x - 4, top - 4}, {x + 4, top + 4}, 1.5, grey);
      draw::line(img, {x - 4, top + 4}, {x + 4, top - 4}, 1.5, grey);
      prev = nullptr;
      continue;
    }
    if (prev) draw::line(img, {px(prev->sigma), py(prev->loo_rms)}, {px(s.sigma), py(s.loo_rms)}, 2.0, draw::kBlue);
    draw::disc(img, {px(s.sigma), py(s.loo_rms)}, 3.0, draw::kBlue);
    prev = &s;
  }
  draw::disc(img, {px(search.best_sigma), py(search.best_loo_rms)}, 6.0, draw::kRed);

  draw::text(img, {left, 6}, title, 2.0, draw::kBlack);
  const std::string xlabel = "sigma (log scale; x = numerically singular)";
  draw::text(img, {left + pw / 2 - draw::text_width(xlabel, 1.5) / 2, h - 26.0}, xlabel, 1.5, draw::kBlack);
  draw::text(img, {8, top - 26.0}, "LOO RMS error (base)", 1.5, draw::kBlack);
  const std::string best = "best sigma " + format_number("%.4g", search.best_sigma);
  draw::text(img, {left + pw - draw::text_width(best, 1.5), top + 4}, best, 1.5, draw::kRed);
  return img;
}

void print_table(const SigmaSearch& s) {
  std::printf("leave-one-out error against sigma (RMS over samples and coordinates, base units):\n");
  std::printf("  %-10s %-14s %-12s\n", "sigma", "loo_rms", "cond(A)");
  for (const SigmaScore& r : s.table) {
    if (r.usable)
      std::printf("  %-10.5g %-14.6g %-12.3g%s\n", r.sigma, r.loo_rms, r.condition_number,
                  r.sigma == s.best_sigma ? "  <- chosen" : "");
    else
      std::printf("  %-10.5g %-14s %-12.3g (numerically singular)\n", r.sigma, "-", r.condition_number);
  }
}

}  // namespace

int cmd_train(const Args& args) {
  ArgParser p("train", "Train an expression model from a training set and write the model file.");
  p.positionals("TRAINSET.json", 1, 1, "training set (mien-trainingset JSON)")
      .option("kind", "KIND", "model kind: rbn1 (degrees), rbn2 (mixtures) or additive")
      .option("sigma", "S|auto",
              "RBF width; 'auto' (default) picks it by leave-one-out cross-validation between the smallest "
              "and largest distance of the inputs; 'paper' uses the paper's (rbn1 0.5, rbn2 1)")
      .option("sigma-grid", "N", "number of sigmas scored by --sigma auto (default 25)")
      .option("sigma-plot", "PLOT.png", "with --sigma auto: also write the error-against-sigma plot")
      .flag("average-duplicates", "average samples that share an emotion vector (default: refuse them)")
      .option("threads", "N", "threads for the solve (default 0: every core)")
      .option("progress", "MODE",
              "auto (a bar on a terminal, lines otherwise, once training takes over a second; default), bar, "
              "lines or none")
      .option("output", "MODEL.json", "the model file to write", "o")
      .epilog(
          "Example: mien train assets/training/default.json --kind rbn1 --sigma 0.5 -o rbn1.json\n"
          "Prints the training time, sigma, the min/max distance between inputs, the condition number\n"
          "of the RBF system and the largest training error. Nothing is written on error.");
  if (!p.parse(args)) return 0;
  const std::string set_path = p.positional().front();
  const std::string out = p.required("output");
  TrainOptions options;
  options.kind = p.required("kind");
  const auto kinds = model_kinds();
  if (std::find(kinds.begin(), kinds.end(), options.kind) == kinds.end()) {
    std::string list;
    for (const auto& k : kinds) list += (list.empty() ? "" : ", ") + k;
    throw UsageError("--kind " + options.kind + " is not a model kind (valid: " + list + ")");
  }
  const std::string sigma_text = p.value_or("sigma", "auto");
  if (sigma_text == "auto") {
    options.auto_sigma = true;
  } else if (sigma_text == "paper") {
    options.sigma = paper_sigma(options.kind);
  } else {
    // Not a number: bad usage (2). A number <= 0: a bad value for the network (1),
    // like any other impossible training request.
    const double s = p.double_value("sigma", 0.0);
    if (!std::isfinite(s) || s <= 0.0)
      throw Error("--sigma " + sigma_text + ": the RBF width must be a finite number > 0 (or 'auto' / 'paper')");
    options.sigma = s;
  }
  options.sigma_grid = p.int_value("sigma-grid", 25);
  if (options.sigma_grid < 2 || options.sigma_grid > 1000) throw UsageError("--sigma-grid must be between 2 and 1000");
  options.average_duplicates = p.has("average-duplicates");
  options.threads = p.int_value("threads", 0);
  if (options.threads < 0 || options.threads > 256) throw UsageError("--threads must be between 0 (every core) and 256");
  const std::string progress_text = p.value_or("progress", "auto");
  const ProgressMode progress_mode = parse_progress_mode(progress_text);
  const auto plot_path = p.value("sigma-plot");
  require_extension(out, ".json", "--output");
  if (plot_path) require_extension(*plot_path, ".png", "--sigma-plot");
  if (plot_path && !options.auto_sigma) throw UsageError("--sigma-plot needs --sigma auto");
  refuse_outputs_over_inputs({{"--output", out}, {"--sigma-plot", plot_path.value_or("")}},
                             {{"the training set", set_path}});

  const TrainingSet set = read_training_set(set_path);
  {
    // The annotation files the set names are inputs too.
    const std::filesystem::path dir = std::filesystem::path(set_path).parent_path();
    std::vector<NamedPath> inputs;
    auto add = [&](const std::filesystem::path& rel) {
      if (!rel.empty()) inputs.push_back({"the set's annotation", rel.is_absolute() ? rel : dir / rel});
    };
    for (const Subject& s : set.subjects) {
      add(s.neutral_path);
      for (const ExpressiveEntry& e : s.expressive) add(e.annotation_path);
    }
    refuse_outputs_over_inputs({{"--output", out}, {"--sigma-plot", plot_path.value_or("")}}, inputs);
  }
  const auto start = std::chrono::steady_clock::now();
  TrainResult result;
  TrainProgress progress(progress_mode, progress_text != "auto");
  options.progress = [&progress](const TrainingProgress& step) { return progress(step); };
  try {
    result = train_model(set.training_samples(), options, std::filesystem::path(set_path).generic_string());
  } catch (const DataError& e) {
    progress.finish();
    throw FileError(set_path, e.what());
  }
  progress.finish();
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (result.sigma_search) print_table(*result.sigma_search);
  for (const auto& note : result.notes) std::printf("note: %s\n", note.c_str());
  if (plot_path && !result.sigma_search)
    throw UsageError("--sigma-plot: the " + options.kind + " model has no sigma to search (use rbn1 or rbn2)");
  // The plot and the model together or neither: a failing model write leaves an
  // existing plot (and model) as they were.
  OutputTransaction outputs;
  if (plot_path) {
    const std::string title = "leave-one-out error vs sigma: " + options.kind + ", " +
                              std::to_string(result.samples) + " samples + neutral";
    save_png(*plot_path, sigma_plot(*result.sigma_search, title, paper_sigma(options.kind)));
  }
  save_model(out, *result.model);
  outputs.commit();

  const TrainReport& r = result.report;
  std::printf("trained %s from %s: %zu samples (+ the neutral at the zero vector)\n", options.kind.c_str(),
              set_path.c_str(), result.samples);
  std::printf("training time: %.1f us (network solve), %.1f us in all%s\n", r.seconds * 1e6, total * 1e6,
              result.sigma_search ? " with the sigma search" : "");
  // A model without an RBF system (additive with no mixed samples) has no sigma,
  // distances or conditioning to report: say so instead of printing zeros.
  if (r.condition_number > 0) {
    std::printf("sigma: %.6g (%s)\n", r.sigma,
                result.sigma_search ? "automatic, leave-one-out" : (sigma_text == "paper" ? "the paper's" : "given"));
    std::printf("input distances: min %.6g, max %.6g\n", r.min_input_distance, r.max_input_distance);
    if (r.condition_exact)
      std::printf("conditioning: cond_2(A) = %.4g\n", r.condition_number);
    else
      std::printf("conditioning: cond_1(A) ~ %.4g (an estimate: the exact 2-norm needs an SVD, skipped above %d "
                  "samples)\n", r.condition_number, static_cast<int>(kExactConditionMaxSamples));
  } else {
    std::printf("sigma: none (the %s model solves no RBF system for these samples)\n", options.kind.c_str());
  }
  std::printf("max training error: %.3g base\n", r.max_training_error);
  if (plot_path) std::printf("wrote %s\n", plot_path->c_str());
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace mien::cli
