#include "ShaderProgram.h"

#include <glm/gtc/type_ptr.hpp>
#include <set>
#include <sstream>

#include "BufferBindings.h"
#include "flowlens/render/GlContext.h"
#include "flowlens/render/Scene.h"

namespace flowlens::render::detail {
namespace {

template <class Slot, std::size_t n>
void appendDefines(const std::string& prefix, const GlslName<Slot> (&names)[n], std::string& out) {
  for (const auto& g : names)
    out += "#define " + prefix + g.name + " " + std::to_string(static_cast<GLuint>(g.slot)) + "\n";
}

// `#include "file.glsl"` lines replaced by the file (recursively, each file once); the binding
// and texture unit names of BufferBindings.h defined after `#version`.
void appendWithIncludes(std::string_view name, std::set<std::string, std::less<>>& included,
                        std::string& out) {
  if (!included.insert(std::string(name)).second) return;
  std::istringstream in{std::string(embeddedShader(name))};
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("#include \"", 0) == 0) {
      const auto end = line.find('"', 10);
      appendWithIncludes(line.substr(10, end - 10), included, out);
      continue;
    }
    out += line + "\n";
    if (line.rfind("#version", 0) == 0) {
      out += "#define MAX_CUTAWAYS " + std::to_string(kMaxCutaways) + "\n";
      appendDefines("BINDING_", kBindingNames, out);
      appendDefines("TEXTURE_", kTextureUnitNames, out);
    }
  }
}

std::string withIncludes(std::string_view name) {
  std::set<std::string, std::less<>> included;
  std::string out;
  appendWithIncludes(name, included, out);
  return out;
}

}  // namespace

ShaderProgram::ShaderProgram(const GlFunctions& gl,
                             const std::vector<std::pair<GLenum, std::string>>& stages)
    : gl_(gl), program_(gl.CreateProgram()) {
  std::vector<GLuint> shaders;
  for (const auto& [stage, file] : stages) {
    const std::string source = withIncludes(file);
    const char* text = source.c_str();
    const GLuint shader = gl.CreateShader(stage);
    gl.ShaderSource(shader, 1, &text, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[4096];
      gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
      gl.DeleteShader(shader);
      throw RenderError("shader " + file + " does not compile: " + log);
    }
    gl.AttachShader(program_, shader);
    shaders.push_back(shader);
  }
  gl.LinkProgram(program_);
  for (GLuint s : shaders) gl.DeleteShader(s);
  GLint ok = 0;
  gl.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    gl.GetProgramInfoLog(program_, sizeof log, nullptr, log);
    throw RenderError("shader program (" + stages.front().second + ", ...) does not link: " + log);
  }
}

ShaderProgram::~ShaderProgram() { gl_.DeleteProgram(program_); }

GLint ShaderProgram::location(const char* name) const {
  return gl_.GetUniformLocation(program_, name);
}
void ShaderProgram::set(const char* name, int value) const { gl_.Uniform1i(location(name), value); }
void ShaderProgram::set(const char* name, unsigned value) const {
  gl_.Uniform1ui(location(name), value);
}
void ShaderProgram::set(const char* name, float value) const {
  gl_.Uniform1f(location(name), value);
}
void ShaderProgram::set(const char* name, const glm::vec3& v) const {
  gl_.Uniform3f(location(name), v.x, v.y, v.z);
}
void ShaderProgram::set(const char* name, const glm::mat4& m) const {
  gl_.UniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}

void ShaderProgram::set(const char* name, const std::vector<glm::vec4>& values) const {
  if (!values.empty())
    gl_.Uniform4fv(location(name), static_cast<GLsizei>(values.size()),
                   glm::value_ptr(values.front()));
}

}  // namespace flowlens::render::detail
