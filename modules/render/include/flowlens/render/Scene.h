#pragma once
// What the renderer draws: triangle meshes in LPS mm with a colour each and, for the flow
// texture, a vector and a scalar per vertex; the cutaways that remove part of them from the
// picture; and the RGBA image it returns.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <utility>
#include <vector>

#include "flowlens/core/CutShape.h"
#include "flowlens/core/TriangleMesh.h"

namespace flowlens::render {

// What a mesh is, for the rules that depend on it: the flow texture samples a vessel wall's
// velocity inside the lumen, an automatic cutaway opens the vessel to show vortices or a
// selection, a marker (the cursor) is never cut.
enum class MeshRole { Vessel, Vortex, Selection, Marker, Other };

struct SceneMesh {
  SceneMesh() = default;
  SceneMesh(std::string meshName, TriangleMesh triangles, const glm::vec3& meshColour,
            MeshRole meshRole = MeshRole::Other)
      : name(std::move(meshName)), mesh(std::move(triangles)), colour(meshColour), role(meshRole) {}
  std::string name;                    // for messages ("vessel", "lambda2 track 1")
  TriangleMesh mesh;                   // LPS mm, per-vertex unit normals
  glm::vec3 colour{0.8f, 0.8f, 0.8f};  // linear RGB 0..1
  MeshRole role = MeshRole::Other;
  // Optional, one per point: the vector field the LIC texture follows (LPS, any unit: only its
  // direction along the surface counts) and the scalar it can be coloured by (e.g. cm/s).
  std::vector<glm::vec3> vectorsLps;
  std::vector<float> scalars;
  // Optional, one per point: the degree of interest the cutaway objective weighs the surface by
  // (positive: wanted in view; negative: in the way; 0: neither).
  std::vector<float> interest;
  // The scene's cutaways remove this mesh's inside (false: what a cutaway is meant to reveal,
  // e.g. a vortex behind the vessel wall).
  bool cuttable = true;
};

// A region left out of the picture (thesis chapter 3's cutaway primitives; a clip box or plane):
// every style draws nothing of a cuttable mesh inside it.
struct Cutaway {
  CutShape shape = CutShape::Sphere;
  glm::vec3 centreLps{0.0f};
  // The primitive's axes in LPS, unit and orthogonal (columns): a cuboid's edges; a cylinder's
  // axis is the third; a half-space removes what lies on the third's side of the centre.
  glm::mat3 axesLps{1.0f};
  // mm: a sphere's radius is x; a cuboid's half sizes along the axes are x, y, z; a cylinder's
  // radius is x and its half length z; a half-space has none.
  glm::vec3 halfSizeMm{10.0f};
};

// The most cutaways one scene may hold (the shaders' uniform arrays are this long).
inline constexpr int kMaxCutaways = 16;

struct Scene {
  std::vector<SceneMesh> meshes;
  std::vector<Cutaway> cutaways;
  // Where a cutaway meets a cuttable surface, a band this wide (mm) just outside it is drawn as
  // the cut line, in amber (shaders/cut_line.glsl); 0: no cut lines. A cutaway that passes
  // within the width of a surface without cutting it marks it too.
  float cutLineWidthMm = 0.0f;
  // Bounding box of every point (LPS mm); a unit box at the origin when empty.
  std::pair<glm::vec3, glm::vec3> bounds() const;
  // The radius of a sphere about `point` that holds the whole scene (the camera's near and far
  // planes enclose it), mm.
  float radiusAround(const glm::vec3& point) const;
};

// The cut lines' width where the user asks for them without saying how wide, mm.
inline constexpr float kDefaultCutLineWidthMm = 1.5f;

// 8-bit RGBA, row 0 at the top of the image.
struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4
  const std::uint8_t* at(int x, int y) const { return &pixels[4 * (std::size_t(y) * width + x)]; }
};

}  // namespace flowlens::render
