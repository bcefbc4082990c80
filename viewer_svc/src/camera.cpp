// SPDX-License-Identifier: MIT
#include "viewer_svc/src/camera.hpp"

namespace flightsim::viewer {

Camera follow_camera(CameraMode mode, const Vec3& position, const Quat& attitude, double distance_m) {
  Vec3 heading = rotate(attitude, {1.0, 0.0, 0.0});
  heading[1] = 0.0;
  heading = norm(heading) > 1e-6 ? normalized_or_zero(heading) : Vec3{1.0, 0.0, 0.0};  // nose straight up: keep x
  const Vec3 up{0.0, 1.0, 0.0};
  const Vec3 starboard = cross(heading, up);
  Camera c;
  c.target = position;
  c.near_m = 0.02 * distance_m;
  c.far_m = 100.0 * distance_m;
  switch (mode) {
    case CameraMode::chase: c.eye = position - 0.85 * distance_m * heading + 0.45 * distance_m * up + 0.25 * distance_m * starboard; break;
    case CameraMode::side: c.eye = position - distance_m * starboard + 0.1 * distance_m * up; break;
    case CameraMode::top:
      c.eye = position + distance_m * up;
      c.up = heading;
      break;
  }
  return c;
}

Mat4 view_matrix(const Camera& c) {
  const Vec3 f = normalized_or_zero(c.target - c.eye);
  const Vec3 s = normalized_or_zero(cross(f, c.up));
  const Vec3 u = cross(s, f);
  auto F = [](double v) { return static_cast<float>(v); };
  return {F(s[0]), F(u[0]), F(-f[0]), 0.0f, F(s[1]), F(u[1]), F(-f[1]), 0.0f, F(s[2]), F(u[2]), F(-f[2]), 0.0f,
          F(-dot(s, c.eye)), F(-dot(u, c.eye)), F(dot(f, c.eye)), 1.0f};
}

Mat4 projection_matrix(const Camera& c, double aspect) {
  const double t = 1.0 / std::tan(0.5 * c.fovy_rad);
  const double n = c.near_m, f = c.far_m;
  Mat4 m{};
  m[0] = static_cast<float>(t / aspect);
  m[5] = static_cast<float>(t);
  m[10] = static_cast<float>((f + n) / (n - f));
  m[11] = -1.0f;
  m[14] = static_cast<float>(2.0 * f * n / (n - f));
  return m;
}

}  // namespace flightsim::viewer
