#include "foothold/fitting/levenberg_marquardt.h"

#include <cmath>

#include "foothold/common/error.h"

namespace foothold {

std::string_view ToString(LmTermination termination) {
  switch (termination) {
    case LmTermination::kGradientTolerance:
      return "gradient_tolerance";
    case LmTermination::kZeroCost:
      return "zero_cost";
    case LmTermination::kParameterTolerance:
      return "parameter_tolerance";
    case LmTermination::kFunctionTolerance:
      return "function_tolerance";
    case LmTermination::kMaxIterations:
      return "max_iterations";
    case LmTermination::kNumericalFailure:
      return "numerical_failure";
  }
  return "unknown";
}

void Validate(const LmOptions& options) {
  RequireValue(options.max_iterations >= 1, "LmOptions.max_iterations", options.max_iterations,
               "must be >= 1");
  RequireValue(std::isfinite(options.function_tolerance) && options.function_tolerance >= 0.0,
               "LmOptions.function_tolerance", options.function_tolerance,
               "must be finite and >= 0");
  RequireValue(std::isfinite(options.parameter_tolerance) && options.parameter_tolerance >= 0.0,
               "LmOptions.parameter_tolerance", options.parameter_tolerance,
               "must be finite and >= 0");
  RequireValue(std::isfinite(options.gradient_tolerance) && options.gradient_tolerance >= 0.0,
               "LmOptions.gradient_tolerance", options.gradient_tolerance,
               "must be finite and >= 0");
  RequireValue(std::isfinite(options.initial_lambda) && options.initial_lambda > 0.0,
               "LmOptions.initial_lambda", options.initial_lambda, "must be finite and > 0");
}

}  // namespace foothold
