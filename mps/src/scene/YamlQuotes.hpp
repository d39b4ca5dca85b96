#pragma once
#include <yaml-cpp/yaml.h>

#include <string>

namespace overmps {

/// yaml-cpp 0.7 accepts a quoted scalar that is never closed: it runs to the end of the file
/// and swallows every key after it, so the error would name a key the file does have. Returns
/// the 1-based line of the first quoted scalar of `root` whose closing quote is missing from
/// `text` (the text `root` was parsed from), 0 when there is none.
int unclosedQuoteLine(const std::string& text, const YAML::Node& root);

}  // namespace overmps
