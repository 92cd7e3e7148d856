# rotavg::widgets — the Qt6 widgets of rotavg-gui: the VTK view (our own
# QOpenGLWidget host; Debian's VTK Qt module is Qt5 and is not linked), the
# panels and the main window. Depends on rotavg::core and rotavg::render.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets Concurrent)
find_package(VTK REQUIRED COMPONENTS RenderingOpenGL2 RenderingUI InteractionStyle)

# The window (main_window) lays out and wires the pieces; each piece owns its
# actions and state. The headers are listed too: AUTOMOC finds their Q_OBJECTs
# only among the target's sources (they are not next to the .cpp files).
set(ROTAVG_WIDGETS_SOURCES
    src/brushed_rows.cpp src/data_panel.cpp src/dataset.cpp src/display_panel.cpp src/dock_layout.cpp
    src/export_action.cpp src/figure_export.cpp
    src/figure_job.cpp src/file_dialogs.cpp src/render_command_line.cpp
    src/format_dialog.cpp src/help_menu.cpp src/help_text.cpp src/load_job.cpp src/load_progress.cpp src/loader.cpp
    src/main_window.cpp src/methods_panel.cpp src/recent_files_menu.cpp src/results_export.cpp
    src/playback.cpp src/plot_panel.cpp src/plot_view.cpp
    src/sample_model.cpp src/sample_order.cpp src/samples.cpp src/samples_export.cpp src/session.cpp src/window_settings.cpp src/scene_view.cpp
    src/selection_sync.cpp src/vtk_view.cpp src/subset_model.cpp src/subset_job.cpp
    src/active_subset.cpp src/equivalent_command.cpp src/box_select.cpp src/frozen_column.cpp
    src/table_copy.cpp src/groups_model.cpp src/groups_panel.cpp src/group_figures.cpp src/marker_choice.cpp
    src/marker_chooser.cpp src/marker_preview.cpp)
set(ROTAVG_WIDGETS_HEADERS
    brushed_rows.hpp data_panel.hpp dataset.hpp display_panel.hpp dock_layout.hpp export_action.hpp
    job.hpp figure_export.hpp figure_job.hpp file_dialogs.hpp render_command_line.hpp format_dialog.hpp
    help_menu.hpp help_text.hpp load_job.hpp load_progress.hpp loader.hpp main_window.hpp methods_panel.hpp
    playback.hpp plot_panel.hpp plot_view.hpp
    recent_files_menu.hpp results_export.hpp sample_model.hpp samples.hpp samples_export.hpp session.hpp
    scene_view.hpp selection_sync.hpp vtk_view.hpp subset_model.hpp subset_job.hpp
    active_subset.hpp equivalent_command.hpp box_select.hpp frozen_column.hpp table_copy.hpp
    groups_model.hpp groups_panel.hpp group_figures.hpp marker_choice.hpp marker_chooser.hpp marker_preview.hpp)
list(TRANSFORM ROTAVG_WIDGETS_HEADERS PREPEND include/rotavg/widgets/)
add_library(rotavg_widgets STATIC ${ROTAVG_WIDGETS_SOURCES} ${ROTAVG_WIDGETS_HEADERS}
            ${PROJECT_SOURCE_DIR}/resources/rotavg.qrc)
add_library(rotavg::widgets ALIAS rotavg_widgets)
set_target_properties(rotavg_widgets PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(rotavg_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rotavg_widgets
    PUBLIC rotavg::core rotavg::render Qt6::Widgets Qt6::OpenGLWidgets
           VTK::RenderingOpenGL2 VTK::RenderingUI VTK::InteractionStyle
    PRIVATE Qt6::Concurrent)
vtk_module_autoinit(TARGETS rotavg_widgets
    MODULES VTK::RenderingOpenGL2 VTK::RenderingUI VTK::InteractionStyle)
# Export Figure runs rotavg-render (FigureJob), found next to the executable,
# as installed (render_command_line.cpp): no build-tree path is compiled in.
if(ROTAVG_RENDER)
  add_dependencies(rotavg_widgets rotavg-render)
endif()
