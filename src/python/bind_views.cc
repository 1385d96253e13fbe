// Named accessors of a Data, as MuJoCo's data.body("name"): data.body("hull"),
// data.body("load"), data.site("boom_tip"), data.rope, data.drive. Each view keeps its
// Data alive and reads it when asked (never a copy taken at creation); the hull's pose
// and twist and the rope's paid-out length are set through sim/set_state.h, so the next
// step starts from them.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "python/bindings.h"
#include "sim/set_state.h"

namespace py = pybind11;

namespace heavesim {
namespace {
// a view's Data: the caster checks it was made by __init__ and is not in use elsewhere
PyData& D(const py::object& data) { return data.cast<PyData&>(); }
const EngineState& E(const py::object& data) { return D(data).data->engine_state(); }
}  // namespace

struct BodyView {
  py::object data;
  std::string name;
  bool hull() const { return name == "hull"; }
  const Pose& pose() const { return hull() ? E(data).hull_cog : E(data).load; }
  const Twist& twist() const { return hull() ? E(data).hull_twist : E(data).load_twist; }
  void RequireHull(const char* what) const {
    if (!hull())
      throw py::value_error(std::string("the load's ") + what +
                            " follows the rope: set data.rope.paid_out_m, or the hull's pose or twist");
  }
};

struct SiteView {
  py::object data;
  std::string name;
};

struct RopeView {
  py::object data;
};

struct DriveView {
  py::object data;
};

}  // namespace heavesim

namespace pybind11::detail {
// a view made without __init__ raises as every bound class does (python/bindings.h)
template <>
class type_caster<heavesim::BodyView> : public initialised_caster<heavesim::BodyView> {};
template <>
class type_caster<heavesim::SiteView> : public initialised_caster<heavesim::SiteView> {};
template <>
class type_caster<heavesim::RopeView> : public initialised_caster<heavesim::RopeView> {};
template <>
class type_caster<heavesim::DriveView> : public initialised_caster<heavesim::DriveView> {};
}  // namespace pybind11::detail

namespace heavesim {
namespace {

const std::vector<std::string> kBodies = {"hull", "load"};
const std::vector<std::string> kSites = {"boom_tip"};


py::array ReadOnly(py::array a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}
// three doubles inside the Data, kept alive by the array
py::array View3(const Vec3& v, const py::object& owner) {
  return ReadOnly(py::array(py::dtype::of<double>(), {3}, {sizeof(double)}, v.data(), owner));
}
py::array Copy(std::vector<double> values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return ReadOnly(a);
}

// a value given to a setter: exactly n finite-or-not doubles (the engine checks finiteness)
std::vector<double> Values(const py::object& value, std::size_t n, const char* what) {
  const py::array_t<double, py::array::c_style | py::array::forcecast> a = py::array_t<double>::ensure(value);
  if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.size()) != n)
    throw py::value_error(std::string(what) + " takes " + std::to_string(n) + " numbers (shape (" + std::to_string(n) +
                          ",))");
  return std::vector<double>(a.data(), a.data() + n);
}

// the Data held for this thread while it is set (InUse refuses a broken Data)
template <class F>
void Set(const py::object& data, F&& apply) {
  PyData& d = D(data);
  InUse use(nullptr, &d, "set");
  apply(d);
}

std::string Names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

void BindBodyView(py::module_& m) {
  py::class_<BodyView>(m, "BodyView",
                       "A body of a Data by name (data.body(\"hull\"), data.body(\"load\")): its pose and twist, "
                       "world frame (x east, y north, z up), read when asked. The hull's position_m, "
                       "quaternion_wxyz, velocity_mps and angular_velocity_rad_s may be set (the crane, the rope's "
                       "direction and the load go with the hull); the load follows the rope.")
      .def_readonly("name", &BodyView::name, "the body's name")
      .def_property(
          "position_m", [](const BodyView& b) { return View3(b.pose().position_m, b.data); },
          [](const BodyView& b, const py::object& value) {
            b.RequireHull("position");
            const std::vector<double> p = Values(value, 3, "position_m");
            Set(b.data, [&](PyData& d) { SetHullPose(*d.data, {Vec3(p[0], p[1], p[2]), E(b.data).hull_cog.orientation}); });
          },
          "the centre of gravity (hull) or centre (load), m; a read-only view that follows the Data")
      .def_property(
          "quaternion_wxyz",
          [](const BodyView& b) {
            const Quat& q = b.pose().orientation;
            return Copy({q.w(), q.x(), q.y(), q.z()});
          },
          [](const BodyView& b, const py::object& value) {
            b.RequireHull("orientation");
            const std::vector<double> q = Values(value, 4, "quaternion_wxyz");
            Set(b.data, [&](PyData& d) {
              SetHullPose(*d.data, {E(b.data).hull_cog.position_m, Quat(q[0], q[1], q[2], q[3])});
            });
          },
          "orientation, body to world, a unit quaternion (w, x, y, z); a copy (the load's is the rope's)")
      .def_property_readonly(
          "roll_pitch_yaw_rad",
          [](const BodyView& b) {
            const Vec3 rpy = RollPitchYaw(b.pose().orientation);
            return Copy({rpy.x(), rpy.y(), rpy.z()});
          },
          "orientation as R = Rz(yaw) Ry(pitch) Rx(roll), rad; a copy")
      .def_property(
          "velocity_mps", [](const BodyView& b) { return View3(b.twist().linear_mps, b.data); },
          [](const BodyView& b, const py::object& value) {
            b.RequireHull("velocity");
            const std::vector<double> v = Values(value, 3, "velocity_mps");
            Set(b.data, [&](PyData& d) {
              SetHullTwist(*d.data, {Vec3(v[0], v[1], v[2]), E(b.data).hull_twist.angular_rad_s});
            });
          },
          "linear velocity, m/s; a read-only view that follows the Data")
      .def_property(
          "angular_velocity_rad_s", [](const BodyView& b) { return View3(b.twist().angular_rad_s, b.data); },
          [](const BodyView& b, const py::object& value) {
            b.RequireHull("angular velocity");
            const std::vector<double> w = Values(value, 3, "angular_velocity_rad_s");
            Set(b.data, [&](PyData& d) {
              SetHullTwist(*d.data, {E(b.data).hull_twist.linear_mps, Vec3(w[0], w[1], w[2])});
            });
          },
          "angular velocity, world frame, rad/s; a read-only view that follows the Data")
      .def("__repr__", [](const BodyView& b) { return "<heavesim.BodyView '" + b.name + "'>"; });
}

void BindOtherViews(py::module_& m) {
  py::class_<SiteView>(m, "SiteView",
                       "A point of the rig by name (data.site(\"boom_tip\"): the hoisting point A), world frame.")
      .def_readonly("name", &SiteView::name, "the site's name")
      .def_property_readonly(
          "position_m", [](const SiteView& s) { return View3(E(s.data).boom_tip_m, s.data); },
          "position, m; a read-only view that follows the Data (it moves with the hull: set the hull's pose)")
      .def_property_readonly(
          "velocity_mps", [](const SiteView& s) { return View3(E(s.data).boom_tip_velocity_mps, s.data); },
          "velocity, m/s; a read-only view that follows the Data")
      .def("__repr__", [](const SiteView& s) { return "<heavesim.SiteView '" + s.name + "'>"; });

  py::class_<RopeView>(m, "RopeView",
                       "The rope and winch of a Data (data.rope), read when asked; paid_out_m may be set in a passive "
                       "run (the winch pays out to it at once, the load on it).")
      .def_property(
          "length_m", [](const RopeView& r) { return E(r.data).rope_length_m; },
          [](const RopeView&, const py::object&) {
            throw py::attribute_error(
                "rope.length_m is the distance from the boom tip to the load, which follows the rope: set "
                "rope.paid_out_m (what the winch has paid out)");
          },
          "boom tip to load centre, m (stretched when the rope is elastic); read-only")
      .def_property_readonly("rate_mps", [](const RopeView& r) { return E(r.data).rope_rate_mps; },
                             "d length_m / dt, m/s")
      .def_property(
          "paid_out_m", [](const RopeView& r) { return E(r.data).winch_length_m; },
          [](const RopeView& r, double length_m) {
            Set(r.data, [&](PyData& d) { SetPaidOutLength(*d.model, *d.data, length_m); });
          },
          "rope the winch has paid out (unstretched), m; settable in a passive run within rope.min_length_m .. "
          "rope.max_length_m (a driven winch's is its drive's: ValueError)")
      .def_property_readonly("paid_out_rate_mps", [](const RopeView& r) { return E(r.data).winch_rate_mps; },
                             "the winch's pay-out rate, m/s")
      .def_property_readonly("tension_N", [](const RopeView& r) { return E(r.data).rope_tension_N; },
                             "tension at the last step, N (the payload's weight before the first step)")
      .def_property_readonly("slack", [](const RopeView& r) { return E(r.data).rope_slack; },
                             "True when the last step left the rope without tension")
      .def_property_readonly(
          "alpha_rad",
          [](const RopeView& r) { return SwingAnglesFromRope(E(r.data).load.position_m - E(r.data).boom_tip_m).alpha_rad; },
          "inner swing angle of the rope (Formula 4), rad")
      .def_property_readonly(
          "beta_rad",
          [](const RopeView& r) { return SwingAnglesFromRope(E(r.data).load.position_m - E(r.data).boom_tip_m).beta_rad; },
          "outer swing angle of the rope (Formula 4), rad")
      .def("__repr__", [](const RopeView&) { return std::string("<heavesim.RopeView>"); });

  py::class_<DriveView>(m, "DriveView",
                        "The winch drive of a Data (data.drive): HeaveSim's PMSM where it runs; None for each value "
                        "of a passive run or a plugin without that channel.")
      .def_property_readonly("motor_speed_rad_s", [](const DriveView& v) { return Telemetry(D(v.data), "motor_speed_rad_s"); },
                             "the motor shaft's speed, rad/s, or None")
      .def_property_readonly("i_d_A", [](const DriveView& v) { return Telemetry(D(v.data), "i_d_A"); },
                             "d-axis current, A, or None")
      .def_property_readonly("i_q_A", [](const DriveView& v) { return Telemetry(D(v.data), "i_q_A"); },
                             "q-axis current, A, or None")
      .def_property_readonly(
          "telemetry",
          [](const DriveView& v) { return TelemetryByName(D(v.data)); },
          "every telemetry channel of the winch plugin now, by name (empty for a passive run)")
      .def("__repr__", [](const DriveView&) { return std::string("<heavesim.DriveView>"); });
}

}  // namespace

void BindViews(py::module_& m) {
  BindBodyView(m);
  BindOtherViews(m);
}

void BindDataViews(py::class_<PyData>& data) {
  data.def(
          "body",
          [](py::object self, const std::string& name) {
            self.cast<PyData&>();
            for (const std::string& b : kBodies)
              if (b == name) return BodyView{self, name};
            throw py::key_error("no body '" + name + "' (bodies: " + Names(kBodies) + ")");
          },
          py::arg("name"), "the body `name` (Model.body_names: hull, load) as a BodyView; KeyError for another name")
      .def(
          "site",
          [](py::object self, const std::string& name) {
            self.cast<PyData&>();
            for (const std::string& s : kSites)
              if (s == name) return SiteView{self, name};
            throw py::key_error("no site '" + name + "' (sites: " + Names(kSites) + ")");
          },
          py::arg("name"), "the site `name` (Model.site_names: boom_tip) as a SiteView; KeyError for another name")
      .def_property_readonly(
          "rope",
          [](py::object self) {
            self.cast<PyData&>();
            return RopeView{self};
          },
          "the rope and winch, a RopeView")
      .def_property_readonly(
          "drive",
          [](py::object self) {
            self.cast<PyData&>();
            return DriveView{self};
          },
          "the winch drive, a DriveView");
}

std::vector<std::string> BodyNames() { return kBodies; }
std::vector<std::string> SiteNames() { return kSites; }

}  // namespace heavesim
