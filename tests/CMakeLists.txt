find_package(GTest REQUIRED)
find_package(DCMTK REQUIRED CONFIG)  # the bad-input tests edit DICOM copies
include(GoogleTest)

add_library(flowlens_test_support STATIC support/TestSupport.cpp)
target_include_directories(flowlens_test_support PUBLIC support)
target_link_libraries(flowlens_test_support PUBLIC FlowLens::core FlowLens::phantom FlowLens::dicom
                      FlowLens::io GTest::gtest)
target_compile_definitions(flowlens_test_support PUBLIC
  FLOWLENS_CLI="$<TARGET_FILE:flowlens-cli>" FLOWLENS_TEST_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}/integration")
# Issue 12's vortex-detection score of a processed phantom case (also used by bench/).
add_library(flowlens_vortex_case_score STATIC support/VortexCaseScore.cpp)
target_include_directories(flowlens_vortex_case_score PUBLIC support)
target_link_libraries(flowlens_vortex_case_score PUBLIC flowlens_test_support FlowLens::phantom
                      FlowLens::io)

flowlens_add_gtest(core_tests
  SOURCES unit/core/GeometryTest.cpp unit/core/AtomicOutputTest.cpp unit/core/ParallelForTest.cpp
          unit/core/Polynomial3Test.cpp unit/core/InputSafetyTest.cpp unit/core/PatientSliceTest.cpp
          unit/core/BackgroundPriorityTest.cpp unit/core/TerminalTextTest.cpp
          unit/core/OptionSpecTest.cpp
  DEPS FlowLens::core flowlens_test_support)
flowlens_add_gtest(phantom_tests
  SOURCES unit/phantom/PhantomFieldTest.cpp unit/phantom/ForwardModelTest.cpp
          unit/phantom/VortexTruthTest.cpp
  DEPS FlowLens::phantom flowlens_test_support)
# The .vti files we write are checked with VTK's own reader.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
flowlens_add_gtest(io_tests
  SOURCES unit/io/FileFormatsTest.cpp
  DEPS FlowLens::io flowlens_test_support VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
flowlens_add_gtest(dicom_tests
  SOURCES unit/dicom/RoundTripTest.cpp unit/dicom/BadInputTest.cpp
          unit/dicom/CancellationTest.cpp unit/dicom/HeaderFieldsTest.cpp
  DEPS FlowLens::dicom flowlens_test_support DCMTK::dcmdata)
flowlens_add_gtest(analysis_tests
  SOURCES unit/analysis/VortexCriteriaTest.cpp unit/analysis/PodTest.cpp
          unit/analysis/FlowQuantificationTest.cpp unit/analysis/VortexRegionsTest.cpp
          unit/analysis/PodVersusGaussianTest.cpp unit/analysis/VortexCoreLinesTest.cpp
          unit/analysis/CriterionNoiseTest.cpp unit/analysis/SurfaceFlowTest.cpp
          unit/analysis/StatisticsTest.cpp unit/analysis/VortexDetectionTest.cpp
          unit/analysis/VelocityNoiseTest.cpp unit/analysis/ParticleTracesTest.cpp
          unit/analysis/FlowConsistencyTest.cpp unit/analysis/WallShearStressTest.cpp
          unit/analysis/PulseWaveVelocityTest.cpp unit/analysis/RelativePressureTest.cpp
          unit/analysis/DivergenceFreeProjectionTest.cpp
  DEPS FlowLens::analysis FlowLens::phantom FlowLens::segment flowlens_test_support)
flowlens_add_gtest(segment_tests
  SOURCES unit/segment/SegmentationTest.cpp unit/segment/IsosurfaceTest.cpp
          unit/segment/VesselSurfaceTest.cpp unit/segment/CentrelineTest.cpp
  DEPS FlowLens::segment FlowLens::phantom flowlens_test_support)
flowlens_add_gtest(residual_vorticity_tests
  SOURCES unit/analysis/ResidualVorticityAgreementTest.cpp
  DEPS FlowLens::analysis
  LABEL slow)
# Checked against a peer tool or data it wrote (dcm2niix, pydicom, dciodvfy, DCMTK's and GDCM's
# converters, the independent pydicom writer).
flowlens_add_gtest(peer_tests
  SOURCES integration/PeerToolsTest.cpp integration/VendorConventionsTest.cpp
          integration/DicomdirTest.cpp integration/CharacterSetTest.cpp
  DEPS FlowLens::dicom flowlens_test_support
  LABEL peers)
flowlens_add_gtest(cli_tests
  SOURCES integration/CliTest.cpp integration/ProcessPipelineTest.cpp
          integration/SafetyTest.cpp integration/CliDocsTest.cpp integration/EncodingCheckTest.cpp
          integration/CohortTest.cpp integration/RegressTest.cpp integration/ReportTest.cpp
          integration/CaseTest.cpp integration/PathlinesTest.cpp integration/WallShearTest.cpp
          integration/PulseWaveTest.cpp integration/PressureTest.cpp
  DEPS flowlens_test_support FlowLens::analysis FlowLens::io FlowLens::render FlowLens::pipeline
       FlowLens::phantom
       FlowLens::cohort FlowLens::qa FlowLens::report
  LABEL integration)
target_link_libraries(cli_tests PRIVATE flowlens_cli_commands)
target_compile_definitions(cli_tests PRIVATE FLOWLENS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(cli_tests flowlens-cli)
add_dependencies(peer_tests flowlens-cli)
flowlens_add_gtest(preprocess_tests
  SOURCES unit/preprocess/UnwrapTest.cpp unit/preprocess/EddyCurrentTest.cpp
          unit/preprocess/FrameNoiseCorrelationTest.cpp unit/preprocess/NeumannPoissonTest.cpp
  DEPS FlowLens::preprocess flowlens_test_support)
# The accuracy goals of the issues, on phantoms and independent studies: vortex detection (issue
# 12, 33), phase unwrapping and eddy-current correction, the clinical numbers (issue 33).
flowlens_add_gtest(goal_tests
  SOURCES goal/VortexDetectionGoalTest.cpp goal/CorrectionGoalTest.cpp goal/ClinicalNumbersTest.cpp
  DEPS flowlens_vortex_case_score FlowLens::preprocess FlowLens::phantom
  LABEL goal)
target_compile_definitions(goal_tests PRIVATE FLOWLENS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(goal_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/preprocess)
add_dependencies(goal_tests flowlens-cli)
flowlens_add_gtest(pipeline_tests
  SOURCES unit/pipeline/CaseParametersTest.cpp unit/pipeline/ParameterSchemaTest.cpp
          unit/pipeline/CaseFilesTest.cpp unit/pipeline/PlaneFlowTest.cpp
  DEPS FlowLens::pipeline flowlens_test_support)
# The review layer without a display (no Qt): the session, picking, brushing, the banner.
flowlens_add_gtest(review_tests
  SOURCES unit/review/ReviewSessionTest.cpp unit/review/DegreeOfInterestTest.cpp
          unit/review/PatientBannerTest.cpp unit/review/VortexPickingTest.cpp
          unit/review/EditHistoryTest.cpp unit/review/PlanePlacementTest.cpp
          unit/review/SliceQuantityTest.cpp unit/review/CrossSectionTest.cpp
          unit/review/PlaneTableTest.cpp unit/review/PathlineSceneTest.cpp
          unit/review/PathlineParticlesTest.cpp
  DEPS FlowLens::review FlowLens::phantom flowlens_test_support)
# The command table and its parser (app/cli/CommandLine.h), in-process.
flowlens_add_gtest(command_line_tests
  SOURCES unit/cli/CommandLineTest.cpp
  DEPS flowlens_cli_commands FlowLens::dicom FlowLens::pipeline FlowLens::render FlowLens::review)
flowlens_add_gtest(cohort_tests
  SOURCES unit/cohort/CohortManifestTest.cpp
  DEPS FlowLens::cohort flowlens_test_support)
flowlens_add_gtest(cutaway_tests
  SOURCES unit/cutaway/AnnealingTest.cpp
  DEPS FlowLens::cutaway)
flowlens_add_gtest(render_tests
  SOURCES render/RendererTest.cpp render/TransparencyTest.cpp render/RenderTestSupport.cpp render/FillReferenceTest.cpp
          render/LicTest.cpp render/BackgroundRendererTest.cpp render/CutawayTest.cpp
          render/CutawayObjectiveTest.cpp render/CutawaySearchTest.cpp render/CutawayEditingTest.cpp
          render/AnnotationsTest.cpp
  DEPS FlowLens::render FlowLens::cutaway)
flowlens_add_gtest(render_regression_tests
  SOURCES render/RenderRegressionTest.cpp render/ImageComparison.cpp render/RenderTestSupport.cpp
  DEPS FlowLens::render FlowLens::io flowlens_test_support
  LABEL integration)
target_compile_definitions(render_regression_tests PRIVATE
  FLOWLENS_RENDER_BASELINES="${CMAKE_CURRENT_SOURCE_DIR}/render/baselines"
  FLOWLENS_RENDER_FAILURES="${CMAKE_BINARY_DIR}/render-failures")
add_dependencies(render_regression_tests flowlens-cli)

# The workstation under Xvfb (a GLX context of OpenGL 4.5 core on llvmpipe).
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(gui_tests gui/WorkstationTest.cpp)
set_target_properties(gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(gui_tests PRIVATE flowlens_workstation Qt6::Test)
target_compile_definitions(gui_tests PRIVATE FLOWLENS_CLI="$<TARGET_FILE:flowlens-cli>"
                           FLOWLENS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(gui_tests flowlens-cli)
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME Workstation.Gui
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:gui_tests>)
set_tests_properties(Workstation.Gui PROPERTIES LABELS "gui;integration" TIMEOUT 600
                     ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/gui-test-cache;XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/gui-test-config")
# The same at twice the pixel density (a 4K screen's device pixel ratio), on a screen that holds
# the 1366 x 768 window at 2732 x 1536 pixels.
add_test(NAME Workstation.GuiAtDevicePixelRatio2
         COMMAND ${XVFB_RUN} -a -s "-screen 0 3000x1800x24" $<TARGET_FILE:gui_tests>)
set_tests_properties(Workstation.GuiAtDevicePixelRatio2 PROPERTIES LABELS "gui;integration"
                     TIMEOUT 600
                     ENVIRONMENT "QT_SCALE_FACTOR=2;XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/gui-test-cache-dpr2;XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/gui-test-config-dpr2")
# The PACS client against a real Orthanc started on loopback (tests/support/OrthancServer).
add_library(flowlens_orthanc_server STATIC support/OrthancServer.cpp)
target_include_directories(flowlens_orthanc_server PUBLIC support)
target_link_libraries(flowlens_orthanc_server PUBLIC flowlens_test_support
                      nlohmann_json::nlohmann_json)
flowlens_add_gtest(pacs_tests
  SOURCES integration/PacsTest.cpp
  DEPS flowlens_orthanc_server
  LABEL peers)
