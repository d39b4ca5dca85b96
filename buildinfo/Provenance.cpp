#include <unistd.h>

#include <ctime>

#include "BuildInfo.hpp"

namespace overmps::buildinfo {

std::string versionLine(const std::string& tool) {
  return tool + " " + version() + " (commit " + commit() + ", " + buildType() + ", " + compiler() + ")";
}

std::string shellQuote(const std::string& arg) {
  const bool plain = !arg.empty() && arg.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789-_./=:,+@%") == std::string::npos;
  if (plain) return arg;
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

nlohmann::ordered_json provenance(int argc, const char* const* argv) {
  char host[256] = "unknown";
  if (gethostname(host, sizeof host) != 0) host[0] = '\0';
  host[sizeof host - 1] = '\0';
  char date[32] = "";
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + shellQuote(argv[i]);
  return {{"version", version()}, {"commit", commit()}, {"build_type", buildType()}, {"compiler", compiler()},
          {"host", host},         {"date", date},       {"command", command}};
}

}  // namespace overmps::buildinfo
