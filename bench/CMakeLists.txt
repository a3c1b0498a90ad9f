# Benchmarks print figures next to a peer; they are never run as tests (bench/README.md).
add_executable(import_stages import_stages.cpp)
target_compile_options(import_stages PRIVATE ${FLOWLENS_WARNINGS})
target_link_libraries(import_stages PRIVATE FlowLens::dicom FlowLens::io)
add_executable(correction_stages correction_stages.cpp)
target_compile_options(correction_stages PRIVATE ${FLOWLENS_WARNINGS})
target_link_libraries(correction_stages PRIVATE FlowLens::preprocess FlowLens::phantom FlowLens::dicom)
