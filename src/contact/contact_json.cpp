#include "foothold/contact/contact_json.h"

#include <cmath>

namespace foothold {
namespace {

nlohmann::json Array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json Points(const std::vector<Eigen::Vector3d>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Eigen::Vector3d& p : points) out.push_back(Array(p));
  return out;
}

nlohmann::json ContactJson(const Contact& c) {
  nlohmann::json j;
  j["yaw"] = c.yaw_rad;
  j["offset"] = {c.offset_L.x(), c.offset_L.y()};
  j["delta"] = c.set.delta_m;
  j["type"] = std::string(ToString(c.set.type));
  j["points"] = Points(c.set.AllPoints());
  j["points_world"] = Points(c.points_W);
  nlohmann::json lines = nlohmann::json::array();
  for (const ContactLine& line : c.set.lines_L) lines.push_back(Points(line.points_L));
  j["lines"] = std::move(lines);
  j["pose"] = {{"r", Array(c.X_WS.r())}, {"t", Array(c.X_WS.t())}};
  j["stable"] = c.stable;
  nlohmann::json hull = nlohmann::json::array();
  for (const Eigen::Vector2d& v : c.support.vertices_S) hull.push_back({v.x(), v.y()});
  j["support_polygon"] = std::move(hull);
  j["support_area"] = c.support.area_m2;
  j["margin"] = c.support.margin_m;
  j["centre_inside"] = c.support.centre_inside;
  if (c.residual) {
    const PositiveResidual& r = *c.residual;
    j["positive_residual"] = r.rms_m;
    j["points_above"] = r.points_above;
    j["points_in_footprint"] = r.points_in_footprint;
    j["max_height"] =
        std::isfinite(r.max_height_m) ? nlohmann::json(r.max_height_m) : nlohmann::json(nullptr);
    j["residual_threshold"] = r.threshold_m;
    j["risky"] = r.risky;
  }
  return j;
}

}  // namespace

nlohmann::json ContactToJson(const ContactAnalysis& analysis) {
  nlohmann::json j;
  j["contained"] = analysis.contained;
  nlohmann::json intervals = nlohmann::json::array();
  for (const YawInterval& in : analysis.yaw_intervals) intervals.push_back({in.lo, in.hi});
  j["yaw_intervals"] = std::move(intervals);
  j["contact"] = analysis.contact ? ContactJson(*analysis.contact) : nlohmann::json(nullptr);
  j["reason"] = analysis.reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(analysis.reason);
  return j;
}

}  // namespace foothold
