#include "foothold/contact/contact_set.h"

namespace foothold {

std::string_view ToString(ContactType type) {
  switch (type) {
    case ContactType::kPoints:
      return "points";
    case ContactType::kLine:
      return "line";
    case ContactType::kSurface:
      return "surface";
  }
  return "unknown";
}

std::vector<Eigen::Vector3d> ContactSet::AllPoints() const {
  if (!surface_L.empty()) return surface_L;
  std::vector<Eigen::Vector3d> out;
  for (const ContactLine& line : lines_L) {
    out.insert(out.end(), line.points_L.begin(), line.points_L.end());
  }
  out.insert(out.end(), points_L.begin(), points_L.end());
  return out;
}

}  // namespace foothold
