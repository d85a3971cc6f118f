#include "foothold/fitting/fit_json.h"

#include <array>

#include "common/enum_text.h"
#include "common/json_fields.h"
#include "foothold/common/error.h"
#include "foothold/patch/patch_json.h"

namespace foothold {
namespace {

using internal::JsonField;
using internal::NumberOrNull;
using internal::RequireJsonField;

constexpr std::array<const char*, 10> kSummaryFields = {
    "seed",       "num_points", "valid",      "residual",   "coverage", "curvature_extent",
    "fit_status", "iterations", "covariance", "rejected_by"};

nlohmann::json CovarianceJson(const std::optional<Eigen::Matrix<double, 8, 8>>& covariance) {
  if (!covariance) return nullptr;
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 8; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 8; ++j) row.push_back(NumberOrNull((*covariance)(i, j)));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::optional<Eigen::Matrix<double, 8, 8>> CovarianceFromJson(const nlohmann::json& json,
                                                              const std::string& field) {
  if (json.is_null()) return std::nullopt;
  if (!json.is_array() || json.size() != 8) {
    ThrowInvalid(field, internal::ShowJson(json), "must be null or 8 rows of 8 numbers");
  }
  Eigen::Matrix<double, 8, 8> c;
  for (std::size_t i = 0; i < 8; ++i) {
    const std::string row_field = internal::JsonIndex(field, i);
    const nlohmann::json& row = json[i];
    if (!row.is_array() || row.size() != 8) {
      ThrowInvalid(row_field, internal::ShowJson(row), "must be a row of 8 numbers");
    }
    for (std::size_t j = 0; j < 8; ++j) {
      c(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          internal::JsonNumberOrNaN(row[j], internal::JsonIndex(row_field, j));
    }
  }
  return c;
}

}  // namespace

nlohmann::json FitSummaryToJson(const FitSummary& s) {
  nlohmann::json out = nlohmann::json::object();
  out["seed"] = internal::JsonArray(s.seed_W);
  out["num_points"] = s.num_points;
  out["valid"] = s.accepted();
  out["residual"] = NumberOrNull(s.rms_distance_m);
  out["coverage"] = NumberOrNull(s.coverage);
  out["curvature_extent"] = NumberOrNull(s.curvature_extent);
  out["fit_status"] = std::string(ToString(s.status));
  out["iterations"] = s.iterations;
  out["covariance"] = CovarianceJson(s.covariance);
  if (!s.accepted()) {
    out["rejected_by"] = {{"test", std::string(ToString(s.rejection))},
                          {"value", NumberOrNull(s.rejected_value)},
                          {"threshold", NumberOrNull(s.rejected_threshold)},
                          {"message", s.message}};
  }
  return out;
}

FitSummary FitSummaryFromJson(const nlohmann::json& json, std::string_view path) {
  const auto field = [&](const char* key) { return RequireJsonField(json, key, path); };
  FitSummary s;
  s.seed_W = internal::JsonVector3(field("seed"), JsonField(path, "seed"));
  s.num_points = internal::JsonCount(field("num_points"), JsonField(path, "num_points"));
  const bool valid = internal::JsonBool(field("valid"), JsonField(path, "valid"));
  s.rms_distance_m = internal::JsonNumberOrNaN(field("residual"), JsonField(path, "residual"));
  s.coverage = internal::JsonNumberOrNaN(field("coverage"), JsonField(path, "coverage"));
  s.curvature_extent =
      internal::JsonNumberOrNaN(field("curvature_extent"), JsonField(path, "curvature_extent"));
  s.status = internal::EnumFromText<FitStatus>(
      internal::JsonString(field("fit_status"), JsonField(path, "fit_status")), kFitStatusCount,
      JsonField(path, "fit_status"));
  const nlohmann::json& iterations = field("iterations");
  if (!iterations.is_number_integer()) {
    ThrowInvalid(JsonField(path, "iterations"), internal::ShowJson(iterations),
                 "must be an integer");
  }
  s.iterations = iterations.get<int>();
  s.covariance = CovarianceFromJson(field("covariance"), JsonField(path, "covariance"));
  const bool has_rejection = json.contains("rejected_by");
  if (has_rejection == valid) {
    ThrowInvalid(JsonField(path, "rejected_by"), has_rejection ? "present" : "(missing)",
                 "a fit has \"rejected_by\" exactly when it is not valid");
  }
  if (has_rejection) {
    const std::string at = JsonField(path, "rejected_by");
    const nlohmann::json& r = json["rejected_by"];
    const std::string test_field = JsonField(at, "test");
    s.rejection = internal::EnumFromText<PatchRejection>(
        internal::JsonString(RequireJsonField(r, "test", at), test_field), kPatchRejectionCount,
        test_field);
    if (s.rejection == PatchRejection::kNone) {
      ThrowInvalid(test_field, "\"none\"", "a rejected fit names the test it failed");
    }
    s.rejected_value =
        internal::JsonNumberOrNaN(RequireJsonField(r, "value", at), JsonField(at, "value"));
    s.rejected_threshold =
        internal::JsonNumberOrNaN(RequireJsonField(r, "threshold", at), JsonField(at, "threshold"));
    s.message = internal::JsonString(RequireJsonField(r, "message", at), JsonField(at, "message"));
  }
  return s;
}

bool IsFitSummaryField(const std::string& key) {
  for (const char* f : kSummaryFields) {
    if (key == f) return true;
  }
  return false;
}

nlohmann::json SeedFitToJson(const SeedFit& seed_fit) {
  nlohmann::json out =
      seed_fit.fit.patch.has_value() ? PatchToJson(*seed_fit.fit.patch) : nlohmann::json::object();
  const nlohmann::json summary = FitSummaryToJson(SummarizeFit(seed_fit));
  for (const auto& [key, value] : summary.items()) out[key] = value;
  return out;
}

nlohmann::json FitDocumentToJson(std::string_view cloud, std::optional<double> radius_m,
                                 const Eigen::Vector3d& viewpoint_W,
                                 std::span<const SeedFit> fits) {
  nlohmann::json out;
  out["cloud"] = std::string(cloud);
  out["radius"] = radius_m ? nlohmann::json(*radius_m) : nlohmann::json(nullptr);
  out["viewpoint"] = internal::JsonArray(viewpoint_W);
  out["patches"] = nlohmann::json::array();
  out["failed"] = nlohmann::json::array();
  for (const SeedFit& f : fits) {
    (f.fit.patch.has_value() ? out["patches"] : out["failed"]).push_back(SeedFitToJson(f));
  }
  return out;
}

}  // namespace foothold
