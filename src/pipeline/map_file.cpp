#include "foothold/pipeline/map_file.h"

#include <span>
#include <stdexcept>
#include <string>

#include "foothold/common/error.h"
#include "foothold/pipeline/summary.h"
#include "io/file_bytes.h"

namespace foothold {
namespace {

nlohmann::json VectorJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// The map's own fields, which MapFileFromJson leaves out of MapFile::extra.
bool IsMapField(const std::string& key) {
  return key == "foot" || key == "up" || key == "cell_size" || key == "patches";
}

}  // namespace

nlohmann::json MapFileToJson(const PipelineResult& result, const Foot& foot) {
  nlohmann::json map = result.map.ToJson();
  nlohmann::json out;
  out["foot"] = foot.Description();
  out["up"] = map["up"];
  out["cell_size"] = map["cell_size"];
  out["radius"] = result.radius_m;
  out["viewpoint"] = VectorJson(result.viewpoint_W);
  out["seeds"] = result.seeds.size();
  nlohmann::json outcomes = {{"foothold", 0},  {"no_patch", 0},   {"rejected", 0},
                             {"too_steep", 0}, {"no_contact", 0}, {"outranked", 0}};
  for (const SeedResult& s : result.seeds) {
    outcomes[std::string(ToString(s.outcome))] =
        outcomes[std::string(ToString(s.outcome))].get<int>() + 1;
    if (s.outcome == SeedOutcome::kFoothold && !s.map_index.has_value()) {
      outcomes["outranked"] = outcomes["outranked"].get<int>() + 1;
    }
  }
  out["outcomes"] = outcomes;
  const SeedSummary summary = SummarizeSeeds(result);
  nlohmann::json rejections = nlohmann::json::object();
  for (std::size_t r = 1; r < kPatchRejectionCount; ++r) {
    rejections[std::string(ToString(static_cast<PatchRejection>(r)))] = summary.rejections[r];
  }
  out["rejections"] = rejections;
  out["patches"] = std::move(map["patches"]);
  return out;
}

std::string MapFileText(const nlohmann::json& map_file) { return map_file.dump(2) + "\n"; }

std::string MapFileText(const PipelineResult& result, const Foot& foot) {
  return MapFileText(MapFileToJson(result, foot));
}

void WriteMapFile(const std::filesystem::path& path, const nlohmann::json& map_file) {
  const std::string text = MapFileText(map_file);
  internal::WriteFileBytes(path, std::as_bytes(std::span<const char>(text)));
}

void WriteMapFile(const std::filesystem::path& path, const PipelineResult& result,
                  const Foot& foot) {
  WriteMapFile(path, MapFileToJson(result, foot));
}

MapFile MapFileFromJson(const nlohmann::json& json) {
  if (!json.is_object()) ThrowInvalid("map", json.type_name(), "must be an object");
  MapFile file{"", PatchMap::FromJson(json), nlohmann::json::object()};
  if (json.contains("foot")) {
    if (!json["foot"].is_string()) ThrowInvalid("foot", json["foot"].dump(), "must be a string");
    file.foot = json["foot"].get<std::string>();
  }
  for (const auto& [key, value] : json.items()) {
    if (!IsMapField(key)) file.extra[key] = value;
  }
  return file;
}

MapFile ReadMapFile(const std::filesystem::path& path) {
  const std::string text = internal::ReadFileText(path);
  try {
    return MapFileFromJson(nlohmann::json::parse(text));
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError(path.string() + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw ParseError(path.string() + ": " + e.what());
  }
}

}  // namespace foothold
