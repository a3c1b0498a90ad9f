find_package(CLI11 2 REQUIRED CONFIG)
# The command table and its parser, shared with the tests that check docs/cli.md against it.
add_library(flowlens_cli_commands STATIC CommandLine.cpp CommandTable.cpp)
target_compile_options(flowlens_cli_commands PRIVATE ${FLOWLENS_WARNINGS})
target_include_directories(flowlens_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flowlens_cli_commands PUBLIC FlowLens::core PRIVATE CLI11::CLI11
                      FlowLens::dicom FlowLens::pacs FlowLens::pipeline FlowLens::render
                      FlowLens::review)

add_executable(flowlens-cli main.cpp HelpCommand.cpp ProgressLine.cpp PhantomCommand.cpp
               InfoCommand.cpp ImportCommand.cpp ProcessCommand.cpp RenderCommand.cpp
               RenderCutaways.cpp CohortCommand.cpp RegressCommand.cpp SelfProcess.cpp
               ReportCommand.cpp PacsCommand.cpp)
target_compile_options(flowlens-cli PRIVATE ${FLOWLENS_WARNINGS})
target_link_libraries(flowlens-cli PRIVATE flowlens_cli_commands FlowLens::core
                      FlowLens::phantom FlowLens::dicom FlowLens::io FlowLens::preprocess
                      FlowLens::analysis FlowLens::pipeline FlowLens::review FlowLens::report
                      FlowLens::cohort FlowLens::qa FlowLens::pacs FlowLens::render
                      FlowLens::cutaway)
