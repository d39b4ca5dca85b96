#include "depth_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <vtkCell.h>
#include <vtkPoints.h>

namespace overmps::compare {

int DepthGrid::nx() const { return std::max(1, static_cast<int>(std::lround((x1 - x0) / cell))); }
int DepthGrid::ny() const { return std::max(1, static_cast<int>(std::lround((y1 - y0) / cell))); }

DepthMap depthFromParticles(const DepthGrid& g, const std::vector<Vec3>& pos, const std::vector<double>& spacing) {
  const int nx = g.nx(), ny = g.ny();
  DepthMap m{g, std::vector<double>(static_cast<std::size_t>(nx * ny), 0.0)};
  for (std::size_t k = 0; k < pos.size(); ++k) {
    double s = spacing[k], h = 0.5 * s;
    double xa = std::max(g.x0, pos[k][0] - h), xb = std::min(g.x1, pos[k][0] + h);
    double ya = std::max(g.y0, pos[k][1] - h), yb = std::min(g.y1, pos[k][1] + h);
    if (xa >= xb || ya >= yb) continue;
    const double dx = g.dx(), dy = g.dy();
    int i0 = std::max(0, static_cast<int>((xa - g.x0) / dx));
    int i1 = std::min(nx - 1, static_cast<int>((xb - g.x0) / dx));
    int j0 = std::max(0, static_cast<int>((ya - g.y0) / dy));
    int j1 = std::min(ny - 1, static_cast<int>((yb - g.y0) / dy));
    for (int i = i0; i <= i1; ++i) {
      double cx0 = g.x0 + i * dx, cx1 = cx0 + dx;
      double wx = std::min(xb, cx1) - std::max(xa, cx0);
      if (wx <= 0) continue;
      for (int j = j0; j <= j1; ++j) {
        double cy0 = g.y0 + j * dy, cy1 = cy0 + dy;
        double wy = std::min(yb, cy1) - std::max(ya, cy0);
        if (wy <= 0) continue;
        m.at(i, j) += s * wx * wy;  // s^3 * (wx wy / s^2)
      }
    }
  }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.at(i, j) /= g.area(i, j);
  return m;
}

DepthMap depthFromSurface(const DepthGrid& g, vtkPolyData* surface, const std::vector<Box>& obstacles, int sub) {
  const int nx = g.nx(), ny = g.ny();
  // The sample lines: sub x sub per cell, at sub-cell centres, nudged off the lattice.
  const int lx = nx * sub, ly = ny * sub;
  auto line_x = [&](int a) { return g.x0 + (a + 0.5) * g.dx() / sub + 1.234567e-7; };
  auto line_y = [&](int b) { return g.y0 + (b + 0.5) * g.dy() / sub + 2.345678e-7; };
  std::vector<double> lxs(lx), lys(ly);
  for (int a = 0; a < lx; ++a) lxs[a] = line_x(a);
  for (int b = 0; b < ly; ++b) lys[b] = line_y(b);
  std::vector<std::vector<double>> cross(static_cast<std::size_t>(lx * ly));

  double p[3][3];
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c) {
    vtkCell* cell = surface->GetCell(c);
    if (cell->GetNumberOfPoints() != 3) continue;
    for (int k = 0; k < 3; ++k) surface->GetPoint(cell->GetPointId(k), p[k]);
    double xmin = std::min({p[0][0], p[1][0], p[2][0]}), xmax = std::max({p[0][0], p[1][0], p[2][0]});
    double ymin = std::min({p[0][1], p[1][1], p[2][1]}), ymax = std::max({p[0][1], p[1][1], p[2][1]});
    double det = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
    if (std::abs(det) < 1e-20) continue;  // vertical or degenerate in x-y
    auto a0 = std::lower_bound(lxs.begin(), lxs.end(), xmin) - lxs.begin();
    auto b0 = std::lower_bound(lys.begin(), lys.end(), ymin) - lys.begin();
    for (auto a = a0; a < lx && lxs[a] <= xmax; ++a)
      for (auto b = b0; b < ly && lys[b] <= ymax; ++b) {
        double x = lxs[a], y = lys[b];
        double l1 = ((x - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (y - p[0][1])) / det;
        double l2 = ((p[1][0] - p[0][0]) * (y - p[0][1]) - (x - p[0][0]) * (p[1][1] - p[0][1])) / det;
        double l0 = 1 - l1 - l2;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        cross[static_cast<std::size_t>(a + lx * b)].push_back(l0 * p[0][2] + l1 * p[1][2] + l2 * p[2][2]);
      }
  }

  DepthMap m{g, std::vector<double>(static_cast<std::size_t>(nx * ny), 0.0)};
  for (int b = 0; b < ly; ++b)
    for (int a = 0; a < lx; ++a) {
      auto& z = cross[static_cast<std::size_t>(a + lx * b)];
      std::sort(z.begin(), z.end());
      z.erase(std::unique(z.begin(), z.end(), [](double u, double v) { return std::abs(u - v) < 1e-9; }), z.end());
      double floor = 0;
      for (const auto& o : obstacles)
        if (o.containsXy(lxs[a], lys[b])) floor = std::max(floor, o.max[2]);
      double wet = 0;
      long mcount = static_cast<long>(z.size());
      for (long k = mcount - 1; k >= 1; k -= 2) wet += std::max(0.0, z[k] - std::max(floor, z[k - 1]));
      if (mcount % 2 == 1) wet += std::max(0.0, z[0] - floor);
      m.at(a / sub, b / sub) += wet / (sub * sub);
    }
  return m;
}

DepthMap difference(const DepthMap& a, const DepthMap& b) {
  DepthMap d = a;
  for (std::size_t k = 0; k < d.h.size(); ++k) d.h[k] = a.h[k] - b.h[k];
  return d;
}

DepthDiffStats diffStats(const DepthMap& d) {
  DepthDiffStats s;
  double sum = 0;
  for (double v : d.h) {
    if (!std::isfinite(v)) continue;
    sum += std::abs(v);
    s.max_abs = std::max(s.max_abs, std::abs(v));
    ++s.cells;
  }
  if (s.cells) s.mean_abs = sum / static_cast<double>(s.cells);
  return s;
}

double volume(const DepthMap& m) {
  double v = 0;
  for (int j = 0; j < m.grid.ny(); ++j)
    for (int i = 0; i < m.grid.nx(); ++i)
      if (std::isfinite(m.at(i, j))) v += m.at(i, j) * m.grid.area(i, j);
  return v;
}

}  // namespace overmps::compare
