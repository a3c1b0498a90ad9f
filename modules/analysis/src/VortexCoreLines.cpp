#include "flowlens/analysis/VortexCoreLines.h"

#include <cmath>
#include <unordered_map>

#include "flowlens/core/Error.h"

namespace flowlens::analysis {
namespace {

struct CorePoint {
  Eigen::Vector3d ijk;
  std::vector<std::size_t> segments;
};

class CoreLineSearch {
 public:
  CoreLineSearch(const VolumeGeometry& g, const std::array<FloatVolume, 3>& v,
                 const GradientField& j)
      : g_(g), v_(v), j_(j) {}

  // The parallel-vectors points on face (axis a, lower corner c), computed once per face.
  const std::vector<std::size_t>& facePoints(int a, const std::array<int, 3>& c) {
    const std::size_t id =
        static_cast<std::size_t>(a) * g_.voxelCount() + g_.linearIndex(c[0], c[1], c[2]);
    const auto found = faces_.find(id);
    if (found != faces_.end()) return found->second;
    std::vector<std::size_t>& out = faces_[id];
    const int b = (a + 1) % 3, d = (a + 2) % 3;
    std::array<int, 3> p10 = c, p01 = c, p11 = c;
    p10[b]++, p01[d]++, p11[b]++, p11[d]++;
    for (const auto& tri : {std::array{c, p10, p11}, std::array{c, p11, p01}}) {
      Eigen::Vector3d point;
      if (!solveTriangle(tri, point)) continue;
      bool duplicate = false;  // a point on the shared diagonal is found by both triangles
      for (std::size_t q : out) duplicate = duplicate || (points_[q].ijk - point).norm() < 1e-6;
      if (duplicate) continue;
      out.push_back(points_.size());
      points_.push_back({point, {}});
    }
    return out;
  }

  std::vector<CorePoint>& points() { return points_; }

 private:
  Eigen::Vector3d velocityAt(const std::array<int, 3>& p) const {
    const auto n = g_.linearIndex(p[0], p[1], p[2]);
    return {v_[0][n], v_[1][n], v_[2][n]};
  }
  Eigen::Matrix3d gradientAt(const std::array<int, 3>& p) const {
    return j_.at(g_.linearIndex(p[0], p[1], p[2]));
  }

  bool solveTriangle(const std::array<std::array<int, 3>, 3>& tri, Eigen::Vector3d& point) const {
    Eigen::Matrix3d V, W;
    std::array<Eigen::Matrix3d, 3> J;
    for (int k = 0; k < 3; ++k) {
      J[static_cast<std::size_t>(k)] = gradientAt(tri[static_cast<std::size_t>(k)]);
      V.col(k) = velocityAt(tri[static_cast<std::size_t>(k)]);
      W.col(k) = J[static_cast<std::size_t>(k)] * V.col(k);
    }
    // V b = lambda W b: eigenvectors of W^-1 V (or of V^-1 W when W is the worse conditioned).
    const bool useW = std::abs(W.determinant()) >= std::abs(V.determinant());
    const Eigen::Matrix3d A = useW ? W : V, B = useW ? V : W;
    if (std::abs(A.determinant()) < 1e-12 * std::pow(A.norm(), 3)) return false;
    Eigen::EigenSolver<Eigen::Matrix3d> eigen(A.inverse() * B);
    for (int e = 0; e < 3; ++e) {
      if (std::abs(eigen.eigenvalues()[e].imag()) > 1e-9 * (1.0 + std::abs(eigen.eigenvalues()[e])))
        continue;
      Eigen::Vector3d bary = eigen.eigenvectors().col(e).real();
      const double sum = bary.sum();
      if (std::abs(sum) < 1e-12) continue;
      bary /= sum;
      if (bary.minCoeff() < -1e-9) continue;
      const Eigen::Vector3d velocity = V * bary;
      if (velocity.norm() < 1e-6 * V.norm()) continue;
      // Swirl: J (interpolated the same way) must have complex eigenvalues.
      const Eigen::Matrix3d j = bary[0] * J[0] + bary[1] * J[1] + bary[2] * J[2];
      Eigen::EigenSolver<Eigen::Matrix3d> swirl(j, false);
      double imaginary = 0.0;
      for (int k = 0; k < 3; ++k)
        imaginary = std::max(imaginary, std::abs(swirl.eigenvalues()[k].imag()));
      if (imaginary <= 1e-6 * (j.norm() + 1e-12)) continue;
      point = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k)
        point += bary[k] * Eigen::Vector3d(tri[static_cast<std::size_t>(k)][0],
                                           tri[static_cast<std::size_t>(k)][1],
                                           tri[static_cast<std::size_t>(k)][2]);
      return true;
    }
    return false;
  }

  const VolumeGeometry& g_;
  const std::array<FloatVolume, 3>& v_;
  const GradientField& j_;
  std::unordered_map<std::size_t, std::vector<std::size_t>> faces_;
  std::vector<CorePoint> points_;
};

}  // namespace

PolylineSet vortexCoreLines(const VolumeGeometry& g, const std::array<FloatVolume, 3>& velocity,
                            const GradientField& gradient, const std::vector<std::uint8_t>* mask,
                            const CoreLineOptions& options) {
  const std::size_t n = g.voxelCount();
  for (const auto& c : velocity)
    if (c.size() != n) throw InputError("vortex core lines: velocity and grid sizes differ");
  if (gradient.components[0].size() != n || (mask && mask->size() != n))
    throw InputError("vortex core lines: gradient or mask and grid sizes differ");
  CoreLineSearch search(g, velocity, gradient);
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  for (int k = 0; k + 1 < g.size[2]; ++k) {
    for (int j = 0; j + 1 < g.size[1]; ++j) {
      for (int i = 0; i + 1 < g.size[0]; ++i) {
        bool inside = true;
        for (int corner = 0; corner < 8 && inside && mask; ++corner)
          inside =
              (*mask)[g.linearIndex(i + (corner & 1), j + ((corner >> 1) & 1), k + (corner >> 2))];
        if (!inside) continue;
        std::vector<std::size_t> cellPoints;
        for (int a = 0; a < 3; ++a) {
          for (int side = 0; side < 2; ++side) {
            std::array<int, 3> c = {i, j, k};
            c[static_cast<std::size_t>(a)] += side;
            for (std::size_t p : search.facePoints(a, c)) cellPoints.push_back(p);
          }
        }
        // Exactly two face points: the core passes through the cell. Other counts are
        // ambiguous (or no core) and are left out.
        if (cellPoints.size() == 2) {
          search.points()[cellPoints[0]].segments.push_back(segments.size());
          search.points()[cellPoints[1]].segments.push_back(segments.size());
          segments.emplace_back(cellPoints[0], cellPoints[1]);
        }
      }
    }
  }
  // Chain segments through shared points: start at line ends (one segment), then close loops.
  auto& points = search.points();
  std::vector<bool> used(segments.size(), false);
  PolylineSet out;
  auto walk = [&](std::size_t start) {
    std::vector<std::size_t> chain = {start};
    std::size_t at = start;
    for (;;) {
      std::size_t next = segments.size();
      for (std::size_t s : points[at].segments)
        if (!used[s]) next = s;
      if (next == segments.size()) break;
      used[next] = true;
      at = segments[next].first == at ? segments[next].second : segments[next].first;
      chain.push_back(at);
    }
    if (chain.size() < std::max<std::size_t>(options.minPoints, 2)) return;
    std::vector<std::uint32_t> line;
    for (std::size_t p : chain) {
      line.push_back(static_cast<std::uint32_t>(out.pointsLps.size()));
      out.pointsLps.push_back(g.lpsFromIjk(points[p].ijk).cast<float>());
    }
    out.lines.push_back(std::move(line));
  };
  for (std::size_t p = 0; p < points.size(); ++p)
    if (points[p].segments.size() == 1 && !used[points[p].segments[0]]) walk(p);
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!used[s]) walk(segments[s].first);
  return out;
}

}  // namespace flowlens::analysis
