#include "design/nlopt_minimizer.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>

namespace tachopll {
namespace {

struct Context {
  const Objective* objective = nullptr;
  int evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
  std::exception_ptr error;
  int give_up_after = 0;
  double give_up_above = std::numeric_limits<double>::infinity();
  bool gave_up = false;
  double last = 0.0;
};

// NLopt 2.7 calls a plain function; anything but forced_stop escaping it is undefined.
double Trampoline(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  auto* ctx = static_cast<Context*>(data);
  try {
    const double f = (*ctx->objective)(x);
    ++ctx->evaluations;
    ctx->last = f;
    if (f < ctx->best || std::isnan(ctx->best)) {
      ctx->best = f;
      ctx->best_x = x;
    }
  } catch (...) {
    ctx->error = std::current_exception();
    throw nlopt::forced_stop();
  }
  // Counted with x0 (Minimize's own evaluation), as MinimizationSummary::evaluations is.
  if (ctx->give_up_after > 0 && ctx->evaluations + 1 >= ctx->give_up_after && !(ctx->best <= ctx->give_up_above)) {
    ctx->gave_up = true;
    throw nlopt::forced_stop();
  }
  return ctx->last;
}

TerminationType Classify(nlopt::result r) {
  switch (r) {
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
    case nlopt::SUCCESS: return TerminationType::kConverged;
    case nlopt::STOPVAL_REACHED: return TerminationType::kStopValue;
    case nlopt::MAXEVAL_REACHED:
    case nlopt::MAXTIME_REACHED: return TerminationType::kMaxEvaluations;
    case nlopt::ROUNDOFF_LIMITED: return TerminationType::kRoundoffLimited;
    default: return TerminationType::kFailure;
  }
}

const char* ResultText(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stop value reached";
    case nlopt::FTOL_REACHED: return "relative/absolute f tolerance reached";
    case nlopt::XTOL_REACHED: return "relative/absolute x tolerance reached";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget exhausted";
    case nlopt::MAXTIME_REACHED: return "time budget exhausted";
    case nlopt::ROUNDOFF_LIMITED: return "round-off limited";
    case nlopt::FORCED_STOP: return "forced stop";
    case nlopt::OUT_OF_MEMORY: return "out of memory";
    case nlopt::INVALID_ARGS: return "invalid arguments";
    default: return "failure";
  }
}

nlopt::result RunStage(const std::string& algorithm, int max_evaluations, double tolerance,
                       const MinimizerOptions& options, Context& ctx, std::vector<double>& x,
                       const std::vector<double>& lower, const std::vector<double>& upper) {
  if (options.seed_each_stage) nlopt::srand(options.seed);
  nlopt::opt opt(algorithm.c_str(), static_cast<unsigned>(x.size()));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(&Trampoline, &ctx);
  opt.set_maxeval(max_evaluations);
  opt.set_xtol_rel(tolerance);
  opt.set_ftol_rel(tolerance);
  double f = 0.0;
  try {
    return opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    return nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    return nlopt::FORCED_STOP;
  }
}

std::string GaveUpText(const std::string& algorithm, const MinimizerOptions& options, const Context& ctx) {
  return fmt::format("{}: stopped early after {} evaluations, its best cost {:.3g} above {:.3g} (it cannot come "
                     "close to the best found before it)",
                     algorithm, ctx.evaluations + 1, ctx.best, options.give_up_above);
}

}  // namespace

void SeedMinimizer(unsigned seed) { nlopt::srand(seed); }

std::string MinimizationSummary::BriefReport() const {
  const char* t = termination == TerminationType::kConverged         ? "CONVERGED"
                  : termination == TerminationType::kStopValue       ? "STOP VALUE"
                  : termination == TerminationType::kMaxEvaluations  ? "MAX EVALUATIONS"
                  : termination == TerminationType::kRoundoffLimited ? "ROUNDOFF LIMITED"
                  : termination == TerminationType::kGaveUp          ? "STOPPED EARLY"
                                                                     : "FAILURE";
  return fmt::format("{}: cost {:.6g} -> {:.6g} in {} evaluations ({})", t, initial_cost,
                     final_cost, evaluations, message);
}

MinimizationSummary Minimize(const Objective& objective, std::vector<double> x0,
                             const std::vector<double>& lower, const std::vector<double>& upper,
                             const MinimizerOptions& options) {
  Context ctx;
  ctx.objective = &objective;
  MinimizationSummary s;
  s.initial_cost = std::isnan(options.x0_cost) ? objective(x0) : options.x0_cost;
  ctx.best = s.initial_cost;
  ctx.best_x = x0;
  ctx.give_up_after = options.give_up_after;
  ctx.give_up_above = options.give_up_above;
  std::vector<std::string> messages;
  nlopt::result last = nlopt::SUCCESS;
  std::vector<double> x = x0;
  if (!options.global_algorithm.empty()) {
    last = RunStage(options.global_algorithm, options.global_max_evaluations,
                    options.relative_tolerance, options, ctx, x, lower, upper);
    messages.push_back(ctx.gave_up ? GaveUpText(options.global_algorithm, options, ctx) : fmt::format("{}: {}", options.global_algorithm, ResultText(last)));
    x = ctx.best_x;
  }
  if (!ctx.error && !ctx.gave_up && !options.local_algorithm.empty()) {
    last = RunStage(options.local_algorithm, options.local_max_evaluations,
                    options.relative_tolerance, options, ctx, x, lower, upper);
    messages.push_back(ctx.gave_up ? GaveUpText(options.local_algorithm, options, ctx) : fmt::format("{}: {}", options.local_algorithm, ResultText(last)));
  }
  if (ctx.error) std::rethrow_exception(ctx.error);
  s.termination = ctx.gave_up ? TerminationType::kGaveUp : Classify(last);
  s.message = fmt::format("{}", fmt::join(messages, "; "));
  s.final_cost = ctx.best;
  s.x = ctx.best_x;
  s.evaluations = ctx.evaluations + 1;
  return s;
}

}  // namespace tachopll
