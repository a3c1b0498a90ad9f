flowlens_add_module(pipeline
  SOURCES src/CaseParameters.cpp src/ParameterSchema.cpp src/StageCache.cpp src/CorrectionStage.cpp
          src/SegmentationStage.cpp src/AnalysisStage.cpp src/ProcessCase.cpp src/Case.cpp
          src/CaseExport.cpp src/CaseFiles.cpp src/CaseMetrics.cpp src/PhantomCase.cpp
          src/StudyScan.cpp src/PlaneFlow.cpp src/PhantomOptions.cpp src/CaseWallShear.cpp src/CasePulseWave.cpp
          src/CasePressure.cpp
  PUBLIC_DEPS core dicom phantom preprocess segment analysis io nlohmann_json::nlohmann_json)
