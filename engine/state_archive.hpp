#pragma once
// A run's state as bytes, for checkpoints (output.checkpoint, sim --restart).
//
// Each class that holds state names it once, in one function that takes
// the archive, `void checkpoint(StateArchive& a)`: writing calls it on an
// archive being written, restoring on one being read, so what is saved and
// what is restored cannot drift apart. A section name is written before
// each class's part and checked when read: a checkpoint of another layout
// fails at the first section that differs, naming it, instead of loading
// shifted bytes.
//
// The values are the process's own bytes (doubles bit for bit, so that a
// restarted run goes on exactly); a checkpoint is read back by the same
// build (the header's engine version, study/run/checkpoint_file.hpp).
//
// Sample use:
//   StateArchive out = StateArchive::writer();
//   sim.checkpoint(out);                       // out.bytes() to a file
//   StateArchive in = StateArchive::reader(bytes);
//   sim.checkpoint(in);                        // sim as it was
//   in.expect_end();

#include <bitset>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace pneumap {

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StateArchive {
 public:
  static StateArchive writer() { return StateArchive(false, {}); }
  static StateArchive reader(std::string bytes) { return StateArchive(true, std::move(bytes)); }

  bool loading() const { return loading_; }
  const std::string& bytes() const { return bytes_; }

  // Marks (or, reading, checks) the start of a part of the state.
  void section(const std::string& name) {
    std::string seen = name;
    io(seen);
    if (loading_ && seen != name)
      throw CheckpointError("the checkpoint holds '" + seen + "' where this pneumap expects '" + name +
                            "': it was written for another scene or another layout");
  }

  template <class T>
    requires std::is_arithmetic_v<T>
  void io(T& v) {
    raw(&v, sizeof v);
  }
  void io(std::string& s) {
    std::uint64_t n = s.size();
    io(n);
    if (loading_) {
      need(n);
      s.assign(bytes_.data() + at_, n);
      at_ += n;
    } else {
      bytes_.append(s);
    }
  }
  template <class T>
    requires std::is_arithmetic_v<T>
  void io(std::vector<T>& v) {
    std::uint64_t n = v.size();
    io(n);
    if (loading_) {
      need(n * sizeof(T));
      v.resize(n);
    }
    raw(v.data(), n * sizeof(T));
  }
  template <std::size_t N>
  void io(std::bitset<N>& b) {
    static_assert(N <= 64);
    std::uint64_t bits = b.to_ullong();
    io(bits);
    b = std::bitset<N>(bits);
  }
  // A vector of anything with its own checkpoint(StateArchive&).
  template <class T>
    requires(!std::is_arithmetic_v<T>)
  void io(std::vector<T>& v) {
    std::uint64_t n = v.size();
    io(n);
    if (loading_) v.resize(n);
    for (T& x : v) x.checkpoint(*this);
  }

  // Reading: every byte was read (a longer checkpoint holds state this
  // build does not restore).
  void expect_end() const {
    if (loading_ && at_ != bytes_.size())
      throw CheckpointError("the checkpoint holds " + std::to_string(bytes_.size() - at_) +
                            " bytes more than this pneumap reads");
  }

 private:
  StateArchive(bool loading, std::string bytes) : loading_(loading), bytes_(std::move(bytes)) {}
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) throw CheckpointError("the checkpoint ends early: it is cut short or damaged");
  }
  void raw(void* p, std::size_t n) {
    if (n == 0) return;
    if (loading_) {
      need(n);
      std::memcpy(p, bytes_.data() + at_, n);
      at_ += n;
    } else {
      bytes_.append(static_cast<const char*>(p), n);
    }
  }

  bool loading_;
  std::string bytes_;
  std::size_t at_ = 0;
};

}  // namespace pneumap
