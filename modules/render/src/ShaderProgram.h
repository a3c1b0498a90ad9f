#pragma once
// Internal: GLSL programs built from the embedded shaders, with `#include "file.glsl"` resolved
// from the same table (nested, each file once) and the buffer bindings of BufferBindings.h
// defined as BINDING_<NAME>, and MAX_CUTAWAYS as kMaxCutaways (Scene.h).

#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "GlFunctions.h"

namespace flowlens::render::detail {

std::string_view embeddedShader(std::string_view name);  // generated from shaders/*.glsl

class ShaderProgram {
 public:
  // (stage, shader file) pairs, e.g. {GL_VERTEX_SHADER, "mesh.vert.glsl"}. Throws RenderError
  // with the compiler's log on failure.
  ShaderProgram(const GlFunctions& gl, const std::vector<std::pair<GLenum, std::string>>& stages);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { gl_.UseProgram(program_); }
  void set(const char* name, int value) const;
  void set(const char* name, unsigned value) const;
  void set(const char* name, float value) const;
  void set(const char* name, const glm::vec3& value) const;
  void set(const char* name, const glm::mat4& value) const;
  void set(const char* name, const std::vector<glm::vec4>& values) const;  // a vec4 array

 private:
  GLint location(const char* name) const;
  const GlFunctions& gl_;
  GLuint program_ = 0;
};

}  // namespace flowlens::render::detail
