#include "render/osmesa_backend.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "render/font.hpp"
#include "render/render_error.hpp"

namespace skyherd {

namespace {

// Sphere impostors: one quad per sphere, perpendicular to the ray from the
// eye to the centre and just big enough to hold the sphere's silhouette
// (a cone of half-angle asin(r/d)). The fragment shader intersects the view
// ray with the sphere, shades the hit and writes its true depth.
const char* kSphereVS = R"(#version 330 core
layout(location = 0) in vec4 center_radius;
layout(location = 1) in vec4 color;
uniform mat4 u_view;
uniform mat4 u_proj;
out vec3 v_pos;
flat out vec3 v_center;
flat out float v_radius;
flat out vec4 v_color;
void main() {
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  vec3 c = (u_view * vec4(center_radius.xyz, 1.0)).xyz;
  float r = center_radius.w;
  float d = length(c);
  v_center = c;
  v_radius = r;
  v_color = color;
  if (d <= r * 1.001) {  // eye inside the sphere: not drawn
    v_pos = vec3(0.0);
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  vec3 dir = c / d;
  vec3 up0 = abs(dir.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 rx = normalize(cross(up0, dir));
  vec3 ry = cross(dir, rx);
  float dq = d - r;
  float s = r * dq / sqrt(d * d - r * r) * 1.02;
  vec3 p = dir * dq + (rx * corner.x + ry * corner.y) * s;
  v_pos = p;
  gl_Position = u_proj * vec4(p, 1.0);
}
)";

const char* kSphereFS = R"(#version 330 core
in vec3 v_pos;
flat in vec3 v_center;
flat in float v_radius;
flat in vec4 v_color;
uniform mat4 u_proj;
uniform int u_shell;
out vec4 frag;
void main() {
  vec3 rd = normalize(v_pos);
  float b = dot(rd, v_center);
  vec3 q = v_center - rd * b;          // closest point of the ray to the centre
  float h2 = v_radius * v_radius - dot(q, q);
  if (h2 < 0.0) discard;
  float t = b - sqrt(h2);
  vec3 hit = rd * t;
  vec3 n = (hit - v_center) / v_radius;
  vec4 clip = u_proj * vec4(hit, 1.0);
  gl_FragDepth = clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
  float ndv = max(dot(n, -rd), 0.0);
  if (u_shell != 0) {
    float rim = 1.0 - ndv;
    frag = vec4(v_color.rgb, v_color.a * (0.35 + 0.65 * rim * rim));
    return;
  }
  vec3 light = normalize(vec3(-0.35, 0.55, 0.75));
  float diff = max(dot(n, light), 0.0);
  vec3 hv = normalize(light - rd);
  float spec = pow(max(dot(n, hv), 0.0), 40.0);
  vec3 col = v_color.rgb * (0.38 + 0.62 * diff) * (0.8 + 0.2 * ndv) + vec3(0.22 * spec);
  frag = vec4(col, 1.0);
}
)";

const char* kLineVS = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec4 color;
uniform mat4 u_view;
uniform mat4 u_proj;
out vec4 v_color;
void main() {
  v_color = color;
  gl_Position = u_proj * u_view * vec4(pos, 1.0);
}
)";

const char* kLineFS = R"(#version 330 core
in vec4 v_color;
out vec4 frag;
void main() { frag = v_color; }
)";

// 2D overlay in pixels (y down): solid boxes (uv.x < 0) and font glyphs.
const char* kOverlayVS = R"(#version 330 core
layout(location = 0) in vec2 pos_px;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 color;
uniform vec2 u_size;
out vec2 v_uv;
out vec4 v_color;
void main() {
  v_uv = uv;
  v_color = color;
  gl_Position = vec4(pos_px.x / u_size.x * 2.0 - 1.0, 1.0 - pos_px.y / u_size.y * 2.0, 0.0, 1.0);
}
)";

const char* kOverlayFS = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_font;
out vec4 frag;
void main() {
  if (v_uv.x < 0.0) { frag = v_color; return; }
  float on = texture(u_font, v_uv).r;
  if (on < 0.5) discard;
  frag = v_color;
}
)";

GLuint compile(GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw RenderError(std::string("OSMesa back end: shader does not compile: ") + log);
  }
  return s;
}

GLuint link(const char* vs, const char* fs) {
  const GLuint p = glCreateProgram();
  const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw RenderError(std::string("OSMesa back end: shaders do not link: ") + log);
  }
  return p;
}

struct OverlayVertex {
  float x, y, u, v;
  float rgba[4];
};

void to_float(const Eigen::Matrix4d& m, float out[16]) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[c * 4 + r] = static_cast<float>(m(r, c));  // column-major
}

}  // namespace

struct OSMesaBackend::Impl {
  int width = 0, height = 0;
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> pixels;
  GLuint sphere_prog = 0, line_prog = 0, overlay_prog = 0;
  GLuint sphere_vao = 0, line_vao = 0, overlay_vao = 0;
  GLuint sphere_vbo = 0, line_vbo = 0, overlay_vbo = 0;
  GLuint font_tex = 0;
  int font_tex_w = 0;
  float line_width_max = 1;
  std::string renderer, version;
  std::vector<OverlayVertex> overlay;

  void make_current() {
    if (!OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, width, height))
      throw RenderError("OSMesa back end: OSMesaMakeCurrent failed");
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the image
  }

  void quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, const Rgba& c) {
    const OverlayVertex a{x0, y0, u0, v0, {c.r, c.g, c.b, c.a}}, b{x1, y0, u1, v0, {c.r, c.g, c.b, c.a}},
        d{x1, y1, u1, v1, {c.r, c.g, c.b, c.a}}, e{x0, y1, u0, v1, {c.r, c.g, c.b, c.a}};
    overlay.insert(overlay.end(), {a, b, d, a, d, e});
  }
};

OSMesaBackend::OSMesaBackend(int width, int height) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (width <= 0 || height <= 0) throw RenderError("OSMesa back end: bad frame size");
  m.width = width;
  m.height = height;
  m.pixels.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
  const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA,         OSMESA_DEPTH_BITS, 24,
                         OSMESA_STENCIL_BITS, 0,                   OSMESA_ACCUM_BITS, 0,
                         OSMESA_PROFILE,      OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3,          0};
  m.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!m.ctx)
    throw RenderError("OSMesa back end: cannot create a GL 3.3 core context (is libosmesa6 installed? "
                      "Debian: apt-get install libosmesa6-dev)");
  m.make_current();
  m.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  m.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  GLfloat range[2] = {1, 1};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  m.line_width_max = range[1];

  m.sphere_prog = link(kSphereVS, kSphereFS);
  m.line_prog = link(kLineVS, kLineFS);
  m.overlay_prog = link(kOverlayVS, kOverlayFS);

  // Spheres: per-instance centre+radius and colour; the quad's corners come from gl_VertexID.
  glGenVertexArrays(1, &m.sphere_vao);
  glGenBuffers(1, &m.sphere_vbo);
  glBindVertexArray(m.sphere_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.sphere_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(SphereInstance), reinterpret_cast<void*>(0));
  glVertexAttribDivisor(0, 1);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(SphereInstance),
                        reinterpret_cast<void*>(offsetof(SphereInstance, rgba)));
  glVertexAttribDivisor(1, 1);

  glGenVertexArrays(1, &m.line_vao);
  glGenBuffers(1, &m.line_vbo);
  glBindVertexArray(m.line_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.line_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                        reinterpret_cast<void*>(offsetof(LineVertex, rgba)));

  glGenVertexArrays(1, &m.overlay_vao);
  glGenBuffers(1, &m.overlay_vbo);
  glBindVertexArray(m.overlay_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.overlay_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<void*>(offsetof(OverlayVertex, u)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<void*>(offsetof(OverlayVertex, rgba)));
  glBindVertexArray(0);

  // Font atlas: the glyphs side by side, one byte per font pixel.
  const int glyphs = font::kLast - font::kFirst + 1;
  m.font_tex_w = glyphs * font::kGlyphW;
  std::vector<std::uint8_t> atlas(static_cast<size_t>(m.font_tex_w) * font::kGlyphH, 0);
  for (int g = 0; g < glyphs; ++g)
    for (int row = 0; row < font::kGlyphH; ++row) {
      const std::uint8_t bits = font::glyph_row(static_cast<char>(font::kFirst + g), row);
      for (int x = 0; x < font::kGlyphW; ++x)
        if (bits & (1u << (font::kGlyphW - 1 - x)))
          atlas[static_cast<size_t>(row) * static_cast<size_t>(m.font_tex_w) + static_cast<size_t>(g * font::kGlyphW + x)] = 255;
    }
  glGenTextures(1, &m.font_tex);
  glBindTexture(GL_TEXTURE_2D, m.font_tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, m.font_tex_w, font::kGlyphH, 0, GL_RED, GL_UNSIGNED_BYTE, atlas.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  if (glGetError() != GL_NO_ERROR) throw RenderError("OSMesa back end: GL error while setting up");
}

OSMesaBackend::~OSMesaBackend() {
  if (impl_ && impl_->ctx) {
    impl_->make_current();
    glDeleteTextures(1, &impl_->font_tex);
    GLuint bufs[] = {impl_->sphere_vbo, impl_->line_vbo, impl_->overlay_vbo};
    glDeleteBuffers(3, bufs);
    GLuint vaos[] = {impl_->sphere_vao, impl_->line_vao, impl_->overlay_vao};
    glDeleteVertexArrays(3, vaos);
    glDeleteProgram(impl_->sphere_prog);
    glDeleteProgram(impl_->line_prog);
    glDeleteProgram(impl_->overlay_prog);
    OSMesaDestroyContext(impl_->ctx);
  }
}

std::string OSMesaBackend::description() const { return impl_->renderer + ", OpenGL " + impl_->version; }

ImageView OSMesaBackend::draw(const Scene& sc) {
  Impl& m = *impl_;
  if (sc.width != m.width || sc.height != m.height)
    throw RenderError("OSMesa back end: scene is " + std::to_string(sc.width) + "x" + std::to_string(sc.height) +
                      ", back end " + std::to_string(m.width) + "x" + std::to_string(m.height));
  m.make_current();
  glViewport(0, 0, m.width, m.height);
  glClearColor(sc.background.r, sc.background.g, sc.background.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // Colour blends; destination alpha stays 1 (the frame is opaque).
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  float view[16], proj[16];
  to_float(sc.camera.view(), view);
  to_float(sc.camera.projection(), proj);

  // 1. Opaque spheres.
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glUseProgram(m.sphere_prog);
  glUniformMatrix4fv(glGetUniformLocation(m.sphere_prog, "u_view"), 1, GL_FALSE, view);
  glUniformMatrix4fv(glGetUniformLocation(m.sphere_prog, "u_proj"), 1, GL_FALSE, proj);
  glUniform1i(glGetUniformLocation(m.sphere_prog, "u_shell"), 0);
  glBindVertexArray(m.sphere_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.sphere_vbo);
  if (!sc.spheres.empty()) {
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sc.spheres.size() * sizeof(SphereInstance)),
                 sc.spheres.data(), GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(sc.spheres.size()));
  }

  // 2. Lines: blended, depth-tested, not written to depth.
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  if (!sc.lines.empty()) {
    glUseProgram(m.line_prog);
    glUniformMatrix4fv(glGetUniformLocation(m.line_prog, "u_view"), 1, GL_FALSE, view);
    glUniformMatrix4fv(glGetUniformLocation(m.line_prog, "u_proj"), 1, GL_FALSE, proj);
    glBindVertexArray(m.line_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.line_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sc.lines.size() * sizeof(LineVertex)), sc.lines.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(sc.lines.size()));
  }
  if (!sc.wide_lines.empty()) {
    glUseProgram(m.line_prog);
    glUniformMatrix4fv(glGetUniformLocation(m.line_prog, "u_view"), 1, GL_FALSE, view);
    glUniformMatrix4fv(glGetUniformLocation(m.line_prog, "u_proj"), 1, GL_FALSE, proj);
    glBindVertexArray(m.line_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.line_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sc.wide_lines.size() * sizeof(LineVertex)),
                 sc.wide_lines.data(), GL_STREAM_DRAW);
    glLineWidth(std::clamp(sc.wide_line_px, 1.0f, m.line_width_max));
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(sc.wide_lines.size()));
    glLineWidth(1.0f);
  }

  // 3. Translucent shells, far to near.
  if (!sc.translucent.empty()) {
    glUseProgram(m.sphere_prog);
    glUniform1i(glGetUniformLocation(m.sphere_prog, "u_shell"), 1);
    glBindVertexArray(m.sphere_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.sphere_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sc.translucent.size() * sizeof(SphereInstance)),
                 sc.translucent.data(), GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(sc.translucent.size()));
  }

  // 4. Overlay: boxes, then glyphs.
  m.overlay.clear();
  for (const OverlayBox& b : sc.boxes)
    m.quad(static_cast<float>(b.x_px), static_cast<float>(b.y_px), static_cast<float>(b.x_px + b.w_px),
           static_cast<float>(b.y_px + b.h_px), -1, -1, -1, -1, b.color);
  const float tw = static_cast<float>(m.font_tex_w);
  for (const TextItem& t : sc.text) {
    float x = static_cast<float>(t.x_px);
    const float y = static_cast<float>(t.y_px), s = static_cast<float>(t.scale);
    for (char ch : t.text) {
      int code = static_cast<unsigned char>(ch);
      if (code < font::kFirst || code > font::kLast) code = '?';
      if (code != ' ') {
        const float u0 = static_cast<float>((code - font::kFirst) * font::kGlyphW) / tw;
        const float u1 = static_cast<float>((code - font::kFirst + 1) * font::kGlyphW) / tw;
        m.quad(x, y, x + font::kGlyphW * s, y + font::kGlyphH * s, u0, 0, u1, 1, t.color);
      }
      x += font::kCellW * s;
    }
  }
  if (!m.overlay.empty()) {
    glDisable(GL_DEPTH_TEST);
    glUseProgram(m.overlay_prog);
    glUniform2f(glGetUniformLocation(m.overlay_prog, "u_size"), static_cast<float>(m.width),
                static_cast<float>(m.height));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m.font_tex);
    glUniform1i(glGetUniformLocation(m.overlay_prog, "u_font"), 0);
    glBindVertexArray(m.overlay_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.overlay_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.overlay.size() * sizeof(OverlayVertex)),
                 m.overlay.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.overlay.size()));
  }
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
  glFinish();  // OSMesa fills the buffer here
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) throw RenderError("OSMesa back end: GL error " + std::to_string(err) + " while drawing");
  return ImageView{m.width, m.height, m.pixels.data()};
}

}  // namespace skyherd
