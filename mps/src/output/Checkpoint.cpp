#include "output/Checkpoint.hpp"

#include <fstream>
#include <sstream>

#include "output/AtomicFile.hpp"

namespace overmps {

std::uint64_t checkpoint::fnv1a(const char* data, std::size_t size) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= std::uint8_t(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

void CheckpointWriter::save(const std::filesystem::path& file) const {
  CheckpointWriter head;
  head.buf_.append(checkpoint::kMagic, 8);
  head.put(checkpoint::kVersion);
  head.put(std::uint32_t(checkpoint::kHeaderSize));
  head.put(std::uint64_t(buf_.size()));
  head.put(checkpoint::fnv1a(buf_.data(), buf_.size()));
  writeFileAtomically(file, head.buf_ + buf_);
}

CheckpointReader::CheckpointReader(const std::filesystem::path& file) : file_(file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(file, "cannot read the checkpoint");
  std::ostringstream s;
  s << in.rdbuf();
  buf_ = s.str();
  if (buf_.size() < checkpoint::kHeaderSize || buf_.compare(0, 8, checkpoint::kMagic, 8) != 0)
    throw CheckpointError(file, "not an overmps checkpoint (no OVMPSCKP header)");
  at_ = 8;
  std::uint32_t version, header;
  std::uint64_t size, sum;
  get(version);
  get(header);
  get(size);
  get(sum);
  if (version != checkpoint::kVersion || header != checkpoint::kHeaderSize)
    throw CheckpointError(file, "checkpoint format version " + std::to_string(version) + ", this overmps reads " +
                                    std::to_string(checkpoint::kVersion));
  if (buf_.size() - checkpoint::kHeaderSize != size)
    throw CheckpointError(file, "truncated or padded: the header says " + std::to_string(size) +
                                    " payload bytes, the file holds " +
                                    std::to_string(buf_.size() - checkpoint::kHeaderSize));
  if (checkpoint::fnv1a(buf_.data() + at_, size) != sum) throw CheckpointError(file, "checksum mismatch (corrupt)");
}

const char* CheckpointReader::take(std::size_t bytes) {
  if (bytes > buf_.size() - at_) throw CheckpointError(file_, "ends in the middle of a section");
  const char* p = buf_.data() + at_;
  at_ += bytes;
  return p;
}

std::uint64_t CheckpointReader::length(std::size_t element) {
  std::uint64_t n;
  get(n);
  if (n > (buf_.size() - at_) / element) throw CheckpointError(file_, "a vector's length exceeds the file");
  return n;
}

void CheckpointReader::tag(const char (&t)[5]) {
  const char* p = take(4);
  if (std::string(p, 4) != std::string(t, 4))
    throw CheckpointError(file_, "expected section " + std::string(t, 4) + ", found '" + std::string(p, 4) + "'");
}

void CheckpointReader::require(bool ok, const std::string& what) const {
  if (!ok) throw CheckpointError(file_, "does not fit this simulation: " + what);
}

void CheckpointReader::finish() const {
  if (at_ != buf_.size()) throw CheckpointError(file_, std::to_string(buf_.size() - at_) + " bytes left unread");
}

}  // namespace overmps
