# libFuzzer targets (FLOWLENS_BUILD_FUZZ=ON, clang only): bash fuzz/run.sh builds and runs them.

find_package(DCMTK REQUIRED CONFIG)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore)

# flowlens_add_fuzzer(NAME SOURCE... DEPS...): a libFuzzer executable (libFuzzer's main); the
# arguments ending in .cpp are sources, the others libraries to link.
function(flowlens_add_fuzzer name)
  set(sources ${ARGN})
  list(FILTER sources INCLUDE REGEX "\\.cpp$")
  set(deps ${ARGN})
  list(FILTER deps EXCLUDE REGEX "\\.cpp$")
  add_executable(${name} ${sources})
  target_compile_options(${name} PRIVATE ${FLOWLENS_WARNINGS} -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${deps})
endfunction()

flowlens_add_fuzzer(fuzz_dicom_file FuzzDicomFile.cpp DicomMutations.cpp FlowLens::dicom DCMTK::dcmdata
                    DCMTK::oflog)
flowlens_add_fuzzer(fuzz_vtp_file FuzzVtpFile.cpp FlowLens::io VTK::CommonCore)
# Debian's ITK 5.2 headers refuse clang ("Unsupported compiler" in itk_compiler_detection.h), so
# flowlens_pipeline (which links segment, i.e. ITK) cannot be built here: compile the pipeline
# sources under test (the parameters and the schema they are checked by) directly, with the
# headers they need, and link only the modules they call.
flowlens_add_fuzzer(fuzz_parameters FuzzParameters.cpp
                    ${PROJECT_SOURCE_DIR}/modules/pipeline/src/CaseParameters.cpp
                    ${PROJECT_SOURCE_DIR}/modules/pipeline/src/ParameterSchema.cpp
                    FlowLens::preprocess FlowLens::dicom FlowLens::analysis
                    nlohmann_json::nlohmann_json)
target_include_directories(fuzz_parameters PRIVATE
  $<TARGET_PROPERTY:flowlens_pipeline,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:flowlens_io,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:flowlens_segment,INTERFACE_INCLUDE_DIRECTORIES>)
