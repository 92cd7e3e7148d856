# Installing rotavg as a desktop application: the package files of
# rotavg::core, the sample data sets, the menu entry and its icons, man pages
# and bash completion made from --help, and the Debian package (cpack.cmake).
# The executables and the library install by rules beside them (app/, core/).
include(CMakePackageConfigHelpers)

# find_package(rotavg) in another project: rotavg::core alone.
set(ROTAVG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rotavg)
install(EXPORT rotavgTargets NAMESPACE rotavg:: DESTINATION ${ROTAVG_CMAKE_DIR}
        COMPONENT Development)
configure_package_config_file(rotavgConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rotavgConfig.cmake
                              INSTALL_DESTINATION ${ROTAVG_CMAKE_DIR})
# 0.x: a new minor version may change the interface.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rotavgConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rotavgConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rotavgConfigVersion.cmake
        DESTINATION ${ROTAVG_CMAKE_DIR} COMPONENT Development)

# The sample data sets, where rotavg-gui looks (../share/rotavg/datasets).
set(ROTAVG_DATASETS_DIR ${CMAKE_INSTALL_DATADIR}/rotavg/datasets)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/datasets/ DESTINATION ${ROTAVG_DATASETS_DIR}
        COMPONENT Runtime FILES_MATCHING PATTERN "*.csv" PATTERN "*.c3d" PATTERN "*.trc")

# Man pages and bash completion, made from each program's --help at build time.
function(rotavg_help_docs target name see_also)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/docs)
  set(scripts help/make-docs.sh help/dump-help.sh help/parse.awk help/to-man.awk help/to-bash.awk)
  add_custom_command(
      OUTPUT ${out}/${name}.help ${out}/${name}.1 ${out}/${name}.bash
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/help/make-docs.sh $<TARGET_FILE:${target}> ${name} ${out}
              "rotavg ${PROJECT_VERSION}" "${see_also}" ${ROTAVG_DATASETS_DIR}
      DEPENDS ${target} ${ARGN} ${scripts}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
      COMMENT "Man page and bash completion of ${name} from its --help" VERBATIM)
  add_custom_target(${name}_docs ALL DEPENDS ${out}/${name}.1 ${out}/${name}.bash)
  install(FILES ${out}/${name}.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT Runtime)
  install(FILES ${out}/${name}.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME ${name} COMPONENT Runtime)
endfunction()

if(TARGET rotavg-gui)
  # `rotavg render --help` is rotavg-render's.
  rotavg_help_docs(rotavg rotavg "rotavg-gui(1)" rotavg-render)
  rotavg_help_docs(rotavg-gui rotavg-gui "rotavg(1)")
elseif(TARGET rotavg-render)
  rotavg_help_docs(rotavg rotavg "" rotavg-render)
else()
  rotavg_help_docs(rotavg rotavg "")
endif()

# The menu entry (opens CSV and TSV files from the file manager) and its icon.
if(TARGET rotavg-gui)
  find_package(Qt6 REQUIRED COMPONENTS Gui)
  add_executable(rotavg_scale_icon scale_icon.cpp)
  target_link_libraries(rotavg_scale_icon PRIVATE rotavg::core Qt6::Gui)
  set(icons ${CMAKE_CURRENT_BINARY_DIR}/icons)
  set(sizes 16 22 24 32 48 64 128 256)
  set(pngs ${sizes})
  list(TRANSFORM pngs REPLACE "(.+)" "${icons}/\\1x\\1/apps/rotavg.png")
  add_custom_command(OUTPUT ${pngs}
      # (In a sanitized build, Qt's allocations left at exit are no error.)
      COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
              $<TARGET_FILE:rotavg_scale_icon> ${PROJECT_SOURCE_DIR}/resources/icons/rotavg.png
              ${icons} rotavg ${sizes}
      DEPENDS rotavg_scale_icon ${PROJECT_SOURCE_DIR}/resources/icons/rotavg.png
      COMMENT "rotavg's icon at the sizes menus use" VERBATIM)
  add_custom_target(rotavg_icons ALL DEPENDS ${pngs})
  install(DIRECTORY ${icons}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor COMPONENT Runtime)
  install(FILES rotavg.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications
          COMPONENT Runtime)
endif()

include(cpack.cmake)
