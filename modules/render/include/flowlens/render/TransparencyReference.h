#pragma once
// The transparency operators on the CPU, from a read-back illustration buffer: the same neighbour
// search, initial and boundary conditions, diffusion and compositing as the GPU passes, written
// plainly, so tests can compare both on the same fragments.

#include <vector>

#include "flowlens/render/Renderer.h"

namespace flowlens::render {

// Neighbour links by thesis Algorithm 2 with the symmetrised measure of Eq. 12-15.
std::vector<NeighbourLinks> referenceNeighbours(const FragmentLayers& layers, float sceneRadiusMm,
                                                const TransparencyParameters& parameters);

struct ReferenceTransparency {
  std::vector<glm::vec3> fields;  // per fragment: alpha, beta, gamma after the diffusion
  std::vector<float> opacity;     // per fragment: the opacity it composites with
  std::vector<glm::vec3> colour;  // per pixel
};

ReferenceTransparency referenceTransparency(const FragmentLayers& layers,
                                            const std::vector<NeighbourLinks>& neighbours,
                                            const TransparencyParameters& parameters,
                                            const std::vector<glm::vec3>& meshColours,
                                            const glm::vec3& background);

}  // namespace flowlens::render
