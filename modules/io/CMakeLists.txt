find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOImage)
find_package(ZLIB REQUIRED)  # to check compressed .vtp blocks before VTK reads them
flowlens_add_module(io
  SOURCES src/VtiFile.cpp src/RawAppendedVti.cpp src/VtpFile.cpp src/PngFile.cpp src/ImageDifference.cpp src/PvdFile.cpp src/FrameCollection.cpp src/StudyJson.cpp src/StudyExport.cpp
          src/CsvTable.cpp src/CsvFile.cpp
  PUBLIC_DEPS core nlohmann_json::nlohmann_json
  PRIVATE_DEPS ${VTK_LIBRARIES} ZLIB::ZLIB)
