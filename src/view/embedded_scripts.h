// The scripts inlined into the HTML view, embedded into the library at build time by
// cmake/EmbedFile.cmake (see CMakeLists.txt).
#pragma once

#include <cstddef>
#include <string_view>

namespace foothold::internal {

extern const unsigned char kThreeMinJs[];
extern const std::size_t kThreeMinJsSize;
extern const unsigned char kOrbitControlsJs[];
extern const std::size_t kOrbitControlsJsSize;
extern const unsigned char kViewerJs[];
extern const std::size_t kViewerJsSize;

/// three.js r147, build/three.min.js (defines the global THREE).
inline std::string_view ThreeMinJs() {
  return {reinterpret_cast<const char*>(kThreeMinJs), kThreeMinJsSize};
}
/// three.js r147, examples/js/controls/OrbitControls.js (defines THREE.OrbitControls).
inline std::string_view OrbitControlsJs() {
  return {reinterpret_cast<const char*>(kOrbitControlsJs), kOrbitControlsJsSize};
}
/// src/view/viewer.js, foothold's page script.
inline std::string_view ViewerJs() {
  return {reinterpret_cast<const char*>(kViewerJs), kViewerJsSize};
}

}  // namespace foothold::internal
