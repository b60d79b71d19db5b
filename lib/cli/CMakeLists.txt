# The one executable: grainproof <subcommand>. A thin layer over the library.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(grainproof ${CLI_SOURCES})
target_link_libraries(grainproof PRIVATE grainproof_lib grainproof_theory CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(grainproof PRIVATE GRAINPROOF_VERSION="${PROJECT_VERSION}")
install(TARGETS grainproof RUNTIME DESTINATION bin)
