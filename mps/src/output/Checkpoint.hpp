#pragma once
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/Types.hpp"

namespace overmps {

/// A checkpoint file that cannot be used: missing, truncated, corrupt, of another format
/// version, or written for another scene. The message starts with the file's name.
class CheckpointError : public std::runtime_error {
 public:
  CheckpointError(const std::filesystem::path& file, const std::string& message)
      : std::runtime_error(file.string() + ": " + message) {}
};

/// The checkpoint file format. A 32-byte header, then the payload:
///   "OVMPSCKP" | u32 version | u32 header size (32) | u64 payload size | u64 FNV-1a-64 of the payload
/// The payload is a sequence of sections, each a 4-character tag and the values of the class
/// that owns them (Particles, Level, ImaginaryCells, Exchange, OverlapStats, RunStats, Simulation), in the machine's
/// byte order; a vector is its u64 length and then its elements.
namespace checkpoint {
constexpr char kMagic[8] = {'O', 'V', 'M', 'P', 'S', 'C', 'K', 'P'};
constexpr std::uint32_t kVersion = 7;
constexpr std::size_t kHeaderSize = 32;
/// FNV-1a, 64 bit: h = (h ^ byte) * 1099511628211, from 14695981039346656037.
std::uint64_t fnv1a(const char* data, std::size_t size);
/// Values stored as raw bytes: trivially copyable ones, and Eigen's 3-vectors (three doubles).
template <class T>
constexpr bool raw = std::is_trivially_copyable_v<T> || std::is_same_v<T, Vec3>;
}  // namespace checkpoint

/// Builds a checkpoint payload in memory; save() writes it with its header, atomically.
class CheckpointWriter {
 public:
  void tag(const char (&t)[5]) { buf_.append(t, 4); }
  template <class T>
  void put(const T& v) {
    static_assert(checkpoint::raw<T>);
    buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& v) {
    static_assert(checkpoint::raw<T>);
    put(std::uint64_t(v.size()));
    buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put(const std::string& s) {
    put(std::uint64_t(s.size()));
    buf_.append(s);
  }
  const std::string& payload() const { return buf_; }
  /// Empties the payload, keeping its memory (a writer used again and again).
  void clear() { buf_.clear(); }
  /// Header + payload into `file`, through a temporary name and a rename.
  void save(const std::filesystem::path& file) const;

 private:
  std::string buf_;
};

/// Reads a checkpoint file, verifying its header and checksum, and hands out its values in
/// the order they were written. Every failure throws CheckpointError naming the file.
class CheckpointReader {
 public:
  explicit CheckpointReader(const std::filesystem::path& file);
  /// A payload held in memory (no header to check): a step's rollback. `name` stands for the
  /// file in messages.
  CheckpointReader(const std::filesystem::path& name, std::string payload) : file_(name), buf_(std::move(payload)) {}
  /// The next section must be `t`.
  void tag(const char (&t)[5]);
  template <class T>
  void get(T& v) {
    static_assert(checkpoint::raw<T>);
    std::memcpy(static_cast<void*>(&v), take(sizeof(T)), sizeof(T));
  }
  template <class T>
  void get(std::vector<T>& v) {
    static_assert(checkpoint::raw<T>);
    const std::uint64_t n = length(sizeof(T));
    v.resize(n);
    if (n) std::memcpy(static_cast<void*>(v.data()), take(n * sizeof(T)), n * sizeof(T));
  }
  void get(std::string& s) {
    const std::uint64_t n = length(1);
    s.assign(take(n), n);
  }
  /// Refuses the checkpoint unless `ok`: it does not fit the simulation it is loaded into.
  void require(bool ok, const std::string& what) const;
  /// Every byte must have been read.
  void finish() const;
  const std::filesystem::path& file() const { return file_; }

 private:
  const char* take(std::size_t bytes);
  std::uint64_t length(std::size_t element);
  std::filesystem::path file_;
  std::string buf_;
  std::size_t at_ = 0;
};

}  // namespace overmps
