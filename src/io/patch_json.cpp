#include "foothold/io/patch_json.h"

#include <span>
#include <stdexcept>
#include <string>

#include "common/json_fields.h"
#include "foothold/common/error.h"
#include "foothold/patch/patch_json.h"
#include "io/file_bytes.h"

namespace foothold {
namespace {

using nlohmann::json;

[[noreturn]] void ThrowParse(std::string_view source, const std::string& message) {
  throw ParseError(std::string(source) + ": " + message);
}

}  // namespace

json PatchRecordToJson(const PatchRecord& record) {
  json out = PatchToJson(record.patch);
  if (record.extra.is_null()) return out;
  if (!record.extra.is_object())
    ThrowInvalid("extra", internal::ShowJson(record.extra), "must be a JSON object");
  for (const auto& [key, value] : record.extra.items()) {
    if (IsPatchField(key))
      ThrowInvalid("extra." + key, internal::ShowJson(value), "is a patch field, not extra");
    out[key] = value;
  }
  return out;
}

PatchRecord PatchRecordFromJson(const json& j, std::string_view path) {
  PatchRecord record{PatchFromJson(j, path), json::object()};
  for (const auto& [key, value] : j.items()) {
    if (!IsPatchField(key)) record.extra[key] = value;
  }
  return record;
}

PatchFile ParsePatches(std::string_view text, std::string_view source) {
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    ThrowParse(source, "malformed JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const json::exception& e) {
    // E.g. a number too large for a double (out_of_range.406), which has no byte position.
    ThrowParse(source, std::string("invalid JSON: ") + e.what());
  }
  PatchFile file;
  try {
    if (root.is_array()) {
      for (std::size_t i = 0; i < root.size(); ++i) {
        file.patches.push_back(PatchRecordFromJson(root[i], internal::JsonIndex("", i)));
      }
    } else if (root.is_object() && root.contains("patches")) {
      const json& patches = root["patches"];
      if (!patches.is_array()) {
        ThrowInvalid("patches", internal::ShowJson(patches), "must be an array of patches");
      }
      for (std::size_t i = 0; i < patches.size(); ++i) {
        file.patches.push_back(PatchRecordFromJson(patches[i], internal::JsonIndex("patches", i)));
      }
      for (const auto& [key, value] : root.items()) {
        if (key != "patches") file.extra[key] = value;
      }
    } else if (root.is_object()) {
      file.patches.push_back(PatchRecordFromJson(root, ""));
    } else {
      ThrowInvalid("the top level", internal::ShowJson(root),
                   "must be a patch object, an array of patches or {\"patches\": [...]}");
    }
  } catch (const std::invalid_argument& e) {
    ThrowParse(source, e.what());
  }
  return file;
}

PatchFile ReadPatches(const std::filesystem::path& path) {
  return ParsePatches(internal::ReadFileText(path), path.string());
}

std::string FormatPatches(const PatchFile& file) {
  json root = json::object();
  if (!file.extra.is_null()) {
    if (!file.extra.is_object())
      ThrowInvalid("PatchFile.extra", internal::ShowJson(file.extra), "must be a JSON object");
    for (const auto& [key, value] : file.extra.items()) {
      if (key == "patches")
        ThrowInvalid("PatchFile.extra.patches", internal::ShowJson(value),
                     "is reserved for the patches");
      root[key] = value;
    }
  }
  json patches = json::array();
  for (std::size_t i = 0; i < file.patches.size(); ++i) {
    try {
      patches.push_back(PatchRecordToJson(file.patches[i]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(internal::JsonIndex("patches", i) + ": " + e.what());
    }
  }
  root["patches"] = std::move(patches);
  return root.dump(2) + "\n";
}

void WritePatches(const std::filesystem::path& path, const PatchFile& file) {
  const std::string text = FormatPatches(file);
  internal::WriteFileBytes(path, std::as_bytes(std::span<const char>(text)));
}

}  // namespace foothold
