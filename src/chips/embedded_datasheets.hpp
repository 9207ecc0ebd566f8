#pragma once

#include <string_view>
#include <utility>
#include <vector>

namespace tachopll {

/// The datasheets/*.json files, compiled into the library by CMake so that the binary needs no
/// data directory at run time. Each entry is (file name, JSON text).
const std::vector<std::pair<std::string_view, std::string_view>>& EmbeddedDatasheets();

}  // namespace tachopll
