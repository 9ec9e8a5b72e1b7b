// App: construction, frame bookkeeping, edits and undo sessions, keys. No GL, GLFW or
// ImGui calls here (app.h).
#include "gui/app.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include <imgui.h>

#include "gui/queue_panel.h"
#include "mien/video_encoder.h"
#include "mien/defaults.h"
#include "mien/error.h"
#include "mien/paths.h"

namespace mien::gui {
namespace fs = std::filesystem;

const char* view_name(View v) {
  switch (v) {
    case View::annotate: return "annotate";
    case View::train: return "train";
    case View::mix: return "mix";
    case View::teach: return "teach";
  }
  return "?";
}

void Messages::info(std::string m) {
  status = m;
  log.push_back(std::move(m));
}

void Messages::error(std::string m) {
  log.push_back("error: " + m);
  status = "error: " + m;
  pending_error += (pending_error.empty() ? "" : "\n") + m;  // several problems at once: all shown
}

int AppState::next_point() const {
  if (!schema || !face.has_image()) return -1;
  if (annotate.replace >= 0) return annotate.replace;
  return edit.points.size() < schema->size() ? static_cast<int>(edit.points.size()) : -1;
}

const FaceDocument& AppState::mix_face() const {
  return face.linked_to_training() && face.training_entry >= 0 && subject_neutral.has_image() ? subject_neutral : face;
}

const Shape& AppState::mix_points() const {
  if (&mix_face() == &subject_neutral && face.training_subject < static_cast<int>(edit.training.subjects.size()))
    return edit.training.subjects[static_cast<std::size_t>(face.training_subject)].neutral.points;
  return edit.points;
}

namespace {

/// The bundled face's points scaled into [0,1]^2: the template of the schematic face.
Shape load_schematic() {
  try {
    Annotation a = read_annotation(asset_path(kDefaultFacePoints));
    if (a.points.empty()) return {};
    Vec2 lo = a.points[0], hi = a.points[0];
    for (const Vec2& p : a.points) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    const double side = std::max(hi.x - lo.x, hi.y - lo.y);
    if (side <= 0) return {};
    Shape out;
    for (const Vec2& p : a.points)
      out.push_back(Vec2(0.5 + (p.x - (lo.x + hi.x) / 2) / side, 0.5 + (p.y - (lo.y + hi.y) / 2) / side));
    return out;
  } catch (const std::exception&) {
    return {};  // no schematic: the panel still names the next point
  }
}

}  // namespace

App::App(AppOptions options, double start) : layout(options.layout_file) {
  state.options = std::move(options);
  if (!state.options.frame_log.empty()) frame_log_ = std::make_unique<FrameLog>(state.options.frame_log);
  state.schema = &Schema::fcp30();
  ffmpeg_available = find_ffmpeg().has_value();
  state.schematic = load_schematic();
  register_commands();

  if (state.options.files.empty() && !state.options.no_default_face) open_path(asset_path(kDefaultFace));
  open_startup_files(state.options.files);
  if (!state.model.model) {
    try {
      state.model.model = load_model(asset_path(kDefaultModel));
      state.model.label = fs::path(kDefaultModel).filename().string() + " (bundled)";
      ++state.model.revision;
    } catch (const std::exception& e) {
      state.messages.info(std::string("no default model: ") + e.what());
    }
  }
  if (!state.options.start_view.empty()) {
    bool known = false;
    for (View v : {View::annotate, View::train, View::mix, View::teach})
      if (state.options.start_view == view_name(v)) {
        state.view = v;
        known = true;
      }
    if (!known)
      state.messages.error("--view: unknown view '" + state.options.start_view + "' (annotate, train, mix, teach)");
  }
  for (auto& step : split_script(state.options.exec)) script_.push_back(step);
  state.undo.clear();  // opening files is not an edit
  now = start;
  last_frame_time_ = start;
  state.stats.window_start = start;
}

App::~App() = default;

std::string App::title() const {
  std::string name = "mien";
  if (state.face.has_image())
    name = state.face.image_path.filename().string() + (state.face_dirty() ? " *" : "") + " - mien";
  if (state.training_dirty()) name += " (training set *)";
  if (state.model.unsaved) name += " (model *)";
  return name;
}

gl::WarpRenderer& App::warp_renderer() {
  if (!warp_) {
    warp_ = std::make_unique<gl::WarpRenderer>();
    live.invalidate();  // a new renderer holds no photo and no mesh yet
  }
  return *warp_;
}

gl::OverlayRenderer& App::overlay_renderer() {
  if (!overlay_) overlay_ = std::make_unique<gl::OverlayRenderer>();
  return *overlay_;
}

std::string App::take_screenshot_request() {
  std::string path;
  path.swap(screenshot_path_);
  return path;
}

void App::fit_views() {
  annotate_panel.image.view.fit_pending = true;
  mix_panel.neutral.view.fit_pending = true;
  mix_panel.synthesized.view.fit_pending = true;
}

void App::new_model(TrainResult result) {
  state.model.model = std::move(result.model);
  state.model.label = "trained " + state.model.model->kind() + " (unsaved)";
  state.model.report = result.report;
  state.model.notes = result.notes;
  state.model.samples = result.samples;
  state.model.unsaved = true;
  ++state.model.revision;
}

// ---------------------------------------------------------------- edits

void App::record(const std::string& label) { state.undo.push(state.edit, label); }

void App::points_changed() {
  queue_points_changed();
  if (!state.face.linked_to_training()) return;
  auto& subjects = state.edit.training.subjects;
  if (state.face.training_subject >= static_cast<int>(subjects.size())) return;
  Subject& subject = subjects[static_cast<std::size_t>(state.face.training_subject)];
  if (state.face.training_entry < 0) subject.neutral.points = state.edit.points;
  else if (state.face.training_entry < static_cast<int>(subject.expressive.size()))
    subject.expressive[static_cast<std::size_t>(state.face.training_entry)].annotation.points = state.edit.points;
  training_changed();
}

void App::edit_session(const std::string& label, bool started, bool finished, bool ended,
                       const std::function<void(Editable&)>& revert) {
  if (started) {
    session_before_ = state.edit;
    revert(*session_before_);
    session_before_->training_revision = frame_start_training_revision_;
  }
  if (finished && session_before_) {
    state.undo.push(std::move(*session_before_), label);
    session_before_.reset();
  } else if (ended) {
    session_before_.reset();
  }
}

// ---------------------------------------------------------------- keys

void App::dispatch_keys(bool blocked, bool text_input) {
  keys_.swap(key_queue_);
  key_queue_.clear();
  had_keys_ = !keys_.empty();
  frame_start_training_revision_ = state.edit.training_revision;
  if (blocked) return;
  std::vector<KeyEvent> rest;
  for (const KeyEvent& k : keys_) {
    const Shortcut chord{k.key, (k.mods & kModControl) != 0, (k.mods & kModShift) != 0};
    const Command* c = commands.bound_to_enabled(chord);
    if (c && (chord.ctrl || !text_input)) commands.run(c->name);
    else rest.push_back(k);
  }
  keys_.swap(rest);
  frame_start_training_revision_ = state.edit.training_revision;  // a key's command may have edited
}

// ---------------------------------------------------------------- frames

void App::on_drop(const std::vector<std::string>& paths) {
  for (const auto& p : paths) open_path(p);
}

void App::on_close_requested() {
  if (state.dirty()) unsaved_prompt = true;
  else exit_now_ = true;
}

bool App::busy() const {
  return job.running() || live.uploading() || state.mix.playing || unsaved_prompt || saving_to_quit_ || (state.view == View::teach && teach_panel.busy(now)) || !script_.empty() || script_wait_frames_ > 0 || script_waits_for_job_ || frame_index_ < 5 || !screenshot_path_.empty();
}

void App::begin_frame(double t) {
  now = t;
  ui_start_ = std::chrono::steady_clock::now();
  {
    PhaseTimer timer(phases.jobs_ms);
    poll_jobs();
  }
  run_pending_script();
  frame_start_training_revision_ = state.edit.training_revision;
  if (state.mix.playing) {
    state.mix.play_t = std::min(1.0, (now - state.mix.play_started) / std::max(0.1, state.mix.play_seconds));
    if (state.mix.play_t >= 1.0) state.mix.playing = false;
  }
}

void App::end_frame() {
  continue_saving_to_quit();
  autosave_if_due();
  update_stats();
  ++frame_index_;
  if (state.quit_requested) {
    state.quit_requested = false;
    on_close_requested();
  }
}

void App::run_pending_script() {
  if (frame_index_ < 3) return;  // let the first layouts settle
  if (script_waits_for_job_) {
    if (job.running()) return;
    script_waits_for_job_ = false;
  }
  if (script_wait_frames_ > 0) {
    --script_wait_frames_;
    return;
  }
  while (!script_.empty()) {
    auto [name, arg] = script_.front();
    script_.pop_front();
    if (name == "wait") {
      script_wait_frames_ = arg.empty() ? 1 : std::max(1, std::atoi(arg.c_str()));
      return;
    }
    if (name == "wait-job") {  // the rest of the script waits until the background job has landed
      script_waits_for_job_ = true;
      return;
    }
    if (!commands.run(name, arg)) state.messages.error("--exec: unknown or disabled command '" + name + "'");
    if (name == "app.screenshot") return;  // one screenshot per frame
    if (job.running()) {  // a script is a sequence: what follows sees the job's result
      script_waits_for_job_ = true;
      return;
    }
  }
}

void App::autosave_if_due() {
  PhaseTimer timer(phases.journal_ms);
  for (const std::string& e : state.journal.take_errors()) state.messages.info(e);
  if (!state.options.autosave || !state.face.has_image() || is_bundled(state.face.annotation_path)) return;
  // Every completed edit is handed to the face's journal at once (one short line,
  // appended and fdatasync'd by the journal's own thread: journal_writer.h), so a crash
  // or kill -9 loses none but the one being written. A drag in progress is not a
  // completed edit: it is written when the button is released (no ImGui context when
  // the App is driven headless: nothing is being dragged then). While found unsaved
  // work is being offered, the journal it came from is left alone.
  if (state.edit.points == state.last_autosaved_points || !state.autosave_offer.empty()) return;
  if (!state.journal.is_open() && !state.face_dirty()) return;
  if (ImGui::GetCurrentContext() != nullptr && ImGui::IsAnyMouseDown()) return;
  state.last_autosave = now;
  state.journal.record(journal_path_for(state.face.annotation_path), state.face.saved_points, state.edit.points);
  state.last_autosaved_points = state.edit.points;
}

void App::update_stats() {
  state.stats.last_frame_ms = (now - last_frame_time_) * 1000.0;
  last_frame_time_ = now;
  if (frame_log_) {
    timespec cpu{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu);
    const double window_cpu = static_cast<double>(cpu.tv_sec) + static_cast<double>(cpu.tv_nsec) * 1e-9 -
                              job.workers_cpu_seconds();
    timespec ui{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ui);
    const double ui_cpu = static_cast<double>(ui.tv_sec) + static_cast<double>(ui.tv_nsec) * 1e-9;
    FrameLog::Frame f = phases;
    f.ui_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - ui_start_).count();
    f.ui_cpu_ms = last_ui_cpu_ < 0 ? 0.0 : (ui_cpu - last_ui_cpu_) * 1000.0;
    last_ui_cpu_ = ui_cpu;
    double run_s = 0.0, delay_s = 0.0;
    FrameLog::thread_schedstat(run_s, delay_s);
    f.ui_queued_ms = last_ui_delay_ < 0 ? 0.0 : (delay_s - last_ui_delay_) * 1000.0;
    last_ui_delay_ = delay_s;
    f.gl_queued_ms = frame_log_->gl_threads_queued_ms();
    state.journal.take_work(f.journal_disk_ms, f.journal_records);
    timespec mono{};
    clock_gettime(CLOCK_MONOTONIC, &mono);
    f.time_s = static_cast<double>(mono.tv_sec) + static_cast<double>(mono.tv_nsec) * 1e-9;
    f.index = frame_index_;
    f.interval_ms = state.stats.last_frame_ms;
    f.job_running = job.running();
    f.fraction = job.status().fraction;
    f.cpu_ms = last_window_cpu_ < 0 ? 0.0 : std::max(0.0, (window_cpu - last_window_cpu_) * 1000.0);
    f.photo = !state.face.has_image() ? 0 : (state.face.loading() ? 1 : 2);
    last_window_cpu_ = window_cpu;
    frame_log_->add(f, now);
  }
  phases = FrameLog::Frame{};
}

void App::note_frame_cost(double ms) {
  FrameStats& st = state.stats;
  st.cost_ms = ms;
  // Only frames that redrew the warp count: idle frames (waiting for events) would
  // make the average meaningless; nor does a frame that exported (seconds of work
  // that are not drawing).
  if (st.exclude_frame) {
    st.exclude_frame = false;
  } else if (live.warped_this_frame()) {
    st.last_warp_time = now;
    ++st.frames_in_window;
    st.window_sum += st.last_frame_ms;
    st.window_max = std::max(st.window_max, st.last_frame_ms);
    st.cost_sum += ms;
    st.cost_max = std::max(st.cost_max, ms);
    st.warp_sum += live.warp_ms();
    ++st.warp_count;
  }
  if (now - st.window_start < 1.0) return;
  if (st.frames_in_window > 0) {
    st.avg_ms = st.window_sum / st.frames_in_window;
    st.max_ms = st.window_max;
    st.warp_ms = st.warp_sum / std::max(1, st.warp_count);
    st.avg_cost_ms = st.cost_sum / st.frames_in_window;
    st.max_cost_ms = st.cost_max;
    if (state.options.stats) {
      std::printf("stats: %d warped frames; frame cost avg %.2f ms max %.2f ms; interval avg %.2f ms max %.2f ms; "
                  "model+warp avg %.2f ms (image %dx%d)\n",
                  st.frames_in_window, st.avg_cost_ms, st.max_cost_ms, st.avg_ms, st.max_ms, st.warp_ms,
                  state.face.width(), state.face.height());
      std::fflush(stdout);
    }
  }
  st.frames_in_window = 0;
  st.window_sum = st.window_max = st.warp_sum = st.cost_sum = st.cost_max = 0.0;
  st.warp_count = 0;
  st.window_start = now;
}

}  // namespace mien::gui
