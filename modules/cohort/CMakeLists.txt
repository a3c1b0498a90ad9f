flowlens_add_module(cohort
  SOURCES src/CohortManifest.cpp src/Cohort.cpp src/CohortReport.cpp
  PUBLIC_DEPS core analysis io pipeline report nlohmann_json::nlohmann_json)
