// SO(3) through the exponential map: rotation vectors r in R^3 (axis * angle, radians).
//
// Exp(r) = I + alpha [r]x + beta [r]x^2 with theta = |r|, alpha = sin(theta)/theta and
// beta = (1 - cos(theta))/theta^2 (Rodrigues). Near theta = 0 every coefficient is a Taylor
// series, so Exp, its derivative and Log are smooth and accurate to machine precision there.
// Log goes through a unit quaternion (Shepperd's method in Eigen), which stays accurate near
// theta = pi where acos((trace - 1)/2) loses half the digits.
#pragma once

#include <array>

#include <Eigen/Core>

namespace foothold {

/// [v]x, the skew-symmetric matrix with [v]x w = v x w.
Eigen::Matrix3d Hat(const Eigen::Vector3d& v);

/// The rotation matrix of rotation vector `r` (radians). Any finite r is accepted; above
/// |r| = 1e100 the unit-axis form I + sin(theta) [u]x + (1 - cos(theta)) [u]x^2 is used, and a
/// |r| beyond the double range (about 1.8e308) has the angle |r / s| fmod(s, 2 pi), s = max |r_i|.
Eigen::Matrix3d Exp(const Eigen::Vector3d& r);

/// The partial derivatives dExp(r)/dr_i, i = 0, 1, 2, each a 3x3 matrix.
std::array<Eigen::Matrix3d, 3> ExpDerivative(const Eigen::Vector3d& r);

/// The rotation vector of rotation matrix `R`, with |r| in [0, pi]. At |r| = pi, r and -r are the
/// same rotation; which of the two is returned is unspecified. `R` must be a rotation matrix
/// (orthonormal, det +1) to about 1e-9; the result is that of the nearest rotation.
Eigen::Vector3d Log(const Eigen::Matrix3d& R);

/// The rotation vector of the same rotation as `r` with |result| <= pi.
Eigen::Vector3d NormalizeRotationVector(const Eigen::Vector3d& r);

}  // namespace foothold
