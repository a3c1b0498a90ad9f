find_package(DCMTK REQUIRED CONFIG)
flowlens_add_module(dicom
  SOURCES src/VendorStyle.cpp src/DicomAttributes.cpp src/PhantomStudyWriter.cpp
          src/EnhancedMrWriter.cpp src/DcmtkCodecs.cpp src/VendorRecognition.cpp
          src/StudyScanner.cpp src/ImportPlanner.cpp src/ImportDecoder.cpp
          src/DicomPreScan.cpp src/SiemensEncoding.cpp
  PUBLIC_DEPS core phantom
  PRIVATE_DEPS DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls DCMTK::ofstd)
target_compile_definitions(flowlens_dicom PRIVATE FLOWLENS_VERSION="${PROJECT_VERSION}")
