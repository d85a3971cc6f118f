#include "support/type_cases.h"

namespace foothold::test {

std::vector<TypeCase> FootholdScaleTypeCases() {
  return {
      {"elliptic", SurfaceType::kEllipticParaboloid, {2.0, 5.0}, Boundary::Ellipse(0.1, 0.08)},
      {"hyperbolic", SurfaceType::kHyperbolicParaboloid, {-3.0, 4.0}, Boundary::Ellipse(0.1, 0.1)},
      {"cylindric", SurfaceType::kCylindricParaboloid, {0.0, 6.0}, Boundary::Rectangle(0.1, 0.08)},
      {"circular", SurfaceType::kCircularParaboloid, {4.0, 4.0}, Boundary::Circle(0.1)},
      {"plane circle", SurfaceType::kPlane, {0.0, 0.0}, Boundary::Circle(0.1)},
      {"plane ellipse", SurfaceType::kPlane, {0.0, 0.0}, Boundary::Ellipse(0.12, 0.07)},
      {"plane rectangle", SurfaceType::kPlane, {0.0, 0.0}, Boundary::Rectangle(0.1, 0.06)},
      {"plane quad", SurfaceType::kPlane, {0.0, 0.0}, Boundary::Quad(0.1, 0.08, 0.12, 0.09, 0.6)},
      {"sphere", SurfaceType::kSphere, {-9.5, -9.5}, Boundary::Circle(0.1)},
      {"cylinder", SurfaceType::kCylinder, {0.0, -9.5}, Boundary::Rectangle(0.1, 0.1)},
  };
}

}  // namespace foothold::test
