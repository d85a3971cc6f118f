// libFuzzer target: the patch JSON reader (io/patch_json.h) on arbitrary text. It must read it
// or throw foothold::ParseError; patches it reads must be written and read back bit for bit,
// with their extra fields.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "foothold/common/error.h"
#include "foothold/io/patch_json.h"
#include "fuzz_input.h"

namespace {

bool SamePatch(const foothold::Patch& a, const foothold::Patch& b) {
  return a.surface() == b.surface() && a.boundary() == b.boundary() && a.k() == b.k() &&
         a.pose().r() == b.pose().r() && a.pose().t() == b.pose().t();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using foothold::fuzz::Check;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  foothold::PatchFile file;
  try {
    file = foothold::ParsePatches(text, "fuzz.json");
  } catch (const foothold::ParseError&) {
    return 0;
  }
  foothold::PatchFile round_trip = file;
  if (round_trip.extra.is_null()) round_trip.extra = nlohmann::json::object();
  std::string formatted;
  try {
    formatted = foothold::FormatPatches(round_trip);
  } catch (const std::invalid_argument&) {
    // Documented: a file whose top level holds "patches" inside extra, or a record whose extra
    // holds a patch field, cannot be formatted. The reader never produces those.
    Check(false);
  }
  const foothold::PatchFile back = foothold::ParsePatches(formatted, "fuzz-round-trip.json");
  Check(back.patches.size() == file.patches.size());
  for (std::size_t i = 0; i < file.patches.size(); ++i) {
    Check(SamePatch(back.patches[i].patch, file.patches[i].patch));
    Check(back.patches[i].extra == file.patches[i].extra);
  }
  Check(back.extra == round_trip.extra);
  return 0;
}
