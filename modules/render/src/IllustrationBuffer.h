#pragma once
// Internal: the GPU side of one illustration-buffer frame: its storage buffers and the passes
// fill, sort, connect, initialise, solve and compose (shaders/*.comp.glsl, fill.frag.glsl).

#include <vector>

#include "BufferPool.h"
#include "GlFunctions.h"
#include "GpuScene.h"
#include "ShaderProgram.h"
#include "flowlens/render/Renderer.h"

namespace flowlens::render::detail {

// One stored fragment, bytes (shaders/fragment_layout.glsl in std430).
inline constexpr std::size_t kFragmentBytes = 48;

struct IllustrationPrograms {
  explicit IllustrationPrograms(const GlFunctions& gl);
  ShaderProgram fill, sort, connect, initialise, solve, compose;
};

class IllustrationBuffer {
 public:
  IllustrationBuffer(const GlFunctions& gl, const IllustrationPrograms& programs, BufferPool& pool,
                     int width, int height, std::size_t storageLimitBytes);

  // Fill and sort; `times` gets clear, fill and sort. Returns the number of fill passes.
  int build(const Scene& scene, const GpuScene& meshes, const Camera& camera,
            std::size_t initialCapacity, PassTimes& times);
  // Instead of build(), for layers that another pass writes (the cutaway objective's removal):
  // room for `fragments` sorted fragments, their links and the per-pixel ranges.
  void reserveLayers(std::size_t fragments);
  void connect(float sceneRadius, const TransparencyParameters& p, PassTimes& times);
  void initialiseAndSolve(const TransparencyParameters& p, PassTimes& times);
  std::vector<glm::vec3> compose(const TransparencyParameters& p,
                                 const std::vector<glm::vec3>& meshColours,
                                 const glm::vec3& background, PassTimes& times);

  FragmentLayers readLayers() const;
  std::vector<NeighbourLinks> readNeighbours() const;
  std::vector<glm::vec3> readFields() const;
  std::size_t fragmentCount() const { return total_; }
  std::size_t capacity() const { return capacity_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Binds the fragment lists, the sorted layers and the links (for passes of other techniques
  // on the same buffer), and the latest transparency fields.
  void bindLayers() const;
  GLuint fields() const { return fields_[currentFields_]; }
  GLuint sortedFragments() const { return sorted_; }
  GLuint pixelFirst() const { return first_; }
  GLuint pixelCount() const { return count_; }

 private:
  GLuint makeBuffer(const std::string& role, std::size_t bytes) { return pool_.get(role, bytes); }
  const GlFunctions& gl_;
  const IllustrationPrograms& programs_;
  BufferPool& pool_;
  int width_, height_;
  std::size_t limitFragments_;
  std::size_t total_ = 0, capacity_ = 0;
  GLuint counters_ = 0, heads_ = 0, unsorted_ = 0, sorted_ = 0, first_ = 0, count_ = 0;
  GLuint neighbours_ = 0, fields_[2] = {0, 0}, meshColours_ = 0, colours_ = 0;
  int currentFields_ = 0;  // which of fields_ holds the latest values
};

}  // namespace flowlens::render::detail
