flowlens_add_module(qa
  SOURCES src/Regression.cpp
  PUBLIC_DEPS core io pipeline report nlohmann_json::nlohmann_json)
