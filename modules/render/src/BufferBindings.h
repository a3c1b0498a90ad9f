#pragma once
// Internal: the storage-buffer binding of every illustration-buffer and LIC buffer, in one table.
// ShaderProgram defines BINDING_<NAME> from it in every shader, and shaders/buffers_*.glsl
// declare each buffer once with its binding and layout, in groups that a pass includes as it
// needs them (Mesa counts every declared block against the 16 a stage may have); C++ binds
// through bind() below.

#include <cstdint>

#include "GlFunctions.h"

namespace flowlens::render::detail {

enum class Binding : GLuint {
  Counters,          // fragment count, sorted count, deepest list
  Heads,             // per pixel: the first fragment of its fill list
  Unsorted,          // fragments as filled
  Sorted,            // fragments sorted front to back, per pixel contiguous
  PixelFirst,        // per pixel: its first sorted fragment
  PixelCount,        // per pixel: its number of layers
  Neighbours,        // per sorted fragment: the linked fragment left, right, up, down
  Fields,            // per sorted fragment: transparency alpha, beta, gamma, which are free
  FieldsNext,        // the next iteration's fields
  MeshColours,       // per mesh: RGBA
  Colours,           // per pixel: the composed colour
  LicRho,            // per sorted fragment: the texture rho
  LicFlux,           // per sorted fragment: the flux (g, h), two halves
  LicInitialNoise,   // per sorted fragment: the noise rho^0
  LicDirection,      // per sorted fragment: the unit screen flow (x, y)
  LicScalar,         // per sorted fragment: the colour scalar
  LicNoisePoint,     // per sorted fragment: where the noise is sampled, the octaves' weight
  LicNoiseLowering,  // per sorted fragment: the noise's lowering at its pixel
  SurfaceVertices,   // every mesh's vertices: LPS position (xyz), scalar (w)
  SurfaceVectors,    // every mesh's vertices: the vector field (LPS)
  SurfaceTriangles,  // every mesh's triangles: three vertex indices into SurfaceVertices
  SurfaceMeshes,     // per mesh: its first triangle in SurfaceTriangles
  Partials,          // per work group of a reduction: partial sums
  UncutFragments,    // the cutaway objective's captured layers: sorted fragments
  UncutFirst,        // ... per pixel: its first captured fragment
  UncutCount,        // ... per pixel: its number of captured layers
  UncutInterest,     // ... per captured fragment: its interest
  MeshCuttable,      // per mesh: 1 where a cutaway may cut it
};

// A binding or texture unit and the name GLSL knows it by.
template <class Slot>
struct GlslName {
  Slot slot;
  const char* name;  // BINDING_<name> or TEXTURE_<name>
};
inline constexpr GlslName<Binding> kBindingNames[] = {
    {Binding::Counters, "COUNTERS"},
    {Binding::Heads, "HEADS"},
    {Binding::Unsorted, "UNSORTED"},
    {Binding::Sorted, "SORTED"},
    {Binding::PixelFirst, "PIXEL_FIRST"},
    {Binding::PixelCount, "PIXEL_COUNT"},
    {Binding::Neighbours, "NEIGHBOURS"},
    {Binding::Fields, "FIELDS"},
    {Binding::FieldsNext, "FIELDS_NEXT"},
    {Binding::MeshColours, "MESH_COLOURS"},
    {Binding::Colours, "COLOURS"},
    {Binding::LicRho, "LIC_RHO"},
    {Binding::LicFlux, "LIC_FLUX"},
    {Binding::LicInitialNoise, "LIC_INITIAL_NOISE"},
    {Binding::LicDirection, "LIC_DIRECTION"},
    {Binding::LicScalar, "LIC_SCALAR"},
    {Binding::LicNoisePoint, "LIC_NOISE_POINT"},
    {Binding::LicNoiseLowering, "LIC_NOISE_LOWERING"},
    {Binding::SurfaceVertices, "SURFACE_VERTICES"},
    {Binding::SurfaceVectors, "SURFACE_VECTORS"},
    {Binding::SurfaceTriangles, "SURFACE_TRIANGLES"},
    {Binding::SurfaceMeshes, "SURFACE_MESHES"},
    {Binding::Partials, "PARTIALS"},
    {Binding::UncutFragments, "UNCUT_FRAGMENTS"},
    {Binding::UncutFirst, "UNCUT_FIRST"},
    {Binding::UncutCount, "UNCUT_COUNT"},
    {Binding::UncutInterest, "UNCUT_INTEREST"},
    {Binding::MeshCuttable, "MESH_CUTTABLE"},
};

// The texture unit of every storage buffer that a pass reads as a buffer texture
// (BufferTexture.h); ShaderProgram defines TEXTURE_<NAME> from it.
enum class TextureUnit : GLuint {
  Sorted,      // the sorted fragments, as Binding::Sorted (three RGBA32UI texels each)
  Fields,      // the transparency fields of the current iteration
  Neighbours,  // the links, as Binding::Neighbours
};

inline constexpr GlslName<TextureUnit> kTextureUnitNames[] = {
    {TextureUnit::Sorted, "SORTED"},
    {TextureUnit::Fields, "FIELDS"},
    {TextureUnit::Neighbours, "NEIGHBOURS"},
};

inline void bind(const GlFunctions& gl, Binding binding, GLuint buffer) {
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, static_cast<GLuint>(binding), buffer);
}

}  // namespace flowlens::render::detail
