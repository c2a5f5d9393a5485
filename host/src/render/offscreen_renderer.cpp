#include "render/offscreen_renderer.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace morphomap::render {

struct OffscreenRenderer::Context {
  OSMesaContext gl = nullptr;
  std::vector<std::uint8_t> buffer;  // OSMesa's colour buffer, rows bottom to top
};

namespace {

// Newell's normal: robust for any planar-ish polygon, its length twice the area.
glm::vec3 polygon_normal(const PolygonSoup& soup, std::size_t f) {
  const auto face = soup.face(f);
  glm::vec3 n(0.0f);
  for (std::size_t k = 0; k < face.size(); ++k) {
    const glm::vec3& a = soup.positions[face[k]];
    const glm::vec3& b = soup.positions[face[(k + 1) % face.size()]];
    n += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return n;
}

glm::vec3 safe_normalize(const glm::vec3& v) {
  const float len = glm::length(v);
  return len > 0.0f ? v / len : glm::vec3(0.0f, 0.0f, 1.0f);
}

// Triangles (a fan per polygon) as flat arrays for glDrawArrays.
struct TriangleArrays {
  std::vector<float> positions, normals, colors;
};

TriangleArrays triangulate(const RenderMesh& mesh, const std::vector<glm::vec3>& colors,
                           Shading shading) {
  const auto& soup = mesh.soup;
  std::vector<glm::vec3> face_normals(soup.face_count());
  for (std::size_t f = 0; f < soup.face_count(); ++f) face_normals[f] = polygon_normal(soup, f);
  std::vector<glm::vec3> vertex_normals;
  if (shading == Shading::smooth) {
    // Area-weighted; a tear duplicates the lip vertices, so the normals do not blur across it.
    vertex_normals.assign(soup.positions.size(), glm::vec3(0.0f));
    for (std::size_t f = 0; f < soup.face_count(); ++f)
      for (const auto v : soup.face(f)) vertex_normals[v] += face_normals[f];
  }
  TriangleArrays t;
  const auto push = [&](std::uint32_t v, const glm::vec3& n, const glm::vec3& c) {
    const glm::vec3& p = soup.positions[v];
    t.positions.insert(t.positions.end(), {p.x, p.y, p.z});
    t.normals.insert(t.normals.end(), {n.x, n.y, n.z});
    t.colors.insert(t.colors.end(), {c.x, c.y, c.z, 1.0f});
  };
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const auto face = soup.face(f);
    const glm::vec3 fn = safe_normalize(face_normals[f]);
    const auto normal_of = [&](std::uint32_t v) {
      return shading == Shading::smooth ? safe_normalize(vertex_normals[v]) : fn;
    };
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      for (const auto v : {face[0], face[k], face[k + 1]}) push(v, normal_of(v), colors[f]);
  }
  return t;
}

void draw_lines(const PolygonSoup& soup, const std::vector<Edge>& edges, const glm::vec3& color,
                float width) {
  if (edges.empty() || width <= 0.0f) return;
  std::vector<float> points;
  points.reserve(edges.size() * 6);
  for (const auto& [a, b] : edges)
    for (const auto v : {a, b})
      points.insert(points.end(), {soup.positions[v].x, soup.positions[v].y, soup.positions[v].z});
  glLineWidth(width);
  glColor3f(color.x, color.y, color.z);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, points.data());
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(points.size() / 3));
  glDisableClientState(GL_VERTEX_ARRAY);
}

}  // namespace

OffscreenRenderer::OffscreenRenderer() : context_(std::make_unique<Context>()) {
  context_->gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_->gl)
    throw RenderError(
        "OSMesa could not create an OpenGL context (is Mesa's libosmesa6 installed? "
        "cmake/setup-debian.sh installs it)");
  // A 1x1 surface just to make the context current and ask who renders.
  context_->buffer.assign(4, 0);
  if (!OSMesaMakeCurrent(context_->gl, context_->buffer.data(), GL_UNSIGNED_BYTE, 1, 1))
    throw RenderError("OSMesa could not make its context current");
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  renderer_ = name ? name : "unknown";
}

OffscreenRenderer::~OffscreenRenderer() {
  if (context_->gl) OSMesaDestroyContext(context_->gl);
}

Image OffscreenRenderer::render(const RenderMesh& mesh, const std::vector<glm::vec3>& colors,
                                const Camera& camera, const RenderOptions& options) {
  if (options.width <= 0 || options.height <= 0 || options.supersample < 1)
    throw RenderError("render size must be positive and supersampling at least 1");
  if (colors.size() != mesh.soup.face_count())
    throw RenderError("render: " + std::to_string(colors.size()) + " colours for " +
                      std::to_string(mesh.soup.face_count()) + " faces");
  const int ss = options.supersample;
  const int w = options.width * ss, h = options.height * ss;
  GLint max_size[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_size);
  if (w > max_size[0] || h > max_size[1])
    throw RenderError("render: " + std::to_string(w) + "x" + std::to_string(h) +
                      " (size x supersampling) is larger than OpenGL allows here (" +
                      std::to_string(max_size[0]) + "x" + std::to_string(max_size[1]) + ")");
  context_->buffer.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0);
  if (!OSMesaMakeCurrent(context_->gl, context_->buffer.data(), GL_UNSIGNED_BYTE, w, h))
    throw RenderError("OSMesa could not bind a " + std::to_string(w) + "x" + std::to_string(h) +
                      " buffer");

  const Camera cam = with_clip_planes(camera, mesh_bounds(mesh.soup));
  glViewport(0, 0, w, h);
  const auto bg = options.background;
  glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);  // dithering would make equal colours differ from pixel to pixel

  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(cam.projection(static_cast<float>(w) / static_cast<float>(h))));
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  // A head light (set under the identity, so it moves with the camera), a little above and left.
  const GLfloat light_dir[4] = {-0.3f, 0.45f, 1.0f, 0.0f};
  const GLfloat ambient[4] = {0.32f, 0.32f, 0.32f, 1.0f};
  const GLfloat diffuse[4] = {0.75f, 0.75f, 0.75f, 1.0f};
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
  glLightfv(GL_LIGHT0, GL_AMBIENT, black);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, black);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLoadMatrixf(glm::value_ptr(cam.view()));

  // Faces: the front material follows the vertex colour, the back one stays back_color.
  const GLfloat back[4] = {options.back_color.x, options.back_color.y, options.back_color.z, 1.0f};
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glShadeModel(options.shading == Shading::smooth ? GL_SMOOTH : GL_FLAT);
  // Faces pushed back a little so lines on their edges win the depth test.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 2.0f);
  const TriangleArrays tris = triangulate(mesh, colors, options.shading);
  if (!tris.positions.empty()) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, tris.positions.data());
    glNormalPointer(GL_FLOAT, 0, tris.normals.data());
    glColorPointer(4, GL_FLOAT, 0, tris.colors.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(tris.positions.size() / 3));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_LIGHTING);

  if (options.wireframe)
    draw_lines(mesh.soup, mesh.edges, options.wire_color, static_cast<float>(ss));
  draw_lines(mesh.soup, mesh.boundary_edges, options.outline_color,
             options.outline_width * static_cast<float>(ss));
  glFinish();
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    throw RenderError("OpenGL reported error 0x" +
                      [&] {
                        char hex[16];
                        std::snprintf(hex, sizeof hex, "%04x", error);
                        return std::string(hex);
                      }() +
                      " while rendering " + mesh.soup.source);

  // OSMesa's rows run bottom to top; images run top to bottom. Alpha is opaque everywhere.
  Image image(w, h);
  const auto row_bytes = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y) {
    const auto* from = &context_->buffer[static_cast<std::size_t>(h - 1 - y) * row_bytes];
    std::copy(from, from + row_bytes, &image.pixels[static_cast<std::size_t>(y) * row_bytes]);
  }
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return downscale(image, ss);
}

}  // namespace morphomap::render
