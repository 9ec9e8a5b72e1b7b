// Train: the training set (subjects, each a neutral photo and expressive photos with
// an emotion vector), completeness per photo, training with the paper's sigma guidance,
// and the training report. Errors from the core are messages here, never crashes.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include <imgui.h>

#include "gui/app.h"
#include "mien/duplicate_samples.h"
#include "mien/emotion.h"
#include "mien/error.h"
#include "mien/rbf.h"
#include "mien/training_progress.h"

namespace mien::gui {
namespace fs = std::filesystem;
namespace {

const ImVec4 kGood(0.4f, 1.0f, 0.5f, 1.0f);
const ImVec4 kBad(1.0f, 0.55f, 0.4f, 1.0f);

/// Coloured text that wraps at the panel's edge (a side panel is narrow, and a problem
/// cut off mid-sentence tells the user nothing).
void wrapped_colored(const ImVec4& colour, const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

void completeness(const Annotation& a, std::size_t needed) {
  const bool complete = a.points.size() == needed;
  ImGui::TextColored(complete ? kGood : kBad, "%zu/%zu points", a.points.size(), needed);
}

std::string photo_name(const Annotation& a, const fs::path& annotation_path) {
  if (!a.image.empty()) return a.image.filename().string();
  if (!annotation_path.empty()) return annotation_path.filename().string();
  return "(inline)";
}

void section(const char* title) {
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextUnformatted(title);
}

}  // namespace

void TrainPanel::train(App& app, const std::string& kind_arg) {
  AppState& s = app.state;
  last_error.clear();
  try {
    TrainOptions options;
    options.kind = kind_arg.empty() ? kind : kind_arg;
    options.auto_sigma = automatic_sigma;
    options.average_duplicates = average_duplicates;
    if (!automatic_sigma) options.sigma = static_cast<double>(sigma);
    if (!kind_arg.empty()) {  // scripted: that kind with the paper's sigma (the UI's kind is left alone)
      options.sigma = paper_sigma(kind_arg);
      options.auto_sigma = false;
    }
    const auto samples = s.edit.training.training_samples(*s.schema);
    // A background job (background_job.h): automatic sigma on a large set takes seconds.
    // The core's progress callback (training_progress.h) drives the bar and hears Cancel.
    const std::string file = s.training_doc.path.string();
    const bool started = app.job.start("Train " + options.kind, [this, &app, samples, options, file](JobControl& c) -> JobApply {
      const std::string count = std::to_string(samples.size()) + " samples";
      c.progress(-1, "training on " + count);
      TrainOptions with_progress = options;
      with_progress.progress = [&c, count](const TrainingProgress& p) {
        c.progress(p.fraction, p.stage + " (" + count + ")");
        return !c.cancelled();
      };
      std::shared_ptr<TrainResult> result;
      try {
        result = std::make_shared<TrainResult>(train_model(samples, with_progress, file));
      } catch (const TrainingCancelled&) {
        return {};  // Cancel: nothing to apply, the old model stays
      }
      return [this, &app, result, options] {
        app.new_model(std::move(*result));
        sigma = static_cast<float>(app.state.model.report->sigma);
        kind = options.kind;
        app.state.messages.info("trained " + options.kind + " on " + std::to_string(app.state.model.samples) +
                                (app.state.model.samples == 1 ? " sample" : " samples"));
      };
    });
    if (!started) throw Error("wait for \"" + app.job.status().name + "\" to finish (or cancel it)");
  } catch (const std::exception& e) {
    // DataError (duplicates, singular system, no samples) and anything else: shown, not thrown.
    last_error = e.what();
    s.messages.error(std::string("training failed: ") + e.what());
  }
}

void TrainPanel::draw_side(App& app) {
  AppState& s = app.state;
  ImGui::TextUnformatted("Train");
  ImGui::Separator();
  if (!s.training_doc.loaded) {
    ImGui::TextWrapped("No training set open.");
    if (ImGui::Button("Open bundled training set")) app.commands.run("train.open-default");
    if (ImGui::Button("Open training set...")) app.commands.run("train.open");
    if (ImGui::Button("New training set")) app.commands.run("train.new");
    ImGui::Separator();
    if (ImGui::Button("Load model...")) app.commands.run("model.load");
    return;
  }
  const TrainingSet& set = s.edit.training;
  // A long description (the bundled set's is 14 lines at 640x400) would push the model's
  // controls below the window: at most four lines here, the rest scrolls in its box.
  const char* description = set.description.empty() ? "(no description)" : set.description.c_str();
  const float wrap = ImGui::GetContentRegionAvail().x;
  const float lines_h = ImGui::CalcTextSize(description, nullptr, false, wrap - ImGui::GetStyle().ScrollbarSize).y;
  const float box_h = std::min(lines_h, 4 * ImGui::GetTextLineHeightWithSpacing()) + 2;
  ImGui::BeginChild("train.description", ImVec2(0, box_h), false);
  ImGui::TextWrapped("%s", description);
  ImGui::EndChild();
  app.layout.item("train.description");
  ImGui::TextDisabled("%s%s", s.training_doc.path.empty() ? "(not saved yet)" : s.training_doc.path.filename().string().c_str(),
                      s.training_dirty() ? "  *unsaved*" : "");
  std::size_t photos = 0;
  for (const Subject& subject : set.subjects) photos += subject.expressive.size();
  ImGui::TextWrapped("%zu subjects, %zu expressive photos, %zu derived samples", set.subjects.size(), photos, set.samples.size());
  if (ImGui::Button("Save training set")) app.commands.run(s.training_doc.path.empty() ? "train.save-as" : "file.save");
  ImGui::SameLine();
  if (ImGui::Button("Save as...")) app.commands.run("train.save-as");

  section("Model");
  std::vector<TrainingSample> samples;
  std::string sample_problem;
  try {
    samples = set.training_samples(*s.schema);
  } catch (const std::exception& e) {
    sample_problem = e.what();
  }
  // The GUI tests aim at the closed combo (train.kind) and, once it is open, at its
  // choices (train.kind.<kind>): while open, the last item is inside the popup.
  const bool kind_open = ImGui::BeginCombo("kind", kind.c_str());
  if (!kind_open) app.layout.item("train.kind");
  if (kind_open) {
    for (const std::string& k : model_kinds()) {
      if (ImGui::Selectable(k.c_str(), k == kind)) {
        kind = k;
        if (auto paper = paper_sigma(k)) sigma = static_cast<float>(*paper);
      }
      app.layout.item("train.kind." + k);
    }
    ImGui::EndCombo();
  }
  app.layout.text("train.kind", kind);
  ImGui::Checkbox("automatic sigma (leave-one-out)", &automatic_sigma);
  app.layout.item("train.auto_sigma");
  app.layout.value("train.auto_sigma", automatic_sigma ? 1 : 0);
  app.layout.value("train.sigma", static_cast<double>(sigma));
  ImGui::BeginDisabled(automatic_sigma);
  ImGui::SliderFloat("sigma", &sigma, 0.05f, 3.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
  ImGui::EndDisabled();
  const SampleSummary& summary = sample_summary.get(samples);
  if (const auto& range = summary.distance_range)
    ImGui::TextWrapped("Paper: pick sigma between the min and max distance between inputs: %.3f .. %.3f", range->first,
                       range->second);
  // One line for every kind, so that choosing one never moves the Train button.
  if (auto paper = paper_sigma(kind)) ImGui::TextDisabled("paper's value for %s: %.2f", kind.c_str(), *paper);
  else ImGui::TextDisabled("%s: sigma only shapes its mixture correction", kind.c_str());
  // Photos with one label (three subjects' smiles, all happy=1): averaged into one
  // sample, or refused when unticked (an interpolating model has one output per input).
  ImGui::Checkbox("average photos with the same label", &average_duplicates);
  std::string averaged;
  for (const DuplicateGroup& g : summary.duplicates) {
    const std::string line = describe_averaging(g);
    averaged += (averaged.empty() ? "" : "\n") + line;
    if (average_duplicates) ImGui::TextWrapped("%s", line.c_str());
    else wrapped_colored(kBad, "refused: " + line.substr(0, line.find(" averaged")) + " (one input, several outputs)");
  }
  app.layout.text("train.averaged", average_duplicates ? averaged : std::string());
  // What the model will be trained on: the averaged groups count once (a walk-through
  // read "5 usable samples" here and "trained on 1 samples" after training).
  std::size_t merged = 0;
  for (const DuplicateGroup& g : summary.duplicates) merged += g.members.size() - 1;
  const std::size_t trained_on = average_duplicates ? samples.size() - merged : samples.size();
  if (trained_on != samples.size())
    ImGui::TextWrapped("%zu usable samples, %zu after averaging", samples.size(), trained_on);
  else
    ImGui::Text("%zu usable samples", samples.size());
  app.layout.value("train.usable", static_cast<double>(samples.size()));
  app.layout.value("train.trained_on", static_cast<double>(trained_on));
  if (!sample_problem.empty()) wrapped_colored(kBad, sample_problem);
  if (ImGui::Button("Train", ImVec2(120, 0))) train(app, "");
  app.layout.item("train.run");
  ImGui::SameLine();
  if (ImGui::Button("Save model...")) app.commands.run("model.save");
  app.layout.item("train.save-model");
  ImGui::SameLine();
  if (ImGui::Button("Load model...")) app.commands.run("model.load");
  if (ImGui::Button("Use bundled model")) app.commands.run("model.use-bundled");
  if (!last_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kBad);
    ImGui::TextWrapped("%s", last_error.c_str());
    ImGui::PopStyleColor();
  }

  section("Current model");
  ImGui::TextWrapped("%s", s.model.model ? s.model.label.c_str() : "(none)");
  if (s.model.report) {
    const TrainReport& r = *s.model.report;
    ImGui::Text("samples        %zu", s.model.samples);
    ImGui::Text("sigma          %.4f", r.sigma);
    ImGui::Text("input distance %.4f .. %.4f", r.min_input_distance, r.max_input_distance);
    ImGui::Text("training time  %.3f ms", r.seconds * 1000.0);
    ImGui::Text("condition      %.3g", r.condition_number);
    ImGui::Text("training error %.3g (max)", r.max_training_error);
    std::string notes;
    for (const std::string& note : s.model.notes) {
      ImGui::TextWrapped("- %s", note.c_str());
      notes += (notes.empty() ? "" : "\n") + note;
    }
    app.layout.text("train.notes", notes);
  }
}

void TrainPanel::draw_main(App& app, ImVec2 size) {
  AppState& s = app.state;
  (void)size;
  if (!s.training_doc.loaded) {
    ImGui::TextWrapped(
        "A training set holds subjects: each has a neutral photo and expressive photos, and each expressive photo "
        "an emotion vector (six values, paper order). Open the bundled set (numbers only, no photos) or start a new "
        "one and add your own photos.");
    return;
  }
  TrainingSet& set = s.edit.training;
  const std::size_t needed = s.schema->size();
  ImGui::BeginChild("subjects", ImVec2(0, 0), false);
  int remove_subject = -1;
  for (std::size_t si = 0; si < set.subjects.size(); ++si) {
    Subject& subject = set.subjects[si];
    ImGui::PushID(static_cast<int>(si));
    if (ImGui::CollapsingHeader(("Subject " + subject.id).c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::Text("neutral: %s", photo_name(subject.neutral, subject.neutral_path).c_str());
      ImGui::SameLine();
      completeness(subject.neutral, needed);
      ImGui::SameLine();
      if (ImGui::SmallButton("Annotate")) app.open_training_photo(static_cast<int>(si), -1);
      app.layout.item("train.annotate." + std::to_string(si) + ".neutral");
      ImGui::SameLine();
      if (ImGui::SmallButton("Remove subject")) remove_subject = static_cast<int>(si);
      int remove_entry = -1;
      if (ImGui::BeginTable("expressive", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
        ImGui::TableSetupColumn("photo", ImGuiTableColumnFlags_WidthFixed, 170);
        ImGui::TableSetupColumn("complete", ImGuiTableColumnFlags_WidthFixed, 150);
        ImGui::TableSetupColumn("emotion", ImGuiTableColumnFlags_WidthStretch);
        ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, 130);
        ImGui::TableHeadersRow();
        for (std::size_t ei = 0; ei < subject.expressive.size(); ++ei) {
          ExpressiveEntry& entry = subject.expressive[ei];
          ImGui::PushID(static_cast<int>(ei));
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(photo_name(entry.annotation, entry.annotation_path).c_str());
          ImGui::TableNextColumn();
          completeness(entry.annotation, needed);
          ImGui::SameLine();
          ImGui::TextColored(entry.labelled ? kGood : kBad, entry.labelled ? "labelled" : "no label");
          ImGui::TableNextColumn();
          const float w = (ImGui::GetContentRegionAvail().x - 5 * ImGui::GetStyle().ItemSpacing.x) / 6.0f;
          for (std::size_t k = 0; k < kEmotionCount; ++k) {
            if (k > 0) ImGui::SameLine();
            ImGui::SetNextItemWidth(w);
            const double lo = kLabelRange.min, hi = kLabelRange.max;  // what training accepts
            const std::string label = "##" + std::string(kEmotionNames[k]);
            const std::string format = std::string(kEmotionNames[k]).substr(0, 3) + " %.1f";
            const double before = entry.emotion[k];
            const bool was_labelled = entry.labelled;
            if (ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &entry.emotion[k], &lo, &hi, format.c_str(),
                                    ImGuiSliderFlags_AlwaysClamp)) {
              entry.labelled = true;
              app.training_changed();
            }
            undo_guard(app, "label " + std::string(kEmotionNames[k]), [&](Editable& e) {
              ExpressiveEntry& was = e.training.subjects[si].expressive[ei];
              was.emotion[k] = before;
              was.labelled = was_labelled;
            });
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(kEmotionNames[k]).c_str());
          }
          ImGui::TableNextColumn();
          if (ImGui::SmallButton("Annotate")) app.open_training_photo(static_cast<int>(si), static_cast<int>(ei));
          app.layout.item("train.annotate." + std::to_string(si) + "." + std::to_string(ei));
          ImGui::SameLine();
          if (ImGui::SmallButton("Remove")) remove_entry = static_cast<int>(ei);
          ImGui::PopID();
        }
        ImGui::EndTable();
      }
      if (remove_entry >= 0) {
        app.record("remove photo");
        subject.expressive.erase(subject.expressive.begin() + remove_entry);
        app.training_changed();
      }
      if (ImGui::Button("Add expressive photo...")) {
        const int index = static_cast<int>(si);
        app.dialog.open("Add expressive photo", FileDialog::Mode::open, {".png", ".jpg", ".jpeg"}, app.dialog_dir(),
                        [&app, index](const fs::path& photo) { app.add_expressive_photo(index, photo); });
      }
    }
    ImGui::PopID();
  }
  if (remove_subject >= 0) {
    app.record("remove subject");
    set.subjects.erase(set.subjects.begin() + remove_subject);
    app.training_changed();
  }
  if (ImGui::Button("Add subject (neutral photo)...")) app.commands.run("train.add-subject");
  if (set.subjects.empty())
    ImGui::TextDisabled("No photo subjects yet: this set trains from its derived samples only.");
  if (ImGui::CollapsingHeader(("Derived samples (" + std::to_string(set.samples.size()) + ")").c_str())) {
    if (ImGui::BeginTable("samples", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
      ImGui::TableSetupColumn("emotion");
      ImGui::TableSetupColumn("origin");
      ImGui::TableSetupColumn("note");
      ImGui::TableHeadersRow();
      for (const DerivedSample& d : set.samples) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(format_emotion(d.emotion).c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(d.origin.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(d.note.c_str());
      }
      ImGui::EndTable();
    }
  }
  ImGui::EndChild();
}

}  // namespace mien::gui
