// The app's append-only edit journal. See edit_journal.h.
#include "mien/edit_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <vector>
#include <charconv>
#include <cstring>
#include <limits>
#include <string_view>
#include <utility>

#include "mien/error.h"
#include "mien/paths.h"

namespace mien {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kHeader = "mien-journal 1\n";
// A face has tens of points (189 for a FRL template); far more is not a journal of ours.
constexpr std::size_t kMaxPoints = 100000;

std::uint32_t crc32(std::string_view data) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (char ch : data) c = table[(c ^ static_cast<unsigned char>(ch)) & 0xffu] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, r.ptr);
}

std::string line_for(const std::string& payload) {
  char head[32];
  std::snprintf(head, sizeof head, "%zu %08x ", payload.size(), crc32(payload));
  return head + payload + "\n";
}

std::string base_payload(const Shape& base) {
  std::string p = "base " + std::to_string(base.size());
  for (const Vec2& v : base) {
    p += ' ';
    append_number(p, v.x);
    p += ' ';
    append_number(p, v.y);
  }
  return p;
}

/// The edit from `from` to `to`, or empty when they are equal.
std::string edit_payload(const Shape& from, const Shape& to) {
  std::string changes;
  for (std::size_t i = 0; i < to.size(); ++i) {
    if (i < from.size() && from[i].x == to[i].x && from[i].y == to[i].y) continue;
    changes += ' ' + std::to_string(i) + ':';
    append_number(changes, to[i].x);
    changes += ',';
    append_number(changes, to[i].y);
  }
  if (changes.empty() && from.size() == to.size()) return {};
  return "edit " + std::to_string(to.size()) + changes;
}

/// A small cursor over one payload.
struct JournalReader {
  std::string_view s;
  bool word(std::string_view w) {
    if (s.substr(0, w.size()) != w) return false;
    s.remove_prefix(w.size());
    return true;
  }
  bool number(double& v) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || !std::isfinite(v)) return false;
    s.remove_prefix(static_cast<std::size_t>(r.ptr - s.data()));
    return true;
  }
  bool count(std::size_t& v, std::size_t limit) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || v > limit) return false;
    s.remove_prefix(static_cast<std::size_t>(r.ptr - s.data()));
    return true;
  }
  bool space() { return word(" "); }
};

bool apply_base(std::string_view payload, Shape& out) {
  JournalReader r{payload};
  std::size_t n = 0;
  if (!r.word("base ") || !r.count(n, kMaxPoints)) return false;
  Shape pts(n);
  for (Vec2& v : pts)
    if (!r.space() || !r.number(v.x) || !r.space() || !r.number(v.y)) return false;
  if (!r.s.empty()) return false;
  out = std::move(pts);
  return true;
}

bool apply_edit(std::string_view payload, Shape& state) {
  JournalReader r{payload};
  std::size_t n = 0;
  if (!r.word("edit ") || !r.count(n, kMaxPoints)) return false;
  Shape next = state;
  next.resize(n, Vec2(0.0));
  std::vector<bool> given(n, false);
  while (!r.s.empty()) {
    std::size_t i = 0;
    Vec2 v;
    if (!r.space() || !r.count(i, n - 1) || n == 0 || !r.word(":") || !r.number(v.x) || !r.word(",") || !r.number(v.y))
      return false;
    next[i] = v;
    given[i] = true;
  }
  // Points beyond the old count must all be given: an edit never invents a position.
  for (std::size_t i = state.size(); i < n; ++i)
    if (!given[i]) return false;
  state = std::move(next);
  return true;
}

/// Splits "<n> <crc> <payload>\n" at the front of `rest`; false when it is cut short
/// or does not check out.
bool next_record(std::string_view& rest, std::string_view& payload) {
  const std::size_t newline = rest.find('\n');
  if (newline == std::string_view::npos) return false;
  const std::string_view line = rest.substr(0, newline);
  std::size_t length = 0;
  const auto r1 = std::from_chars(line.data(), line.data() + line.size(), length);
  if (r1.ec != std::errc() || r1.ptr == line.data() + line.size() || *r1.ptr != ' ') return false;
  const std::string_view after = line.substr(static_cast<std::size_t>(r1.ptr - line.data()) + 1);
  if (after.size() < 9 || after[8] != ' ') return false;
  std::uint32_t crc = 0;
  const auto r2 = std::from_chars(after.data(), after.data() + 8, crc, 16);
  if (r2.ec != std::errc() || r2.ptr != after.data() + 8) return false;
  payload = after.substr(9);
  if (payload.size() != length || crc32(payload) != crc) return false;
  rest.remove_prefix(newline + 1);
  return true;
}

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
  const int e = errno;
  throw FileError(path.string(), what + (e ? std::string(" (") + std::strerror(e) + ")" : std::string()));
}

void write_all(int fd, const std::string& data, const fs::path& path) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(path, "cannot append to the edit journal");
    done += static_cast<std::size_t>(n);
  }
}

int open_for_append(const fs::path& path) {
  errno = 0;
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot open the edit journal for appending");
  return fd;
}

}  // namespace

fs::path journal_path_for(const fs::path& annotation) {
  return annotation.parent_path() / (annotation.stem().string() + ".journal");
}

std::optional<JournalReplay> replay_journal(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const std::string text = read_file(path);
  // A kill during the very first write can leave a part of the header: nothing to replay.
  if (text.size() < kHeader.size() && kHeader.substr(0, text.size()) == text) {
    JournalReplay empty;
    empty.torn_tail = !text.empty();
    return empty;
  }
  if (std::string_view(text).substr(0, kHeader.size()) != kHeader)
    throw FileError(path.string(), "not a mien edit journal (the first line is not \"mien-journal 1\")");
  JournalReplay out;
  std::string_view rest = std::string_view(text).substr(kHeader.size());
  out.good_bytes = kHeader.size();
  bool have_base = false;
  std::string_view payload;
  while (!rest.empty()) {
    std::string_view before = rest;
    bool ok = next_record(rest, payload);
    if (ok) {
      if (!have_base) {
        ok = apply_base(payload, out.base);
        if (ok) out.points = out.base;
        have_base = ok;
      } else {
        ok = apply_edit(payload, out.points);
        if (ok) ++out.edits;
      }
    }
    if (!ok) {
      out.torn_tail = true;
      break;
    }
    out.good_bytes += before.size() - rest.size();
  }
  return out;
}

EditJournal::EditJournal(fs::path path, int fd, Shape state, std::size_t edits)
    : path_(std::move(path)), fd_(fd), state_(std::move(state)), edits_(edits) {}

EditJournal::EditJournal(EditJournal&& o) noexcept
    : path_(std::move(o.path_)), fd_(std::exchange(o.fd_, -1)), state_(std::move(o.state_)), edits_(o.edits_) {}

EditJournal& EditJournal::operator=(EditJournal&& o) noexcept {
  if (this != &o) {
    close_fd();
    path_ = std::move(o.path_);
    fd_ = std::exchange(o.fd_, -1);
    state_ = std::move(o.state_);
    edits_ = o.edits_;
  }
  return *this;
}

EditJournal::~EditJournal() { close_fd(); }

void EditJournal::close_fd() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

EditJournal EditJournal::create(const fs::path& path, const Shape& base) {
  write_file_atomically(path, std::string(kHeader) + line_for(base_payload(base)));
  return EditJournal(path, open_for_append(path), base, 0);
}

EditJournal EditJournal::resume(const fs::path& path, const JournalReplay& replay) {
  if (replay.good_bytes <= kHeader.size() && replay.base.empty() && replay.points.empty())
    return create(path, replay.points);  // nothing usable in it: start afresh
  errno = 0;
  if (::truncate(path.c_str(), static_cast<off_t>(replay.good_bytes)) != 0)
    fail(path, "cannot cut the damaged end off the edit journal");
  return EditJournal(path, open_for_append(path), replay.points, replay.edits);
}

bool EditJournal::record(const Shape& points) {
  const std::string payload = edit_payload(state_, points);
  if (payload.empty()) return false;
  if (fd_ < 0) fail(path_, "the edit journal is closed");
  if (edits_ + 1 >= kCompactAfterEdits) {
    compact(points);
    return true;
  }
  errno = 0;
  write_all(fd_, line_for(payload), path_);  // O_APPEND: one write per record
  if (::fdatasync(fd_) != 0) fail(path_, "cannot flush the edit journal to disk");
  state_ = points;
  ++edits_;
  return true;
}

void EditJournal::compact(const Shape& base) {
  EditJournal fresh = create(path_, base);  // on failure this journal goes on as it was
  *this = std::move(fresh);
}

}  // namespace mien
