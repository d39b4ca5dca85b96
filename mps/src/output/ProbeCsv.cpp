#include "output/ProbeCsv.hpp"

#include <stdexcept>

namespace overmps {

ProbeCsv::ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& names,
                   bool append) {
  f_ = std::fopen(file.c_str(), append ? "ab" : "wb");
  if (!f_) throw std::runtime_error("cannot write " + file.string());
  if (!append) {
    std::string h = "time";
    for (const auto& n : names) h += "," + n;
    buffer_ = h + "\n";
    flush();
  }
}

ProbeCsv::~ProbeCsv() {
  if (f_) {
    flush();
    std::fclose(f_);
  }
}

void ProbeCsv::row(double time, const std::vector<double>& values) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", time);
  buffer_ += b;
  for (double v : values) {
    std::snprintf(b, sizeof b, ",%.9g", v);
    buffer_ += b;
  }
  buffer_ += '\n';
  if (buffer_.size() > (1u << 16)) flush();
}

void ProbeCsv::flush() {
  if (buffer_.empty()) return;
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), f_) != buffer_.size())
    throw std::runtime_error("error while writing probes.csv");
  std::fflush(f_);
  buffer_.clear();
}

}  // namespace overmps
