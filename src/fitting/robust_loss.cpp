#include "foothold/fitting/robust_loss.h"

#include <string>

#include "common/enum_text.h"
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
  return internal::EnumFromText<RobustLoss>(name, static_cast<std::size_t>(RobustLoss::kCauchy) + 1,
                                            field);
}

}  // namespace foothold
