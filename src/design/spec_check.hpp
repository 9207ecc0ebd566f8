#pragma once

#include <string>

#include "chips/chip_checks.hpp"
#include "chips/chip_library.hpp"
#include "spec/spec.hpp"
#include "window/feasibility.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

/// Everything `tachopll check` knows about a spec: its window, its chip and the verdict.
struct CheckReport {
  std::string source;  ///< the spec file as the user named it.
  Spec spec;
  FrequencyWindow window;
  const ChipModel* chip{nullptr};
  VcoReach reach;
  Feasibility verdict;
};

/// Resolves the chip, applies the chip's input rules, derives the window and judges feasibility.
/// @throws InputError when the chip is unknown or the spec breaks a chip rule (exit status 2).
CheckReport CheckSpec(const Spec& spec, const std::string& source, const ChipLibrary& chips);

}  // namespace tachopll
