#pragma once

#include <string>
#include <string_view>

#include "spec/spec.hpp"

namespace tachopll {

/// Parses and validates a spec from JSON text. Every key is checked for type and range, cross-field
/// rules are applied (min speed < max speed, profile low < high), unknown keys are rejected with a
/// did-you-mean suggestion, and absent optional keys take their documented defaults (recorded in
/// Spec::defaults_used). Chip-dependent rules (supply range, chip name) are checked by the chip
/// library, not here.
/// @param text the JSON document.
/// @param source how to name the input in messages (usually the file path as the user gave it).
/// @throws InputError with every problem found, one per offending key.
Spec ParseSpec(std::string_view text, const std::string& source);

/// Reads a spec file and parses it with ParseSpec.
/// @throws InputError if the file is missing, a directory, unreadable, empty or invalid.
Spec LoadSpecFile(const std::string& path);

/// The Levenshtein distance between two strings (for did-you-mean suggestions).
int EditDistance(std::string_view a, std::string_view b);

}  // namespace tachopll
