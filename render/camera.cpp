// Camera's matrices and projections (render/scene.hpp), in a file of their
// own because both the scene builder and the OSMesa module
// (render/CMakeLists.txt) need them.
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>  // cross()

#include "render/scene.hpp"

namespace skyherd {

Eigen::Matrix4d Camera::view() const {
  const Vec3 f = (target_m - eye_m).normalized();
  Vec3 s = f.cross(up);
  if (s.norm() < 1e-9) s = f.cross(Vec3::UnitY());
  s.normalize();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye_m);
  m(1, 3) = -u.dot(eye_m);
  m(2, 3) = f.dot(eye_m);
  return m;
}

Eigen::Matrix4d Camera::projection() const {
  const double t = 1.0 / std::tan(deg_to_rad(fov_y_deg) / 2);
  const double aspect = static_cast<double>(width) / height;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (far_m + near_m) / (near_m - far_m);
  p(2, 3) = 2 * far_m * near_m / (near_m - far_m);
  p(3, 2) = -1;
  return p;
}

bool Camera::project(const Vec3& p, double* x_px, double* y_px) const {
  const Eigen::Vector4d c = projection() * view() * Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
  if (c.w() <= 0) return false;
  *x_px = (c.x() / c.w() * 0.5 + 0.5) * width;
  *y_px = (0.5 - c.y() / c.w() * 0.5) * height;
  return true;
}

double Camera::depth(const Vec3& p) const { return (p - eye_m).dot((target_m - eye_m).normalized()); }

double Camera::pixels_per_metre(double depth_m) const {
  return height / (2 * std::tan(deg_to_rad(fov_y_deg) / 2) * std::max(depth_m, 1e-9));
}

}  // namespace skyherd
