# `rotavg`: the headless command line.
file(GLOB ROTAVG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(rotavg ${ROTAVG_CLI_SOURCES})
target_include_directories(rotavg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotavg PRIVATE rotavg::core CLI11::CLI11)
if(ROTAVG_RENDER)
  # `rotavg render` lives in cli/render/ and links rotavg::render (OSMesa path).
  file(GLOB ROTAVG_CLI_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/render/*.cpp)
  if(ROTAVG_CLI_RENDER_SOURCES)
    target_sources(rotavg PRIVATE ${ROTAVG_CLI_RENDER_SOURCES})
    # The OSMesa glX* redirection first, before VTK and libGL on the link line;
    # only this headless process links it, never the GUI.
    target_link_libraries(rotavg PRIVATE rotavg::render_osmesa rotavg::render)
    target_compile_definitions(rotavg PRIVATE ROTAVG_HAVE_RENDER=1)
  endif()
endif()
if(ROTAVG_RENDER AND ROTAVG_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
