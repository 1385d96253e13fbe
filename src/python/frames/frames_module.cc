// heavesim._render: frames of a Data drawn by HeaveSim's own OSMesa renderer (render/),
// for the environment's render_mode="rgb_array". An extension of its own, imported only
// when a frame is asked for: OSMesa and LLVM bring about a hundred shared libraries,
// which `import heavesim` should not load (src/app/render_command.h says the same of
// the command line). The staging of hull and crane is the one `heavesim run --render`
// makes (src/app/render_command.cc, Stage and Snapshot), from the Model's scenario.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/load_hydro.h"
#include "hydro/hull_forces.h"
#include "python/bindings.h"
#include "render/frame_renderer.h"
#include "render/snapshot_util.h"
#include "sim/lift_metrics.h"
#include "sim/recorder.h"
#include "sim/step.h"

namespace py = pybind11;

namespace heavesim {

inline render::Vec3d V(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

class PyFrameRenderer {
 public:
  PyFrameRenderer(const PyModel& model, int width_px, int height_px, const std::string& camera) : model_(model.model) {
    if (width_px < 16 || height_px < 16 || width_px > 8192 || height_px > 8192)
      throw py::value_error("FrameRenderer: width_px and height_px must be within 16 .. 8192, got " +
                            std::to_string(width_px) + " x " + std::to_string(height_px));
    const Scenario& s = model_->scenario;
    const HullModel hull = BuildHullModel(s.hull, s.sea.water_density_kgpm3, s.sea.gravity_mps2);
    render::RenderSettings settings;
    settings.width_px = width_px;
    settings.height_px = height_px;
    settings.camera = camera;
    settings.hull_mesh_path = s.hull.mesh_path;
    settings.payload_size_m = V(PayloadBoundingBox(s.payload));
    settings.hull_box_m = {s.hull.length_m, s.hull.beam_m, s.hull.depth_m};
    settings.sea_threads = 2;  // WaveField::Elevation is const and thread-safe
    settings.sea_height_bound_m = model_->waves.MaxElevationBound();
    cog_in_mesh_ = V(hull.cog_in_hull_m);
    crane_base_ = render::CraneBaseOnDeck(V(s.crane.boom_tip_m), hull.length_m, hull.beam_m, s.hull.depth_m);
    const double g = s.sea.gravity_mps2;
    const double submerged_N = (s.payload.mass_kg - s.sea.water_density_kgpm3 * PayloadVolume(s.payload)) * g;
    slack_threshold_N_ = SlackThresholdN(s.lift, s.payload.mass_kg, submerged_N, g);
    try {
      renderer_ = std::make_unique<render::FrameRenderer>(settings);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(std::string("FrameRenderer: ") + e.what());
    }
  }

  py::array_t<std::uint8_t> Render(const PyData& data) {
    // the staging is the renderer's Model's (hull, crane, payload), the sea the Data's own
    // Model's: an env's episodes differ only in their sea's seed
    const Model& model = *data.model;
    const SimSample s = Sample(model, *data.data);
    const EngineState& e = s.engine;
    const Vec3 rpy = RollPitchYaw(e.hull_cog.orientation);
    render::SceneSnapshot snap;
    snap.time_s = e.time_s;
    snap.hull_position_m = V(e.hull_cog.position_m);
    snap.hull_orientation = render::FromRollPitchYaw(rpy.x(), rpy.y(), rpy.z());
    snap.hull_cog_in_mesh_m = cog_in_mesh_;
    snap.boom_tip_m = V(e.boom_tip_m);
    snap.crane_base_in_mesh_m = crane_base_;
    snap.load_position_m = V(e.load.position_m);
    const Vec3 rope = e.load.position_m - e.boom_tip_m;
    const Quat q = rope.norm() > 0 ? Quat::FromTwoVectors(Vec3(0, 0, -1), rope) : Quat::Identity();
    snap.load_orientation = {q.w(), q.x(), q.y(), q.z()};
    snap.rope_length_m = e.rope_length_m;
    snap.load_error_m = s.load_error_m;
    snap.has_load_error = true;
    snap.rope_tension_N = e.rope_tension_N;
    snap.has_rope_tension = true;
    snap.rope_slack = e.rope_tension_N < slack_threshold_N_;
    const WaveField& waves = model.waves;
    const double t = e.time_s;
    {
      py::gil_scoped_release release;
      renderer_->Draw(snap, [&](double x, double y) { return waves.Elevation(x, y, t); });
    }
    const std::vector<std::uint8_t>& rgb = renderer_->rgb();
    py::array_t<std::uint8_t> out({renderer_->height(), renderer_->width(), 3});
    std::memcpy(out.mutable_data(), rgb.data(), rgb.size());
    return out;
  }

  int width() const { return renderer_->width(); }
  int height() const { return renderer_->height(); }

 private:
  std::shared_ptr<const Model> model_;
  std::unique_ptr<render::FrameRenderer> renderer_;
  render::Vec3d cog_in_mesh_, crane_base_;
  double slack_threshold_N_ = 0.0;
};

}  // namespace heavesim

namespace pybind11::detail {
// a FrameRenderer made without __init__ raises as every bound class does (python/bindings.h)
template <>
class type_caster<heavesim::PyFrameRenderer> : public initialised_caster<heavesim::PyFrameRenderer> {};
}  // namespace pybind11::detail

PYBIND11_MODULE(_render, m) {
  m.doc() = "HeaveSim's OSMesa renderer for Python: frames of a Data as RGB arrays (heavesim.envs' rgb_array)";
  // the Model and Data types are _heavesim's: load it first so that they are registered
  py::module_::import("heavesim._heavesim");
  py::class_<heavesim::PyFrameRenderer>(
      m, "FrameRenderer",
      "Off-screen frames (OSMesa, no display or GPU) of the Data of one Model, staged as `heavesim run --render` "
      "stages them: sky, sea, hull, crane, rope and load, with the overlay.")
      .def(py::init<const heavesim::PyModel&, int, int, const std::string&>(), py::arg("model"),
           py::arg("width_px") = 640, py::arg("height_px") = 360, py::arg("camera") = "side",
           "a renderer for the Data of `model`; camera: side, overview or follow-load")
      .def("render", &heavesim::PyFrameRenderer::Render, py::arg("data"),
           "the frame of `data` now: a new uint8 array of shape (height_px, width_px, 3), top row first; hull, "
           "crane and payload as the renderer's Model has them, the sea of the Data's own Model")
      .def_property_readonly("width_px", &heavesim::PyFrameRenderer::width, "frame width, pixels")
      .def_property_readonly("height_px", &heavesim::PyFrameRenderer::height, "frame height, pixels");
}
