#include "gui/queue_state_file.h"

#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "gui/state_folder.h"
#include "mien/paths.h"

namespace mien::gui {
namespace fs = std::filesystem;
namespace {

const char* kFormat = "mien-queue-state";

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

/// The states worth a record (the others follow from the points).
bool recorded(FaceState s) { return s == FaceState::auto_placed || s == FaceState::reviewed; }

/// The file's faces by photo name; empty for a missing or unreadable file.
std::map<std::string, nlohmann::json> read_faces(const fs::path& file) {
  std::map<std::string, nlohmann::json> out;
  std::ifstream in(file);
  if (!in) return out;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object() || j.value("format", "") != kFormat || !j.contains("faces") || !j["faces"].is_array()) return out;
    for (const nlohmann::json& f : j["faces"])
      if (f.is_object() && f.contains("photo") && f["photo"].is_string()) out[f["photo"].get<std::string>()] = f;
  } catch (const std::exception&) {
    out.clear();  // a damaged file is as good as none: the states follow the points
  }
  return out;
}

}  // namespace

fs::path queue_state_path(const fs::path& photo_folder) {
  return writable_place_for(photo_folder / "mien-queue.json");
}

std::uint64_t annotation_hash(const fs::path& annotation) {
  std::ifstream in(annotation, std::ios::binary);
  if (!in) return 0;
  std::uint64_t h = 1469598103934665603ull;
  char buffer[4096];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 1099511628211ull;
    }
  }
  return h;
}

std::uint64_t QueueStateFile::hash_of(const fs::path& annotation) {
  std::error_code ec1, ec2;
  const auto time = fs::last_write_time(annotation, ec1);
  const auto size = fs::file_size(annotation, ec2);
  if (ec1 || ec2) return 0;
  auto it = hashes_.find(annotation);
  if (it != hashes_.end() && it->second.time == time && it->second.size == size) return it->second.hash;
  const std::uint64_t h = annotation_hash(annotation);
  hashes_[annotation] = {time, size, h};
  return h;
}

std::size_t QueueStateFile::restore(FaceQueue& queue) {
  std::map<fs::path, std::map<std::string, nlohmann::json>> files;
  std::size_t restored = 0;
  for (std::size_t i = 0; i < queue.size(); ++i) {
    QueueItem& item = queue.item(i);
    const fs::path file = queue_state_path(item.photo.parent_path());
    auto [at, fresh] = files.try_emplace(file);
    if (fresh) at->second = read_faces(file);
    const auto face = at->second.find(item.photo.filename().string());
    if (face == at->second.end() || item.state != FaceState::done) continue;  // only complete faces have these states
    const std::string state = face->second.value("state", "");
    const std::string hash = face->second.value("annotation", "");
    if (hash.empty() || hash != hex(hash_of(item.annotation))) continue;  // recorded for other points
    if (state == face_state_name(FaceState::auto_placed)) item.state = FaceState::auto_placed;
    else if (state == face_state_name(FaceState::reviewed)) item.state = FaceState::reviewed;
    else continue;
    ++restored;
  }
  // What is on disk now is what a save would compare against.
  for (const auto& [file, faces] : files) {
    (void)faces;
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    written_[file] = in ? text.str() : std::string();
  }
  return restored;
}

std::string QueueStateFile::save(const FaceQueue& queue) {
  // Per state file: the queue's faces in that folder, and which of them it records.
  struct Folder {
    std::set<std::string> photos;
    std::map<std::string, nlohmann::json> faces;
  };
  std::map<fs::path, Folder> folders;
  for (const QueueItem& item : queue.items()) {
    Folder& f = folders[queue_state_path(item.photo.parent_path())];
    const std::string name = item.photo.filename().string();
    f.photos.insert(name);
    if (recorded(item.state))
      f.faces[name] = {{"photo", name}, {"state", face_state_name(item.state)}, {"annotation", hex(hash_of(item.annotation))}};
  }
  std::string problems;
  for (auto& [file, folder] : folders) {
    // Faces of this folder that are not in the queue keep what the file says about them.
    for (auto& [name, face] : read_faces(file))
      if (!folder.photos.count(name)) folder.faces.emplace(name, face);
    nlohmann::json faces = nlohmann::json::array();
    for (auto& [name, face] : folder.faces) faces.push_back(face);
    std::error_code ec;
    if (faces.empty() && !fs::exists(file, ec)) continue;  // nothing to keep: no file made
    const std::string text =
        nlohmann::json{{"format", kFormat}, {"version", 1}, {"faces", faces}}.dump(1) + "\n";
    auto last = written_.find(file);
    if (last != written_.end() && last->second == text) continue;
    try {
      write_file_atomically(file, text);
      written_[file] = text;
    } catch (const std::exception& e) {
      problems += (problems.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  return problems;
}

}  // namespace mien::gui
