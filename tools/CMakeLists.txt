# Command-line tools over the core library.
add_executable(fluidbed-tool fluidbed-tool.cpp)
target_link_libraries(fluidbed-tool PRIVATE fluidbed_core)
target_compile_options(fluidbed-tool PRIVATE ${FLUIDBED_WARNINGS})
set_target_properties(fluidbed-tool PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
