#include "flowlens/render/TransparencyReference.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flowlens::render {
namespace {

constexpr int kDirections[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};  // (column, row) steps
constexpr float kInfinite = 3.0e38f;

float continuityOneWay(const Fragment& i, const Fragment& j, float dx, float dy, float radius,
                       const TransparencyParameters& p) {
  const float predicted = i.depthMm + dx * i.depthGradient.x + dy * i.depthGradient.y;
  const float epsZ = std::abs(predicted - j.depthMm) / radius;
  const float epsN = 1.0f - glm::dot(i.normalView, j.normalView);
  return p.weightDepth * epsZ + p.weightNormal * epsN;
}

float continuity(const Fragment& i, const Fragment& j, float dx, float dy, float radius,
                 const TransparencyParameters& p) {
  if (i.component != j.component) return kInfinite;
  return 0.5f *
         (continuityOneWay(i, j, dx, dy, radius, p) + continuityOneWay(j, i, -dx, -dy, radius, p));
}

bool better(float e, std::uint32_t index, float bestE, std::uint32_t bestIndex) {
  return e < bestE || (e == bestE && index < bestIndex);
}

float shapeProfile(float u, const TransparencyParameters& p) {
  if (p.profile == ProfileFunction::Exponential)
    return (std::exp(-p.p * (1 - u) * (1 - u)) - std::exp(-p.p)) / (1 - std::exp(-p.p));
  if (p.profile == ProfileFunction::Power) return std::pow(u, p.p);
  return u;
}

}  // namespace

std::vector<NeighbourLinks> referenceNeighbours(const FragmentLayers& l, float radius,
                                                const TransparencyParameters& p) {
  std::vector<NeighbourLinks> out(l.fragments.size(),
                                  {kNoNeighbour, kNoNeighbour, kNoNeighbour, kNoNeighbour});
  for (int y = 0; y < l.height; ++y) {
    for (int x = 0; x < l.width; ++x) {
      const std::size_t pixel = std::size_t(y) * l.width + x;
      const std::uint32_t firstA = l.first[pixel], countA = l.count[pixel];
      for (std::uint32_t a = firstA; a < firstA + countA; ++a) {
        for (int d = 0; d < 4; ++d) {
          const int qx = x + kDirections[d][0], qy = y + kDirections[d][1];
          if (qx < 0 || qy < 0 || qx >= l.width || qy >= l.height) continue;
          const std::size_t q = std::size_t(qy) * l.width + qx;
          const float dx = float(kDirections[d][0]), dy = float(kDirections[d][1]);
          std::uint32_t best = kNoNeighbour;
          float bestE = kInfinite;
          for (std::uint32_t b = l.first[q]; b < l.first[q] + l.count[q]; ++b) {
            const float e = continuity(l.fragments[a], l.fragments[b], dx, dy, radius, p);
            if (e < kInfinite && better(e, b, bestE, best)) bestE = e, best = b;
          }
          if (best == kNoNeighbour) continue;
          bool mutual = true;
          for (std::uint32_t a2 = firstA; a2 < firstA + countA && mutual; ++a2) {
            if (a2 == a) continue;
            const float e2 = continuity(l.fragments[a2], l.fragments[best], dx, dy, radius, p);
            if (better(e2, a2, bestE, a)) mutual = false;
          }
          if (mutual) out[a][static_cast<std::size_t>(d)] = best;
        }
      }
    }
  }
  return out;
}

ReferenceTransparency referenceTransparency(const FragmentLayers& l,
                                            const std::vector<NeighbourLinks>& neighbours,
                                            const TransparencyParameters& p,
                                            const std::vector<glm::vec3>& meshColours,
                                            const glm::vec3& background) {
  const std::size_t n = l.fragments.size();
  std::vector<glm::vec3> fields(n);
  std::vector<unsigned> free(n, 7u);
  // The layer index of fragment a and the pixel of each fragment.
  std::vector<std::uint32_t> layer(n), pixelOf(n);
  for (std::size_t pixel = 0; pixel < l.first.size(); ++pixel) {
    for (std::uint32_t k = 0; k < l.count[pixel]; ++k) {
      layer[l.first[pixel] + k] = k;
      pixelOf[l.first[pixel] + k] = static_cast<std::uint32_t>(pixel);
    }
  }
  for (std::size_t a = 0; a < n; ++a) {
    const Fragment& f = l.fragments[a];
    const auto& nb = neighbours[a];
    float alpha = p.s, beta = 0.0f, gamma = 0.0f;
    if (p.style == TransparencyStyle::AngleBased) alpha = p.s + (1 - p.s) * (1 - f.facing);
    if (p.style == TransparencyStyle::NormalVariation) {
      float variation = 0.0f;
      for (auto b : nb)
        if (b != kNoNeighbour)
          variation = std::max(variation, 1.0f - glm::dot(f.normalView, l.fragments[b].normalView));
      alpha = p.s + (1 - p.s) * std::min(1.0f, p.normalVariationGain * variation);
    }
    if (p.style == TransparencyStyle::Smart) {
      const auto count = l.count[pixelOf[a]];
      if (p.alphaInitialisation == AlphaInitialisation::LayerAdaptive)
        alpha = 1.0f - std::pow(1.0f - p.s, 1.0f / float(count));
      const int linked = int(
          std::count_if(nb.begin(), nb.end(), [](std::uint32_t b) { return b != kNoNeighbour; }));
      if (linked < 4) beta = 1.0f, free[a] &= ~2u;
      for (auto b : nb) {
        if (b == kNoNeighbour) continue;
        if (layer[a] < layer[b]) gamma = 1.0f, free[a] &= ~4u;
        if (layer[a] > layer[b] && linked == 4) beta = 0.0f, free[a] &= ~2u;
      }
    }
    fields[a] = {alpha, beta, gamma};
  }
  if (p.style == TransparencyStyle::Smart) {
    std::vector<glm::vec3> next(n);
    for (int k = 0; k < p.iterations; ++k) {
      for (std::size_t a = 0; a < n; ++a) {
        const glm::vec3 f = fields[a];
        float sumAlpha = 0.0f, maxBeta = 0.0f, maxGamma = 0.0f;
        int m = 0;
        for (auto b : neighbours[a]) {
          if (b == kNoNeighbour) continue;
          sumAlpha += fields[b].x - f.x;
          maxBeta = std::max(maxBeta, fields[b].y);
          maxGamma = std::max(maxGamma, fields[b].z);
          ++m;
        }
        glm::vec3 out = f;
        if (m > 0) {
          if (free[a] & 1u) out.x = f.x + p.lambdaAlpha * sumAlpha / float(m);
          if (free[a] & 2u) out.y = std::max(f.y, maxBeta - p.lambdaBeta);
          if (free[a] & 4u) out.z = std::max(f.z, maxGamma - p.lambdaGamma);
        }
        next[a] = out;
      }
      fields.swap(next);
    }
  }
  ReferenceTransparency result;
  result.fields = fields;
  result.opacity.resize(n);
  result.colour.resize(l.first.size());
  for (std::size_t pixel = 0; pixel < l.first.size(); ++pixel) {
    float transmittance = 1.0f;
    glm::vec3 c(0.0f);
    for (std::uint32_t a = l.first[pixel]; a < l.first[pixel] + l.count[pixel]; ++a) {
      const glm::vec3 f = fields[a];
      const float beta = shapeProfile(f.y, p), gamma = shapeProfile(f.z, p);
      const float ahat = (1 - gamma) * (f.x + (1 - f.x) * beta);
      result.opacity[a] = ahat;
      const Fragment& fragment = l.fragments[a];
      const glm::vec3 ci = meshColours.at(fragment.mesh) * (0.3f + 0.7f * fragment.facing);
      c += transmittance * ahat * ci;
      transmittance *= 1 - ahat;
    }
    result.colour[pixel] = c + transmittance * background;
  }
  return result;
}

}  // namespace flowlens::render
