flowlens_add_module(pipeline
  SOURCES src/CaseParameters.cpp src/ParameterSchema.cpp src/StageCache.cpp src/CsvTable.cpp
          src/CorrectionStage.cpp src/SegmentationStage.cpp src/FlowFilter.cpp src/MaskedField.cpp
          src/VortexDetection.cpp src/VesselBox.cpp src/AnalysisStage.cpp src/ProcessCase.cpp src/Case.cpp src/CaseExport.cpp
          src/CaseFiles.cpp src/PhantomCase.cpp src/StudyScan.cpp src/ReviewSession.cpp
          src/DegreeOfInterest.cpp src/PlaneFlow.cpp src/PatientBanner.cpp
          src/VortexPicking.cpp src/Statistics.cpp src/CohortManifest.cpp src/CohortMetrics.cpp
          src/Cohort.cpp src/Regression.cpp src/SvgPlot.cpp src/CaseReport.cpp src/PlanesPicture.cpp src/CohortReport.cpp src/CsvFile.cpp
  PUBLIC_DEPS core dicom phantom preprocess segment analysis nlohmann_json::nlohmann_json
  PRIVATE_DEPS FlowLens::io)
