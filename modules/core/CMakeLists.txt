flowlens_add_module(core
  SOURCES src/Geometry.cpp src/FlowSeries.cpp src/Polynomial3.cpp src/AtomicOutput.cpp src/OutputSafety.cpp src/InputFiles.cpp
          src/ContentHash.cpp src/Progress.cpp src/VoxelArray.cpp
          src/EncodingTransform.cpp src/PatientSlice.cpp src/BackgroundPriority.cpp src/CutShape.cpp
          src/TerminalText.cpp src/Utf8.cpp src/OptionSpec.cpp src/NumberText.cpp src/SeparableFilter.cpp
  PUBLIC_DEPS Eigen3::Eigen Threads::Threads)
# The one place the software version reaches the code (provenance, cache keys).
target_compile_definitions(flowlens_core PUBLIC FLOWLENS_VERSION="${PROJECT_VERSION}")
