#include "foothold/common/version.h"

namespace foothold {

std::string_view Version() { return FOOTHOLD_VERSION; }

}  // namespace foothold
