find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
find_library(FFTW3F_THREADS_LIBRARY NAMES fftw3f_threads REQUIRED)
flowlens_add_module(preprocess
  SOURCES src/PhaseUnwrapping.cpp src/TemporalUnwrap.cpp src/LaplacianUnwrap.cpp
          src/ConsistencyCleanup.cpp src/StaticTissueMask.cpp src/EddyCurrentCorrection.cpp
          src/RobustFit.cpp src/EdgeBands.cpp src/NeumannPoisson.cpp
          src/CorrectionPipeline.cpp src/NoiseEstimate.cpp
  PUBLIC_DEPS core
  PRIVATE_DEPS ${FFTW3F_THREADS_LIBRARY} PkgConfig::FFTW3F)
