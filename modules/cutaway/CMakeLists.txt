flowlens_add_module(cutaway
  SOURCES src/CutConfiguration.cpp src/Annealing.cpp
  PUBLIC_DEPS core)
