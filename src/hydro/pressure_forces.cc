// PressureHullForces: integrate p = max(0, WaveField pressure) over the hull mesh.
//
// Per call: drop the triangles that lie wholly above the highest the sea can reach
// (their pressure is negative everywhere), evaluate the sea's pressure once at each
// vertex the rest use, and integrate the linear interpolant of the vertex pressures
// exactly over each triangle's part where it is positive, in body axes with each
// triangle's pose-free constants made once (pressure_integration.cc); the wrench is then
// turned into world axes. On meshes with few distinct body coordinates per axis the
// sea's pressure comes from tables along the body axes (separable_pressure.h): the same
// linear field, equal to round-off, at a fraction of the cost. Hydrostatics and
// Froude-Krylov come together: in still water (or at the start of the ramp) the same sum
// is the buoyancy and its moment.
// Departs from the paper: the paper's closed forms (2), (3) are linear and box-only;
// this follows the instantaneous wetted surface of any shape.
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <utility>

#include "hydro/hull_forces.h"
#include "hydro/pressure_integration.h"
#include "hydro/separable_pressure.h"
#include "sea/dispersion.h"

namespace heavesim {
namespace {

// the distinct values of one coordinate of the vertices, sorted, and each vertex's index
std::vector<double> DistinctCoordinates(const std::vector<Vec3>& vertices, int axis,
                                        std::vector<int>& index) {
  std::vector<double> values;
  values.reserve(vertices.size());
  for (const Vec3& v : vertices) values.push_back(v[axis]);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  index.resize(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    index[i] = static_cast<int>(
        std::lower_bound(values.begin(), values.end(), vertices[i][axis]) - values.begin());
  return values;
}

}  // namespace

PressureHullForces::PressureHullForces(const HullModel& hull, const WaveField& waves,
                                       bool allow_axis_tables)
    : hull_(hull), waves_(waves), triangles_(hydro_internal::MakeIntegrationTriangles(hull.mesh_body)) {
  // all scratch sized once here, so Compute never allocates
  const std::size_t nv = hull.mesh_body.vertices_m.size();
  vertex_height_.resize(nv);
  pressure_.resize(nv);
  stamp_.assign(nv, 0u);
  active_.reserve(hull.mesh_body.triangles.size());
  point_vertex_.reserve(nv);
  points_.reserve(nv);
  point_pressure_.reserve(nv);

  // the body-axis tables pay where they are cheaper than the field per vertex: their
  // entries (below and above still water, each an exp and a sincos) against the vertices'
  // cos and exp, a factor of ~4 for the two sets
  std::vector<double> coord[3];
  std::vector<int> index[3];
  std::size_t coordinates = 0;
  for (int a = 0; a < 3; ++a) {
    coord[a] = DistinctCoordinates(hull.mesh_body.vertices_m, a, index[a]);
    coordinates += coord[a].size();
  }
  axis_tables_ = allow_axis_tables && nv > 0 && 4 * coordinates <= nv;
  if (!axis_tables_) return;
  for (int e = 0; e < waves.EpochCount(); ++e) {
    epoch_kx_.emplace_back();
    epoch_ky_.emplace_back();
    epoch_q_.emplace_back();
    const std::optional<double>& depth = waves.depth_m();
    for (const WaveComponent& wc : waves.EpochComponents(e)) {
      const double k = wc.wavenumber_rad_m;
      epoch_kx_.back().push_back(k * std::cos(wc.direction_rad));
      epoch_ky_.back().push_back(k * std::sin(wc.direction_rad));
      // as the wave field picks deep-water profiles (sea/dispersion.h)
      const bool deep = !depth || k * *depth >= kDeepWaterKh;
      epoch_q_.back().push_back(deep ? 0.0 : std::exp(-2.0 * k * *depth));
    }
  }
  // the axis with the most coordinates alone, the other two paired
  std::sort(slot_axis_, slot_axis_ + 3, [&](int a, int b) {
    return coord[a].size() != coord[b].size() ? coord[a].size() > coord[b].size() : a < b;
  });
  std::sort(slot_axis_ + 1, slot_axis_ + 3);
  for (int s = 0; s < 3; ++s) {
    slot_coord_[s] = coord[slot_axis_[s]];
    // evenly spaced (a box's panels): the tables by recurrence along the slot
    const std::vector<double>& v = slot_coord_[s];
    if (v.size() < 3) continue;
    const double step = (v.back() - v.front()) / static_cast<double>(v.size() - 1);
    bool even = true;
    for (std::size_t i = 0; i < v.size() && even; ++i)
      even = std::abs(v[i] - (v.front() + static_cast<double>(i) * step)) <=
             hydro_internal::kEvenSpacingTolerance_m;
    if (even) slot_step_[s] = step;
  }
  const std::vector<int>& i1 = index[slot_axis_[1]];
  const std::vector<int>& i2 = index[slot_axis_[2]];
  std::unordered_map<long long, int> pair_of;
  vertex_index_.resize(2 * nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const long long key = static_cast<long long>(i1[v]) * static_cast<long long>(nv) + i2[v];
    const auto [it, added] = pair_of.try_emplace(key, static_cast<int>(pairs_.size() / 2));
    const int p = it->second;
    if (added) pairs_.insert(pairs_.end(), {i1[v], i2[v]});
    vertex_index_[2 * v] = index[slot_axis_[0]][v];
    vertex_index_[2 * v + 1] = p;
  }
  // the sums walk the vertices in this order, so that a pair's table row stays in the
  // cache for the vertices that use it
  vertex_order_.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) vertex_order_[v] = static_cast<int>(v);
  std::sort(vertex_order_.begin(), vertex_order_.end(), [&](int a, int b) {
    return std::pair(vertex_index_[2 * a + 1], vertex_index_[2 * a]) <
           std::pair(vertex_index_[2 * b + 1], vertex_index_[2 * b]);
  });
  point_of_vertex_.assign(nv, -1);
  for (PointSet* set : {&above_points_, &below_points_}) {
    set->pair_stamp.assign(pairs_.size() / 2, 0u);
    set->pair_slot.assign(pairs_.size() / 2, -1);
  }
}

Wrench PressureHullForces::Compute(const Pose& cog_pose, double t_s) const {
  const HullMesh& mesh = hull_.mesh_body;
  const Eigen::Matrix3d R = cog_pose.orientation.toRotationMatrix();
  const Vec3& c = cog_pose.position_m;
  const std::size_t nv = mesh.vertices_m.size();

  // the world height of each vertex above the CoG: all the dry test needs
  const Vec3 up = R.row(2).transpose();
  for (std::size_t i = 0; i < nv; ++i) vertex_height_[i] = up.dot(mesh.vertices_m[i]);

  // a new stamp per call marks the vertices evaluated in this call (0 is never used)
  if (++generation_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    generation_ = 1;
  }

  // triangles wholly above z = max |eta| are dry: there p <= rho g (sum a - z) < 0
  const double dry_above = waves_.MaxElevationBound() - c.z();  // in CoG-relative z
  active_.resize(mesh.triangles.size());
  std::size_t active = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::array<int, 3>& tri = mesh.triangles[t];
    const double zmin =
        std::min({vertex_height_[tri[0]], vertex_height_[tri[1]], vertex_height_[tri[2]]});
    active_[active] = static_cast<int>(t);
    active += zmin <= dry_above;  // branch-free: the dry and wet sides interleave
  }
  active_.resize(active);
  points_.clear();
  point_vertex_.clear();
  for (const int t : active_) {
    for (int v : mesh.triangles[t]) {
      if (stamp_[v] == generation_) continue;  // shared vertex: evaluated once
      stamp_[v] = generation_;
      if (axis_tables_) point_of_vertex_[v] = static_cast<int>(point_vertex_.size());
      point_vertex_.push_back(v);
      points_.push_back(R * mesh.vertices_m[v] + c);
    }
  }

  // the sea's pressure at the distinct vertices in use, then back onto the vertices
  if (axis_tables_)
    TablePressures(cog_pose, t_s);
  else
    waves_.PressureAt(points_, t_s, point_pressure_);
  for (std::size_t j = 0; j < points_.size(); ++j) pressure_[point_vertex_[j]] = point_pressure_[j];

  // in body axes (the triangles' constants are), then turned into the world's
  const hydro_internal::PressureIntegral in = hydro_internal::IntegratePositivePressure(
      triangles_, &active_, mesh.vertices_m.data(), pressure_.data());
  last_wetted_area_m2_ = in.wetted_area_m2;
  Wrench w;
  w.force_N = R * in.force_N;
  w.moment_Nm = R * in.moment_Nm;
  return w;
}

void PressureHullForces::TablePressures(const Pose& cog_pose, double t_s) const {
  using hydro_internal::kAboveWater, hydro_internal::kBelowWater, hydro_internal::kSeabedImage;
  const Eigen::Matrix3d R = cog_pose.orientation.toRotationMatrix();
  const Vec3& c = cog_pose.position_m;
  const double rho_g = waves_.water_density_kgpm3() * waves_.gravity_mps2();
  const std::optional<double>& depth = waves_.depth_m();

  // hydrostatics, and each point to its profile: the exponential below still water, held
  // at 1 above it; under the seabed (a finite depth's clamp) the field's own evaluation
  const std::size_t n = points_.size();
  point_pressure_.resize(n);
  for (PointSet* set : {&above_points_, &below_points_}) {
    set->index.clear();
    set->point.clear();
    set->pairs.clear();
  }
  direct_point_.clear();
  for (const int v : vertex_order_) {
    if (stamp_[v] != generation_) continue;  // not in use in this call
    const std::size_t j = point_of_vertex_[v];
    const double z = points_[j].z();
    point_pressure_[j] = -rho_g * z;
    PointSet* set = z > 0.0 ? &above_points_ : (!depth || z >= -*depth) ? &below_points_ : nullptr;
    if (!set) {
      direct_point_.push_back(static_cast<int>(j));
      continue;
    }
    // each set builds the pair tables of only the pairs its points use
    const int* ix = &vertex_index_[2 * point_vertex_[j]];
    const int pair = ix[1];
    if (set->pair_stamp[pair] != generation_) {
      set->pair_stamp[pair] = generation_;
      set->pair_slot[pair] = static_cast<int>(set->pairs.size() / 2);
      set->pairs.insert(set->pairs.end(), {pairs_[2 * pair], pairs_[2 * pair + 1]});
    }
    set->index.insert(set->index.end(), {ix[0], set->pair_slot[pair]});
    set->point.push_back(static_cast<int>(j));
  }

  // per component: the rates (slot a is body axis slot_axis_[a]) and the bases
  // b = A e^{+-k c_z + i th} of the three sets (separable_pressure.h)
  // sized for every component first (no reallocation in the loop), trimmed to `used`
  bool any_image = false;
  WaveField::WeightedSet wave_sets[2];
  const int n_wave_sets = waves_.SetsAt(t_s, wave_sets);
  std::size_t most = 0;
  for (int w = 0; w < n_wave_sets; ++w) most += wave_sets[w].components->size();
  const std::size_t room = (most + hydro_internal::kSeparablePad - 1) /
                           hydro_internal::kSeparablePad * hydro_internal::kSeparablePad;
  for (auto* v : {&amp_, &q_, &phase_, &kcz_}) v->assign(room, 0.0);
  for (int a = 0; a < 3; ++a) {
    rate_re_[a].assign(room, 0.0);
    rate_im_[a].assign(room, 0.0);
  }
  std::size_t used = 0;
  for (int w = 0; w < n_wave_sets; ++w) {
    const std::vector<WaveComponent>& components = *wave_sets[w].components;
    const int e = wave_sets[w].epoch;
    for (std::size_t i = 0; i < components.size(); ++i) {
      const WaveComponent& wc = components[i];
      const double amp = wave_sets[w].weight * rho_g * wc.amplitude_m;
      if (amp == 0.0) continue;
      const double k = wc.wavenumber_rad_m, kx = epoch_kx_[e][i], ky = epoch_ky_[e][i];
      for (int slot = 0; slot < 3; ++slot) {
        const int a = slot_axis_[slot];
        rate_re_[slot][used] = k * R(2, a);
        rate_im_[slot][used] = R(0, a) * kx + R(1, a) * ky;  // (R^T k)_a
      }
      amp_[used] = amp;
      q_[used] = epoch_q_[e][i];
      any_image = any_image || q_[used] != 0.0;
      phase_[used] = WrapPhase(wc.phase_rad - wc.omega_rad_s * t_s) + kx * c.x() + ky * c.y();
      kcz_[used] = k * c.z();
      ++used;
    }
  }
  // padded with inert entries (amplitude 0)
  const std::size_t count = (used + hydro_internal::kSeparablePad - 1) /
                            hydro_internal::kSeparablePad * hydro_internal::kSeparablePad;
  sin_.resize(count);
  cos_.resize(count);
  exp_kcz_.resize(count);
  hydro_internal::SinCosExp(phase_.data(), kcz_.data(), count, sin_.data(), cos_.data(), exp_kcz_.data());
  for (int set = 0; set < 3; ++set) {
    base_re_[set].assign(count, 0.0);
    base_im_[set].assign(count, 0.0);
  }
  for (std::size_t j = 0; j < used; ++j) {
    // the profile (e^{k z} + q e^{-k z}) / (1 + q), q = e^{-2 k h} (0 in deep water)
    const double inv_1pq = 1.0 / (1.0 + q_[j]);
    const double abs[3] = {amp_[j], amp_[j] * inv_1pq * exp_kcz_[j],
                           amp_[j] * q_[j] * inv_1pq / exp_kcz_[j]};
    for (int set = 0; set < 3; ++set) {
      base_re_[set][j] = abs[set] * cos_[j];
      base_im_[set][j] = abs[set] * sin_[j];
    }
  }
  if (used == 0) {  // still water
    for (int j : direct_point_) point_pressure_[j] = waves_.Pressure(points_[j], t_s);
    return;
  }

  // the wanted sets' tables and pair tables
  const bool wanted[3] = {!above_points_.point.empty(), !below_points_.point.empty(),
                          !below_points_.point.empty() && any_image};
  hydro_internal::SeparableTerms terms;
  hydro_internal::SeparableTables tables[3];
  terms.count = count;
  for (int a = 0; a < 3; ++a) {
    terms.rate_re[a] = rate_re_[a].data();
    terms.rate_im[a] = rate_im_[a].data();
    terms.coord[a] = slot_coord_[a].data();
    terms.coord_count[a] = slot_coord_[a].size();
    terms.step[a] = slot_step_[a];
  }
  table_scratch_.resize(6 * count);
  terms.scratch = table_scratch_.data();
  for (int set = 0; set < 3; ++set) {
    if (!wanted[set]) continue;
    terms.base_re[set] = base_re_[set].data();
    terms.base_im[set] = base_im_[set].data();
    SetTables& st = tables_[set];
    for (int a = 0; a < 3; ++a) {
      st.re[a].resize(count * slot_coord_[a].size());
      st.im[a].resize(count * slot_coord_[a].size());
      tables[set].re[a] = st.re[a].data();
      tables[set].im[a] = st.im[a].data();
    }
    const PointSet& points = set == kAboveWater ? above_points_ : below_points_;
    st.pair_re.resize(count * points.pairs.size() / 2);
    st.pair_im.resize(count * points.pairs.size() / 2);
  }
  hydro_internal::BuildSeparableTables(terms, tables);

  // the sums: above still water one set, below it the exponential and its image
  for (int set = 0; set < 3; ++set) {
    if (!wanted[set]) continue;
    SetTables& st = tables_[set];
    PointSet& points = set == kAboveWater ? above_points_ : below_points_;
    hydro_internal::BuildPairTable(tables[set], count, points.pairs.data(), points.pairs.size() / 2,
                                   st.pair_re.data(), st.pair_im.data());
    if (set != kSeabedImage) points.sum.assign(points.point.size(), 0.0);
    hydro_internal::AddSeparableSum(tables[set], st.pair_re.data(), st.pair_im.data(), count,
                                    points.index.data(), points.point.size(), points.sum.data());
  }
  for (const PointSet* points : {&above_points_, &below_points_})
    for (std::size_t i = 0; i < points->point.size(); ++i)
      point_pressure_[points->point[i]] += points->sum[i];
  for (int j : direct_point_) point_pressure_[j] = waves_.Pressure(points_[j], t_s);
}

}  // namespace heavesim
