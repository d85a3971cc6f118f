#include "plan/map_entry.h"

#include <limits>

namespace foothold::internal {

MapEntryFacts MapEntryFactsOf(const MapPatch& entry) {
  MapEntryFacts facts;
  const nlohmann::json& extra = entry.record.extra;
  if (!extra.is_object() || !extra.contains("contact") || !extra["contact"].is_object()) {
    return facts;
  }
  const nlohmann::json& contact = extra["contact"];
  const auto boolean = [&](const char* key) {
    return contact.contains(key) && contact[key].is_boolean() && contact[key].get<bool>();
  };
  facts.stable = boolean("stable");
  facts.risky = boolean("risky");
  facts.positive_residual_m =
      contact.contains("positive_residual") && contact["positive_residual"].is_number()
          ? contact["positive_residual"].get<double>()
          : std::numeric_limits<double>::quiet_NaN();
  return facts;
}

}  // namespace foothold::internal
