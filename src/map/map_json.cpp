#include "foothold/map/map_json.h"

#include <string>

#include "common/json_fields.h"
#include "foothold/common/error.h"
#include "foothold/contact/contact_json.h"
#include "foothold/fitting/fit_json.h"
#include "foothold/patch/patch_json.h"

namespace foothold {
namespace {

using internal::JsonField;
using internal::RequireJsonField;

// The fields MapPatchToJson writes itself besides the patch's and the fit summary's.
constexpr const char* kMapFields[] = {"contained",   "yaw_intervals", "contact",
                                      "slope",       "noise_sigma",   "footprint",
                                      "score_terms", "score",         "foothold"};

// A field written from MapPatch's typed members other than the patch.
bool IsTypedField(const std::string& key) {
  for (const char* f : kMapFields) {
    if (key == f) return true;
  }
  return IsFitSummaryField(key);
}

}  // namespace

nlohmann::json ScoreTermsToJson(const FootholdScore& s) {
  return {{"positive_residual", s.positive_residual},
          {"stability", s.stability},
          {"slope", s.slope},
          {"fit", s.fit}};
}

FootholdScore ScoreTermsFromJson(const nlohmann::json& json, double score, std::string_view path) {
  const auto factor = [&](const char* key) {
    return internal::JsonNumber(RequireJsonField(json, key, path), JsonField(path, key));
  };
  FootholdScore s;
  s.positive_residual = factor("positive_residual");
  s.stability = factor("stability");
  s.slope = factor("slope");
  s.fit = factor("fit");
  s.score = score;
  return s;
}

nlohmann::json MapPatchToJson(const MapPatch& p) {
  nlohmann::json j = PatchToJson(p.patch);
  if (!p.extra.is_null() && !p.extra.is_object()) {
    ThrowInvalid("extra", internal::ShowJson(p.extra), "must be an object");
  }
  if (p.extra.is_object()) {
    for (const auto& [key, value] : p.extra.items()) {
      if (IsPatchField(key) || IsTypedField(key)) {
        ThrowInvalid("extra." + key, internal::ShowJson(value),
                     "is a field foothold writes itself");
      }
      j[key] = value;
    }
  }
  if (p.fit) {
    const nlohmann::json fit = FitSummaryToJson(*p.fit);
    for (const auto& [key, value] : fit.items()) j[key] = value;
  }
  if (p.contact) {
    j["contained"] = p.contact->contained;
    j["yaw_intervals"] = YawIntervalsToJson(p.contact->yaw_intervals);
    if (!p.contact->contact) {
      ThrowInvalid("contact.contact", "(none)", "a map entry's contact analysis has a contact");
    }
    j["contact"] = ContactToJson(*p.contact->contact);
  }
  if (p.slope_rad) j["slope"] = *p.slope_rad;
  if (p.score_terms) j["score_terms"] = ScoreTermsToJson(*p.score_terms);
  if (p.noise_sigma_m) j["noise_sigma"] = *p.noise_sigma_m;
  if (p.footprint) j["footprint"] = FootprintCheckToJson(*p.footprint);
  j["score"] = p.score;
  j["foothold"] = {{"p", internal::JsonArray(p.p_W)},
                   {"heading", internal::JsonArray(p.heading_W)}};
  return j;
}

MapPatch MapPatchFromJson(const nlohmann::json& json, std::string_view path) {
  MapPatch p{PatchFromJson(json, path)};
  const auto at = [&](const char* key) { return JsonField(path, key); };
  p.score = internal::JsonNumber(RequireJsonField(json, "score", path), at("score"));
  const nlohmann::json& foothold = RequireJsonField(json, "foothold", path);
  p.p_W = internal::JsonVector3(RequireJsonField(foothold, "p", at("foothold")),
                                JsonField(at("foothold"), "p"));
  p.heading_W = internal::JsonVector3(RequireJsonField(foothold, "heading", at("foothold")),
                                      JsonField(at("foothold"), "heading"));
  bool has_fit = false;
  for (const auto& [key, value] : json.items()) has_fit = has_fit || IsFitSummaryField(key);
  if (has_fit) p.fit = FitSummaryFromJson(json, path);
  if (json.contains("contact") || json.contains("contained") || json.contains("yaw_intervals")) {
    ContactAnalysis analysis;
    analysis.contained =
        internal::JsonBool(RequireJsonField(json, "contained", path), at("contained"));
    analysis.yaw_intervals =
        YawIntervalsFromJson(RequireJsonField(json, "yaw_intervals", path), at("yaw_intervals"));
    const nlohmann::json& contact = RequireJsonField(json, "contact", path);
    if (!contact.is_object()) {
      ThrowInvalid(at("contact"), internal::ShowJson(contact),
                   "must be a contact object (a foothold has a contact)");
    }
    analysis.contact = ContactFromJson(contact, at("contact"));
    p.contact = std::move(analysis);
  }
  if (json.contains("slope")) p.slope_rad = internal::JsonNumber(json["slope"], at("slope"));
  if (json.contains("noise_sigma")) {
    p.noise_sigma_m = internal::JsonNumber(json["noise_sigma"], at("noise_sigma"));
  }
  if (json.contains("footprint")) {
    p.footprint = FootprintCheckFromJson(json["footprint"], at("footprint"));
  }
  if (json.contains("score_terms")) {
    p.score_terms = ScoreTermsFromJson(json["score_terms"], p.score, at("score_terms"));
  }
  for (const auto& [key, value] : json.items()) {
    if (!IsPatchField(key) && !IsTypedField(key)) p.extra[key] = value;
  }
  return p;
}

}  // namespace foothold
