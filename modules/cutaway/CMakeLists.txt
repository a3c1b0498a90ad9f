flowlens_add_module(cutaway
  SOURCES src/CutConfiguration.cpp src/Annealing.cpp src/CutawayFile.cpp
  PUBLIC_DEPS core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
