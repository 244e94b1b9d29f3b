#include "conga/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <iterator>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/LU>

#include "conga/render/error.hpp"
#include "gl_api.hpp"
#include "meshes.hpp"

namespace conga::render {

namespace {

// Phong shading in eye space with two lights fixed to the camera (a key light above-left and a
// weak fill from the right), so every preset is lit alike. `invariant gl_Position` makes the
// depth pre-pass and the colour pass of translucent objects produce bit-identical depths.
constexpr const char* vertex_shader_source = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_end;  // capsules: 1 on the upper hemisphere (0 when absent)
uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;
uniform float u_capsule_length;  // segment length over radius; 0 for every other shape
out vec3 v_position;
out vec3 v_normal;
invariant gl_Position;
void main() {
  vec3 local = a_position + vec3(0.0, 0.0, a_end * u_capsule_length);
  vec4 p = u_model_view * vec4(local, 1.0);
  v_position = p.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_projection * p;
}
)";

constexpr const char* fragment_shader_source = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
uniform vec4 u_color;
out vec4 frag_color;
const vec3 key_direction = normalize(vec3(-0.35, 0.55, 0.75));
const vec3 fill_direction = normalize(vec3(0.60, -0.25, 0.45));
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;  // two-sided: planes are seen from both sides
  vec3 to_eye = normalize(-v_position);
  float key = max(dot(n, key_direction), 0.0);
  float fill = max(dot(n, fill_direction), 0.0);
  vec3 reflected = reflect(-key_direction, n);
  float specular = key > 0.0 ? pow(max(dot(reflected, to_eye), 0.0), 32.0) : 0.0;
  vec3 lit = u_color.rgb * (0.32 + 0.62 * key + 0.20 * fill) + vec3(0.22 * specular);
  frag_color = vec4(min(lit, vec3(1.0)), u_color.a);
}
)";

struct GpuMesh {
  GLuint vertex_array = 0;
  GLuint vertex_buffer = 0;
  GLuint index_buffer = 0;
  GLuint flag_buffer = 0;
  GLsizei index_count = 0;
};

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<Context> context;
  detail::GlApi gl;
  std::string renderer_string;
  std::string version_string;
  RendererOptions options;
  int samples = 1;
  GLint max_renderbuffer_size = 0;

  GLuint program = 0;
  GLint u_model_view = -1;
  GLint u_projection = -1;
  GLint u_normal_matrix = -1;
  GLint u_color = -1;
  GLint u_capsule_length = -1;

  // Spheres and cylinders at several tessellations, chosen per shape from its size on screen.
  std::map<int, GpuMesh> spheres;    ///< by number of slices
  std::map<int, GpuMesh> cylinders;  ///< by number of slices
  std::map<int, GpuMesh> capsules;   ///< by number of slices
  GpuMesh box;
  GpuMesh square;
  std::map<int, GpuMesh> tori;  ///< by tube ratio in thousandths

  // Multisampled framebuffer we draw into, and the single-sampled one we resolve to and read.
  int framebuffer_width = 0;
  int framebuffer_height = 0;
  GLuint draw_framebuffer = 0;
  GLuint draw_color = 0;
  GLuint draw_depth = 0;
  GLuint resolve_framebuffer = 0;
  GLuint resolve_color = 0;
  double pixels_per_unit_at_unit_depth = 1.0;  ///< of the frame being drawn

  explicit Impl(const RendererOptions& renderer_options) : options(renderer_options) {
    context = create_context(options.backend);
    gl.load(*context);
    renderer_string = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
    version_string = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
    GLint max_samples = 1;
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer_size);
    samples = std::clamp(options.samples, 1, std::max(1, max_samples));
    if (options.log_renderer) {
      std::clog << "conga::render: " << context->description() << ", GL_RENDERER '"
                << renderer_string << "', GL_VERSION '" << version_string << "', " << samples
                << "x MSAA\n";
    }
    build_program();
    box = upload(detail::make_box());
    square = upload(detail::make_square());
    detail::check_gl(gl, "renderer set-up");
  }

  ~Impl() {
    try {
      context->make_current();
    } catch (const RenderError&) {
      return;  // the context goes away with its objects
    }
    destroy_framebuffers();
    for (GpuMesh* mesh : {&box, &square}) destroy(*mesh);
    for (auto* cache : {&spheres, &cylinders, &capsules, &tori}) {
      for (auto& [key, mesh] : *cache) destroy(mesh);
    }
    if (program != 0) gl.DeleteProgram(program);
  }

  GLuint compile(GLenum type, const char* source, const char* what) {
    const GLuint shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
      char log[2048] = {};
      gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
      gl.DeleteShader(shader);
      throw RenderError(std::string("conga::render: ") + what + " shader does not compile: " + log);
    }
    return shader;
  }

  void build_program() {
    const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_shader_source, "vertex");
    const GLuint fragment = compile(GL_FRAGMENT_SHADER, fragment_shader_source, "fragment");
    program = gl.CreateProgram();
    gl.AttachShader(program, vertex);
    gl.AttachShader(program, fragment);
    gl.LinkProgram(program);
    gl.DeleteShader(vertex);
    gl.DeleteShader(fragment);
    GLint ok = GL_FALSE;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
      char log[2048] = {};
      gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
      throw RenderError(std::string("conga::render: shader program does not link: ") + log);
    }
    u_model_view = gl.GetUniformLocation(program, "u_model_view");
    u_projection = gl.GetUniformLocation(program, "u_projection");
    u_normal_matrix = gl.GetUniformLocation(program, "u_normal_matrix");
    u_color = gl.GetUniformLocation(program, "u_color");
    u_capsule_length = gl.GetUniformLocation(program, "u_capsule_length");
  }

  GpuMesh upload(const detail::MeshData& data) {
    GpuMesh mesh;
    gl.GenVertexArrays(1, &mesh.vertex_array);
    gl.BindVertexArray(mesh.vertex_array);
    gl.GenBuffers(1, &mesh.vertex_buffer);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh.vertex_buffer);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(float)),
                  data.vertices.data(), GL_STATIC_DRAW);
    gl.GenBuffers(1, &mesh.index_buffer);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.index_buffer);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint32_t)),
                  data.indices.data(), GL_STATIC_DRAW);
    constexpr GLsizei stride = 6 * sizeof(float);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(3 * sizeof(float)));
    gl.EnableVertexAttribArray(0);
    gl.EnableVertexAttribArray(1);
    if (!data.end_flags.empty()) {
      gl.GenBuffers(1, &mesh.flag_buffer);
      gl.BindBuffer(GL_ARRAY_BUFFER, mesh.flag_buffer);
      gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.end_flags.size() * sizeof(float)),
                    data.end_flags.data(), GL_STATIC_DRAW);
      gl.VertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(float), nullptr);
      gl.EnableVertexAttribArray(2);
    }
    gl.BindVertexArray(0);
    mesh.index_count = static_cast<GLsizei>(data.indices.size());
    return mesh;
  }

  void destroy(GpuMesh& mesh) {
    if (mesh.vertex_array != 0) gl.DeleteVertexArrays(1, &mesh.vertex_array);
    if (mesh.vertex_buffer != 0) gl.DeleteBuffers(1, &mesh.vertex_buffer);
    if (mesh.index_buffer != 0) gl.DeleteBuffers(1, &mesh.index_buffer);
    if (mesh.flag_buffer != 0) gl.DeleteBuffers(1, &mesh.flag_buffer);
    mesh = {};
  }

  // The fewest slices (from a fixed ladder) whose polygon stays within 0.2 px of the true circle
  // of a radius of `radius_pixels`: llvmpipe's cost is per triangle, and a 32-slice sphere for a
  // capsule 10 px across would spend most of a frame on invisible facets.
  static int slices_for(double radius_pixels) {
    constexpr int ladder[] = {8, 12, 16, 24, 32, 48, 64};
    for (int slices : ladder) {
      if (radius_pixels * (1.0 - std::cos(std::numbers::pi / slices)) <= 0.2) return slices;
    }
    return ladder[std::size(ladder) - 1];
  }

  GpuMesh& cached(std::map<int, GpuMesh>& cache, int key, auto&& make) {
    auto found = cache.find(key);
    if (found == cache.end()) found = cache.emplace(key, upload(make())).first;
    return found->second;
  }

  const GpuMesh& mesh_for(const Shape& shape, const Eigen::Matrix4d& model_view) {
    switch (shape.kind) {
      case ShapeKind::box:
        return box;
      case ShapeKind::square:
        return square;
      case ShapeKind::sphere:
      case ShapeKind::cylinder:
      case ShapeKind::capsule: {
        // Radius in pixels at the nearest end of the shape (eye looks along −z).
        const double radius = model_view.block<3, 1>(0, 0).norm();
        double depth = -model_view(2, 3);
        if (shape.kind == ShapeKind::cylinder) depth = std::min(depth, depth - model_view(2, 2));
        if (shape.kind == ShapeKind::capsule) {
          depth = std::min(depth, depth - model_view(2, 2) * shape.length_ratio);
        }
        depth = std::max(depth - radius, 1e-3);
        const int slices = slices_for(radius * pixels_per_unit_at_unit_depth / depth);
        if (shape.kind == ShapeKind::sphere) {
          return cached(spheres, slices, [&] { return detail::make_sphere(slices, slices / 2); });
        }
        if (shape.kind == ShapeKind::capsule) {
          return cached(capsules, slices, [&] { return detail::make_capsule(slices); });
        }
        return cached(cylinders, slices, [&] { return detail::make_cylinder(slices); });
      }
      case ShapeKind::torus:
        break;
    }
    const int key = std::clamp(static_cast<int>(std::lround(shape.tube_ratio * 1000.0)), 1, 500);
    return cached(tori, key, [&] { return detail::make_torus(key / 1000.0, 96, 16); });
  }

  void destroy_framebuffers() {
    if (draw_framebuffer != 0 && draw_framebuffer != resolve_framebuffer) {
      gl.DeleteFramebuffers(1, &draw_framebuffer);
    }
    if (resolve_framebuffer != 0) gl.DeleteFramebuffers(1, &resolve_framebuffer);
    for (GLuint* buffer : {&draw_color, &draw_depth, &resolve_color}) {
      if (*buffer != 0 && !(buffer == &draw_color && draw_color == resolve_color)) {
        gl.DeleteRenderbuffers(1, buffer);
      }
    }
    draw_framebuffer = draw_color = draw_depth = resolve_framebuffer = resolve_color = 0;
    framebuffer_width = framebuffer_height = 0;
  }

  GLuint renderbuffer(GLsizei sample_count, GLenum format, int width, int height) {
    GLuint buffer = 0;
    gl.GenRenderbuffers(1, &buffer);
    gl.BindRenderbuffer(GL_RENDERBUFFER, buffer);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, sample_count, format, width, height);
    return buffer;
  }

  void require_complete(const char* which) {
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError(std::string("conga::render: ") + which +
                        " framebuffer incomplete, status " + std::to_string(status));
    }
  }

  void ensure_framebuffers(int width, int height) {
    if (width == framebuffer_width && height == framebuffer_height) return;
    destroy_framebuffers();
    resolve_color = renderbuffer(0, GL_RGBA8, width, height);
    gl.GenFramebuffers(1, &resolve_framebuffer);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_framebuffer);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                               resolve_color);
    if (samples > 1) {
      draw_color = renderbuffer(samples, GL_RGBA8, width, height);
      draw_depth = renderbuffer(samples, GL_DEPTH24_STENCIL8, width, height);
      gl.GenFramebuffers(1, &draw_framebuffer);
      gl.BindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, draw_color);
    } else {
      draw_depth = renderbuffer(0, GL_DEPTH24_STENCIL8, width, height);
      draw_framebuffer = resolve_framebuffer;
      draw_color = resolve_color;
    }
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                               draw_depth);
    require_complete("draw");
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_framebuffer);
    require_complete("resolve");
    detail::check_gl(gl, "framebuffer set-up");
    framebuffer_width = width;
    framebuffer_height = height;
  }

  void draw(const Shape& shape, const Eigen::Matrix4d& view) {
    const Eigen::Matrix4d model_view = view * shape.model;
    const Eigen::Matrix4f model_view_f = model_view.cast<float>();
    // Normals transform by the inverse transpose, which differs from the matrix itself for the
    // non-uniformly scaled cylinders and boxes.
    const Eigen::Matrix3f normal_matrix =
        model_view.topLeftCorner<3, 3>().inverse().transpose().cast<float>();
    const float color[4] = {shape.color.r, shape.color.g, shape.color.b, shape.color.a};
    gl.UniformMatrix4fv(u_model_view, 1, GL_FALSE, model_view_f.data());
    gl.UniformMatrix3fv(u_normal_matrix, 1, GL_FALSE, normal_matrix.data());
    gl.Uniform4fv(u_color, 1, color);
    gl.Uniform1f(u_capsule_length,
                 shape.kind == ShapeKind::capsule ? static_cast<float>(shape.length_ratio) : 0.0f);
    const GpuMesh& mesh = mesh_for(shape, model_view);
    gl.BindVertexArray(mesh.vertex_array);
    gl.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  }

  Image render(const Scene& scene, const Camera& camera, int width, int height) {
    context->make_current();
    ensure_framebuffers(width, height);
    const Eigen::Matrix4d view = camera.view_matrix();
    pixels_per_unit_at_unit_depth =
        0.5 * height / std::tan(0.5 * camera.vertical_fov_deg * std::numbers::pi / 180.0);
    const Eigen::Matrix4f projection =
        camera.projection_matrix(static_cast<double>(width) / height).cast<float>();

    gl.BindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer);
    gl.Viewport(0, 0, width, height);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    gl.StencilMask(0xFF);
    gl.ClearColor(options.background.r, options.background.g, options.background.b, 1.0f);
    gl.ClearDepth(1.0);
    gl.ClearStencil(0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.UseProgram(program);
    gl.UniformMatrix4fv(u_projection, 1, GL_FALSE, projection.data());

    // Opaque first, in insertion order.
    std::map<std::size_t, std::vector<const Shape*>> translucent;
    for (const Shape& shape : scene.shapes()) {
      if (shape.color.is_translucent()) {
        translucent[shape.object].push_back(&shape);
      } else {
        draw(shape, view);
      }
    }

    // Translucent objects far to near (by the eye depth of their shapes' mean position). Each is
    // drawn as one layer: a depth-only pass keeps its nearest surface, then the colour pass
    // blends that surface once per pixel (the stencil stops overlapping coincident fragments
    // from blending twice).
    if (!translucent.empty()) {
      std::vector<std::pair<double, const std::vector<const Shape*>*>> order;
      for (const auto& [object, shapes] : translucent) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const Shape* shape : shapes) mean += shape->model.topRightCorner<3, 1>();
        mean /= static_cast<double>(shapes.size());
        order.emplace_back((view * mean.homogeneous()).z(), &shapes);
      }
      std::stable_sort(order.begin(), order.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      gl.Enable(GL_STENCIL_TEST);
      // Colour blends; destination alpha stays 1 so the image is opaque.
      gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
      for (const auto& [depth, shapes] : order) {
        gl.Clear(GL_STENCIL_BUFFER_BIT);
        gl.Disable(GL_BLEND);
        gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        gl.DepthMask(GL_TRUE);
        gl.DepthFunc(GL_LESS);
        gl.StencilFunc(GL_ALWAYS, 0, 0xFF);
        gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        for (const Shape* shape : *shapes) draw(*shape, view);
        gl.Enable(GL_BLEND);
        gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        gl.DepthMask(GL_FALSE);
        gl.DepthFunc(GL_LEQUAL);
        gl.StencilFunc(GL_EQUAL, 0, 0xFF);
        gl.StencilOp(GL_KEEP, GL_KEEP, GL_INCR);
        for (const Shape* shape : *shapes) draw(*shape, view);
      }
      gl.Disable(GL_STENCIL_TEST);
      gl.Disable(GL_BLEND);
      gl.DepthMask(GL_TRUE);
      gl.DepthFunc(GL_LESS);
    }
    gl.BindVertexArray(0);
    detail::check_gl(gl, "drawing");

    if (draw_framebuffer != resolve_framebuffer) {
      gl.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_framebuffer);
      gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_framebuffer);
      gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_framebuffer);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    Image image(width, height);
    std::vector<std::uint8_t> bottom_up(image.rgba.size());
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    detail::check_gl(gl, "reading the framebuffer");
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    // GL rows run bottom to top; ours top to bottom.
    const std::size_t row = 4 * static_cast<std::size_t>(width);
    for (int y = 0; y < height; ++y) {
      std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>(row * (height - 1 - y)), row,
                  image.rgba.begin() + static_cast<std::ptrdiff_t>(row * y));
    }
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    return image;
  }
};

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Image Renderer::render(const Scene& scene, const Camera& camera, int width, int height) {
  if (!impl_)
    throw std::logic_error(
        "conga::render::Renderer::render: this Renderer was moved from (it has no GL context)");
  if (width < 1 || height < 1 || width > max_image_size || height > max_image_size) {
    throw std::invalid_argument("conga::render::Renderer::render: image size " +
                                std::to_string(width) + "x" + std::to_string(height) +
                                " outside [1, " + std::to_string(max_image_size) + "] per side");
  }
  if (width > impl_->max_renderbuffer_size || height > impl_->max_renderbuffer_size) {
    throw std::invalid_argument("conga::render::Renderer::render: image size " +
                                std::to_string(width) + "x" + std::to_string(height) +
                                " exceeds GL_MAX_RENDERBUFFER_SIZE " +
                                std::to_string(impl_->max_renderbuffer_size));
  }
  camera.validate();
  return impl_->render(scene, camera, width, height);
}

namespace {
const std::string& no_string() noexcept {
  static const std::string empty;
  return empty;
}
}  // namespace

const std::string& Renderer::renderer_string() const noexcept {
  return impl_ ? impl_->renderer_string : no_string();
}
const std::string& Renderer::version_string() const noexcept {
  return impl_ ? impl_->version_string : no_string();
}
Backend Renderer::backend() const noexcept {
  return impl_ ? impl_->context->backend() : Backend::automatic;
}
int Renderer::samples() const noexcept {
  return impl_ ? impl_->samples : 0;
}

}  // namespace conga::render
