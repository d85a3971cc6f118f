#include "foothold/fitting/robust_loss.h"

#include <string>

#include "foothold/common/error.h"

namespace foothold {

std::string_view ToString(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone:
      return "none";
    case RobustLoss::kHuber:
      return "huber";
    case RobustLoss::kCauchy:
      return "cauchy";
  }
  return "unknown";
}

RobustLoss RobustLossFromString(std::string_view name, std::string_view field) {
  for (RobustLoss loss : {RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kCauchy}) {
    if (ToString(loss) == name) return loss;
  }
  ThrowInvalid(field, "\"" + std::string(name) + "\"", "must be one of none, huber, cauchy");
}

}  // namespace foothold
