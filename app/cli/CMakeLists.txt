add_executable(flowlens-cli main.cpp CliArgs.cpp ProgressLine.cpp PhantomCommand.cpp
               InfoCommand.cpp ImportCommand.cpp ProcessCommand.cpp RenderCommand.cpp
               RenderCutaways.cpp CohortCommand.cpp RegressCommand.cpp
               SelfProcess.cpp ReportCommand.cpp)
target_compile_options(flowlens-cli PRIVATE ${FLOWLENS_WARNINGS})
target_link_libraries(flowlens-cli PRIVATE FlowLens::core FlowLens::phantom FlowLens::dicom
                      FlowLens::io FlowLens::preprocess FlowLens::analysis FlowLens::pipeline
                      FlowLens::review FlowLens::report FlowLens::cohort FlowLens::qa
                      FlowLens::render FlowLens::cutaway)
