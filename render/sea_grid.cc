#include "render/sea_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

namespace heavesim::render {

namespace {
constexpr double kCentreFraction = 0.25;  // a: the share of the linear term
constexpr double kSnap_m = 20.0;          // the grid centre moves in steps of this
constexpr double kFullDetail_m = 90.0;    // half-width of the square sampled at every vertex
const Eigen::Vector3f kSeaColour{0.05f, 0.22f, 0.32f};
}  // namespace

SeaGrid::SeaGrid(int cells, double radius_m, int threads, double height_bound_m)
    : cells_(cells), radius_m_(radius_m), threads_(threads), height_bound_m_(height_bound_m) {
  if (cells < 2 || cells > 1000 || !(radius_m > 0) || threads < 1 || threads > 16)
    throw std::invalid_argument(
        "render settings: the sea grid needs 2..1000 cells, a radius > 0 and 1..16 threads, got " +
        std::to_string(cells) + ", " + std::to_string(radius_m) + " m and " + std::to_string(threads));
  const int n = cells_ + 1;
  offsets_m_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double u = -1.0 + 2.0 * i / cells_;
    offsets_m_[i] = radius_m_ * (kCentreFraction * u + (1.0 - kCentreFraction) * u * u * u);
  }
  vertices_.assign(static_cast<std::size_t>(n) * n, MeshVertex{Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), kSeaColour});
  CpuMesh init;
  init.vertices = vertices_;
  gpu_ = GpuMesh(init);
  indices_.reserve(static_cast<std::size_t>(cells_) * cells_ * 6);
  needed_.assign(vertices_.size(), 1);
}

namespace {
// the clip planes a point is outside of, one bit per plane (homogeneous: also right for
// points behind the camera, w < 0). The planes are widened by 0.1 % so that rounding in
// float cannot drop a cell that touches the view.
unsigned Outcode(const Eigen::Vector4f& c) {
  const float w = c.w() + 1e-3f * std::abs(c.w());
  return (c.x() < -w) | (c.x() > w) << 1 | (c.y() < -w) << 2 | (c.y() > w) << 3 | (c.z() < -w) << 4 |
         (c.z() > w) << 5;
}
}  // namespace

void SeaGrid::AllCells() {
  const int n = cells_ + 1;
  indices_.clear();
  // two triangles per cell, counter-clockwise seen from above
  for (int j = 0; j < cells_; ++j)
    for (int i = 0; i < cells_; ++i) {
      const unsigned a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      for (unsigned k : {a, b, d, a, d, c}) indices_.push_back(k);
    }
  std::fill(needed_.begin(), needed_.end(), 1);
}

void SeaGrid::CullCells(double cx, double cy, const Eigen::Matrix4f& view_proj) {
  const int n = cells_ + 1;
  // per vertex: the planes both ends of its vertical segment (z = -bound, +bound) are outside
  std::vector<unsigned> code(vertices_.size());
  const Eigen::Vector4f up = view_proj.col(2) * float(height_bound_m_);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector4f base = view_proj * Eigen::Vector4f(float(cx + offsets_m_[i]), float(cy + offsets_m_[j]), 0, 1);
      code[j * n + i] = Outcode(base - up) & Outcode(base + up);
    }
  indices_.clear();
  std::fill(needed_.begin(), needed_.end(), 0);
  for (int j = 0; j < cells_; ++j)
    for (int i = 0; i < cells_; ++i) {
      const unsigned a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      if (code[a] & code[b] & code[c] & code[d]) continue;  // all outside one plane
      for (unsigned k : {a, b, d, a, d, c}) indices_.push_back(k);
      // the cell's corners, their neighbours (normals) and theirs (interpolated heights
      // come from the sampled vertices on either side)
      for (int jj = std::max(j - 2, 0); jj <= std::min(j + 3, cells_); ++jj)
        for (int ii = std::max(i - 2, 0); ii <= std::min(i + 3, cells_); ++ii) needed_[jj * n + ii] = 1;
    }
}

void SeaGrid::Update(const SeaSurface& sea, double centre_x_m, double centre_y_m, const Eigen::Matrix4f& view_proj) {
  const int n = cells_ + 1;
  const double cx = std::round(centre_x_m / kSnap_m) * kSnap_m;
  const double cy = std::round(centre_y_m / kSnap_m) * kSnap_m;
  if (height_bound_m_ > 0)
    CullCells(cx, cy, view_proj);
  else
    AllCells();
  // heights from the wave model: every vertex within kFullDetail of the centre, every
  // other one (in both directions) beyond, where the cells are metres wide and hazy
  auto sampled = [&](int i, int j) {
    const bool inner = std::abs(offsets_m_[i]) <= kFullDetail_m && std::abs(offsets_m_[j]) <= kFullDetail_m;
    return inner || (i % 2 == 0 && j % 2 == 0) || i == cells_ || j == cells_;
  };
  std::vector<double> highest_m(threads_, 0.0);  // per thread: the largest |eta| sampled
  auto rows = [&](int j0, int j1, int thread) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = cx + offsets_m_[i], y = cy + offsets_m_[j];
        double z = 0.0;
        if (sea && sampled(i, j) && needed_[j * n + i]) z = sea(x, y);
        if (!std::isfinite(z)) z = 0.0;
        highest_m[thread] = std::max(highest_m[thread], std::abs(z));
        vertices_[j * n + i].position_m = {float(x), float(y), float(z)};
      }
  };
  auto sample = [&] {
    std::vector<std::thread> helpers;
    for (int k = 1; k < threads_; ++k) helpers.emplace_back(rows, n * k / threads_, n * (k + 1) / threads_, k);
    rows(0, n / threads_, 0);
    for (auto& h : helpers) h.join();
  };
  sample();
  // a sea above the bound could reach into view from a cell left out: draw them all
  if (height_bound_m_ > 0 && *std::max_element(highest_m.begin(), highest_m.end()) > height_bound_m_) {
    AllCells();
    sample();
  }
  // the others, linear between sampled neighbours (weights from the uneven spacing)
  auto z_at = [&](int i, int j) { return vertices_[j * n + i].position_m.z(); };
  auto weight = [&](int k) {
    return float((offsets_m_[k] - offsets_m_[k - 1]) / (offsets_m_[k + 1] - offsets_m_[k - 1]));
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (sampled(i, j)) continue;
      const bool odd_i = i % 2 == 1, odd_j = j % 2 == 1;
      float z;
      if (odd_i && odd_j) {
        const float wi = weight(i), wj = weight(j);
        z = (1 - wj) * ((1 - wi) * z_at(i - 1, j - 1) + wi * z_at(i + 1, j - 1)) +
            wj * ((1 - wi) * z_at(i - 1, j + 1) + wi * z_at(i + 1, j + 1));
      } else if (odd_i) {
        z = (1 - weight(i)) * z_at(i - 1, j) + weight(i) * z_at(i + 1, j);
      } else {
        z = (1 - weight(j)) * z_at(i, j - 1) + weight(j) * z_at(i, j + 1);
      }
      vertices_[j * n + i].position_m.z() = z;
    }
  // normals from central differences on the (non-uniform) grid, one-sided at the edges
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int i0 = i > 0 ? i - 1 : i, i1 = i < cells_ ? i + 1 : i;
      const int j0 = j > 0 ? j - 1 : j, j1 = j < cells_ ? j + 1 : j;
      const Eigen::Vector3f dx = vertices_[j * n + i1].position_m - vertices_[j * n + i0].position_m;
      const Eigen::Vector3f dy = vertices_[j1 * n + i].position_m - vertices_[j0 * n + i].position_m;
      vertices_[j * n + i].normal = UnitOr(dx.cross(dy));
    }
  gpu_.Update(vertices_.data(), static_cast<int>(vertices_.size()));
  gpu_.SetIndices(indices_.data(), static_cast<int>(indices_.size()));
}

}  // namespace heavesim::render
