#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "spec/spec.hpp"
#include "spec/spec_json.hpp"

namespace tachopll::test {

/// A file of the source tree, by its path relative to the repository root.
inline std::string SourcePath(const std::string& relative) {
  return std::string(TACHOPLL_SOURCE_DIR) + "/" + relative;
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The Pioneer 2-DX sample spec of designs/.
inline Spec PioneerSpec() { return LoadSpecFile(SourcePath("designs/pioneer-2dx.json")); }

}  // namespace tachopll::test
