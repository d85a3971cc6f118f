#include "foothold/view/html_view.h"

#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "foothold/common/error.h"
#include "view/base64.h"
#include "view/embedded_scripts.h"
#include "view/view_points.h"

namespace foothold {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the page decodes the points as little-endian float32");

constexpr std::string_view kHead = R"html(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>foothold view</title>
<style>
html, body { margin: 0; height: 100%; overflow: hidden; background: #f3f3ef;
  font: 13px/1.45 system-ui, -apple-system, "Segoe UI", sans-serif; color: #222; }
.foothold-box { position: absolute; background: rgba(255, 255, 255, 0.9); border-radius: 4px;
  padding: 6px 9px; box-shadow: 0 1px 3px rgba(0, 0, 0, 0.2); }
#foothold-info { left: 8px; top: 8px; max-width: 60%; }
#foothold-legend { left: 8px; bottom: 8px; }
#foothold-legend i { display: inline-block; width: 9px; height: 9px; margin: 0 4px 0 10px; }
#foothold-legend .ramp { width: 60px; background: linear-gradient(to right, #00224e, #3d4d6e,
  #7c7b78, #bcaf6f, #fee838); }
#foothold-panel { display: none; right: 8px; top: 8px; max-width: 380px; max-height: 85%;
  overflow: auto; }
#foothold-panel th { text-align: left; padding-right: 10px; vertical-align: top;
  font-weight: 600; white-space: nowrap; }
#foothold-panel td { font-family: ui-monospace, monospace; font-size: 12px; }
#foothold-panel-close { float: right; border: none; background: none; font-size: 16px;
  cursor: pointer; }
#foothold-error { display: none; left: 8px; top: 40px; color: #a00; font-weight: 600; }
</style>
</head>
<body>
<div id="foothold-info" class="foothold-box">loading...</div>
<div id="foothold-legend" class="foothold-box">
height: low<i class="ramp"></i>high
<i style="background:#d42a1e"></i>patch
<i style="background:#22aa3a"></i>sole
<i style="background:#ffd400;border-radius:50%"></i>contact point
&nbsp; drag: orbit, scroll: zoom, right-drag: pan, click: patch numbers</div>
<div id="foothold-panel" class="foothold-box"><button id="foothold-panel-close"
title="close">&times;</button><b id="foothold-panel-title"></b><table
id="foothold-panel-table"></table></div>
<div id="foothold-error" class="foothold-box"></div>
)html";

/// JSON text that is safe inside a <script> element: "</" never appears (JSON allows "\/").
std::string ScriptSafeJson(const nlohmann::json& value) {
  const std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += "<\\";
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

void WriteHtmlView(const std::filesystem::path& path, const PointCloud& cloud,
                   const nlohmann::json& map) {
  RequireValue(map.is_null() || map.is_object(), "map", map.type_name(),
               "must be a JSON object (or null)");
  if (map.is_object() && map.contains("patches")) {
    RequireValue(map["patches"].is_array(), "map.patches", map["patches"].type_name(),
                 "must be an array of patch objects");
  }
  const internal::ViewPoints view = internal::SelectViewPoints(cloud, kHtmlViewMaxPoints);
  nlohmann::json cloud_info = {{"count", view.points.size()},
                               {"total", view.total},
                               {"stride", view.stride},
                               {"sensor", nullptr}};
  if (cloud.has_viewpoint && cloud.sensor_origin.allFinite()) {
    cloud_info["sensor"] = {cloud.sensor_origin.x(), cloud.sensor_origin.y(),
                            cloud.sensor_origin.z()};
  }
  cloud_info["points"] =
      internal::Base64Encode(view.points.data(), view.points.size() * sizeof(Eigen::Vector3f));

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
  }
  out << kHead;
  out << "<script type=\"application/json\" id=\"foothold-map\">"
      << ScriptSafeJson(map.is_null() ? nlohmann::json::object() : map) << "</script>\n";
  out << "<script type=\"application/json\" id=\"foothold-cloud\">" << ScriptSafeJson(cloud_info)
      << "</script>\n";
  out << "<script>\n" << internal::ThreeMinJs() << "\n</script>\n";
  out << "<script>\n" << internal::OrbitControlsJs() << "\n</script>\n";
  out << "<script>\n" << internal::ViewerJs() << "\n</script>\n";
  out << "</body>\n</html>\n";
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace foothold
