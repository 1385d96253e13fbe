// Data: the state that changes, with read-only numpy views on the engine's vectors
// (they follow the Data as it steps, as MjData's arrays do), step() through the one
// Run of src/sim/step.h with the GIL released, and checkpoints as bytes.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "plugin/plugin_host.h"
#include "python/bindings.h"
#include "sim/run_columns.h"
#include "sim/recorder.h"
#include "sim/step.h"

namespace py = pybind11;

namespace heavesim {
namespace {

void MakeReadOnly(py::array& a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
}

// a view of three doubles owned by the Data behind `self` (kept alive by the view)
py::array View(const Vec3& v, const py::object& self) {
  py::array a(py::dtype::of<double>(), {3}, {sizeof(double)}, v.data(), self);
  MakeReadOnly(a);
  return a;
}

py::array Copy(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  MakeReadOnly(a);
  return a;
}

const EngineState& E(const py::object& self) { return self.cast<const PyData&>().data->engine_state(); }
const EngineState& E(const PyData& d) { return d.data->engine_state(); }

SwingAngles Swing(const PyData& d) { return SwingAnglesFromRope(E(d).load.position_m - E(d).boom_tip_m); }

}  // namespace

py::object Telemetry(PyData& d, const char* name) {
  if (!d.data->winch) return py::none();
  const auto& names = d.data->winch->telemetry_names();
  const auto& values = d.data->winch->Telemetry();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return py::float_(values[i]);
  return py::none();
}

py::dict TelemetryByName(PyData& d) {
  py::dict out;
  if (!d.data->winch) return out;
  const auto& names = d.data->winch->telemetry_names();
  const auto& values = d.data->winch->Telemetry();
  for (std::size_t i = 0; i < names.size(); ++i) out[py::str(names[i])] = values[i];
  return out;
}

void BindData(py::module_& m) {
  py::register_exception<PluginError>(m, "PluginError", PyExc_RuntimeError);
  py::register_exception<StateError>(m, "StateError", PyExc_ValueError);

  py::class_<PyData> data(m, "Data", "The changing state of a run made from a Model (which it keeps alive).");
  data.def(py::init([](const PyModel& model) {
             // a new Data resets its Model's Python controller: not under a run using it
             InUse controller(model.controller_user.get(), nullptr, "Data");
             PyData d;
             d.model = model.model;
             d.controller_user = model.controller_user;
             d.data = std::make_unique<Data>(*model.model);
             return d;
           }),
           py::arg("model"), "a run's state at t = 0 made from `model` (kept alive by the Data)")
      .def_property_readonly("time_s", [](const PyData& d) { return d.data->time_s(); },
                             "simulated time, s (step_count physics steps)")
      .def_property_readonly("step_count", [](const PyData& d) { return d.data->step(); },
                             "physics steps taken since t = 0")
      .def_property_readonly("hull_position_m", [](py::object self) { return View(E(self).hull_cog.position_m, self); },
                             "hull CoG, world frame (x east, y north, z up)")
      .def_property_readonly("hull_quaternion_wxyz",
                             [](const PyData& d) {
                               const Quat& q = E(d).hull_cog.orientation;
                               return Copy({q.w(), q.x(), q.y(), q.z()});
                             },
                             "hull orientation, body to world, (w, x, y, z); a copy")
      .def_property_readonly("hull_roll_pitch_yaw_rad",
                             [](const PyData& d) {
                               const Vec3 rpy = RollPitchYaw(E(d).hull_cog.orientation);
                               return Copy({rpy.x(), rpy.y(), rpy.z()});
                             },
                             "hull roll, pitch, yaw, rad (R = Rz(yaw) Ry(pitch) Rx(roll)); a copy")
      .def_property_readonly("hull_velocity_mps", [](py::object self) { return View(E(self).hull_twist.linear_mps, self); },
                             "hull CoG velocity, m/s")
      .def_property_readonly("hull_angular_velocity_rad_s",
                             [](py::object self) { return View(E(self).hull_twist.angular_rad_s, self); },
                             "hull angular velocity, world frame, rad/s")
      .def_property_readonly("boom_tip_m", [](py::object self) { return View(E(self).boom_tip_m, self); },
                             "boom tip (hoisting point A), m")
      .def_property_readonly("boom_tip_velocity_mps", [](py::object self) { return View(E(self).boom_tip_velocity_mps, self); },
                             "boom tip velocity, m/s")
      .def_property_readonly("load_position_m", [](py::object self) { return View(E(self).load.position_m, self); },
                             "load centre, m")
      .def_property_readonly("load_velocity_mps", [](py::object self) { return View(E(self).load_twist.linear_mps, self); },
                             "load velocity, m/s")
      .def_property_readonly("rope_length_m", [](const PyData& d) { return E(d).rope_length_m; }, "boom tip to load centre, m")
      .def_property_readonly("rope_rate_mps", [](const PyData& d) { return E(d).rope_rate_mps; },
                             "d rope_length_m / dt, m/s")
      .def_property_readonly("winch_length_m", [](const PyData& d) { return E(d).winch_length_m; },
                             "rope paid out (unstretched), m")
      .def_property_readonly("winch_rate_mps", [](const PyData& d) { return E(d).winch_rate_mps; },
                             "the winch's pay-out rate, m/s")
      .def_property_readonly("rope_tension_N", [](const PyData& d) { return E(d).rope_tension_N; },
                             "rope tension at the last step, N")
      .def_property_readonly("alpha_rad", [](const PyData& d) { return Swing(d).alpha_rad; }, "inner swing angle (Formula 4), rad")
      .def_property_readonly("beta_rad", [](const PyData& d) { return Swing(d).beta_rad; }, "outer swing angle (Formula 4), rad")
      .def_property_readonly("motor_speed_rad_s", [](PyData& d) { return Telemetry(d, "motor_speed_rad_s"); },
                             "the drive's shaft speed (None without HeaveSim's drive)")
      .def_property_readonly("i_d_A", [](PyData& d) { return Telemetry(d, "i_d_A"); },
                             "the drive's d-axis current, A (None without HeaveSim's drive)")
      .def_property_readonly("i_q_A", [](PyData& d) { return Telemetry(d, "i_q_A"); },
                             "the drive's q-axis current, A (None without HeaveSim's drive)")
      .def_property_readonly("telemetry", &TelemetryByName,
                             "the winch plugin's telemetry now, by name (empty for a passive run)")
      .def("sample",
           [](PyData& d) {
             const std::vector<std::string> columns = RunColumns(*d.data);
             std::vector<double> row;
             AppendRunRow(Sample(*d.model, *d.data), *d.data, row);
             py::dict out;
             for (std::size_t i = 0; i < columns.size(); ++i) out[py::str(columns[i])] = row[i];
             return out;
           },
           "the present state as one row of run()'s columns")
      .def("save",
           [](PyData& d) {
             InUse use(d.controller_user.get(), &d, "save");
             const std::vector<std::uint8_t> bytes = SaveData(*d.model, *d.data);
             return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
           },
           "the whole state as bytes (sim/data.h SaveData); PluginError when the winch cannot be saved")
      .def("restore",
           [](PyData& d, const py::bytes& b) {
             InUse use(d.controller_user.get(), &d, "restore");
             const std::string s = b;
             try {
               RestoreData(*d.model, *d.data, std::vector<std::uint8_t>(s.begin(), s.end()));
             } catch (...) {
               // what was read before the bad byte is in the Data already
               d.broken = "a restore() that failed part way left this Data partly restored";
               throw;
             }
             d.broken.clear();
             d.fault.clear();
           },
           py::arg("state"), "back to a state save() gave for this Model; StateError when it does not fit")
      .def("copy",
           [](PyData& d) {
             InUse use(d.controller_user.get(), &d, "copy");
             PyData c;
             c.model = d.model;
             c.controller_user = d.controller_user;
             c.fault = d.fault;
             c.data = std::make_unique<Data>(*d.model);
             RestoreData(*c.model, *c.data, SaveData(*d.model, *d.data));
             return c;
           },
           "an independent Data in the same state (save() and restore())")
      .def("__repr__", [](const PyData& d) {
        return "<heavesim.Data '" + d.model->scenario.name + "' step " + std::to_string(d.data->step()) + ">";
      });
  BindDataViews(data);
}

}  // namespace heavesim
