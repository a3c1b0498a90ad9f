#pragma once
// The colours FlowLens draws a case in, the same in every view and in the CLI's images: the
// vessel a pale blue, each vortex track its own warm, saturated colour, apart from the vessel,
// what the user selected (a picked vortex, brushed voxels) magenta, the cursor green.

#include <array>
#include <glm/vec3.hpp>

namespace flowlens::render {

inline constexpr glm::vec3 kVesselColour{0.62f, 0.72f, 0.86f};

inline constexpr glm::vec3 kSelectionColour{0.86f, 0.0f, 0.63f};
inline constexpr glm::vec3 kCursorColour{0.0f, 1.0f, 0.47f};  // the cursor, in every view

inline constexpr std::array<glm::vec3, 6> kTrackColours = {
    glm::vec3{0.90f, 0.30f, 0.15f}, glm::vec3{0.95f, 0.65f, 0.10f}, glm::vec3{0.75f, 0.15f, 0.45f},
    glm::vec3{0.55f, 0.75f, 0.15f}, glm::vec3{0.95f, 0.45f, 0.55f}, glm::vec3{0.60f, 0.35f, 0.10f}};

// Track 1 takes the first colour; the colours repeat after six tracks.
inline glm::vec3 trackColour(int track) {
  return kTrackColours[static_cast<std::size_t>(track > 1 ? track - 1 : 0) % kTrackColours.size()];
}

}  // namespace flowlens::render
