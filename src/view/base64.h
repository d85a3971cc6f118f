// Base64 (RFC 4648, standard alphabet, with padding) for the HTML view's binary data.
#pragma once

#include <cstddef>
#include <string>

namespace foothold::internal {

std::string Base64Encode(const void* data, std::size_t size);

}  // namespace foothold::internal
