# The Qt 6 workstation. Qt lives only here; the views and panels are a library so that the GUI
# tests (tests/gui) drive the same widgets the binary shows.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets Concurrent Charts)
set(CMAKE_AUTOMOC ON)
add_library(flowlens_workstation STATIC
  CaseController.cpp ChartSupport.cpp CohortView.cpp CurvesView.cpp CutawayPanel.cpp MainWindow.cpp
  MainWindowPlanes.cpp ParameterPanel.cpp
  CrossSectionView.cpp PlaneFlowView.cpp PodSpectrumView.cpp ScatterPlot.cpp SliceView.cpp
  SlicePainting.cpp StudyBrowser.cpp View3D.cpp)
target_include_directories(flowlens_workstation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(flowlens_workstation PRIVATE ${FLOWLENS_WARNINGS})
target_link_libraries(flowlens_workstation PUBLIC FlowLens::pipeline FlowLens::review FlowLens::report
                      FlowLens::cohort FlowLens::render
                      Qt6::Widgets Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Charts)
add_executable(flowlens main.cpp)
target_compile_options(flowlens PRIVATE ${FLOWLENS_WARNINGS})
target_link_libraries(flowlens PRIVATE flowlens_workstation)
