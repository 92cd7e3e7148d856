# The command line is two executables, so that only rendering loads VTK:
# `rotavg` (average, generate, markers; core only) and `rotavg-render` (the render and
# compare commands: VTK, GL, OSMesa), which `rotavg render` and `rotavg
# compare` exec from rotavg's own folder (or ../libexec/rotavg). rotavg_cli
# holds what both share.
add_library(rotavg_cli STATIC cli/cli_app.cpp cli/confidence_options.cpp cli/input_options.cpp
                              cli/selection_options.cpp cli/sibling_program.cpp)
target_include_directories(rotavg_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotavg_cli PUBLIC rotavg::core CLI11::CLI11)

# `rotavg`: the headless command line. Its commands are compiled once, for it
# and rotavg-dynamic; only main.cpp differs between the two (ROTAVG_STATIC).
add_library(rotavg_commands OBJECT cli/average_command.cpp cli/average_groups.cpp
                                   cli/results_table.cpp cli/confidence_output.cpp
                                   cli/samples_output.cpp cli/generate_command.cpp
                                   cli/markers_command.cpp cli/markers_list.cpp)
target_link_libraries(rotavg_commands PUBLIC rotavg_cli)
add_executable(rotavg cli/main.cpp)
target_link_libraries(rotavg PRIVATE rotavg_commands rotavg_cli)
# Linked statically (C and C++ runtimes, OpenMP): resolving shared libraries'
# symbols and faulting in their pages was most of `rotavg --version` (issue 9;
# tests/bench_cli). Not for rotavg-render or the GUI, which share the runtime
# with VTK and Qt. rotavg calls nothing of glibc that needs its shared parts
# (NSS, iconv, dlopen; see cli/no_offload.cpp for libgomp's dlopen).
option(ROTAVG_STATIC_CLI "Link rotavg statically" ON)
if(ROTAVG_STATIC_CLI AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT ROTAVG_SANITIZE)
  target_sources(rotavg PRIVATE cli/no_offload.cpp cli/mat_twin.cpp)
  target_link_options(rotavg PRIVATE -static -Wl,--wrap=dlopen)
  target_compile_definitions(rotavg PRIVATE ROTAVG_STATIC=1)
  set_target_properties(rotavg PROPERTIES ROTAVG_STATIC ON)  # tests/cli/render_launch_test.cpp
  # `rotavg-dynamic`: the same program, for MAT-files (cli/mat_twin.hpp).
  add_executable(rotavg-dynamic cli/main.cpp)
  target_link_libraries(rotavg-dynamic PRIVATE rotavg_commands rotavg_cli)
  target_link_options(rotavg-dynamic PRIVATE -static-libstdc++ -static-libgcc)
  add_dependencies(rotavg rotavg-dynamic)  # built together: rotavg runs it
  install(TARGETS rotavg-dynamic RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/rotavg
          COMPONENT Runtime)
endif()
if(ROTAVG_RENDER)
  foreach(program rotavg rotavg-dynamic)
    if(TARGET ${program})
      target_sources(${program} PRIVATE cli/render_launcher.cpp)
      target_compile_definitions(${program} PRIVATE ROTAVG_HAVE_RENDER=1)
    endif()
  endforeach()

  # `rotavg-render`: `rotavg render` in a process of its own, next to rotavg.
  # The OSMesa glX* redirection first, before VTK and libGL on the link line
  # (install_osmesa_backend() checks it at run time); only this headless
  # process links it, never the GUI.
  add_executable(rotavg-render cli/render/main.cpp cli/render/render_command.cpp
                               cli/render/render_args.cpp cli/render/image_check.cpp
                               cli/render/compare_command.cpp cli/render/plot_command.cpp
                               cli/render/plot_spec.cpp cli/render/group_figures.cpp)
  target_link_libraries(rotavg-render PRIVATE rotavg::render_osmesa rotavg::render rotavg_cli)

  # Installed off PATH, in ../libexec/rotavg (render_launcher.cpp looks there),
  # beside its private shared library, which it finds through $ORIGIN.
  set(ROTAVG_LIBEXEC_DIR ${CMAKE_INSTALL_LIBEXECDIR}/rotavg)
  set_target_properties(rotavg-render PROPERTIES INSTALL_RPATH "$ORIGIN")
  install(TARGETS rotavg-render rotavg_render_osmesa
          RUNTIME DESTINATION ${ROTAVG_LIBEXEC_DIR} COMPONENT Runtime
          LIBRARY DESTINATION ${ROTAVG_LIBEXEC_DIR} COMPONENT Runtime NAMELINK_SKIP)
endif()
install(TARGETS rotavg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
if(ROTAVG_RENDER AND ROTAVG_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
