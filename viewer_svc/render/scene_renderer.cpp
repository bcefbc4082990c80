// SPDX-License-Identifier: MIT
#include "viewer_svc/render/scene_renderer.hpp"

#include <GLES3/gl3.h>

#include <string>

#include "viewer_svc/render/egl_context.hpp"
#include "viewer_svc/render/framebuffer.hpp"
#include "viewer_svc/render/gl_program.hpp"

namespace flightsim::viewer {
namespace {

constexpr const char* mesh_vs = R"(#version 300 es
uniform mat4 u_mvp;
uniform mat4 u_model;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
out vec3 v_normal;
out vec3 v_colour;
void main() {
  v_normal = mat3(u_model) * a_normal;
  v_colour = a_colour;
  gl_Position = u_mvp * vec4(a_position, 1.0);
})";

constexpr const char* mesh_fs = R"(#version 300 es
precision highp float;
uniform vec3 u_light;
uniform float u_opacity;
uniform int u_lit;
uniform float u_ambient;
uniform float u_diffuse;
in vec3 v_normal;
in vec3 v_colour;
out vec4 frag;
void main() {
  vec3 c = v_colour;
  if (u_lit == 1) {
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
    c *= u_ambient + u_diffuse * max(dot(n, u_light), 0.0);
  }
  frag = vec4(c, u_opacity);
})";

constexpr const char* line_vs = R"(#version 300 es
uniform mat4 u_mvp;
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec3 a_colour;
out vec3 v_colour;
void main() {
  v_colour = a_colour;
  gl_Position = u_mvp * vec4(a_position, 1.0);
})";

constexpr const char* line_fs = R"(#version 300 es
precision highp float;
in vec3 v_colour;
out vec4 frag;
void main() { frag = vec4(v_colour, 1.0); })";

void upload(GLuint buffer, GLenum target, const void* data, std::size_t bytes) {
  glBindBuffer(target, buffer);
  glBufferData(target, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
}

}  // namespace

struct SceneRenderer::Gl {
  Gl(int width, int height, int samples)
      : framebuffer(width, height, samples), mesh(mesh_vs, mesh_fs), lines(line_vs, line_fs) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(4, buffers);
  }
  ~Gl() {
    glDeleteBuffers(4, buffers);
    glDeleteVertexArrays(1, &vao);
  }
  Framebuffer framebuffer;
  GlProgram mesh, lines;
  GLuint vao = 0;
  GLuint buffers[4] = {};  // positions, normals, colours, indices
};

SceneRenderer::SceneRenderer(int width, int height, int samples) : gl_(std::make_unique<Gl>(width, height, samples)) {}
SceneRenderer::~SceneRenderer() = default;
int SceneRenderer::width() const noexcept { return gl_->framebuffer.width(); }
int SceneRenderer::height() const noexcept { return gl_->framebuffer.height(); }

void SceneRenderer::render(const SceneFrame& frame, cv::Mat& image) {
  Gl& g = *gl_;
  g.framebuffer.bind();
  glClearColor(frame.background.r, frame.background.g, frame.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  const double aspect = static_cast<double>(g.framebuffer.width()) / g.framebuffer.height();
  const Mat4 view_projection = multiply(projection_matrix(frame.camera, aspect), view_matrix(frame.camera));
  const Mat4 body = pose_matrix(frame.body_position_m, frame.body_attitude);
  const Mat4 identity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const Vec3 l = normalized_or_zero(frame.light_direction);
  glBindVertexArray(g.vao);

  auto draw_mesh = [&](const DrawMesh& m) {
    if (m.indices.empty()) return;
    const Mat4& model = m.inertial ? identity : body;
    const Mat4 mvp = multiply(view_projection, model);
    g.mesh.use();
    glUniformMatrix4fv(g.mesh.uniform("u_mvp"), 1, GL_FALSE, mvp.data());
    glUniformMatrix4fv(g.mesh.uniform("u_model"), 1, GL_FALSE, model.data());
    glUniform3f(g.mesh.uniform("u_light"), static_cast<float>(l[0]), static_cast<float>(l[1]), static_cast<float>(l[2]));
    glUniform1f(g.mesh.uniform("u_opacity"), m.opacity);
    glUniform1i(g.mesh.uniform("u_lit"), m.lit ? 1 : 0);
    glUniform1f(g.mesh.uniform("u_ambient"), shade_ambient);
    glUniform1f(g.mesh.uniform("u_diffuse"), shade_diffuse);
    const std::vector<float>* arrays[3] = {&m.positions, &m.normals, &m.colours};
    for (GLuint a = 0; a < 3; ++a) {
      if (arrays[a]->size() != m.positions.size()) {
        glDisableVertexAttribArray(a);
        glVertexAttrib3f(a, 0.0f, 1.0f, 0.0f);
        continue;
      }
      upload(g.buffers[a], GL_ARRAY_BUFFER, arrays[a]->data(), arrays[a]->size() * sizeof(float));
      glEnableVertexAttribArray(a);
      glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    upload(g.buffers[3], GL_ELEMENT_ARRAY_BUFFER, m.indices.data(), m.indices.size() * sizeof(std::uint32_t));
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT, nullptr);
  };

  for (const DrawMesh& m : frame.meshes) {
    if (m.opacity >= 1.0f) draw_mesh(m);
  }
  g.lines.use();
  for (const LineSet& s : frame.lines) {
    if (s.positions.empty()) continue;
    const Mat4 mvp = multiply(view_projection, s.inertial ? identity : body);
    glUniformMatrix4fv(g.lines.uniform("u_mvp"), 1, GL_FALSE, mvp.data());
    glDisableVertexAttribArray(1);
    upload(g.buffers[0], GL_ARRAY_BUFFER, s.positions.data(), s.positions.size() * sizeof(float));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    upload(g.buffers[2], GL_ARRAY_BUFFER, s.colours.data(), s.colours.size() * sizeof(float));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(s.positions.size() / 3));
  }
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (const DrawMesh& m : frame.meshes) {
    if (m.opacity < 1.0f) draw_mesh(m);
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) throw RenderError("GL: drawing failed (error " + std::to_string(error) + ")");
  g.framebuffer.read_bgr(image);
}

}  // namespace flightsim::viewer
