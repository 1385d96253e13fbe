#include "render/sea_grid.h"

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

SeaGrid::SeaGrid(int cells, double radius_m, int threads) : cells_(cells), radius_m_(radius_m), threads_(threads) {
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
  // two triangles per cell, counter-clockwise seen from above
  std::vector<unsigned> indices;
  indices.reserve(static_cast<std::size_t>(cells_) * cells_ * 6);
  for (int j = 0; j < cells_; ++j)
    for (int i = 0; i < cells_; ++i) {
      const unsigned a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      for (unsigned k : {a, b, d, a, d, c}) indices.push_back(k);
    }
  gpu_.SetIndices(indices.data(), static_cast<int>(indices.size()));
}

void SeaGrid::Update(const SeaSurface& sea, double centre_x_m, double centre_y_m) {
  const int n = cells_ + 1;
  const double cx = std::round(centre_x_m / kSnap_m) * kSnap_m;
  const double cy = std::round(centre_y_m / kSnap_m) * kSnap_m;
  // heights from the wave model: every vertex within kFullDetail of the centre, every
  // other one (in both directions) beyond, where the cells are metres wide and hazy
  auto sampled = [&](int i, int j) {
    const bool inner = std::abs(offsets_m_[i]) <= kFullDetail_m && std::abs(offsets_m_[j]) <= kFullDetail_m;
    return inner || (i % 2 == 0 && j % 2 == 0) || i == cells_ || j == cells_;
  };
  auto rows = [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = cx + offsets_m_[i], y = cy + offsets_m_[j];
        double z = 0.0;
        if (sea && sampled(i, j)) z = sea(x, y);
        vertices_[j * n + i].position_m = {float(x), float(y), float(std::isfinite(z) ? z : 0.0)};
      }
  };
  std::vector<std::thread> helpers;
  for (int k = 1; k < threads_; ++k) helpers.emplace_back(rows, n * k / threads_, n * (k + 1) / threads_);
  rows(0, n / threads_);
  for (auto& h : helpers) h.join();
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
}

}  // namespace heavesim::render
