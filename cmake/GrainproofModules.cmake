# One CMake target per module, linked along the dependency graph, and a build step that enforces it.
#
#   grainproof_module(NAME DIRS dir... [HEADER_ONLY] [DEPS module...] [LINK_PUBLIC target...] [LINK_PRIVATE target...]
#                     [PUBLIC_HEADERS file...] [EXCLUDE_SOURCES file...])
#
# A module owns the sources of its folders. It may include only headers of its own folders and of the modules
# it depends on, directly or through them: DEPS must name modules defined before it, so the graph has no cycle
# by construction, and a build step (cmake/check_layers.cmake) fails the build when a file of the module
# includes a header of any other module (an upward include, or a sideways one not declared). PUBLIC_HEADERS is the
# module's part of the installed header set; a public header may include only public headers.
set(GRAINPROOF_CHECK_LAYERS ${CMAKE_CURRENT_LIST_DIR}/check_layers.cmake)

function(grainproof_module name)
  cmake_parse_arguments(M "HEADER_ONLY" "" "DIRS;DEPS;LINK_PUBLIC;LINK_PRIVATE;PUBLIC_HEADERS;EXCLUDE_SOURCES" ${ARGN})
  set(allowed ${name})
  foreach(dep IN LISTS M_DEPS)
    get_property(known GLOBAL PROPERTY GRAINPROOF_MODULES)
    if(NOT dep IN_LIST known)
      message(FATAL_ERROR "module ${name}: DEPS names '${dep}', which is not a module defined before it (modules: ${known})")
    endif()
    get_property(dep_allowed GLOBAL PROPERTY GRAINPROOF_MODULE_${dep}_ALLOWED)
    list(APPEND allowed ${dep_allowed})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set_property(GLOBAL APPEND PROPERTY GRAINPROOF_MODULES ${name})
  set_property(GLOBAL PROPERTY GRAINPROOF_MODULE_${name}_ALLOWED ${allowed})

  set(sources "")
  set(files "")
  foreach(dir IN LISTS M_DIRS)
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
    set_property(GLOBAL APPEND PROPERTY GRAINPROOF_MODULE_DIRS "${rel}=${name}")
    file(GLOB cpp CONFIGURE_DEPENDS ${dir}/*.cpp)
    file(GLOB hpp CONFIGURE_DEPENDS ${dir}/*.hpp)
    list(APPEND sources ${cpp})
    list(APPEND files ${cpp} ${hpp})
  endforeach()
  foreach(x IN LISTS M_EXCLUDE_SOURCES)
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${x})
  endforeach()

  set(target grainproof_${name})
  if(M_HEADER_ONLY)
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  else()
    add_library(${target} STATIC ${sources})
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    set(scope PUBLIC)
  endif()
  add_library(grainproof::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/grainproof>)
  foreach(dep IN LISTS M_DEPS)
    target_link_libraries(${target} ${scope} grainproof_${dep})
  endforeach()
  if(M_LINK_PUBLIC)
    target_link_libraries(${target} ${scope} ${M_LINK_PUBLIC})
  endif()
  if(M_LINK_PRIVATE)
    if(M_HEADER_ONLY)
      message(FATAL_ERROR "module ${name}: a header-only module has no private links")
    endif()
    target_link_libraries(${target} PRIVATE ${M_LINK_PRIVATE})
  endif()
  set(public "")
  foreach(h IN LISTS M_PUBLIC_HEADERS)
    list(APPEND public ${CMAKE_CURRENT_SOURCE_DIR}/${h})
  endforeach()
  if(public)
    target_sources(${target} ${scope} FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES ${public})
  endif()
  set_property(GLOBAL APPEND PROPERTY GRAINPROOF_PUBLIC_HEADERS ${public})

  # The layering check: re-run whenever a file of the module changes.
  set(config ${CMAKE_CURRENT_BINARY_DIR}/${target}.layers.cmake)
  file(WRITE ${config} "set(MODULE ${name})\nset(ALLOWED \"${allowed}\")\nset(FILES \"${files}\")\nset(PUBLIC \"${public}\")\n")
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${target}.layers.stamp)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DCONFIG=${config} -DMODULES=${CMAKE_BINARY_DIR}/grainproof_modules.cmake
            -DROOT=${PROJECT_SOURCE_DIR} -DSTAMP=${stamp} -P ${GRAINPROOF_CHECK_LAYERS}
    DEPENDS ${files} ${config} ${GRAINPROOF_CHECK_LAYERS} ${CMAKE_BINARY_DIR}/grainproof_modules.cmake
    COMMENT "Checking the includes of module ${name} against its dependencies (${allowed})" VERBATIM)
  add_custom_target(${target}_layers DEPENDS ${stamp})
  add_dependencies(${target} ${target}_layers)
endfunction()

# After the last module: the folder -> module map that the checks read.
function(grainproof_finish_modules)
  get_property(dirs GLOBAL PROPERTY GRAINPROOF_MODULE_DIRS)
  get_property(public GLOBAL PROPERTY GRAINPROOF_PUBLIC_HEADERS)
  set(content "set(MODULE_DIRS \"${dirs}\")\nset(ALL_PUBLIC \"${public}\")\n")
  set(out ${CMAKE_BINARY_DIR}/grainproof_modules.cmake)
  if(EXISTS ${out})
    file(READ ${out} old)
  endif()
  if(NOT old STREQUAL content)
    file(WRITE ${out} "${content}")
  endif()
endfunction()
