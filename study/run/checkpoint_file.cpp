#include "study/run/checkpoint_file.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include "pneumap/version.hpp"

namespace pneumap {
namespace {

namespace fs = std::filesystem;

constexpr const char* magic = "pneumap checkpoint 1\n";

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CheckpointError("cannot read " + path);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// The header fields, then (with the state) the rest.
struct Parsed {
  CheckpointInfo info;
  std::string state;
};

Parsed parse(const std::string& path, bool with_state) {
  std::string bytes = read_file(path);
  const std::string m = magic;
  if (bytes.compare(0, m.size(), m) != 0) throw CheckpointError(path + " is not a pneumap checkpoint");
  StateArchive a = StateArchive::reader(bytes.substr(m.size()));
  Parsed p;
  try {
    a.io(p.info.engine_version), a.io(p.info.scene_text), a.io(p.info.time);
    if (with_state) {
      std::uint64_t hash = 0;
      a.io(p.state), a.io(hash);
      a.expect_end();
      if (fnv1a(p.state) != hash) throw CheckpointError("its state does not match its hash: it is damaged");
    }
  } catch (const CheckpointError& e) {
    throw CheckpointError(path + ": " + e.what());
  }
  return p;
}

}  // namespace

std::string checkpoint_path(const std::string& dir) { return (fs::path(dir) / "checkpoint.bin").string(); }

bool has_checkpoint(const std::string& dir) { return fs::is_regular_file(checkpoint_path(dir)); }

void write_checkpoint(const std::string& dir, const std::string& scene_text, double time, const StateArchive& state) {
  StateArchive a = StateArchive::writer();
  std::string version = engine_version, scene = scene_text, body = state.bytes();
  std::uint64_t hash = fnv1a(body);
  a.io(version), a.io(scene), a.io(time), a.io(body), a.io(hash);
  const std::string path = checkpoint_path(dir), tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + tmp);
  const std::string& out = a.bytes();
  const bool ok = std::fputs(magic, f) >= 0 && std::fwrite(out.data(), 1, out.size(), f) == out.size() &&
                  std::fflush(f) == 0 && fsync(fileno(f)) == 0;
  std::fclose(f);
  if (!ok) throw std::runtime_error("cannot write " + tmp);
  fs::rename(tmp, path);
}

CheckpointInfo read_checkpoint_info(const std::string& dir) { return parse(checkpoint_path(dir), false).info; }

std::string checkpoint_mismatch(const CheckpointInfo& info, const std::string& scene_text) {
  if (info.engine_version != engine_version)
    return "it was written by pneumap " + info.engine_version + ", this is " + engine_version +
           " (a restart goes on bit for bit only with the build that wrote it)";
  if (info.scene_text != scene_text) return "it was written for another scene (the scene file was changed since)";
  return "";
}

StateArchive read_checkpoint(const std::string& dir, const std::string& scene_text) {
  Parsed p = parse(checkpoint_path(dir), true);
  if (const std::string why = checkpoint_mismatch(p.info, scene_text); !why.empty())
    throw CheckpointError(checkpoint_path(dir) + ": " + why);
  return StateArchive::reader(std::move(p.state));
}

void remove_checkpoint(const std::string& dir) {
  std::error_code ec;
  fs::remove(checkpoint_path(dir), ec);
}

}  // namespace pneumap
