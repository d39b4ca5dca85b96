#include "output/AtomicFile.hpp"

#include <fstream>
#include <stdexcept>

namespace overmps {

std::filesystem::path temporaryPath(const std::filesystem::path& path) {
  return path.parent_path() / ("." + path.filename().string() + ".tmp");
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const auto tmp = temporaryPath(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("error while writing " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace overmps
