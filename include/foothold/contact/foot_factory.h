// Feet from their text form, "<kind>:<parameters>" (sizes in m):
//   rect:LxW     a flat rectangular sole of length L and width W, e.g. "rect:0.20x0.10"
//   sphere:R     a spherical foot of radius R, e.g. "sphere:0.05"
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/contact/foot.h"

namespace foothold {

/// A foot from its text form.
/// @throws std::invalid_argument naming the text and the rule for an unknown kind, bad syntax,
///     or a size that is not a finite length > 0.
std::unique_ptr<Foot> ParseFoot(std::string_view text);

/// The known forms, one per foot type, e.g. "rect:LxW".
std::vector<std::string> FootForms();

}  // namespace foothold
