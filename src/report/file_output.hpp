#pragma once

#include <string>

namespace tachopll {

/// Writes `content` to `path` atomically: into a temporary file beside it, then renamed over it,
/// so that an interrupted or failed run never leaves a half-written file.
/// @throws std::runtime_error naming the path when the file cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace tachopll
