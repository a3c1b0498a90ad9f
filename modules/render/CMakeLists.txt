find_package(OpenGL REQUIRED COMPONENTS EGL)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
flowlens_add_module(render
  SOURCES src/GlContext.cpp src/GlFunctions.cpp src/ShaderProgram.cpp src/GpuScene.cpp
          src/Camera.cpp src/Renderer.cpp src/Shapes.cpp src/Scene.cpp src/Transparency.cpp src/IllustrationBuffer.cpp
          src/TransparencyReference.cpp
  PUBLIC_DEPS core
  PRIVATE_DEPS OpenGL::EGL ${OSMESA_LIBRARY})
include(EmbedShaders)
flowlens_embed_shaders(flowlens_render ${PROJECT_SOURCE_DIR}/shaders)
