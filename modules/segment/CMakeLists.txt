find_package(ITK 5.2 REQUIRED COMPONENTS ITKCommon ITKConnectedComponents ITKLabelMap
             ITKBinaryMathematicalMorphology ITKMathematicalMorphology)
include(${ITK_USE_FILE})
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore)
flowlens_add_module(segment
  SOURCES src/Pcmra.cpp src/Thresholds.cpp src/MaskMorphology.cpp src/VesselSegmentation.cpp
          src/VesselSurface.cpp src/ContourMesh.cpp src/Isosurface.cpp
  PUBLIC_DEPS core preprocess
  PRIVATE_DEPS ${ITK_LIBRARIES} ${VTK_LIBRARIES})
