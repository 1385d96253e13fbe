#include "render/frame_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "common/shared_module.h"
#include "render/camera.h"
#include "render/gl_util.h"
#include "render/mesh.h"
#include "render/overlay.h"
#include "render/scene_layout.h"
#include "render/sea_grid.h"
#include "render/sea_patch.h"
#include "render/shaders.h"

namespace heavesim::render {

namespace {

// llvmpipe rasterises on LP_NUM_THREADS threads (Mesa's variable, read when its screen is
// made), by default one per core; while they draw a frame the thread that issued it waits,
// so one thread more than the cores keeps both cores of a 2-core machine busy: 4 % more
// frames per second at 1280x720 (docs/rendering.md, "Speed"). A user's own setting wins.
void SetRasterThreads() {
  static std::once_flag once;
  std::call_once(once, [] {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const unsigned threads = std::min(cores + 1, 16u);  // llvmpipe's LP_MAX_THREADS
    setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), /*overwrite=*/0);
  });
}

const Eigen::Vector3f kSunDirection = UnitOr(Eigen::Vector3f{0.55f, 0.45f, 0.60f});  // 40 degrees up, from the bow quarter
const Eigen::Vector3f kRopeColour{0.12f, 0.12f, 0.13f};
constexpr double kSeaPatchSpacing_m = 4.0;  // the hull's sea patch: a texel every 4 m (the sea mesh: 2.5 m)
constexpr double kSeaPatchMargin_m = 3.0;   // beyond the hull's half-diagonal (roll, pitch)
constexpr int kSeaPatchUnit = 1;            // the texture unit of the mesh program's sea patch
constexpr int kMaxShadowCasters = 3;        // as kMaxCasters of shaders.h

// the OSMesa context; declared first in Impl so that it outlives every GL object
struct Context {
  OSMesaContext ctx = nullptr;
  ~Context() {
    if (ctx) OSMesaDestroyContext(ctx);
  }
};

void Check(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("render settings: " + message);
}

}  // namespace

struct FrameRenderer::Impl {
  Context context;
  RenderSettings settings;
  int w = 0, h = 0;
  // OSMesa's colour buffer, top row first (OSMESA_Y_UP = 0; OSMesa's default is bottom-up),
  // the finished frame with its overlay. RGBA: llvmpipe draws garbage into an OSMESA_RGB
  // buffer (Mesa 22.3). The video takes it as it is; rgb() drops the alpha when asked.
  std::vector<uint8_t> osmesa_rgba;
  std::vector<uint8_t> rgb;  // the frame without alpha, made by rgb() once per frame
  bool rgb_current = false;
  GLuint fbo = 0, colour_rb = 0, depth_rb = 0, sky_vao = 0;
  // the mesh programs (shaders.h, kMeshFragmentBody): the other parts, the hull, the hull
  // under water
  GLuint mesh_program = 0, hull_program = 0, hull_underwater_program = 0, sea_program = 0, sky_program = 0;
  int samples = 0;
  GpuMesh hull, pedestal, boom, hook, payload, cylinder;
  PartDims dims;
  std::unique_ptr<SeaGrid> sea;
  std::unique_ptr<SeaPatch> sea_patch;
  Eigen::Vector3f hull_centre_in_mesh_m = Eigen::Vector3f::Zero();  // of its bounding box
  float hull_half_diagonal_m = 0;                                    // horizontal, of its bounding box
  Eigen::Matrix4f view_proj = Eigen::Matrix4f::Identity();
  int mesh_triangles = 0;

  void MakeCurrent() {
    if (!OSMesaMakeCurrent(context.ctx, osmesa_rgba.data(), GL_UNSIGNED_BYTE, w, h))
      throw std::runtime_error("render: OSMesaMakeCurrent failed");
    OSMesaPixelStore(OSMESA_Y_UP, 0);
  }

  ~Impl() {
    if (!context.ctx) return;
    OSMesaMakeCurrent(context.ctx, osmesa_rgba.data(), GL_UNSIGNED_BYTE, w, h);
    sea.reset();
    sea_patch.reset();
    hull = GpuMesh(), pedestal = GpuMesh(), boom = GpuMesh(), hook = GpuMesh(), payload = GpuMesh();
    cylinder = GpuMesh();
    if (fbo) glDeleteFramebuffers(1, &fbo);
    if (colour_rb) glDeleteRenderbuffers(1, &colour_rb);
    if (depth_rb) glDeleteRenderbuffers(1, &depth_rb);
    if (sky_vao) glDeleteVertexArrays(1, &sky_vao);
    if (mesh_program) glDeleteProgram(mesh_program);
    if (hull_program) glDeleteProgram(hull_program);
    if (hull_underwater_program) glDeleteProgram(hull_underwater_program);
    if (sky_program) glDeleteProgram(sky_program);
    if (sea_program) glDeleteProgram(sea_program);
  }

  const GpuMesh& MeshOf(Part part) const {
    switch (part) {
      case Part::kHull: return hull;
      case Part::kPedestal: return pedestal;
      case Part::kBoom: return boom;
      case Part::kHook: return hook;
      case Part::kPayload: return payload;
      case Part::kRope:
      case Part::kSling: break;
    }
    return cylinder;  // ropes and slings: the unit cylinder, stretched
  }

  // the per-part uniforms of a mesh program
  static void SetModel(GLuint program, const Eigen::Matrix4f& model) {
    float normal_matrix[9];
    NormalMatrix(model, normal_matrix);
    glUniformMatrix4fv(glGetUniformLocation(program, "u_model"), 1, GL_FALSE, model.data());
    glUniformMatrix3fv(glGetUniformLocation(program, "u_normal_matrix"), 1, GL_FALSE, normal_matrix);
  }

  // the uniforms the mesh and sea programs share
  void SetLighting(GLuint program, const Camera& camera) {
    glUseProgram(program);
    glUniformMatrix4fv(glGetUniformLocation(program, "u_view_proj"), 1, GL_FALSE, view_proj.data());
    glUniform3f(glGetUniformLocation(program, "u_sun"), kSunDirection.x(), kSunDirection.y(), kSunDirection.z());
    glUniform3f(glGetUniformLocation(program, "u_eye"), camera.eye_m.x(), camera.eye_m.y(), camera.eye_m.z());
    const double haze = settings.haze_distance_m;
    glUniform1f(glGetUniformLocation(program, "u_fog_density"), haze > 0 ? float(1.0 / haze) : 0.0f);
  }

  // the capsules that cast the sun's shadows, into the hull program (the deck takes the
  // crane's and the load's shadows; the sea takes none: what the eye sees of water is
  // mostly the sky's reflection, which a shadow does not dim)
  void SetShadowCasters(const std::vector<PartInstance>& parts) {
    const std::vector<ShadowCaster> casters = ShadowCasters(parts, settings, dims);
    const int count = std::min(int(casters.size()), kMaxShadowCasters);
    float a[4 * kMaxShadowCasters] = {0}, d[4 * kMaxShadowCasters] = {0}, inv[kMaxShadowCasters] = {0};
    for (int k = count; k < kMaxShadowCasters; ++k) a[4 * k + 3] = -1e6f;  // empty: casts nothing
    for (int k = 0; k < count; ++k) {
      // what the shader's closest points need of the segment and the sun, once a frame
      const ShadowCaster& c = casters[k];
      const Eigen::Vector3f along = c.b_m - c.a_m;
      const float sun_along = kSunDirection.dot(along), den = along.squaredNorm() - sun_along * sun_along;
      a[4 * k] = c.a_m.x(), a[4 * k + 1] = c.a_m.y(), a[4 * k + 2] = c.a_m.z(), a[4 * k + 3] = c.radius_m;
      d[4 * k] = along.x(), d[4 * k + 1] = along.y(), d[4 * k + 2] = along.z(), d[4 * k + 3] = sun_along;
      inv[k] = den > 1e-6f ? 1.0f / den : 0.0f;
    }
    glUniform4fv(glGetUniformLocation(hull_program, "u_caster_a"), kMaxShadowCasters, a);
    glUniform4fv(glGetUniformLocation(hull_program, "u_caster_d"), kMaxShadowCasters, d);
    glUniform1fv(glGetUniformLocation(hull_program, "u_caster_inv"), kMaxShadowCasters, inv);
  }

  // the hull's uniforms of the waterline, in the program in use
  void SetSeaPatch(GLuint program) {
    const Eigen::Vector4f rect = sea_patch->rect();
    glUniform1i(glGetUniformLocation(program, "u_sea_patch"), kSeaPatchUnit);
    glUniform4f(glGetUniformLocation(program, "u_sea_rect"), rect.x(), rect.y(), rect.z(), rect.w());
  }

  // the hull (its waterline and the casters' shadows), then the other parts; the water
  // over the load's centre: the load and its hook are tinted below it
  void DrawMeshes(const std::vector<PartInstance>& parts, const Camera& camera, float waterline) {
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    // the hull is closed and wound outwards (its palette tells deck from bottom by the
    // winding), so its back faces are hidden, and culling them saves shading its keel
    // under its deck
    SetLighting(hull_program, camera);
    SetSeaPatch(hull_program);
    SetShadowCasters(parts);
    glUniform1i(glGetUniformLocation(hull_program, "u_underwater_pass"), 0);
    SetModel(hull_program, parts.front().model);
    glEnable(GL_CULL_FACE);
    hull.Draw();
    glDisable(GL_CULL_FACE);
    SetLighting(mesh_program, camera);
    const GLint waterline_at = glGetUniformLocation(mesh_program, "u_waterline_z");
    glUniform1i(glGetUniformLocation(mesh_program, "u_underwater_pass"), 0);
    for (const PartInstance& p : parts) {
      if (p.part == Part::kHull) continue;
      const bool wettable = p.part == Part::kPayload || p.part == Part::kHook;
      glUniform1f(waterline_at, wettable ? waterline : -1e30f);
      SetModel(mesh_program, p.model);
      MeshOf(p.part).Draw();
    }
  }

  // the sky last, on the far plane behind everything: llvmpipe tests depth before it
  // shades, so only the pixels the sky shows run its shader (drawn first, it would shade
  // the whole frame and the sea paint over half of it)
  void DrawSky(const Camera& camera, float aspect) {
    const Eigen::Vector3f forward = UnitOr(camera.target_m - camera.eye_m);
    const Eigen::Vector3f right = UnitOr(forward.cross(camera.up));
    const Eigen::Vector3f up = right.cross(forward);
    const float tan_half = std::tan(camera.fov_y_rad / 2);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glUseProgram(sky_program);
    glUniform3f(glGetUniformLocation(sky_program, "u_forward"), forward.x(), forward.y(), forward.z());
    glUniform3f(glGetUniformLocation(sky_program, "u_right"), right.x(), right.y(), right.z());
    glUniform3f(glGetUniformLocation(sky_program, "u_up"), up.x(), up.y(), up.z());
    glUniform2f(glGetUniformLocation(sky_program, "u_tan_half"), tan_half * aspect, tan_half);
    glBindVertexArray(sky_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
  }

  // the submerged parts once more, where the sea hides them (depth greater than the
  // sea's, stencil 1), blended over the surface: the hull's wetted part fading with
  // depth, and the load seen entering the water
  void DrawUnderwater(const std::vector<PartInstance>& parts, const Camera& camera, float waterline, bool load_wet) {
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    // stencil read, not written: llvmpipe then tests depth before it shades
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilMask(0x00);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    // the hull's faces towards the eye only: one layer of it seen through the sea
    SetLighting(hull_underwater_program, camera);
    SetSeaPatch(hull_underwater_program);
    glUniform1i(glGetUniformLocation(hull_underwater_program, "u_underwater_pass"), 1);
    SetModel(hull_underwater_program, parts.front().model);
    glEnable(GL_CULL_FACE);
    hull.Draw();
    glDisable(GL_CULL_FACE);
    if (load_wet) {
      SetLighting(mesh_program, camera);
      glUniform1i(glGetUniformLocation(mesh_program, "u_underwater_pass"), 1);
      glUniform1f(glGetUniformLocation(mesh_program, "u_waterline_z"), waterline);
      for (const PartInstance& p : parts) {
        if (p.part != Part::kPayload) continue;
        SetModel(mesh_program, p.model);
        MeshOf(p.part).Draw();
      }
    }
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
  }
};

FrameRenderer::FrameRenderer(const RenderSettings& settings) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.settings = settings;
  // validate at the edge, with the numbers in the message
  Check(settings.width_px >= 16 && settings.width_px <= 8192 && settings.height_px >= 16 && settings.height_px <= 8192,
        "size must be 16..8192 px per side, got " + std::to_string(settings.width_px) + "x" +
            std::to_string(settings.height_px));
  CheckCameraPreset(settings.camera);
  Check(settings.payload_size_m.x > 0 && settings.payload_size_m.y > 0 && settings.payload_size_m.z > 0,
        "payload_size_m must be > 0 on every axis");
  Check(!settings.hull_mesh_path.empty() ||
            (settings.hull_box_m.x > 0 && settings.hull_box_m.y > 0 && settings.hull_box_m.z > 0),
        "hull_box_m must be > 0 on every axis");
  Check(settings.msaa_samples >= 0 && settings.msaa_samples <= 16,
        "msaa_samples must be 0..16, got " + std::to_string(settings.msaa_samples));
  Check(settings.sea_cells >= 2 && settings.sea_cells <= 1000 && settings.sea_radius_m > 0 &&
            settings.sea_threads >= 1 && settings.sea_threads <= 16,
        "the sea grid needs 2..1000 cells, a radius > 0 and 1..16 threads, got " + std::to_string(settings.sea_cells) +
            ", " + std::to_string(settings.sea_radius_m) + " m and " + std::to_string(settings.sea_threads));
  Check(std::isfinite(settings.sea_height_bound_m),
        "sea_height_bound_m must be a number, got " + std::to_string(settings.sea_height_bound_m));
  r.w = settings.width_px;
  r.h = settings.height_px;

  // an OpenGL 4.5 core context rendering into our own buffer (no display, no GPU)
  // clang-format off
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  // clang-format on
  SetRasterThreads();
  r.context.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!r.context.ctx) throw std::runtime_error("render: OSMesaCreateContextAttribs (GL 4.5 core) failed");
  r.osmesa_rgba.assign(static_cast<std::size_t>(r.w) * r.h * 4, 0);
  r.rgb.assign(static_cast<std::size_t>(r.w) * r.h * 3, 0);
  r.MakeCurrent();

  auto fragment = [](const char* defines) { return std::string("#version 330 core\n") + defines + kMeshFragmentBody; };
  r.mesh_program = BuildProgram(kMeshVertex, fragment("#define HULL 0\n#define SHADOWS 0\n").c_str(), "mesh");
  r.hull_program = BuildProgram(kMeshVertex, fragment("#define HULL 1\n#define SHADOWS 1\n").c_str(), "hull");
  r.hull_underwater_program =
      BuildProgram(kMeshVertex, fragment("#define HULL 1\n#define SHADOWS 0\n").c_str(), "hull under water");
  r.sea_program = BuildProgram(kSeaVertex, kColourFragment, "sea");
  r.sky_program = BuildProgram(kSkyVertex, kSkyFragment, "sky");
  glGenVertexArrays(1, &r.sky_vao);

  // a multisampled framebuffer, resolved into OSMesa's buffer after each frame
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  r.samples = std::min(settings.msaa_samples, int(max_samples));
  if (r.samples > 1) {
    glGenFramebuffers(1, &r.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, r.fbo);
    glGenRenderbuffers(1, &r.colour_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, r.colour_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, r.samples, GL_RGBA8, r.w, r.h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r.colour_rb);
    glGenRenderbuffers(1, &r.depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, r.depth_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, r.samples, GL_DEPTH24_STENCIL8, r.w, r.h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, r.depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("render: multisampled framebuffer incomplete (" + std::to_string(r.samples) +
                               " samples)");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  } else {
    r.samples = 0;
  }

  // the meshes: the hull from its file (or a box), the rest from the data directory's
  // assets/ (common/shared_module.h finds it from this module's own file)
  std::string assets = settings.assets_dir;
  if (assets.empty()) {
    const std::string data = HeaveSimDataDir();
    if (data.empty())
      throw std::runtime_error("render: no HeaveSim data directory (share/heavesim) beside this program; "
                               "set HEAVESIM_DATA_DIR");
    assets = data + "/assets";
  }
  const Vec3d& box = settings.hull_box_m;
  const CpuMesh hull = settings.hull_mesh_path.empty()
                           ? MakeBoxMesh({float(-box.x / 2), float(-box.y / 2), 0.0f},
                                         {float(box.x / 2), float(box.y / 2), float(box.z)}, Eigen::Vector3f::Zero(), true)
                           : LoadMesh(settings.hull_mesh_path, Palette::kHull);
  const CpuMesh pedestal = LoadMesh(assets + "/crane/pedestal.obj", Palette::kGrey);
  const CpuMesh boom = LoadMesh(assets + "/crane/boom.obj", Palette::kGrey);
  const CpuMesh hook = LoadMesh(assets + "/hook/hook.obj", Palette::kGrey);
  const CpuMesh payload = LoadMesh(assets + "/payload/payload.obj", Palette::kGrey);
  const CpuMesh cylinder = MakeUnitCylinderX(10, kRopeColour);
  r.dims.boom_foot_z_m = pedestal.max_m.z();
  r.dims.hook_depth_m = -hook.min_m.z();
  r.dims.pedestal_lo_m = pedestal.min_m;
  r.dims.pedestal_hi_m = pedestal.max_m;
  r.dims.boom_radius_m = 0.5f * std::min(boom.max_m.y() - boom.min_m.y(), boom.max_m.z() - boom.min_m.z());
  r.hull = GpuMesh(hull), r.pedestal = GpuMesh(pedestal), r.boom = GpuMesh(boom);
  r.hook = GpuMesh(hook), r.payload = GpuMesh(payload), r.cylinder = GpuMesh(cylinder);
  const std::size_t vertices = hull.vertices.size() + pedestal.vertices.size() + boom.vertices.size() +
                               hook.vertices.size() + payload.vertices.size() + 5 * cylinder.vertices.size();
  r.mesh_triangles = static_cast<int>(vertices / 3);
  r.sea = std::make_unique<SeaGrid>(settings.sea_cells, settings.sea_radius_m, settings.sea_threads,
                                    settings.sea_height_bound_m);
  // the hull's sea patch covers its horizontal bounding box in any heading
  r.hull_centre_in_mesh_m = 0.5f * (hull.min_m + hull.max_m);
  r.hull_half_diagonal_m = 0.5f * (hull.max_m - hull.min_m).head<2>().norm();
  const double half_width_m = r.hull_half_diagonal_m + kSeaPatchMargin_m;
  r.sea_patch = std::make_unique<SeaPatch>(std::clamp(int(std::ceil(2 * half_width_m / kSeaPatchSpacing_m)), 8, 128));
}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::Draw(const SceneSnapshot& scene, const SeaSurface& sea) {
  Impl& r = *impl_;
  r.MakeCurrent();
  const Camera camera = MakeCamera(r.settings.camera, scene);
  const float aspect = float(r.w) / float(r.h);
  r.view_proj = ProjectionMatrix(camera, aspect) * ViewMatrix(camera);

  glDisable(GL_CULL_FACE);
  const std::vector<PartInstance> parts = LayoutScene(scene, r.settings, r.dims, camera);
  const Eigen::Vector3f hull_centre_m = TransformPoint(parts.front().model, r.hull_centre_in_mesh_m);
  r.sea_patch->Update(sea, hull_centre_m.x(), hull_centre_m.y(), r.hull_half_diagonal_m + kSeaPatchMargin_m);
  glActiveTexture(GL_TEXTURE0 + kSeaPatchUnit);
  glBindTexture(GL_TEXTURE_2D, r.sea_patch->texture());
  glActiveTexture(GL_TEXTURE0);

  glBindFramebuffer(GL_FRAMEBUFFER, r.samples ? r.fbo : 0);
  glViewport(0, 0, r.w, r.h);
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  // the lit meshes, then the sea (the hull hides part of it), then the sky where neither
  // is, then what the sea hides of the hull and the load
  const float waterline = float(sea(scene.load_position_m.x, scene.load_position_m.y));
  r.DrawMeshes(parts, camera, waterline);
  r.sea->Update(sea, scene.hull_position_m.x, scene.hull_position_m.y, r.view_proj);
  // the sea marks the pixels it shows (stencil 1): the underwater pass draws there only
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  r.SetLighting(r.sea_program, camera);
  r.sea->Draw();
  glDisable(GL_STENCIL_TEST);
  r.DrawSky(camera, aspect);
  r.DrawUnderwater(parts, camera, waterline,
                   scene.load_position_m.z - 0.5 * r.settings.payload_size_m.z < waterline);

  // resolve the samples into OSMesa's buffer; it is complete after glFinish
  if (r.samples) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, r.w, r.h, 0, 0, r.w, r.h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();

  // every pixel is drawn each frame (the sky fills what the rest leaves), so the overlay
  // can go into OSMesa's buffer: the next frame paints over it
  if (r.settings.overlay) DrawOverlay(r.osmesa_rgba, r.w, r.h, scene);
  r.rgb_current = false;
}

Vec3d SunDirection() { return {kSunDirection.x(), kSunDirection.y(), kSunDirection.z()}; }

const std::vector<uint8_t>& FrameRenderer::rgba() const { return impl_->osmesa_rgba; }

const std::vector<uint8_t>& FrameRenderer::rgb() const {
  Impl& r = *impl_;
  if (!r.rgb_current) {
    const uint8_t* src = r.osmesa_rgba.data();
    uint8_t* dst = r.rgb.data();
    for (std::size_t k = 0, pixels = std::size_t(r.w) * r.h; k < pixels; ++k, src += 4, dst += 3)
      dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
    r.rgb_current = true;
  }
  return r.rgb;
}
int FrameRenderer::width() const { return impl_->w; }
int FrameRenderer::height() const { return impl_->h; }
int FrameRenderer::triangle_count() const { return impl_->mesh_triangles + impl_->sea->triangle_count(); }
int FrameRenderer::drawn_triangle_count() const {
  return impl_->mesh_triangles + impl_->sea->drawn_triangle_count();
}

bool FrameRenderer::WritePng(const std::string& path, std::string* error) const {
  return WriteRgbPng(path, rgb().data(), impl_->w, impl_->h, error);
}

bool FrameRenderer::Project(const Vec3d& world_m, double* x_px, double* y_px) const {
  float w = 0;
  const Eigen::Vector3f clip = TransformPoint(impl_->view_proj, ToVector3f(world_m), &w);
  if (w <= 1e-6f) return false;
  // normalised device coordinates to pixels, y flipped to count rows from the top
  *x_px = (clip.x() / w * 0.5 + 0.5) * impl_->w;
  *y_px = (0.5 - clip.y() / w * 0.5) * impl_->h;
  return true;
}

}  // namespace heavesim::render
