#include "foothold/contact/contact_json.h"

#include <cmath>
#include <numbers>
#include <string>

#include "common/enum_text.h"
#include "common/json_fields.h"
#include "foothold/common/error.h"

namespace foothold {
namespace {

using internal::JsonArray;
using internal::JsonField;
using internal::RequireJsonField;

// The number of ContactType values.
constexpr std::size_t kContactTypeCount = 3;

}  // namespace

nlohmann::json ContactToJson(const Contact& c) {
  nlohmann::json j;
  j["yaw"] = c.yaw_rad;
  j["offset"] = {c.offset_L.x(), c.offset_L.y()};
  j["delta"] = c.set.delta_m;
  j["type"] = std::string(ToString(c.set.type));
  j["points"] = JsonArray(c.set.AllPoints());
  j["points_world"] = JsonArray(c.points_W);
  nlohmann::json lines = nlohmann::json::array();
  for (const ContactLine& line : c.set.lines_L) lines.push_back(JsonArray(line.points_L));
  j["lines"] = std::move(lines);
  j["pose"] = {{"r", JsonArray(c.X_WS.r())}, {"t", JsonArray(c.X_WS.t())}};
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
    j["max_height"] = internal::NumberOrNull(r.max_height_m);
    j["residual_threshold"] = r.threshold_m;
    j["risky"] = r.risky;
  }
  return j;
}

Contact ContactFromJson(const nlohmann::json& json, std::string_view path) {
  const auto field = [&](const char* key) { return RequireJsonField(json, key, path); };
  const auto at = [&](const char* key) { return JsonField(path, key); };
  Contact c;
  c.yaw_rad = internal::JsonNumber(field("yaw"), at("yaw"));
  c.offset_L = internal::JsonVector2(field("offset"), at("offset"));
  c.set.delta_m = internal::JsonNumber(field("delta"), at("delta"));
  c.set.type = internal::EnumFromText<ContactType>(internal::JsonString(field("type"), at("type")),
                                                   kContactTypeCount, at("type"));
  const std::vector<Eigen::Vector3d> points = internal::JsonPoints3(field("points"), at("points"));
  const nlohmann::json& lines = field("lines");
  if (!lines.is_array()) {
    ThrowInvalid(at("lines"), internal::ShowJson(lines), "must be an array of point lists");
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    c.set.lines_L.push_back({internal::JsonPoints3(lines[i], internal::JsonIndex(at("lines"), i))});
  }
  if (c.set.type == ContactType::kSurface) {
    if (points.empty()) {
      ThrowInvalid(at("points"), "[]", "a surface contact lists its outline's points");
    }
    c.set.surface_L = points;
  } else {
    std::size_t n = 0;
    for (const ContactLine& line : c.set.lines_L) {
      for (const Eigen::Vector3d& p : line.points_L) {
        if (n >= points.size() || points[n] != p) {
          ThrowInvalid(internal::JsonIndex(at("points"), n),
                       n < points.size() ? internal::ShowJson(JsonArray(points[n])) : "(missing)",
                       "the points start with the lines' points, in order");
        }
        ++n;
      }
    }
    c.set.points_L.assign(points.begin() + static_cast<std::ptrdiff_t>(n), points.end());
  }
  c.points_W = internal::JsonPoints3(field("points_world"), at("points_world"));
  const std::string pose_at = at("pose");
  const nlohmann::json& pose = field("pose");
  c.X_WS = Pose(internal::JsonVector3(RequireJsonField(pose, "r", pose_at), pose_at + ".r"),
                internal::JsonVector3(RequireJsonField(pose, "t", pose_at), pose_at + ".t"));
  c.stable = internal::JsonBool(field("stable"), at("stable"));
  c.support.vertices_S = internal::JsonPoints2(field("support_polygon"), at("support_polygon"));
  if (!c.support.vertices_S.empty()) {
    const SupportPolygon hull = ComputeSupportPolygon(c.support.vertices_S);
    c.support.width_m = hull.width_m;
    c.support.non_collinear = hull.non_collinear;
  }
  c.support.area_m2 = internal::JsonNumber(field("support_area"), at("support_area"));
  c.support.margin_m = internal::JsonNumber(field("margin"), at("margin"));
  c.support.centre_inside = internal::JsonBool(field("centre_inside"), at("centre_inside"));
  if (json.contains("positive_residual")) {
    PositiveResidual r;
    r.rms_m = internal::JsonNumber(field("positive_residual"), at("positive_residual"));
    r.points_above = internal::JsonCount(field("points_above"), at("points_above"));
    r.points_in_footprint =
        internal::JsonCount(field("points_in_footprint"), at("points_in_footprint"));
    r.max_height_m = internal::JsonNumberOrNaN(field("max_height"), at("max_height"));
    r.threshold_m = internal::JsonNumber(field("residual_threshold"), at("residual_threshold"));
    r.risky = internal::JsonBool(field("risky"), at("risky"));
    c.residual = r;
  }
  return c;
}

nlohmann::json YawIntervalsToJson(const std::vector<YawInterval>& intervals) {
  nlohmann::json out = nlohmann::json::array();
  for (const YawInterval& in : intervals) out.push_back({in.lo, in.hi});
  return out;
}

std::vector<YawInterval> YawIntervalsFromJson(const nlohmann::json& json, std::string_view path) {
  if (!json.is_array()) ThrowInvalid(path, internal::ShowJson(json), "must be [[lo, hi], ...]");
  std::vector<YawInterval> out;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const std::string at = internal::JsonIndex(path, i);
    const Eigen::Vector2d v = internal::JsonVector2(json[i], at);
    RequireValue(0.0 <= v.x() && v.x() <= v.y() && v.y() <= 2.0 * std::numbers::pi, at,
                 internal::ShowJson(json[i]), "must be [lo, hi] with 0 <= lo <= hi <= 2 pi (rad)");
    out.push_back({v.x(), v.y()});
  }
  return out;
}

nlohmann::json ContactToJson(const ContactAnalysis& analysis) {
  nlohmann::json j;
  j["contained"] = analysis.contained;
  j["yaw_intervals"] = YawIntervalsToJson(analysis.yaw_intervals);
  j["contact"] = analysis.contact ? ContactToJson(*analysis.contact) : nlohmann::json(nullptr);
  j["reason"] = analysis.reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(analysis.reason);
  return j;
}

nlohmann::json ContactDocumentToJson(const Foot& foot, std::span<const ContactAnalysis> analyses) {
  nlohmann::json out;
  out["foot"] = foot.Description();
  out["contacts"] = nlohmann::json::array();
  for (std::size_t i = 0; i < analyses.size(); ++i) {
    nlohmann::json j = ContactToJson(analyses[i]);
    j["patch"] = i;
    out["contacts"].push_back(std::move(j));
  }
  return out;
}

nlohmann::json FootprintCheckToJson(const FootprintCheck& check) {
  return {{"cells", check.cells},
          {"unseen", check.unseen},
          {"supported", check.supported},
          {"centre_supported", check.centre_supported},
          {"points_high", check.points_high},
          {"points_shadowing", check.points_shadowing}};
}

FootprintCheck FootprintCheckFromJson(const nlohmann::json& json, std::string_view path) {
  const auto count = [&](const char* key) {
    return internal::JsonCount(RequireJsonField(json, key, path), JsonField(path, key));
  };
  FootprintCheck check;
  check.cells = count("cells");
  check.unseen = count("unseen");
  check.supported = count("supported");
  check.centre_supported = internal::JsonBool(RequireJsonField(json, "centre_supported", path),
                                              JsonField(path, "centre_supported"));
  check.points_high = count("points_high");
  // Absent in maps written before it was counted: none.
  if (json.contains("points_shadowing")) check.points_shadowing = count("points_shadowing");
  return check;
}

}  // namespace foothold
