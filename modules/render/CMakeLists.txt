find_package(OpenGL REQUIRED COMPONENTS EGL)
# OSMesa is opened at run time (GlContext.cpp); only its header is needed here.
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
flowlens_add_module(render
  SOURCES src/GlContext.cpp src/GlFunctions.cpp src/ShaderProgram.cpp src/GpuScene.cpp
          src/Camera.cpp src/Renderer.cpp src/Shapes.cpp src/Scene.cpp src/Transparency.cpp src/IllustrationBuffer.cpp
          src/TransparencyReference.cpp src/DisplayStyle.cpp src/Lic.cpp src/LicTexture.cpp
          src/BackgroundRenderer.cpp src/Cutaways.cpp src/CutawayObjective.cpp
          src/CutawaySearch.cpp src/CutawayEditing.cpp src/Annotations.cpp src/RenderOptions.cpp
  PUBLIC_DEPS core cutaway
  PRIVATE_DEPS OpenGL::EGL ${CMAKE_DL_LIBS})
target_include_directories(flowlens_render PRIVATE ${OSMESA_INCLUDE_DIR})
include(EmbedShaders)
flowlens_embed_shaders(flowlens_render ${PROJECT_SOURCE_DIR}/shaders)
