// SPDX-License-Identifier: MIT
// The whole rendering path (marching cubes -> GLES 3 on EGL, headless -> read-back) against an
// independent reference: a CPU ray-cast of the exact isosurface of an analytic vortex ring
// (a torus, vortex_ring.hpp) with the same camera and shading formula. The two differ only by
// the lattice (facets, gradient normals) and rasterisation at the silhouette; PSNR >= 40 dB
// is the stated bound (measured 49.7 dB on llvmpipe; 32 dB on a 24-point lattice).
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "viewer_svc/render/egl_context.hpp"
#include "viewer_svc/render/overlay.hpp"
#include "viewer_svc/render/scene_renderer.hpp"
#include "viewer_svc/src/iso_surface.hpp"
#include "viewer_svc/src/vortex_ring.hpp"

namespace flightsim::viewer {
namespace {

constexpr int width = 320, height = 240;

struct RingCase {
  VortexRing ring{{0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 1.0, 0.25, 6.0};
  double iso = 0.0, tube = 0.0;
  ColourRange range{-0.8f, 0.8f};  // coloured by y
  Camera camera;
  RingCase() {
    iso = 0.5 * ring.speed_at_rho(1.1209 * ring.core_radius_m);
    tube = ring.outer_rho_of_speed(iso);
    camera.eye = {2.4, 2.0, 3.2};
    camera.target = {0.0, 0.0, 0.0};
    camera.near_m = 0.1;
    camera.far_m = 20.0;
  }
};

SceneFrame ring_frame(const RingCase& c, int n) {
  Lattice lattice;
  const float half = static_cast<float>(c.ring.ring_radius_m + c.tube + 0.15);
  const float half_y = static_cast<float>(c.tube + 0.15);
  lattice.geometry.dims = {n, n * 3 / 8, n};
  lattice.geometry.origin_m = {-half, -half_y, -half};
  lattice.geometry.spacing_m = {2 * half / (n - 1), 2 * half_y / (n * 3 / 8 - 1), 2 * half / (n - 1)};
  sample_vortex_ring(c.ring, lattice);
  auto& y = lattice.get_or_add("y");
  for (int k = 0; k < lattice.geometry.dims[2]; ++k)
    for (int j = 0; j < lattice.geometry.dims[1]; ++j)
      for (int i = 0; i < lattice.geometry.dims[0]; ++i) y[lattice.geometry.index(i, j, k)] = lattice.geometry.position(i, j, k)[1];
  const IsoMesh iso = extract_isosurface(lattice.geometry, lattice.find("speed"), static_cast<float>(c.iso), lattice.find("y"));
  SceneFrame frame;
  frame.camera = c.camera;
  DrawMesh mesh;
  mesh.positions = iso.positions;
  mesh.normals = iso.normals;
  mesh.indices = iso.indices;
  for (float v : iso.colour_values) {
    const Rgb rgb = colour_map(v, c.range);
    mesh.colours.insert(mesh.colours.end(), {rgb.r, rgb.g, rgb.b});
  }
  frame.meshes.push_back(std::move(mesh));
  return frame;
}

// Exact surface: rho(p) = tube. First hit by marching (step << tube) and bisection.
cv::Mat ray_cast(const RingCase& c, const SceneFrame& frame) {
  cv::Mat image(height, width, CV_8UC3);
  const Camera& cam = c.camera;
  const Vec3 f = normalized_or_zero(cam.target - cam.eye), s = normalized_or_zero(cross(f, cam.up)), u = cross(s, f);
  const double t_half = std::tan(0.5 * cam.fovy_rad), aspect = static_cast<double>(width) / height;
  const Vec3 l = normalized_or_zero(frame.light_direction);
  auto inside = [&](const Vec3& p) {
    double rho = 0.0;
    Vec3 swirl{};
    c.ring.core_frame(p, rho, swirl);
    return rho < c.tube;
  };
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      const double nx = 2.0 * (px + 0.5) / width - 1.0, ny = 1.0 - 2.0 * (py + 0.5) / height;
      const Vec3 dir = normalized_or_zero(f + (nx * t_half * aspect) * s + (ny * t_half) * u);
      Rgb colour = frame.background;
      // March only inside the bounding sphere |p - centre| < ring radius + tube.
      const Vec3 oc = cam.eye - c.ring.centre;
      const double b = dot(oc, dir), bound = c.ring.ring_radius_m + c.tube + 0.01;
      const double disc = b * b - (dot(oc, oc) - bound * bound);
      const double t_end = disc > 0.0 ? -b + std::sqrt(disc) : -1.0;
      const double step = 0.004;
      for (double t = disc > 0.0 ? std::max(cam.near_m, -b - std::sqrt(disc)) : 1.0; t < t_end; t += step) {
        if (!inside(cam.eye + t * dir)) continue;
        double lo = t - step, hi = t;
        for (int it = 0; it < 40; ++it) {
          const double mid = 0.5 * (lo + hi);
          (inside(cam.eye + mid * dir) ? hi : lo) = mid;
        }
        const Vec3 p = cam.eye + hi * dir;
        const Vec3 r = p - c.ring.centre;
        Vec3 in_plane = r - dot(r, c.ring.axis) * c.ring.axis;
        Vec3 n = normalized_or_zero(p - c.ring.ring_radius_m * normalized_or_zero(in_plane));  // out of the tube
        if (dot(n, dir) > 0.0) n = -1.0 * n;
        const Rgb base = colour_map(static_cast<float>(p[1]), c.range);
        const double k = shade_ambient + shade_diffuse * std::max(0.0, dot(n, l));
        colour = {static_cast<float>(base.r * k), static_cast<float>(base.g * k), static_cast<float>(base.b * k)};
        break;
      }
      auto byte = [](float v) { return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
      image.at<cv::Vec3b>(py, px) = {byte(colour.b), byte(colour.g), byte(colour.r)};
    }
  return image;
}

TEST(ViewerRenderVortexRing, GlFrameMatchesRayCastOfExactTorusAbove40dB) {
  EglContext context;
  std::printf("EGL %s: %s\n", context.platform_name().c_str(), context.description().c_str());
  SceneRenderer renderer(width, height);
  const RingCase c;
  const SceneFrame frame = ring_frame(c, 96);
  cv::Mat gl_image;
  renderer.render(frame, gl_image);
  const cv::Mat reference = ray_cast(c, frame);
  const double psnr = cv::PSNR(gl_image, reference);
  // Silhouettes: pixels that are not background in each image.
  const cv::Vec3b bg = reference.at<cv::Vec3b>(0, 0);
  int both = 0, either = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool a = gl_image.at<cv::Vec3b>(y, x) != bg, b = reference.at<cv::Vec3b>(y, x) != bg;
      both += a && b;
      either += a || b;
    }
  const double iou = static_cast<double>(both) / either;
  std::printf("vortex ring 96 lattice: PSNR %.2f dB, silhouette IoU %.4f, ring pixels %d\n", psnr, iou, both);
  if (const char* dir = std::getenv("FLIGHTSIM_VIEWER_TEST_IMAGES")) {
    cv::imwrite(std::string(dir) + "/ring_gl.png", gl_image);
    cv::imwrite(std::string(dir) + "/ring_reference.png", reference);
  }
  EXPECT_GT(both, width * height / 10);  // the ring fills a good part of the frame
  EXPECT_GT(iou, 0.98);
  EXPECT_GT(psnr, 40.0);
}

TEST(ViewerRenderVortexRing, CoarserLatticeIsFartherFromTheExactSurface) {
  EglContext context;
  SceneRenderer renderer(width, height);
  const RingCase c;
  const cv::Mat reference = ray_cast(c, ring_frame(c, 96));
  cv::Mat coarse, fine;
  renderer.render(ring_frame(c, 24), coarse);
  renderer.render(ring_frame(c, 96), fine);
  const double psnr_coarse = cv::PSNR(coarse, reference), psnr_fine = cv::PSNR(fine, reference);
  std::printf("PSNR lattice 24: %.2f dB, 96: %.2f dB\n", psnr_coarse, psnr_fine);
  EXPECT_GT(psnr_fine, psnr_coarse + 3.0);
}

TEST(ViewerRenderVortexRing, SameFrameRendersToIdenticalPixelsAndOverlaysDraw) {
  EglContext context;
  SceneRenderer renderer(width, height);
  const RingCase c;
  SceneFrame frame = ring_frame(c, 48);
  cv::Mat a, b;
  renderer.render(frame, a);
  renderer.render(frame, b);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  frame.hud_lines = {"t 1.00 s", "alt 10.0 m"};
  frame.colour_bars = {{"y [m]", c.range}};
  StripChart chart{"attitude", "deg", 0.0, 1.0, {{"roll", {1, 0, 0}, {0.0, 0.5, 1.0}, {0.0, 2.0, 1.0}}}};
  frame.charts = {chart};
  cv::Mat with_overlays = a.clone();
  draw_overlays(frame, with_overlays);
  EXPECT_GT(cv::norm(with_overlays, a, cv::NORM_L1), 1000.0);
}

// The EGL device platform (EGL_EXT_platform_device: how vendor drivers such as NVIDIA's run
// headless) renders here through Mesa's software device, to the same pixels as surfaceless.
TEST(ViewerRenderVortexRing, DevicePlatformRendersTheSameFrameAsSurfaceless) {
  const RingCase c;
  const SceneFrame frame = ring_frame(c, 48);
  cv::Mat by_platform[2];
  const EglPlatform platforms[2] = {EglPlatform::surfaceless, EglPlatform::device};
  for (int k = 0; k < 2; ++k) {
    EglContext context(platforms[k]);
    std::printf("EGL %s: %s\n", context.platform_name().c_str(), context.description().c_str());
    SceneRenderer renderer(width, height);
    renderer.render(frame, by_platform[k]);
  }
  ASSERT_EQ(by_platform[0].size(), by_platform[1].size());
  EXPECT_EQ(cv::norm(by_platform[0], by_platform[1], cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(by_platform[1], cv::NORM_L1), 0.0);
}

}  // namespace
}  // namespace flightsim::viewer
