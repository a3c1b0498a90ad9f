find_package(DCMTK REQUIRED CONFIG)
find_package(OpenJPEG REQUIRED CONFIG)  # JPEG 2000, which Debian's DCMTK cannot decode
find_package(ZLIB REQUIRED)  # to check deflated data sets before DCMTK inflates them
flowlens_add_module(dicom
  SOURCES src/VendorStyle.cpp src/DicomAttributes.cpp src/PhantomStudyWriter.cpp
          src/EnhancedMrWriter.cpp src/DcmtkSetup.cpp src/VendorRecognition.cpp
          src/StudyScanner.cpp src/ImportPlanner.cpp src/ImportDecoder.cpp
          src/DicomPreScan.cpp src/SiemensEncoding.cpp src/Jpeg2000.cpp src/TextDecoding.cpp
          src/PrivateDictionary.cpp src/ImportCommandOptions.cpp
  PUBLIC_DEPS core phantom
  PRIVATE_DEPS DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls DCMTK::ofstd openjp2 ZLIB::ZLIB)
