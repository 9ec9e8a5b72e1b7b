// MIEN_ASSERT stays on in release builds (these tests run in one) and says what broke:
// each failing assertion runs in a child process, whose stderr and end are checked.
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include "mien/assert.h"
#include "mien/mesh.h"
#include "test_common.h"

namespace {

struct Ending {
  bool aborted = false;
  std::string stderr_text;
};

/// Runs `body` in a child process; what it printed on stderr and whether it aborted.
Ending run_in_child(const std::function<void()>& body) {
  int pipe_fd[2];
  REQUIRE(::pipe(pipe_fd) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::signal(SIGABRT, SIG_DFL);  // doctest's crash handler is for the test process, not this child
    ::dup2(pipe_fd[1], STDERR_FILENO);
    ::close(pipe_fd[0]);
    body();
    ::_exit(0);
  }
  ::close(pipe_fd[1]);
  Ending e;
  char buffer[512];
  for (ssize_t n; (n = ::read(pipe_fd[0], buffer, sizeof buffer)) > 0;) e.stderr_text.append(buffer, static_cast<std::size_t>(n));
  ::close(pipe_fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  e.aborted = WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT;
  return e;
}

}  // namespace

TEST_CASE("MIEN_ASSERT_EQ: a broken precondition aborts, printing the place, got and expected") {
  const Ending e = run_in_child([] {
    const std::vector<int> five(5);
    MIEN_ASSERT_EQ(five.size(), std::size_t{6}, "one value per vertex");
  });
  INFO(e.stderr_text);
  CHECK(e.aborted);
  CHECK(e.stderr_text.find("mien: internal error at ") == 0);
  CHECK(e.stderr_text.find("test_assert.cpp:") != std::string::npos);
  CHECK(e.stderr_text.find("one value per vertex: got 5, expected 6") != std::string::npos);
  CHECK(e.stderr_text.find("(five.size() == std::size_t{6} failed)") != std::string::npos);
}

TEST_CASE("MIEN_ASSERT: a true condition is silent, a false one names itself") {
  CHECK(run_in_child([] { MIEN_ASSERT(1 + 1 == 2, "arithmetic"); }).stderr_text.empty());
  const Ending e = run_in_child([] { MIEN_ASSERT(2 < 1, "order"); });
  CHECK(e.aborted);
  CHECK(e.stderr_text.find("order (2 < 1 failed)") != std::string::npos);
}

TEST_CASE("the core's preconditions are on in this build: a mesh given too few points aborts") {
  const mien::Mesh mesh = mien::build_point_mesh({{10, 10}, {50, 12}, {30, 40}}, 64, 64);
  const Ending e = run_in_child([&] { (void)mien::moved_vertices(mesh, {{1, 1}}); });
  INFO(e.stderr_text);
  CHECK(e.aborted);
  CHECK(e.stderr_text.find("moved_vertices: one point per landmark of the mesh: got 1, expected 3") !=
        std::string::npos);
}
