#pragma once
#include <nlohmann/json.hpp>
#include <string>

// What built this program, and what a run records about itself (run.json and metrics.json
// `provenance`, `--version`). The values are baked in at build time by generate.cmake.
namespace overmps::buildinfo {

const char* version();    ///< the project's version (CMake project(VERSION))
const char* commit();     ///< git commit (12 hex digits, "-dirty" if tracked files differed), or "unknown"
const char* buildType();  ///< CMAKE_BUILD_TYPE
const char* compiler();   ///< "GNU 12.2.0"

/// "overmps 0.1.0 (commit 1a2b3c4d5e6f, Release, GNU 12.2.0)": what --version prints.
std::string versionLine(const std::string& tool);

/// version, commit, build_type, compiler, and of this process: host, date (UTC, ISO 8601) and
/// the command line (arguments quoted for a POSIX shell where needed).
nlohmann::ordered_json provenance(int argc, const char* const* argv);

/// One argument as a POSIX shell would need it to read it back.
std::string shellQuote(const std::string& arg);

}  // namespace overmps::buildinfo
