// The app headless (issue 12): Cancel during a training on the Train panel keeps the old
// model and applies nothing; the same training left to run replaces the model. The
// core's side (the callback's false stops the solver, TrainingCancelled) is in
// tests/core/test_training_progress.cpp; the window's bar and button in
// tests/gui/gui_train_cancel.py.
#include <chrono>
#include <thread>

#include "core/synthetic_training.h"
#include "gui/app.h"
#include "mien/training_set.h"
#include "isolated_config.h"
#include "test_common.h"

using namespace mien;
using namespace mien::gui;
namespace fs = std::filesystem;

namespace {

/// A training set of `m` synthetic derived samples (distinct emotions, smooth
/// displacements): an RBN1 system of m + 1 centres, seconds to train for m in the thousands.
fs::path write_large_set(const fs::path& dir, std::size_t m) {
  TrainingSet set;
  set.description = "synthetic samples (test_app_train_cancel.cpp)";
  for (const TrainingSample& s : mien::test::synthetic_training_samples(m))
    set.samples.push_back({s.emotion, s.displacement, "authored", ""});
  const fs::path path = dir / "large.json";
  write_training_set(path, set, false);
  return path;
}

AppOptions headless() {
  AppOptions o;
  o.autosave_prompt = false;
  o.autosave = false;
  return o;
}

/// Starts the panel's training (rbn1, the paper's sigma 0.5, no search) and waits until
/// the job reports a fraction past the preparation, i.e. the solver is working.
void start_rbn1(App& app) {
  app.train_panel.kind = "rbn1";
  app.train_panel.automatic_sigma = false;
  app.train_panel.sigma = 0.5f;
  REQUIRE(app.commands.run("train.run"));
  REQUIRE(app.job.running());
  CHECK(app.job.status().name == "Train rbn1");
}

}  // namespace

TEST_CASE("App: Cancel during a training keeps the old model and applies nothing, left to run, it replaces it") {
  mien::test::IsolatedConfig config;
  const fs::path dir = mien::test::temp_dir("app-train-cancel");
  App app(headless());
  REQUIRE(app.commands.run("train.open", write_large_set(dir, 1500).string()));
  REQUIRE(app.state.messages.pending_error.empty());
  REQUIRE(app.state.edit.training.samples.size() == 1500);

  const ExpressionModel* old_model = app.state.model.model.get();
  REQUIRE(old_model != nullptr);
  const std::string old_label = app.state.model.label;
  const int old_revision = app.state.model.revision;
  CHECK_FALSE(app.state.model.unsaved);
  const EmotionVector happy{1, 0, 0, 0, 0, 0};
  std::vector<double> old_out(old_model->output_size());
  old_model->displacement(happy, old_out.data());

  start_rbn1(app);
  // Cancel once the bar has moved past the preparation (the solver runs); a status
  // is polled as the status bar does each frame.
  double seen = -1.0;
  for (int i = 0; i < 20000 && app.job.running(); ++i) {
    seen = app.job.status().fraction;
    if (seen > 0.01) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  INFO("last fraction before Cancel " << seen);
  REQUIRE(app.job.running());  // 1,500 samples train in about a second, well after this
  CHECK(seen > 0.01);
  CHECK(seen < 1.0);
  app.job.cancel();
  CHECK(app.job.status().cancelling);
  const auto cancelled = app.job.wait();
  REQUIRE(cancelled);
  CHECK(cancelled->kind == JobOutcome::Kind::cancelled);
  CHECK(cancelled->error.empty());
  // Nothing applied: the same model object, label, revision; nothing unsaved.
  CHECK(app.state.model.model.get() == old_model);
  CHECK(app.state.model.label == old_label);
  CHECK(app.state.model.revision == old_revision);
  CHECK_FALSE(app.state.model.unsaved);
  CHECK(app.title().find("(model *)") == std::string::npos);
  std::vector<double> out(old_model->output_size());
  app.state.model.model->displacement(happy, out.data());
  CHECK(out == old_out);

  // The same training, not cancelled: the model is replaced by the trained rbn1.
  start_rbn1(app);
  const auto done = app.job.wait();
  REQUIRE(done);
  CHECK(done->kind == JobOutcome::Kind::done);
  REQUIRE(app.state.model.model != nullptr);
  CHECK(app.state.model.model->kind() == "rbn1");
  CHECK(app.state.model.label == "trained rbn1 (unsaved)");
  CHECK(app.state.model.revision == old_revision + 1);
  CHECK(app.state.model.samples == 1500);
  CHECK(app.state.model.unsaved);
  REQUIRE(app.state.model.report);
  CHECK(app.state.model.report->sigma == 0.5);
  // It interpolates the set: a training sample's emotion gives its displacement (to the
  // solver's accuracy on this well-posed system).
  const auto samples = mien::test::synthetic_training_samples(1500);
  app.state.model.model->displacement(samples[7].emotion, out.data());
  for (std::size_t k = 0; k < out.size(); ++k) CHECK(out[k] == doctest::Approx(samples[7].displacement[k]).epsilon(1e-6));
  fs::remove_all(dir);
}
