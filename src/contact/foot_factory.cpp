#include "foothold/contact/foot_factory.h"

#include <string>

#include "contact/internal/size_text.h"
#include "foothold/contact/rectangular_foot.h"
#include "foothold/contact/spherical_foot.h"

namespace foothold {
namespace {

struct FootType {
  std::string_view kind;  // the text before ':'
  std::string_view form;  // what follows it, for messages
  std::unique_ptr<Foot> (*parse)(std::string_view parameters, std::string_view text);
};

template <typename T>
std::unique_ptr<Foot> ParseAs(std::string_view parameters, std::string_view text) {
  return std::make_unique<T>(T::Parse(parameters, text));
}

// One line per foot type.
constexpr FootType kFootTypes[] = {
    {"rect", "LxW", &ParseAs<RectangularFoot>},
    {"sphere", "R", &ParseAs<SphericalFoot>},
};

std::string KnownForms() {
  std::string out;
  for (const FootType& t : kFootTypes) {
    if (!out.empty()) out += " or ";
    out += std::string(t.kind) + ":" + std::string(t.form);
  }
  return out;
}

}  // namespace

std::unique_ptr<Foot> ParseFoot(std::string_view text) {
  const std::size_t colon = text.find(':');
  const std::string_view kind = text.substr(0, colon);
  for (const FootType& t : kFootTypes) {
    if (colon != std::string_view::npos && kind == t.kind) {
      return t.parse(text.substr(colon + 1), text);
    }
  }
  internal::ThrowFootText(text, "must be " + KnownForms() + " (sizes in m)");
}

std::vector<std::string> FootForms() {
  std::vector<std::string> out;
  for (const FootType& t : kFootTypes)
    out.push_back(std::string(t.kind) + ":" + std::string(t.form));
  return out;
}

}  // namespace foothold
