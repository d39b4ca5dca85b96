#include "output/ProbeCsv.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace overmps {

ProbeCsv::ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& names, bool append)
    : file_(file) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
  if (fd_ < 0) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) == 0) bytes_ = std::uint64_t(st.st_size);
  if (!append) {
    std::string h = "time";
    for (const auto& n : names) h += "," + n;
    write(h + "\n");
  }
}

ProbeCsv::~ProbeCsv() {
  if (fd_ >= 0) ::close(fd_);
}

void ProbeCsv::row(double time, const std::vector<double>& values) {
  std::string line;
  line.reserve(16 * (values.size() + 1));
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", time);
  line += b;
  for (double v : values) {
    std::snprintf(b, sizeof b, ",%.9g", v);
    line += b;
  }
  line += '\n';
  write(line);
}

void ProbeCsv::write(const std::string& text) {
  // One call for the whole row; a short write (disk full) is finished or reported, never
  // left as half a row that the next row would run into.
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t k = ::write(fd_, text.data() + done, text.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) throw std::runtime_error("error while writing " + file_.string() + ": " + std::strerror(errno));
    done += std::size_t(k);
  }
  bytes_ += text.size();
}

}  // namespace overmps
