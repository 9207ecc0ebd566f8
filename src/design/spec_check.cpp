#include "design/spec_check.hpp"

#include "spec/input_error.hpp"

namespace tachopll {

CheckReport CheckSpec(const Spec& spec, const std::string& source, const ChipLibrary& chips) {
  CheckReport r;
  r.source = source;
  r.spec = spec;
  r.chip = &chips.Resolve(spec.pll.chip, source);
  std::vector<InputProblem> problems = ValidateAgainstChip(spec, *r.chip);
  if (!problems.empty()) throw InputError(source, std::move(problems));
  r.window = ComputeFrequencyWindow(spec);
  r.verdict = AssessWindow(spec, r.window);
  AssessChip(spec, r.window, *r.chip, r.verdict);
  r.reach = ComputeVcoReach(spec, *r.chip);
  if (!r.verdict.feasible && r.verdict.binding.empty()) {
    for (const Finding& f : r.verdict.findings) {
      if (f.severity == Severity::kInfeasible) {
        r.verdict.binding = f.code;
        break;
      }
    }
  }
  return r;
}

}  // namespace tachopll
