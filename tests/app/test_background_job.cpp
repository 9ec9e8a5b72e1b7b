// The background-job facility (background_job.h) without a window: results land on the
// polling thread, Cancel drops them, failures carry the worker's message.
#include <atomic>
#include <thread>

#include "gui/background_job.h"
#include "test_common.h"

using namespace mien::gui;

TEST_CASE("BackgroundJob: the result is applied by poll on the polling thread, posted results first, in order") {
  BackgroundJob job;
  std::vector<std::string> applied;
  const auto ui_thread = std::this_thread::get_id();
  std::thread::id apply_thread;
  REQUIRE(job.start("count", [&](JobControl& c) -> JobApply {
    for (int k = 0; k < 3; ++k) {
      c.progress((k + 1) / 3.0, "step " + std::to_string(k));
      c.post([&applied, k] { applied.push_back("posted " + std::to_string(k)); });
    }
    return [&] {
      applied.push_back("final");
      apply_thread = std::this_thread::get_id();
    };
  }));
  CHECK(job.running());
  CHECK_FALSE(job.start("second", [](JobControl&) { return JobApply{}; }));  // one at a time
  std::optional<JobOutcome> out = job.wait();
  REQUIRE(out);
  CHECK(out->kind == JobOutcome::Kind::done);
  CHECK(out->name == "count");
  CHECK(applied == std::vector<std::string>{"posted 0", "posted 1", "posted 2", "final"});
  CHECK(apply_thread == ui_thread);
  CHECK_FALSE(job.running());
  CHECK(job.status().name.empty());
  CHECK_FALSE(job.poll());  // an outcome is reported once
}

TEST_CASE("BackgroundJob: Cancel stops the worker and nothing it made is applied") {
  BackgroundJob job;
  std::atomic<bool> started{false};
  std::atomic<int> loops{0};
  bool applied = false;
  REQUIRE(job.start("spin", [&](JobControl& c) -> JobApply {
    started = true;
    while (!c.cancelled()) {
      ++loops;
      c.progress(-1, "spinning");
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    c.post([&] { applied = true; });
    return [&] { applied = true; };
  }));
  while (!started) std::this_thread::yield();
  CHECK_FALSE(job.poll());  // still working
  const JobStatus st = job.status();
  CHECK(st.name == "spin");
  CHECK(st.fraction < 0);  // indeterminate
  job.cancel();
  CHECK(job.status().cancelling);
  std::optional<JobOutcome> out = job.wait();
  REQUIRE(out);
  CHECK(out->kind == JobOutcome::Kind::cancelled);
  CHECK_FALSE(applied);
  CHECK(loops > 0);
  // The facility is free again.
  bool second = false;
  REQUIRE(job.start("again", [&](JobControl&) -> JobApply { return [&] { second = true; }; }));
  REQUIRE(job.wait());
  CHECK(second);
}

TEST_CASE("BackgroundJob: a worker's exception fails the job with its message, destroying a running job cancels it") {
  BackgroundJob job;
  REQUIRE(job.start("bad", [](JobControl&) -> JobApply { throw std::runtime_error("photo.jpg: truncated JPEG"); }));
  std::optional<JobOutcome> out = job.wait();
  REQUIRE(out);
  CHECK(out->kind == JobOutcome::Kind::failed);
  CHECK(out->error == "photo.jpg: truncated JPEG");
  std::atomic<bool> stopped{false};
  {
    BackgroundJob doomed;
    doomed.start("forever", [&](JobControl& c) -> JobApply {
      while (!c.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      stopped = true;
      return {};
    });
  }
  CHECK(stopped);
}

TEST_CASE("JobControl: progress is clamped to 1 and a negative one is indeterminate") {
  BackgroundJob job;
  std::atomic<bool> reported{false}, go{false};
  job.start("p", [&](JobControl& c) -> JobApply {
    c.progress(1.7, "over");
    reported = true;
    while (!go) std::this_thread::yield();
    return {};
  });
  while (!reported) std::this_thread::yield();
  CHECK(job.status().fraction == doctest::Approx(1.0));
  CHECK(job.status().message == "over");
  go = true;
  REQUIRE(job.wait());
}
