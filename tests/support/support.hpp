// Helpers shared by the C++ tests (written once here): files, scratch directories, running a
// binary, reading what `overmps run` writes (probes.csv, run.json). No assertions in here: a
// helper reports, the test decides.
#pragma once
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace support {

namespace fs = std::filesystem;

/// The whole file as bytes; "" when it cannot be read.
std::string slurp(const fs::path& file);
/// The same, but a file that cannot be read throws std::runtime_error naming it.
std::string slurpExisting(const fs::path& file);
/// Writes `text` into `file` (replacing it), creating the parent directories.
void writeFile(const fs::path& file, const std::string& text);
/// run.json (or any JSON file) parsed; null when the file does not exist.
nlohmann::json readJson(const fs::path& file);

/// <tmp>/overmps_<suite>_<pid>/<name>, emptied, its parent created (the directory itself is
/// not: a test may want to see a run create it). Left behind for a look after the test.
fs::path scratchDir(const std::string& suite, const std::string& name);

/// A fresh directory of its own, removed at the end of the scope unless KEEP_TEST_DIRS is set.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "overmps-test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return dir_; }
  operator const fs::path&() const { return dir_; }
  fs::path operator/(const std::string& name) const { return dir_ / name; }

 private:
  fs::path dir_;
};

/// `s` quoted for the shell (single quotes).
std::string shellQuote(const std::string& s);
/// Runs a shell command line with stdout and stderr into `log`; the exit code (-1 when a
/// signal ended it).
int runCommand(const std::string& command, const fs::path& log);
/// The same, with the output handed back in `output` (through a temporary file).
int runCommand(const std::string& command, std::string& output);

/// probes.csv by column name (the header's names), with the rows that do not have one cell a
/// column (`ragged`) and the cells that are not numbers (`unparsable`, read as 0) counted.
struct ProbesCsv {
  std::map<std::string, std::vector<double>> columns;
  std::size_t rows = 0, ragged = 0, unparsable = 0;
  bool found = false;  ///< the file existed and had a header
};
ProbesCsv readProbesCsv(const fs::path& file);

/// The numerics before issue 12 ("plain": the Dirichlet surface, no artificial viscosity, no
/// wall guard, the gradient over n0 and uncorrected, no dummies in the PPE, the time-scale
/// correction at 40 m/s) as `key=value` overrides, for the tests whose bounds were measured
/// under it (bench/numerics-study spells the same keys). The corrected gradient is off and the
/// wave speed 40 m/s in it: the Dirichlet surface holds still water only so (docs/validation.md,
/// "The corrected gradient as the default").
const std::vector<std::string>& plainMethodKeys();
/// The same as `--set key=value` words for an `overmps run` command line.
std::string plainMethodSets();

}  // namespace support
