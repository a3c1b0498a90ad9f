# Benchmarks print figures next to a peer; they are never run as tests (bench/README.md).
add_executable(import_stages import_stages.cpp)
target_compile_options(import_stages PRIVATE ${FLOWLENS_WARNINGS})
target_link_libraries(import_stages PRIVATE FlowLens::dicom FlowLens::io)
add_executable(correction_stages correction_stages.cpp)
target_compile_options(correction_stages PRIVATE ${FLOWLENS_WARNINGS})
target_link_libraries(correction_stages PRIVATE FlowLens::preprocess FlowLens::phantom FlowLens::dicom)
add_executable(vortex_criteria vortex_criteria.cpp)
target_compile_options(vortex_criteria PRIVATE ${FLOWLENS_WARNINGS})
target_link_libraries(vortex_criteria PRIVATE FlowLens::analysis FlowLens::phantom FlowLens::dicom)
add_executable(analysis_stages analysis_stages.cpp)
target_compile_options(analysis_stages PRIVATE ${FLOWLENS_WARNINGS})
target_link_libraries(analysis_stages PRIVATE FlowLens::analysis FlowLens::segment FlowLens::phantom
                      FlowLens::dicom)
