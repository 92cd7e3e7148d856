# rotavg::render — the VTK scene of a data set and its averages, snapshots and
# figure export. No Qt, no OSMesa: the OSMesa redirection is the separate
# rotavg::render_osmesa, for headless processes only (see osmesa.hpp).
set(ROTAVG_VTK_COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel CommonTransforms FiltersSources
    RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation RenderingGL2PSOpenGL2
    IOImage IOExportGL2PS ImagingCore
    ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2 InteractionStyle)  # 2-D plots
find_package(VTK REQUIRED COMPONENTS ${ROTAVG_VTK_COMPONENTS})
find_package(X11 REQUIRED)  # the x11 backend checks the display before VTK aborts on it
find_package(PNG REQUIRED)  # reading images to compare (VTK's reader crashes on bad files)
find_package(OSMesa QUIET)  # VTK's FindOSMesa.cmake; else the plain library name
if(TARGET OSMesa::OSMesa)
  set(ROTAVG_OSMESA_LIBRARY OSMesa::OSMesa)
else()
  set(ROTAVG_OSMESA_LIBRARY OSMesa)
endif()

add_library(rotavg_render STATIC
    src/box_axes.cpp src/colors.cpp src/creation_date.cpp src/display_options.cpp
    src/figure_keys.cpp src/image_compare.cpp src/offscreen_context.cpp src/offscreen_window.cpp src/png_read.cpp
    src/plot_chart.cpp src/plot_envelope.cpp src/plot_items.cpp src/plot_layout.cpp src/plot_output.cpp src/plot_ticks.cpp src/sample_series.cpp src/live_plot.cpp
    src/legend_rows.cpp src/number_text.cpp src/scene.cpp src/scene_actors.cpp src/scene_assembly.cpp
    src/scene_camera.cpp src/scene_data.cpp src/scene_part.cpp src/snapshot.cpp src/text_lines.cpp
    src/vector_fixups.cpp src/vector_overlay.cpp src/vector_text.cpp src/views.cpp
    src/vtk_errors.cpp src/world_parts.cpp src/x11_probe.cpp
    src/confidence_part.cpp src/outlier_crosses.cpp src/figure_request.cpp src/plot_gaps.cpp)
add_library(rotavg::render ALIAS rotavg_render)
target_include_directories(rotavg_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rotavg_render PUBLIC rotavg::core ${VTK_LIBRARIES} PRIVATE X11::X11 PNG::PNG)
set_target_properties(rotavg_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
vtk_module_autoinit(TARGETS rotavg_render MODULES ${VTK_LIBRARIES})

# Shared, so its glX* definitions come before libGL's in the process's lookup
# order when it is linked before VTK: a headless executable (rotavg-render, the
# render tests) lists rotavg::render_osmesa first on its own link line.
add_library(rotavg_render_osmesa SHARED osmesa/osmesa_backend.cpp)
add_library(rotavg::render_osmesa ALIAS rotavg_render_osmesa)
target_link_libraries(rotavg_render_osmesa PUBLIC rotavg_render PRIVATE ${ROTAVG_OSMESA_LIBRARY} ${CMAKE_DL_LIBS})
