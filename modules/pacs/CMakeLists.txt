find_package(DCMTK REQUIRED CONFIG)
flowlens_add_module(pacs
  SOURCES src/PacsPeer.cpp src/Association.cpp src/DimseClient.cpp src/StudyRetrieve.cpp
          src/StudyMove.cpp
          src/PacsCommandOptions.cpp
  PUBLIC_DEPS core
  PRIVATE_DEPS DCMTK::dcmnet DCMTK::dcmdata DCMTK::ofstd nlohmann_json::nlohmann_json)
