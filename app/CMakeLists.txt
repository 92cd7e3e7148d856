# rotavg_cli: the command line's top level and input options.
add_library(rotavg_cli STATIC cli/cli_app.cpp cli/input_options.cpp)
target_include_directories(rotavg_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotavg_cli PUBLIC rotavg::core CLI11::CLI11)

# `rotavg`: the headless command line.
add_executable(rotavg cli/main.cpp cli/average_command.cpp cli/generate_command.cpp)
target_link_libraries(rotavg PRIVATE rotavg_cli)
if(ROTAVG_RENDER)
  # `rotavg render` lives in cli/render/ and links rotavg::render (OSMesa path).
  target_sources(rotavg PRIVATE cli/render/render_command.cpp cli/render/render_args.cpp)
  # The OSMesa glX* redirection first, before VTK and libGL on the link line;
  # only this headless process links it, never the GUI.
  target_link_libraries(rotavg PRIVATE rotavg::render_osmesa rotavg::render)
  target_compile_definitions(rotavg PRIVATE ROTAVG_HAVE_RENDER=1)
endif()
if(ROTAVG_RENDER AND ROTAVG_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
